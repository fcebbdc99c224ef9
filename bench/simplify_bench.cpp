// The whole simplifier, three sections (see bench/README.md for what each line means):
//
//   table1   the paper's Table 1 on the bunny: Complete vs Lazy full progressive meshes
//            (evaluations, collapses, evaluations per collapse, seconds), next to the paper's;
//   meshopt  LOD chains at 50 / 10 / 2 / 0.5 % against meshoptimizer in the same run: triangles
//            reached, our bound, the measured Hausdorff distance of both (measure.h, the
//            independent referee), their ratio, and the time of the whole chain for both;
//   orders   per model and per greedy order (SimplifyOptions::order): the measured Hausdorff
//            distance at 50 / 10 / 2 / 0.5 %, the triangles simplify() reaches for --error 0.5 %
//            and 2 % of the diagonal (certified), the time of each, and the ratios to Order::Bound;
//   scale    (only with --scale) a generated ~2M-triangle torus: time, peak memory, bytes per
//            input triangle.
//
//   boundlod_bench_simplify [--sections table1,meshopt,orders] [--models stanford-bunny,fandisk,...,torus]
//                           [--orders bound,estimate,quadric] [--samples 500000] [--repeat 2] [--torus-n 199]
//                           [--scale] [--scale-n 1000] [--scale-ratio 0]
//
// Timings: each run is repeated --repeat times and the fastest is reported (2 shared cores).
#include <meshoptimizer.h>

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <sys/resource.h>

#include "boundlod/generate.h"
#include "boundlod/io.h"
#include "boundlod/measure.h"
#include "boundlod/research.h"
#include "boundlod/simplify.h"
#include "boundlod/stats.h"

#include "bench_util.h"

