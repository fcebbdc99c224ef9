// `boundlod lod IN -o OUT.glb [--levels K | --errors e1,e2,…] [--max-bound P%] [--pixels P] [--fov DEG]
// [--height PX] [--format glb|obj|ply] [--texture FILE] [--report report.json] [--measure] [--json]
// [--quiet|--verbose]`:
// each part simplified on its own, sampled into an LOD chain with switching distances (§7.2); a
// scene's halving levels share their triangle targets across its parts (build_scene_lod_chains).
#include <fmt/core.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "boundlod/error.h"
#include "boundlod/io.h"
#include "boundlod/lod.h"
#include "boundlod/measure.h"
#include "boundlod/simplify.h"
#include "boundlod/stats.h"
#include "cli/bound_text.h"
#include "cli/commands.h"
#include "cli/error_option.h"
#include "cli/json_text.h"
#include "cli/number_options.h"
#include "cli/order_option.h"
#include "cli/output_paths.h"
#include "cli/progress.h"
#include "cli/surface_input.h"
#include "cli/threads.h"

namespace boundlod::cli {
namespace {

struct LodArgs {
  std::string input, output, errors, format, report, texture, max_bound = "25%", order = "bound";
  uint32_t levels = 0, min_triangles = 64;
  double pixels = 1, fov = 45, height = 1080;
  bool measure = false, json = false, quiet = false, verbose = false, keep_components = false, no_certify = false;
  int threads = 0;
  std::size_t samples = 0;  // --measure's, per mesh (0: measure's default)
};

// "0.01,0.5%,2": model units, or percentages of the part's bbox diagonal.
std::vector<ErrorSpec> parse_errors(const std::string& text) {
  std::vector<ErrorSpec> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    out.push_back(parse_error_spec(item, "--errors (comma-separated)"));
  }
  if (out.empty()) throw UsageError("--errors is empty");
  return out;
}

// --max-bound: "25%" of the bbox diagonal, model units, or "none".
void set_max_bound(LodOptions& lo, const std::string& text) {
  lo.max_bound = lo.max_bound_relative = std::numeric_limits<double>::infinity();
  if (text == "none") return;
  const ErrorSpec e = parse_error_spec(text, "--max-bound");
  if (!(e.value > 0)) throw UsageError("--max-bound must be > 0 (or none)");
  if (e.percent)
    lo.max_bound_relative = e.value / 100;
  else
    lo.max_bound = e.value;
}

// --texture: a PNG or JPEG by its signature, checked before any work (the GLB embeds its bytes).
void check_texture(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!std::filesystem::is_regular_file(file) || !in) throw InputError(file, "", "cannot read the texture");
  std::string head(8, '\0');
  in.read(head.data(), 8);
  head.resize(static_cast<size_t>(in.gcount()));
  const bool png = head == std::string("\x89PNG\r\n\x1a\n", 8);
  const bool jpeg = head.size() >= 3 && head.compare(0, 3, "\xff\xd8\xff") == 0;
  if (!png && !jpeg) throw InputError(file, "", "not a PNG or JPEG image (--texture)");
}

// --texture: every part with UVs draws it (its material, or a white one, gets the texture); an
// input with UVs and no texture gets a warning instead.
void attach_texture(Scene& scene, const LodArgs& args) {
  std::vector<std::string> untextured;
  bool any_uvs = false;
  for (Part& part : scene.parts) {
    if (!part.mesh.has_uvs()) continue;
    any_uvs = true;
    Material* m = nullptr;
    for (Material& candidate : scene.materials)
      if (!part.material.empty() && candidate.name == part.material) m = &candidate;
    if (!args.texture.empty()) {
      if (!m) {
        part.material = "boundlod_texture";
        if (std::none_of(scene.materials.begin(), scene.materials.end(),
                         [](const Material& x) { return x.name == "boundlod_texture"; }))
          scene.materials.push_back({.name = "boundlod_texture", .base_color = {1, 1, 1, 1}, .base_color_texture = {}});
        for (Material& candidate : scene.materials)
          if (candidate.name == part.material) m = &candidate;
      }
      m->base_color_texture = std::filesystem::absolute(args.texture).string();
    } else if (!m || m->base_color_texture.empty()) {
      untextured.push_back(part.name);
    }
  }
  if (!args.texture.empty() && !any_uvs)
    throw UsageError("--texture: " + args.input + " has no texture coordinates to map it with");
  if (!untextured.empty() && !args.quiet)
    fmt::print(stderr, "warning: {}: {} part(s) with UVs but no texture (first: {}); --texture FILE attaches one\n",
               args.input, untextured.size(), untextured[0]);
}

