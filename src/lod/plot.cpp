// The report plot: guaranteed bound (solid: the whole continuum; dots: the chain's levels) and the
// independently measured Hausdorff distance (dashed) against triangle count, log-log, one colour
// per part, with the LOD table underneath — the paper's Figures 10–12. Hand-written SVG.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "boundlod/lod.h"

namespace boundlod {
namespace {

constexpr double kWidth = 960, kLeft = 90, kTop = 50, kPlotW = 640, kPlotH = 420;
constexpr double kRow = 17;  // table row height
// Colour-blind-safe palette (Okabe–Ito), cycled.
constexpr const char* kColors[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"};

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

// x with 4 significant digits, rounded up in the last (a bound printed lower would not be one;
// the CLI's rounded_up, cli/bound_text.cpp, does the same for the terminal).
std::string up_text(double x) {
  std::string s = fmt::format("{:.4g}", x);
  for (int guard = 0; guard < 4 && std::isfinite(x) && x > 0 && std::strtod(s.c_str(), nullptr) < x; ++guard) {
    const double shown = std::strtod(s.c_str(), nullptr);
    s = fmt::format("{:.4g}", shown + std::pow(10.0, std::floor(std::log10(shown)) - 3));
  }
  return s;
}

std::string decade_label(int e, bool count) {
  if (count && e >= 0 && e <= 6) {
    static const char* names[] = {"1", "10", "100", "1k", "10k", "100k", "1M"};
    return names[e];
  }
  return e == 0 ? "1" : fmt::format("1e{}", e);
}

struct Axis {
  double lo, hi;  // log10 of the range ends (whole decades)
  double at(double v, double pixels) const { return (std::log10(v) - lo) / (hi - lo) * pixels; }
};

Axis decades(double min, double max) {
  double lo = std::floor(std::log10(min)), hi = std::ceil(std::log10(max));
  if (hi <= lo) hi = lo + 1;
  return {lo, hi};
}

}  // namespace

std::string lod_report_svg(const LodScene& scene, const std::vector<std::vector<double>>& measured) {
  // Ranges over everything that will be drawn.
  double xmin = 1e300, xmax = 0, ymax = 0, ypos = 1e300;
  size_t rows = 0;
  for (size_t p = 0; p < scene.parts.size(); ++p) {
    const LodChain& c = scene.parts[p].chain;
    rows += c.levels.size();
    xmax = std::max<double>(xmax, c.input_triangles);
    for (auto [t, b] : c.continuum) {
      xmin = std::min<double>(xmin, std::max<uint32_t>(t, 1));
      ymax = std::max(ymax, b);
      if (b > 0) ypos = std::min(ypos, b);
    }
    for (const LodLevel& l : c.levels) {
      if (l.vanished) continue;  // no triangles to place on the axis (a part gone onto the others)
      xmin = std::min<double>(xmin, std::max<uint32_t>(l.triangles, 1));
      if (l.index > 0) ymax = std::max(ymax, l.bound), ypos = std::min(ypos, l.bound);
      if (p < measured.size() && l.index < measured[p].size() && measured[p][l.index] > 0)
        ymax = std::max(ymax, measured[p][l.index]), ypos = std::min(ypos, measured[p][l.index]);
    }
  }
  if (xmax < 1) xmax = 10, xmin = 1;
  if (ymax <= 0) ymax = 1, ypos = 0.1;
  // Bounds of the first collapses can be ~0 (flat regions): show at most six decades.
  const Axis ax = decades(xmin, xmax), ay = decades(std::max(ypos, ymax * 1e-6), ymax);
  const double ylo = std::pow(10.0, ay.lo);
  auto to_x = [&](double t) { return kLeft + ax.at(std::max(t, 1.0), kPlotW); };
  auto to_y = [&](double b) { return kTop + kPlotH - ay.at(b, kPlotH); };

  const double table_top = kTop + kPlotH + 70;
  const double height = table_top + kRow * static_cast<double>(rows + 1) + 20;
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"12\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{2}\" y=\"28\" font-size=\"16\" font-weight=\"bold\">{3} vs triangle count</text>\n",
      kWidth, height, kLeft, measured.empty() ? "Guaranteed bound" : "Guaranteed bound and measured error");