namespace {

using boundlod::bench::models_dir;
using boundlod::bench::split_list;

using namespace boundlod;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Args {
  std::set<std::string> sections = {"table1", "meshopt", "orders"};
  std::vector<std::string> orders = {"bound", "estimate", "quadric"};  // the first is the reference
  std::vector<std::string> models = {"stanford-bunny", "fandisk", "rocker-arm", "cow", "torus"};
  size_t samples = 500000;  // area samples per side of each Hausdorff measurement (0 = measure.h's automatic)
  int repeat = 2;
  int torus_n = 199;  // the paper's 79,202-triangle torus
  bool scale = false;
  int scale_n = 1000;      // 2·n² triangles
  double scale_ratio = 0;  // 0 = the full progressive mesh
};

// Returns false (and an empty mesh) when a model file is missing.
bool load(const std::string& name, const Args& args, Mesh& mesh, std::string& label) {
  if (name == "torus") {
    mesh = make_wrinkled_torus(args.torus_n);
    label = fmt::format("torus{}", args.torus_n);
    return true;
  }
  auto path = models_dir() / (name + ".obj");
  if (!std::filesystem::exists(path)) {
    fmt::print(stderr, "skipping {}: {} not found (set BOUNDLOD_MODELS)\n", name, path.string());
    return false;
  }
  mesh = merge_parts(read_scene(path));
  label = name;
  return true;
}

Order order_named(const std::string& name) {
  if (name == "quadric") return Order::Quadric;
  if (name == "estimate") return Order::Estimate;
  if (name != "bound") {
    fmt::print(stderr, "unknown order {}\n", name);
    std::exit(2);
  }
  return Order::Bound;
}

HausdorffResult measure(const Mesh& lod, const Mesh& input, const Args& args) {
  HausdorffOptions o;
  o.sampling.samples = args.samples;
  return measure_hausdorff(lod, input, o);
}

// ---------------------------------------------------------------------------------------------
// table1

void section_table1(const Args& args) {
  Mesh bunny;
  std::string label;
  if (!load("stanford-bunny", args, bunny, label)) return;
  fmt::print("\n## table1: full progressive mesh of the bunny ({} triangles), best of {}\n", bunny.triangles.size(),
             args.repeat);
  fmt::print("{:<22} {:>11} {:>9} {:>10} {:>9} {:>13} {:>11} {:>11} {:>6}\n", "run", "evaluations", "collapses",
             "evals/coll", "seconds", "tris in→out", "bound", "measured", "ok");
  struct Case {
    std::string name;
    SimplifyOptions options;
    ResearchOptions research;
  };
  std::vector<Case> cases = {
      {"ours Complete", {.strategy = Strategy::Complete}, {}},
      {"ours Lazy", {.strategy = Strategy::Lazy}, {}},
      {"ours Lazy box-height", {.strategy = Strategy::Lazy}, {.paper_height = false}},
  };
  for (const std::string& o : args.orders)
    if (o != "bound") cases.push_back({"ours order " + o, {.order = order_named(o)}, {}});
  for (const Case& c : cases) {
    SimplifyResult best;
    double best_s = INFINITY;
    for (int i = 0; i < args.repeat; ++i) {
      auto t0 = Clock::now();
      SimplifyResult r = simplify_with(bunny, c.options, c.research);
      double s = seconds_since(t0);
      if (s < best_s) {
        best_s = s;
        best = std::move(r);
      }
    }
    // best.mesh, the LOD as stored (float32): what best.bound, certified, is proven for. The
    // double-precision extraction differs from it by the rounding, which the certified bound need
    // not cover (it did not, by 8e-10, on the full progressive mesh).
    HausdorffResult h = measure(best.mesh, bunny, args);
    fmt::print("{:<22} {:>11} {:>9} {:>10.1f} {:>9.2f} {:>6}→{:<6} {:>11.4g} {:>11.4g} {:>6}\n", c.name,
               best.evaluations, best.collapses,
               static_cast<double>(best.evaluations) / static_cast<double>(std::max<uint64_t>(1, best.collapses)),
               best_s, bunny.triangles.size(), best.triangles, best.bound, h.hausdorff,
               h.hausdorff <= best.bound ? "yes" : "NO!!");
    if (h.hausdorff > best.bound)
      fmt::print("!!! MEASURED > BOUND: bunny {} full PM, measured {:.17g} > bound {:.17g}\n", c.name, h.hausdorff,
                 best.bound);
  }
  fmt::print("{:<22} {:>11} {:>9} {:>10.1f} {:>9} (195 MHz R10000)\n", "paper Complete", 1372122, 34819, 39.4, "301");
  fmt::print("{:<22} {:>11} {:>9} {:>10.1f} {:>9} (195 MHz R10000)\n", "paper Lazy", 436817, 34819, 12.5, "116");
}

// ---------------------------------------------------------------------------------------------
// meshopt

constexpr double kLevels[] = {0.5, 0.1, 0.02, 0.005};

struct Theirs {
  std::vector<unsigned> indices;
  float error = 0;  // meshoptimizer's own estimate, relative to meshopt_simplifyScale
};

Theirs meshopt_level(const std::vector<unsigned>& from, const std::vector<float>& fpos, uint32_t target_triangles) {
  Theirs t;
  t.indices.resize(from.size());
  size_t n = meshopt_simplify(t.indices.data(), from.data(), from.size(), fpos.data(), fpos.size() / 3,
                              3 * sizeof(float), size_t{target_triangles} * 3, FLT_MAX, 0, &t.error);
  t.indices.resize(n);
  return t;
}

Mesh with_indices(const Mesh& input, const std::vector<unsigned>& idx) {
  Mesh m;
  m.positions = input.positions;  // meshoptimizer never moves a vertex: its LODs use the input's
  m.triangles.resize(idx.size() / 3);
  for (size_t t = 0; t < m.triangles.size(); ++t) m.triangles[t] = {idx[3 * t], idx[3 * t + 1], idx[3 * t + 2]};
  return m;
}

struct Totals {
  double ours_s = 0, theirs_s = 0;
  int bound_violations = 0;
};

void section_meshopt_model(const std::string& name, const Args& args, Totals& totals, Order order) {
  Mesh input;
  std::string label;
  if (!load(name, args, input, label)) return;
  const auto n_in = static_cast<uint32_t>(input.triangles.size());
  std::vector<uint32_t> targets;
  for (double f : kLevels) targets.push_back(std::max<uint32_t>(1, static_cast<uint32_t>(std::lround(f * n_in))));

  // Ours: one simplify to the smallest level, then one extraction per level.
  SimplifyResult ours;
  std::vector<Mesh> ours_lods;
  double ours_s = INFINITY;
  for (int i = 0; i < args.repeat; ++i) {
    auto t0 = Clock::now();
    SimplifyResult r = simplify(input, {.target_triangles = targets.back(), .order = order});
    std::vector<Mesh> lods;
    for (uint32_t t : targets) lods.push_back(extract_lod(r.pm, t));
    double s = seconds_since(t0);
    if (s < ours_s) {
      ours_s = s;
      ours = std::move(r);
      ours_lods = std::move(lods);
    }
  }

  // Theirs: a chain, each level simplified from the previous level's indices, float positions.
  std::vector<float> fpos;
  fpos.reserve(3 * input.positions.size());
  for (const Vec3& p : input.positions)
    for (int k = 0; k < 3; ++k) fpos.push_back(static_cast<float>(p[k]));
  std::vector<unsigned> input_idx;
  for (const Tri& t : input.triangles) input_idx.insert(input_idx.end(), t.begin(), t.end());
  std::vector<Theirs> theirs;
  double theirs_s = INFINITY;
  for (int i = 0; i < args.repeat; ++i) {
    auto t0 = Clock::now();
    std::vector<Theirs> chain;
    const std::vector<unsigned>* from = &input_idx;
    for (uint32_t t : targets) {
      chain.push_back(meshopt_level(*from, fpos, t));
      from = &chain.back().indices;
    }
    double s = seconds_since(t0);
    if (s < theirs_s) {
      theirs_s = s;
      theirs = std::move(chain);
    }
  }
  const double scale = meshopt_simplifyScale(fpos.data(), fpos.size() / 3, 3 * sizeof(float));

  const HausdorffResult h_ref = measure(input, input, args);  // only for the diagonal and sample counts
  fmt::print("\n{} ({} triangles, bbox diagonal {:.4g}); our stop: {} at {} triangles\n", label, n_in,
             h_ref.bbox_diagonal, stop_reason_name(ours.stop), ours.triangles);
  size_t lod_samples = 0;
  for (size_t l = 0; l < targets.size(); ++l) {
    const Mesh& o = ours_lods[l];
    const Mesh t = with_indices(input, theirs[l].indices);
    const auto o_n = static_cast<uint32_t>(o.triangles.size()), t_n = static_cast<uint32_t>(t.triangles.size());
    const double bound = bound_after(ours.pm, steps_for_triangles(ours.pm, targets[l]));
    const HausdorffResult ho = measure(o, input, args), ht = measure(t, input, args);
    const bool ok = ho.hausdorff <= bound;
    if (l == 0) lod_samples = ho.a_samples;
    totals.bound_violations += !ok;
    auto line = [&](const char* kind, uint32_t on, double b, double hm_o, uint32_t tn, double hm_t, double est) {
      fmt::print(
          "  {:<14} {:>5.1f}% {:<7} {:>7}→{:<7} bound {:<10.4g} measured {:<10.4g} {:<4} | meshopt {:>7} "
          "measured {:<10.4g} (own est {:<9.3g}) | ours/theirs {:.3f}\n",
          label, 100.0 * kLevels[l], kind, n_in, on, b, hm_o, hm_o <= b ? "ok" : "NO!!", tn, hm_t, est,
          hm_t > 0 ? hm_o / hm_t : 0.0);
    };
    line("chain", o_n, bound, ho.hausdorff, t_n, ht.hausdorff, theirs[l].error * scale);
    if (!ok)
      fmt::print(
          "!!! MEASURED > BOUND: {} level {}% ({} triangles): measured {:.17g} > bound {:.17g}, at ({}, {}, {}) / "
          "({}, {}, {})\n",
          label, 100.0 * kLevels[l], o_n, ho.hausdorff, bound, ho.a_worst.x, ho.a_worst.y, ho.a_worst.z, ho.b_worst.x,
          ho.b_worst.y, ho.b_worst.z);
    // At equal counts: whoever went lower is compared at the other's count.
    if (o_n != t_n) {
      const uint32_t c = std::max(o_n, t_n);
      Mesh oe = o, te = t;
      double be = bound;
      double est = theirs[l].error * scale;
      if (o_n < c) {
        oe = extract_lod(ours.pm, c);
        be = bound_after(ours.pm, steps_for_triangles(ours.pm, c));
      } else {
        const std::vector<unsigned>& from = l == 0 ? input_idx : theirs[l - 1].indices;
        Theirs te_idx = meshopt_level(from, fpos, c);
        te = with_indices(input, te_idx.indices);
        est = te_idx.error * scale;
      }
      const HausdorffResult hoe = o_n < c ? measure(oe, input, args) : ho;
      const HausdorffResult hte = t_n < c ? measure(te, input, args) : ht;
      totals.bound_violations += hoe.hausdorff > be;
      if (hoe.hausdorff > be)
        fmt::print("!!! MEASURED > BOUND: {} at {} triangles: measured {:.17g} > bound {:.17g}\n", label,
                   oe.triangles.size(), hoe.hausdorff, be);
      if (oe.triangles.size() != o_n || te.triangles.size() != t_n)  // else neither could move
        line("equal", static_cast<uint32_t>(oe.triangles.size()), be, hoe.hausdorff,
             static_cast<uint32_t>(te.triangles.size()), hte.hausdorff, est);
    }
  }
  fmt::print(
      "  {:<14} chain time: ours {:.3f} s (simplify {} evaluations, {} collapses + 4 extractions), meshopt "
      "{:.4f} s, ours/theirs {:.0f}×  [Hausdorff: {} points on the 50% LOD, {} on the input]\n",
      label, ours_s, ours.evaluations, ours.collapses, theirs_s, ours_s / theirs_s, lod_samples, h_ref.b_samples);
  totals.ours_s += ours_s;
  totals.theirs_s += theirs_s;
}

void section_meshopt(const Args& args) {
  fmt::print(
      "\n## meshopt: LOD chains at 50 / 10 / 2 / 0.5 % vs meshopt_simplify (target_error FLT_MAX, options 0); "
      "best of {}; Hausdorff area samples per side: {}\n",
      args.repeat, args.samples ? std::to_string(args.samples) : std::string("automatic"));
  Totals totals;
  for (const std::string& o : args.orders) {
    fmt::print("\n### our order: {}\n", o);
    for (const std::string& m : args.models) section_meshopt_model(m, args, totals, order_named(o));
  }
  fmt::print("\nall models: chain time ours {:.2f} s, meshopt {:.3f} s; levels with measured > bound: {}\n",
             totals.ours_s, totals.theirs_s, totals.bound_violations);
}

// ---------------------------------------------------------------------------------------------
// orders

struct OrderRun {
  double chain_s = 0;                  // simplify to the last level (certified) and extract the four
  std::vector<double> measured;        // per level
  std::vector<uint32_t> at_error;      // triangles simplify() reaches per error limit
  std::vector<double> at_error_bound;  // and its bound
  std::vector<double> at_error_s;
  uint64_t evaluations = 0;
};

constexpr double kErrors[] = {0.005, 0.02};  // of the bbox diagonal

OrderRun run_order(const Mesh& input, const std::vector<uint32_t>& targets, double diagonal, Order order,
                   const Args& args, int& violations) {
  OrderRun run;
  auto t0 = Clock::now();
  SimplifyResult r = simplify(input, {.target_triangles = targets.back(), .order = order});
  std::vector<Mesh> lods;
  for (uint32_t t : targets) lods.push_back(extract_lod(r.pm, t));
  run.chain_s = seconds_since(t0);
  run.evaluations = r.evaluations;
  for (size_t l = 0; l < targets.size(); ++l) {
    const double h = measure(lods[l], input, args).hausdorff;
    const double bound = bound_after(r.pm, steps_for_triangles(r.pm, targets[l]));
    violations += h > bound;
    run.measured.push_back(h);
  }
  for (double e : kErrors) {
    auto t1 = Clock::now();
    SimplifyResult re = simplify(input, {.max_error = e * diagonal, .order = order});
    run.at_error_s.push_back(seconds_since(t1));
    const double h = measure(re.mesh, input, args).hausdorff;
    violations += h > re.bound;
    run.at_error.push_back(re.triangles);
    run.at_error_bound.push_back(re.bound);
  }
  return run;
}

void section_orders(const Args& args) {
  fmt::print(
      "\n## orders: per greedy order, measured Hausdorff (referee, {} samples per side) at 50 / 10 / 2 / 0.5 %, and "
      "the triangles simplify() reaches for --error 0.5 % / 2 % of the diagonal (certified); ratios to {}\n",
      args.samples, args.orders.front());
  int violations = 0;
  for (const std::string& name : args.models) {
    Mesh input;
    std::string label;
    if (!load(name, args, input, label)) continue;
    const auto n_in = static_cast<uint32_t>(input.triangles.size());
    std::vector<uint32_t> targets;
    for (double f : kLevels) targets.push_back(std::max<uint32_t>(1, static_cast<uint32_t>(std::lround(f * n_in))));
    const double diagonal = bbox_diagonal(input);
    std::vector<OrderRun> runs;
    for (const std::string& o : args.orders)
      runs.push_back(run_order(input, targets, diagonal, order_named(o), args, violations));
    fmt::print("\n{} ({} triangles)\n", label, n_in);
    for (size_t i = 0; i < runs.size(); ++i) {
      const OrderRun& r = runs[i];
      const OrderRun& ref = runs[0];
      std::string line = fmt::format("  {:<12} {:<12} chain {:>6.2f} s ({:.2f}×) evals {:>8} |", label, args.orders[i],
                                     r.chain_s, r.chain_s / ref.chain_s, r.evaluations);
      for (size_t l = 0; l < r.measured.size(); ++l)
        line += fmt::format(" {:>4.1f}% {:<9.4g} ({:.2f}×)", 100 * kLevels[l], r.measured[l],
                            ref.measured[l] > 0 ? r.measured[l] / ref.measured[l] : 0.0);
      line += " |";
      for (size_t k = 0; k < r.at_error.size(); ++k)
        line += fmt::format(" E={}%: {:>6} tris ({:.2f}×) bound {:<9.4g} {:.2f} s", 100 * kErrors[k], r.at_error[k],
                            static_cast<double>(r.at_error[k]) / std::max<uint32_t>(1, ref.at_error[k]),
                            r.at_error_bound[k], r.at_error_s[k]);
      fmt::print("{}\n", line);
    }
    std::fflush(stdout);
  }
  fmt::print("\norders: levels with measured > bound: {}\n", violations);
}

// ---------------------------------------------------------------------------------------------
// scale

// VmHWM / VmRSS of this process in bytes (0 if /proc is not there).
size_t proc_status_bytes(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string k;
  while (in >> k) {
    if (k == key) {
      size_t kb = 0;
      in >> kb;
      return kb * 1024;
    }
    std::string rest;
    std::getline(in, rest);
  }
  return 0;
}

// User + system CPU seconds of this process: on a shared machine, wall time includes waiting.
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Linux ≥ 4.0: writing 5 to clear_refs resets the peak resident set size to the current one.
bool reset_peak_rss() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  out.flush();
  return static_cast<bool>(out);
}