// The simplifier's target: the last halving target the chain will ask for (⌈n/2⌉ repeatedly).
uint32_t halving_target(uint32_t n, const LodArgs& args) {
  uint32_t t = n;
  for (uint32_t level = 1; args.levels ? level < args.levels : t > args.min_triangles; ++level) {
    if (t <= 1) break;
    t = (t + 1) / 2;
  }
  return t;
}

// The level as the file holds it (float32 positions), so the measured distance is the file's.
Mesh as_written(const Mesh& m) {
  Mesh r;
  r.triangles = m.triangles;
  r.positions.reserve(m.positions.size());
  for (const Vec3& p : m.positions)
    r.positions.push_back({static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)});
  return r;
}

std::vector<SceneLevelSummary> scene_summary(const LodScene& scene) {
  std::vector<const LodChain*> chains;
  for (const LodPart& p : scene.parts) chains.push_back(&p.chain);
  return scene_levels(chains);
}

// Per scene level (file k of --format obj|ply): the parts kept and the largest bound serving it.
nlohmann::ordered_json scene_levels_json(const LodScene& scene) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const SceneLevelSummary& s : scene_summary(scene))
    out.push_back({{"level", s.level}, {"triangles", s.triangles}, {"parts_kept", s.parts_kept}, {"bound", s.bound}});
  return out;
}

nlohmann::ordered_json report_json(const LodArgs& args, const LodScene& scene,
                                   const std::vector<std::vector<double>>& measured, double seconds) {
  nlohmann::ordered_json parts = nlohmann::ordered_json::array();
  uint64_t input = 0, total = 0;
  for (size_t p = 0; p < scene.parts.size(); ++p) {
    const LodChain& c = scene.parts[p].chain;
    input += c.input_triangles;
    total += total_triangles(c);
    nlohmann::ordered_json levels = nlohmann::ordered_json::array();
    for (const LodLevel& l : c.levels) {
      nlohmann::ordered_json j{{"level", l.index},
                               {"triangles", l.triangles},
                               {"steps", l.steps},
                               {"bound", l.bound},
                               {"mapping_bound", l.mapping_bound},
                               {"certified_bound", number_or_null(l.certified_bound)},
                               {"bound_relative", l.bound_relative},
                               {"switch_distance", l.switch_distance},
                               {"screen_coverage", number_or_null(l.screen_coverage)}};
      if (l.vanished) j["vanished"] = true;
      if (p < measured.size()) j["measured"] = number_or_null(measured[p][l.index]);
      levels.push_back(j);
    }
    parts.push_back(
        {{"name", scene.parts[p].name},
         {"input_triangles", c.input_triangles},
         {"total_triangles", total_triangles(c)},
         {"bbox_diagonal", c.bbox_diagonal},
         {"sphere",
          {{"center", {c.sphere.center.x, c.sphere.center.y, c.sphere.center.z}}, {"radius", c.sphere.radius}}},
         {"levels", levels}});
  }
  return {{"input", args.input},
          {"output", args.output},
          {"view", {{"pixels", args.pixels}, {"fov_degrees", args.fov}, {"height_pixels", args.height}}},
          {"max_bound", args.max_bound},
          {"screen_coverage",
           "fraction of the viewport height covered by the bounding sphere's diameter at the "
           "level's switch distance: r / (D tan(fov/2)); a level is used while the coverage is "
           "at most this (docs/lod.md)"},
          {"input_triangles", input},
          {"total_triangles", total},
          {"seconds", seconds},
          {"scene_levels", scene_levels_json(scene)},
          {"parts", parts}};
}

// The report's plot: beside it, as .svg.
std::filesystem::path report_plot_path(const std::string& report) {
  std::filesystem::path svg = report;
  return svg.replace_extension(".svg");
}