  // Grid, ticks and labels.
  s += fmt::format("<g stroke=\"#ddd\" stroke-width=\"1\">\n");
  for (int e = static_cast<int>(ax.lo); e < static_cast<int>(ax.hi); ++e)
    for (int m = 1; m < 10; ++m) {
      const double x = to_x(m * std::pow(10.0, e));
      s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\"{3}/>\n", x, kTop, kTop + kPlotH,
                       m == 1 ? " stroke=\"#bbb\"" : "");
    }
  for (int e = static_cast<int>(ay.lo); e < static_cast<int>(ay.hi); ++e)
    for (int m = 1; m < 10; ++m) {
      const double y = to_y(m * std::pow(10.0, e));
      s += fmt::format("<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\"{3}/>\n", kLeft, y, kLeft + kPlotW,
                       m == 1 ? " stroke=\"#bbb\"" : "");
    }
  s += "</g>\n";
  s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n", kLeft, kTop,
                   kPlotW, kPlotH);
  for (int e = static_cast<int>(ax.lo); e <= static_cast<int>(ax.hi); ++e) {
    const double x = to_x(std::pow(10.0, e));
    s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"black\"/>\n", x, kTop + kPlotH,
                     kTop + kPlotH + 6);
    s += fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", x, kTop + kPlotH + 20,
                     decade_label(e, true));
  }
  for (int e = static_cast<int>(ay.lo); e <= static_cast<int>(ay.hi); ++e) {
    const double y = to_y(std::pow(10.0, e));
    s += fmt::format("<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"black\"/>\n", kLeft - 6, y,
                     kLeft);
    s += fmt::format("<text x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>\n", kLeft - 9, y + 4,
                     decade_label(e, false));
  }
  s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">triangles (log scale)</text>\n", kLeft + kPlotW / 2,
                   kTop + kPlotH + 40);
  s += fmt::format(
      "<text x=\"22\" y=\"{0}\" text-anchor=\"middle\" transform=\"rotate(-90 22 {0})\">distance to the input, model "
      "units (log scale)</text>\n",
      kTop + kPlotH / 2);

  // Curves, clipped to the plot area.
  s += fmt::format("<clipPath id=\"plot\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>\n", kLeft,
                   kTop, kPlotW, kPlotH);
  s += "<g clip-path=\"url(#plot)\" fill=\"none\" stroke-width=\"1.8\">\n";
  for (size_t p = 0; p < scene.parts.size(); ++p) {
    const LodChain& c = scene.parts[p].chain;
    const char* color = kColors[p % std::size(kColors)];
    std::string pts;
    for (auto [t, b] : c.continuum)
      if (b >= ylo) pts += fmt::format("{:.1f},{:.1f} ", to_x(t), to_y(b));
    if (!pts.empty()) s += fmt::format("<polyline stroke=\"{}\" points=\"{}\"/>\n", color, pts);
    for (const LodLevel& l : c.levels)
      if (l.index > 0 && !l.vanished && l.bound >= ylo)
        s += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\" stroke=\"none\"/>\n",
                         to_x(l.triangles), to_y(l.bound), color);
    if (p < measured.size()) {
      std::string mpts;
      for (const LodLevel& l : c.levels) {
        if (l.vanished || l.index >= measured[p].size() || !(measured[p][l.index] >= ylo)) continue;
        const double x = to_x(l.triangles), y = to_y(measured[p][l.index]);
        mpts += fmt::format("{:.1f},{:.1f} ", x, y);
        s += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"7\" height=\"7\" fill=\"white\" stroke=\"{}\"/>\n",
                         x - 3.5, y - 3.5, color);
      }
      if (!mpts.empty())
        s += fmt::format("<polyline stroke=\"{}\" stroke-dasharray=\"6 4\" points=\"{}\"/>\n", color, mpts);
    }
  }
  s += "</g>\n";

  // Legend, right of the plot.
  double ly = kTop + 10;
  const double lx = kLeft + kPlotW + 20;
  for (size_t p = 0; p < scene.parts.size(); ++p, ly += 18) {
    const char* color = kColors[p % std::size(kColors)];
    s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"14\" height=\"10\" fill=\"{}\"/>\n", lx, ly - 9, color);
    s += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", lx + 20, ly, escape(scene.parts[p].name));
  }
  ly += 10;
  s += fmt::format(
      "<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"black\" stroke-width=\"1.8\"/>"
      "<text x=\"{3}\" y=\"{4}\">guaranteed bound</text>\n",
      lx, ly - 4, lx + 24, lx + 30, ly);
  ly += 18;
  s += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"4\"/><text x=\"{}\" y=\"{}\">LOD level (bound)</text>\n", lx + 12,
                   ly - 4, lx + 30, ly);
  if (!measured.empty()) {
    ly += 18;
    s += fmt::format(
        "<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"black\" stroke-width=\"1.8\" "
        "stroke-dasharray=\"6 4\"/><rect x=\"{3}\" y=\"{4}\" width=\"7\" height=\"7\" fill=\"white\" "
        "stroke=\"black\"/><text x=\"{5}\" y=\"{6}\">measured Hausdorff</text>\n",
        lx, ly - 4, lx + 24, lx + 8.5, ly - 7.5, lx + 30, ly);
  }

  // The LOD table.
  const bool with_measured = !measured.empty();
  static const double cols[] = {kLeft - 60,  kLeft + 120, kLeft + 170, kLeft + 250,
                                kLeft + 340, kLeft + 420, kLeft + 520, kLeft + 610};
  const ViewParams& v = scene.parts.empty() ? ViewParams{} : scene.parts[0].chain.view;
  s += fmt::format(
      "<text x=\"{}\" y=\"{}\" font-weight=\"bold\">LOD table (switching for {} px at {}° vertical "
      "field of view, {} px viewport height)</text>\n",
      cols[0], table_top - 12, v.pixels, v.fov_degrees, v.height_pixels);
  const char* heads[] = {"part", "level", "triangles", "bound", "% of diag", "switch dist.", "coverage", "measured"};
  s += "<g font-family=\"DejaVu Sans Mono, monospace\" font-size=\"11\">\n";
  for (size_t i = 0; i < (with_measured ? 8u : 7u); ++i)
    s += fmt::format("<text x=\"{}\" y=\"{}\" font-weight=\"bold\">{}</text>\n", cols[i], table_top + kRow - 4,
                     heads[i]);
  double y = table_top + 2 * kRow - 4;
  for (size_t p = 0; p < scene.parts.size(); ++p) {
    const LodChain& c = scene.parts[p].chain;
    for (const LodLevel& l : c.levels) {
      const std::string cov = std::isfinite(l.screen_coverage) ? fmt::format("{:.4g}", l.screen_coverage) : "-";
      std::string name = scene.parts[p].name;
      if (name.size() > 26) name = name.substr(0, 25) + "…";
      s += fmt::format("<text x=\"{}\" y=\"{}\" fill=\"{}\">{}</text>", cols[0], y, kColors[p % std::size(kColors)],
                       escape(name));
      s += fmt::format("<text x=\"{}\" y=\"{}\">{}</text><text x=\"{}\" y=\"{}\">{}</text>", cols[1], y, l.index,
                       cols[2], y, l.triangles);
      s += fmt::format("<text x=\"{}\" y=\"{}\">{}</text><text x=\"{}\" y=\"{}\">{}</text>", cols[3], y,
                       up_text(l.bound), cols[4], y, up_text(100 * l.bound_relative));
      s += fmt::format("<text x=\"{}\" y=\"{}\">{}</text><text x=\"{}\" y=\"{}\">{}</text>", cols[5], y,
                       up_text(l.switch_distance), cols[6], y, cov);
      if (with_measured && p < measured.size() && l.index < measured[p].size())
        s += fmt::format("<text x=\"{}\" y=\"{}\">{:.4g}</text>", cols[7], y, measured[p][l.index]);
      s += "\n";
      y += kRow;
    }
  }
  s += "</g>\n</svg>\n";
  return s;
}

}  // namespace boundlod