void section_scale(const Args& args) {
  auto t_gen = Clock::now();
  Mesh mesh = make_wrinkled_torus(args.scale_n);
  const auto n_in = static_cast<uint32_t>(mesh.triangles.size());
  const double gen_s = seconds_since(t_gen);
  const uint32_t target = args.scale_ratio > 0 ? static_cast<uint32_t>(std::lround(args.scale_ratio * n_in)) : 0;
  const bool reset = reset_peak_rss();
  const size_t rss0 = proc_status_bytes("VmRSS:"), hwm0 = proc_status_bytes("VmHWM:");
  fmt::print("\n## scale: make_wrinkled_torus({}) = {} triangles (generated in {:.1f} s), target {} ({}); one run\n",
             args.scale_n, n_in, gen_s, target, target ? "partial" : "full progressive mesh");
  auto t0 = Clock::now();
  const double cpu0 = cpu_seconds();
  // As `boundlod pm` runs it: the continuum without certifying its last level (the certifier's
  // memory is its own, docs/certify.md).
  SimplifyResult r = simplify(mesh, {.target_triangles = target, .certify = false});
  const double s = seconds_since(t0), cpu = cpu_seconds() - cpu0;
  const size_t hwm1 = proc_status_bytes("VmHWM:");
  fmt::print(
      "torus{:<10} {}→{} triangles, {} evaluations, {} collapses, {:.1f} s wall ({:.1f} min), {:.1f} s CPU, bound "
      "{:.4g}, stop: {}\n",
      args.scale_n, n_in, r.triangles, r.evaluations, r.collapses, s, s / 60, cpu, r.bound, stop_reason_name(r.stop));
  fmt::print(
      "memory: RSS before {:.0f} MiB (input mesh), peak before {:.0f} MiB{}, peak after {:.0f} MiB; "
      "simplify's peak growth {:.0f} bytes per input triangle, whole-process peak {:.0f} bytes per triangle\n",
      static_cast<double>(rss0) / 1048576.0, static_cast<double>(hwm0) / 1048576.0,
      reset ? " (reset)" : " (could not reset)", static_cast<double>(hwm1) / 1048576.0,
      static_cast<double>(hwm1 - rss0) / n_in, static_cast<double>(hwm1) / n_in);
  fmt::print("paper: armadillo 2M triangles in 42:27 (195 MHz R10000)\n");
  // One level measured, 1 % of the input, to keep the referee honest at scale too.
  const uint32_t check = std::max(r.triangles, n_in / 100);
  const Mesh lod = extract_lod(r.pm, check);
  const double bound = bound_after(r.pm, steps_for_triangles(r.pm, check));
  auto t1 = Clock::now();
  HausdorffResult h = measure(lod, mesh, args);
  fmt::print("torus{:<10} at {} triangles: bound {:.4g}, measured {:.4g} ({}), measured in {:.1f} s\n", args.scale_n,
             lod.triangles.size(), bound, h.hausdorff, h.hausdorff <= bound ? "ok" : "NO!! MEASURED > BOUND",
             seconds_since(t1));
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        fmt::print(stderr, "{} needs a value\n", a);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--sections") {
      auto list = split_list(value());
      args.sections = {list.begin(), list.end()};
    } else if (a == "--orders") {
      args.orders = split_list(value());
    } else if (a == "--models") {
      args.models = split_list(value());
    } else if (a == "--samples") {
      args.samples = std::stoul(value());
    } else if (a == "--repeat") {
      args.repeat = std::max(1, std::stoi(value()));
    } else if (a == "--torus-n") {
      args.torus_n = std::stoi(value());
    } else if (a == "--scale") {
      args.scale = true;
    } else if (a == "--scale-n") {
      args.scale_n = std::stoi(value());
    } else if (a == "--scale-ratio") {
      args.scale_ratio = std::stod(value());
    } else {
      fmt::print(stderr,
                 "usage: {} [--sections table1,meshopt,orders] [--models stanford-bunny,fandisk,rocker-arm,cow,torus] "
                 "[--orders bound,estimate,quadric] "
                 "[--samples N] [--repeat R] [--torus-n N] [--scale] [--scale-n N] [--scale-ratio F]\n"
                 "  --sections none  runs no section (e.g. with --scale for the scale run alone)\n",
                 argv[0]);
      return 2;
    }
  }
  // The scale run first, so that its peak memory is not the other sections'.
  if (args.scale) section_scale(args);
  if (args.sections.count("table1")) section_table1(args);
  if (args.sections.count("meshopt")) section_meshopt(args);
  if (args.sections.count("orders")) section_orders(args);
  return 0;
}