// One table per part, 75 columns wide with the measured column (a terminal's 80).
void print_table(const LodScene& scene, const std::vector<std::vector<double>>& measured) {
  for (size_t p = 0; p < scene.parts.size(); ++p) {
    const LodChain& c = scene.parts[p].chain;
    fmt::print("part {}: {} triangles, bbox diagonal {:.4g}, bounding sphere radius {:.4g}\n", scene.parts[p].name,
               c.input_triangles, c.bbox_diagonal, c.sphere.radius);
    fmt::print("{:>5} {:>10} {:>12} {:>9} {:>12} {:>9}{}\n", "level", "triangles", "bound", "% diag", "switch dist",
               "coverage", measured.empty() ? "" : "     measured");
    for (const LodLevel& l : c.levels) {
      // Bounds and switching distances rounded up: a level is good from its distance on.
      fmt::print("{:>5} {:>10} {:>12} {:>9} {:>12} {:>9}", l.index,
                 l.vanished ? "vanished" : std::to_string(l.triangles), rounded_up(l.bound, 5),
                 rounded_up(100 * l.bound_relative, 4), rounded_up(l.switch_distance, 5),
                 std::isfinite(l.screen_coverage) ? fmt::format("{:.4g}", l.screen_coverage) : "-");
      if (p < measured.size())
        fmt::print(" {:>12}", std::isfinite(measured[p][l.index]) ? fmt::format("{:.5g}", measured[p][l.index]) : "-");
      fmt::print("\n");
    }
  }
  if (scene.parts.size() < 2) return;
  fmt::print("scene levels (file k of --format obj|ply):\n{:>5} {:>10} {:>6} {:>12}\n", "level", "triangles", "parts",
             "bound");
  for (const SceneLevelSummary& s : scene_summary(scene))
    fmt::print("{:>5} {:>10} {:>6} {:>12}\n", s.level, s.triangles, s.parts_kept, rounded_up(s.bound, 5));
}

// glb, obj or ply: --format, else the output's extension. When both are given they must agree;
// no extension with glb writes the name as given.
std::string output_format(const LodArgs& args) {
  const bool has_extension = !std::filesystem::path(args.output).extension().empty();
  const std::string ext = has_extension ? require_extension(args.output, {".glb", ".obj", ".ply"}, "lod -o") : "";
  if (args.format.empty()) return ext.empty() ? "glb" : ext.substr(1);
  if (!ext.empty() && ext != "." + args.format)
    throw UsageError("lod --format " + args.format + " but -o " + args.output + " is " + ext);
  return args.format;
}

// The files lod reads: no output may replace one.
std::vector<std::filesystem::path> input_files(const LodArgs& args) {
  std::vector<std::filesystem::path> files{args.input};
  if (!args.texture.empty()) files.push_back(args.texture);
  return files;
}

// The files lod writes: the GLB or one file per level, the report and its plot.
std::vector<std::filesystem::path> output_files(const LodArgs& args, const std::string& format, size_t levels) {
  std::vector<std::filesystem::path> files;
  if (format == "glb") {
    files.push_back(args.output);
  } else {
    std::filesystem::path base = args.output;
    base.replace_extension("." + format);
    for (size_t k = 0; k < levels; ++k) files.push_back(lod_level_path(base, k));
  }
  if (!args.report.empty()) files.push_back(args.report), files.push_back(report_plot_path(args.report));
  return files;
}

void print_results(const LodArgs& args, const LodScene& out, const std::vector<std::vector<double>>& measured,
                   double seconds, Verbosity verbosity) {
  if (args.json) {
    fmt::print("{}\n", json_text(report_json(args, out, measured, seconds)));
    return;
  }
  if (verbosity == Verbosity::Quiet) return;
  uint64_t input = 0, total = 0;
  for (const LodPart& p : out.parts) input += p.chain.input_triangles, total += total_triangles(p.chain);
  // The file's name only: the line stays within 80 columns however deep the path.
  fmt::print("{}: {} part(s), {} triangles, {:.2f} s\n", std::filesystem::path(args.input).filename().string(),
             out.parts.size(), input, seconds);
  fmt::print("all levels: {} triangles ({:.3f}x the input)\n", total,
             input ? static_cast<double>(total) / static_cast<double>(input) : 0.0);
  // The viewer measures P and the view's height in CSS pixels (docs/viewer.md).
  fmt::print("switch distances for P = {} CSS px, {} deg vertical FOV, a view {} CSS px high\n", args.pixels, args.fov,
             args.height);
  print_table(out, measured);
}

// After the batch is in place: every file, so the user knows what to open.
void print_written(const std::vector<std::filesystem::path>& written, const LodArgs& args, Verbosity verbosity) {
  if (args.json || verbosity == Verbosity::Quiet) return;
  for (const auto& f : written) fmt::print("wrote {}\n", f.string());
}

// Per part, the bar's share (kShare units) moves with the simplifier's progress: the fraction of
// the triangles to remove, or of the error limit reached (whichever is further).
constexpr size_t kShare = 1000;

std::function<void(const SimplifyProgress&)> part_progress(Progress& bar, size_t& shown, uint32_t n,
                                                           const SimplifyOptions& so) {
  const uint32_t target = so.target_triangles;
  const double limit = so.max_error;
  return [&bar, &shown, n, target, limit](const SimplifyProgress& p) {
    double fraction = n > target ? static_cast<double>(n - std::min(n, p.triangles)) / (n - target) : 0.0;
    if (std::isfinite(limit) && limit > 0) fraction = std::max(fraction, p.bound / limit);
    const auto units = static_cast<size_t>(std::clamp(fraction, 0.0, 1.0) * (kShare - 1));
    if (units > shown) bar.advance(units - shown), shown = units;
  };
}

LodOptions chain_options(const LodArgs& args) {
  LodOptions lo;
  lo.levels = args.levels;
  lo.min_triangles = args.min_triangles;
  lo.certify = !args.no_certify;
  lo.keep_components = args.keep_components;
  lo.view = {.pixels = args.pixels, .fov_degrees = args.fov, .height_pixels = args.height};
  set_max_bound(lo, args.max_bound);
  return lo;
}

struct BarShare {
  Progress& bar;
  size_t& shown;  // this part's units of the bar so far
};

// One part: simplified as far as its chain needs, then sampled into the chain (not when `shared`:
// the scene's chains are chosen together once every part's continuum is there, and `pm` keeps it).
// `note` gets the --verbose line.
LodPart simplify_part(const Part& part, const LodArgs& args, const std::vector<ErrorSpec>& errors, LodOptions lo,
                      BarShare share, std::string& note, bool shared, ProgressiveMesh& pm) {
  const auto n = static_cast<uint32_t>(part.mesh.triangles.size());
  share.bar.advance(0, part.name + " (" + std::to_string(n) + " triangles)");
  const auto started = std::chrono::steady_clock::now();
  // The continuum as the mappings prove it: the chain certifies its levels (lod/chain.cpp).
  SimplifyOptions so{.certify = false, .order = order_named(args.order), .keep_components = args.keep_components};
  if (shared) {
    // The whole continuum up to the part's largest level bound: the scene's targets choose from it.
    so.max_error = std::min(lo.max_bound, lo.max_bound_relative * bbox_diagonal(part.mesh));
  } else if (errors.empty()) {
    so.target_triangles = halving_target(n, args);
  } else {
    const double diagonal = bbox_diagonal(part.mesh);
    double largest = 0;
    for (const ErrorSpec& e : errors) {
      lo.errors.push_back(error_in_units(e, diagonal));
      largest = std::max(largest, lo.errors.back());
    }
    // Certified levels can be coarser than the mapping's: the continuum runs past the largest.
    so.max_error = args.no_certify ? largest : kLodCertifyReach * largest;
  }
  if (n > 0) {
    Mesh mesh = part.mesh;
    keep_all_attributes(mesh, so);  // §6: every level keeps UVs, normals, colours, material
    so.progress = part_progress(share.bar, share.shown, n, so);
    SimplifyResult r = simplify(mesh, so);
    note = fmt::format("{}: {} -> {} triangles, bound {}, {} ({} collapses, {} evaluations) in {:.2f} s", part.name, n,
                       r.triangles, rounded_up(r.bound), stop_reason_name(r.stop), r.collapses, r.evaluations,
                       std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    pm = std::move(r.pm);
  } else {
    pm.base = part.mesh;
    pm.triangles_after = {0};
  }
  LodPart lp{.name = part.name,
             .material = part.material,
             .transform = part.transform,
             .chain = shared ? LodChain{} : build_lod_chain(part.mesh, pm, lo)};
  share.bar.advance(kShare - share.shown, part.name);
  return lp;
}

void run(const LodArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string format = output_format(args);
  // Level files beyond the first are only known once the chains are built: those are checked
  // again below, before anything is written.
  check_outputs_are_new(input_files(args), output_files(args, format, 1));
  const std::vector<ErrorSpec> errors = args.errors.empty() ? std::vector<ErrorSpec>{} : parse_errors(args.errors);
  const Verbosity verbosity = args.quiet ? Verbosity::Quiet : args.verbose ? Verbosity::Verbose : Verbosity::Normal;
  const LodOptions options = chain_options(args);
  if (!args.texture.empty()) {
    if (format != "glb") throw UsageError("--texture is embedded in a GLB: it needs --format glb");
    check_texture(args.texture);
  }

  Scene scene = read_surface(args.input);
  attach_texture(scene, args);
  LodScene out;
  out.materials = scene.materials;
  out.texture_dir = std::filesystem::path(args.input).parent_path();
  out.parts.resize(scene.parts.size());

  // Parts are independent: simplify them in parallel (the simplifier is re-entrant). Each part
  // moves its share of the bar from inside the simplifier, so one big part shows progress too.
  Progress bar("lod: simplify", kShare * scene.parts.size(), verbosity, false);
  std::vector<size_t> shown(scene.parts.size(), 0);
  std::vector<std::string> notes(scene.parts.size());  // --verbose, printed once the bar is gone
  // Halving a scene of several parts shares each level's triangle target across them in one bound
  // order (build_scene_lod_chains) instead of halving every part alone.
  const bool shared = errors.empty() && scene.parts.size() > 1;
  std::vector<ProgressiveMesh> pms(scene.parts.size());
  tbb::parallel_for(size_t{0}, scene.parts.size(), [&](size_t i) {
    out.parts[i] =
        simplify_part(scene.parts[i], args, errors, options, {.bar = bar, .shown = shown[i]}, notes[i], shared, pms[i]);
  });
  if (shared) {
    std::vector<LodPartInput> inputs;
    for (size_t i = 0; i < scene.parts.size(); ++i)
      inputs.push_back({.input = &scene.parts[i].mesh, .pm = &pms[i], .transform = scene.parts[i].transform});
    std::vector<LodChain> chains = build_scene_lod_chains(inputs, options);
    for (size_t i = 0; i < chains.size(); ++i) out.parts[i].chain = std::move(chains[i]);
  }
  bar.finish();
  if (verbosity == Verbosity::Verbose)
    for (const std::string& note : notes)
      if (!note.empty()) fmt::print(stderr, "{}\n", note);

  check_outputs_are_new(input_files(args), output_files(args, format, scene_level_count(out)));

  // Every file goes to its temporary first and all are put in place together at the end: a
  // failure (a level beyond float32, a full disk, a signal) leaves the previous files, never a
  // mix of old and new levels.
  OutputBatch batch;
  std::vector<std::filesystem::path> written;
  Progress wbar("lod: write", 1, verbosity, false);
  wbar.advance(0, args.output);
  if (format == "glb") {
    write_lod_glb(batch, args.output, out);
    written.push_back(args.output);
  } else {
    std::filesystem::path base = args.output;
    base.replace_extension("." + format);
    written = write_lod_levels(batch, base, out);
  }
  wbar.advance(1);
  wbar.finish();

  std::vector<std::vector<double>> measured;
  if (args.measure) {
    size_t count = 0;
    for (const LodPart& p : out.parts) count += p.chain.levels.size();
    Progress mbar("lod: measure", count, verbosity);
    measured.resize(out.parts.size());
    for (size_t p = 0; p < out.parts.size(); ++p) {
      const Mesh& input = scene.parts[p].mesh;
      for (const LodLevel& l : out.parts[p].chain.levels) {
        mbar.advance(0, out.parts[p].name + " level " + std::to_string(l.index));
        if (l.vanished) {  // nothing of the part to measure: its bound is the scene's (see scene_levels)
          measured[p].push_back(std::numeric_limits<double>::quiet_NaN());
          mbar.advance(1);
          continue;
        }
        measured[p].push_back(
            measure_hausdorff(as_written(l.mesh), input, {.sampling = {.samples = args.samples, .seed = 1}}).hausdorff);
        mbar.advance(1);
      }
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  if (!args.report.empty()) {
    write_file(batch, args.report, json_text(report_json(args, out, measured, seconds)) + "\n");
    const std::filesystem::path svg = report_plot_path(args.report);
    write_file(batch, svg, lod_report_svg(out, measured));
    written.push_back(args.report), written.push_back(svg);
  }
  print_results(args, out, measured, seconds, verbosity);
  std::fflush(stdout);
  batch.commit();
  print_written(written, args, verbosity);
}

}  // namespace

void add_lod_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("lod", "Build an LOD chain with guaranteed switching distances (glTF MSFT_lod)");
  static LodArgs args;
  cmd->add_option("IN", args.input, "Input mesh (.obj .ply .off .stl .gltf .glb)")->required();
  cmd->add_option("-o,--output", args.output, "Output: .glb, or a base name for --format obj|ply")->required();
  auto* levels = cmd->add_option("--levels", args.levels,
                                 "Number of levels, the input included (default: halve "
                                 "down to --min-triangles or --max-bound)")
                     ->check(CLI::Range(1u, 64u));
  auto* errors = cmd->add_option("--errors", args.errors,
                                 "Bounds of the levels: e1,e2,… in model units or % of the "
                                 "part's bbox diagonal");
  levels->excludes(errors);
  cmd->add_option("--min-triangles", args.min_triangles, "Halving stops at the first level with at most this many")
      ->check(CLI::Range(1u, 1u << 31))
      ->capture_default_str();
  cmd->add_option("--max-bound", args.max_bound,
                  "Halving and --levels stop before a level whose bound exceeds this: "
                  "% of the part's bbox diagonal, model units, or none")
      ->capture_default_str();
  cmd->add_option("--pixels", args.pixels, "Screen-space tolerance in CSS pixels")
      ->check(real_in({.lo = 0, .hi = std::numeric_limits<double>::infinity(), .lo_open = true}))
      ->capture_default_str();
  cmd->add_option("--fov", args.fov, "Vertical field of view in degrees")
      ->check(real_in({.lo = 0.001, .hi = 179.999}))
      ->capture_default_str();
  cmd->add_option("--height", args.height, "Viewport height in CSS pixels")
      ->check(real_in({.lo = 0, .hi = std::numeric_limits<double>::infinity(), .lo_open = true}))
      ->capture_default_str();
  cmd->add_option("--texture", args.texture,
                  "Base-colour texture (PNG or JPEG) for the parts with UVs, embedded "
                  "in the GLB");
  cmd->add_option("--format", args.format,
                  "glb (one file, MSFT_lod), or obj/ply (one file per level); default: "
                  "-o's extension, else glb")
      ->check(CLI::IsMember({"glb", "obj", "ply"}));
  cmd->add_option("--report", args.report, "Write a JSON report here, and the plot beside it (.svg)");
  cmd->add_flag("--no-certify", args.no_certify,
                "Mapping bounds only: skip certifying each level's distance to the input (faster, looser bounds)");
  add_order_option(cmd, args.order);
  cmd->add_flag("--keep-components", args.keep_components,
                "Keep every connected component and every part (by default one may vanish once the bound covers it)");
  cmd->add_flag("--measure", args.measure, "Measure each level's Hausdorff distance to the input (independent)");
  cmd->add_option("--samples", args.samples,
                  "--measure: area-proportional samples per mesh (0: max(1e6, 10 x "
                  "triangles), as boundlod measure)")
      ->check(CLI::Range(std::size_t{0}, std::size_t{100000000}))
      ->capture_default_str();
  cmd->add_flag("--json", args.json, "Print the report as JSON instead of the table");
  auto* quiet = cmd->add_flag("--quiet", args.quiet, "No progress bar and no table");
  auto* verbose = cmd->add_flag("--verbose", args.verbose, "More detail");
  quiet->excludes(verbose);
  add_threads_option(cmd, args.threads);
  cmd->callback([&ctx] {
    const ThreadLimit limit(args.threads);
    run(args);
    ctx.exit_code = 0;
  });
}

}  // namespace boundlod::cli
