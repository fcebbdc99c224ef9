// One edge collapse's evaluation (mapping/evaluate.h), edge by edge: every edge of a fresh mesh is
// evaluated once (zero boxes, as before the first collapse), each call timed with steady_clock.
// Prints per model and per option set: evaluations/second, median / p90 / p99 per evaluation for
// collapsible and rejected edges apart, the fast paths taken (projection
// direction by average normal or by LP, which 2D candidate won) and the rejection reasons, and
// the mean bound of the collapsible edges (what an option buys).
//
//   boundlod_bench_evaluate [--models stanford-bunny,torus] [--torus-n 199] [--repeat 2]
//
// "torus" is make_wrinkled_torus(n); any other name is <models>/<name>.obj (BOUNDLOD_MODELS or
// the default models folder). Each option set runs --repeat times; the run with the lowest total
// time is reported (the machine is shared, so timings are noisy; the mix and bounds are
// deterministic).
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "boundlod/generate.h"
#include "boundlod/io.h"
#include "boundlod/measure.h"
#include "mapping/evaluate.h"
#include "mesh/connectivity.h"
#include "mesh/split.h"

#include "bench_util.h"

namespace {

using boundlod::bench::models_dir;
using boundlod::bench::split_list;

using namespace boundlod;
using namespace boundlod::detail;  // the evaluation is internal (mapping/evaluate.h)
using Clock = std::chrono::steady_clock;

const char* candidate_name(Candidate c) {
  switch (c) {
    case Candidate::Hint: return "Hint (quadric)";
    case Candidate::Midpoint: return "Midpoint";
    case Candidate::KeepA: return "KeepA";
    case Candidate::KeepB: return "KeepB";
    case Candidate::KernelCentre: return "KernelCentre";
  }
  return "?";
}

constexpr Candidate kCandidates[] = {Candidate::Hint, Candidate::Midpoint, Candidate::KeepA, Candidate::KeepB,
                                     Candidate::KernelCentre};
constexpr Reject kRejects[] = {Reject::LinkCondition,       Reject::Locked,           Reject::TooLarge,
                               Reject::NoFoldFreeDirection, Reject::FoldedProjection, Reject::NotOneToOne,
                               Reject::EmptyKernel,         Reject::Uncertain};

// The state of a fresh simplification: the mesh cut into manifold pieces (as simplify does),
// junction vertices locked, every box empty.
struct Fresh {
  std::string name;
  Mesh mesh;
  std::vector<uint8_t> locked;
  Connectivity conn;
  std::vector<StoredBox> boxes;
  std::vector<uint32_t> edges;  // canonical half-edges: twin == kNone or twin > h
};

Fresh prepare(std::string name, Mesh mesh) {
  Fresh f;
  f.name = std::move(name);
  f.mesh = std::move(mesh);
  SplitStats split = make_manifold(f.mesh);
  f.locked = std::move(split.junction);
  f.conn = build_connectivity(f.mesh.triangles, f.mesh.positions.size());
  f.boxes.assign(f.mesh.triangles.size(), StoredBox{});
  for (uint32_t h = 0; h < f.conn.twin.size(); ++h)
    if (f.conn.twin[h] == kNone || f.conn.twin[h] > h) f.edges.push_back(h);
  return f;
}

struct Sample {
  double ns;
  Reject reason;
  bool lp;
  Candidate candidate;
  double bound;
};

struct Run {
  double total_ns = 0;
  std::vector<Sample> samples;  // in edge order
};

Run run_once(const Fresh& f, const CollapseOptions& options) {
  Run r;
  r.samples.reserve(f.edges.size());
  const MeshView view{&f.conn, &f.mesh.positions, &f.boxes, &f.locked};
  EvalScratch scratch;  // one per thread, as the simplifier keeps it
  for (uint32_t h : f.edges) {
    auto t0 = Clock::now();
    CollapseEvaluation ev = evaluate_collapse(view, h, options, scratch);
    auto t1 = Clock::now();
    double ns = std::chrono::duration<double, std::nano>(t1 - t0).count();
    r.total_ns += ns;
    r.samples.push_back({ns, ev.reason, ev.used_lp_direction, ev.candidate, ev.ok() ? ev.bound : 0.0});
  }
  return r;
}

std::string percentiles(std::vector<double> v) {
  if (v.empty()) return "      -";
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1))] / 1000.0; };
  return fmt::format("{:7.2f} {:7.2f} {:7.2f} µs", at(0.5), at(0.9), at(0.99));
}

struct Config {
  const char* name;
  CollapseOptions options;
};

void report(const Fresh& f, const Config& cfg, const Run& r, int repeat, const std::vector<uint8_t>& common) {
  const size_t n = r.samples.size();
  std::vector<double> ok_ns, rej_ns;
  std::map<Reject, size_t> reasons;
  size_t lp = 0, lp_considered = 0;
  std::map<Candidate, size_t> kinds;
  double bound_sum = 0, common_sum = 0, bound_max = 0;
  size_t common_n = 0;
  for (size_t i = 0; i < n; ++i) {
    const Sample& s = r.samples[i];
    if (s.reason == Reject::None) {
      ok_ns.push_back(s.ns);
      kinds[s.candidate]++;
      bound_sum += s.bound;
      bound_max = std::max(bound_max, s.bound);
      if (common[i]) {
        common_sum += s.bound;
        ++common_n;
      }
    } else {
      rej_ns.push_back(s.ns);
      reasons[s.reason]++;
    }
    // The projection direction is chosen for every edge that gets past the topological checks.
    if (s.reason == Reject::None || s.reason == Reject::FoldedProjection || s.reason == Reject::NotOneToOne ||
        s.reason == Reject::EmptyKernel || s.reason == Reject::Uncertain) {
      ++lp_considered;
      lp += s.lp;
    }
  }
  auto pct = [](size_t a, size_t b) { return b ? 100.0 * static_cast<double>(a) / static_cast<double>(b) : 0.0; };
  fmt::print("\n== {} ({} triangles, {} edges) — {} (best of {})\n", f.name, f.mesh.triangles.size(), n, cfg.name,
             repeat);
  fmt::print("  {:.0f} evaluations/s ({:.1f} ms for all {} edges)\n", static_cast<double>(n) / (r.total_ns * 1e-9),
             r.total_ns * 1e-6, n);
  fmt::print("  {:<26} {:>8}   median      p90      p99\n", "per evaluation", "count");
  fmt::print("  {:<26} {:>8} {}\n", "collapsible", ok_ns.size(), percentiles(ok_ns));
  // Border edges are evaluated like the rest (§5.4), so they are in both rows.
  fmt::print("  {:<26} {:>8} {}\n", "rejected", rej_ns.size(), percentiles(rej_ns));
  fmt::print("  projection direction: average normal {} ({:.1f}%), LP {} ({:.1f}%) of {} edges that got that far\n",
             lp_considered - lp, pct(lp_considered - lp, lp_considered), lp, pct(lp, lp_considered), lp_considered);
  fmt::print("  candidate chosen:");
  for (Candidate c : kCandidates)
    fmt::print(" {} {} ({:.1f}%);", candidate_name(c), kinds[c], pct(kinds[c], ok_ns.size()));
  fmt::print("\n  rejections:");
  for (Reject x : kRejects)
    if (reasons[x]) fmt::print(" {} {} ({:.1f}%);", reject_name(x), reasons[x], pct(reasons[x], n));
  fmt::print(
      "\n  bound of collapsible edges: mean {:.6g} (max {:.6g}); mean over the {} edges collapsible in every "
      "option set {:.6g}\n",
      ok_ns.empty() ? 0.0 : bound_sum / static_cast<double>(ok_ns.size()), bound_max, common_n,
      common_n ? common_sum / static_cast<double>(common_n) : 0.0);
}

void bench_model(const Fresh& f, int repeat) {
  const Config configs[] = {
      {"simplifier queue (MinIncremental, cost only)",
       CollapseOptions{.height = HeightRule::MinIncremental, .cost_only = true}},
      {"default (MinBoxBound height)", CollapseOptions{}},
      {"height = MinIncremental (paper §5.2)", CollapseOptions{.height = HeightRule::MinIncremental}},
      {"try_all_candidates = true", CollapseOptions{.try_all_candidates = true}},
      {"quadric_hint = false", CollapseOptions{.quadric_hint = false}},
  };
  std::vector<Run> best;
  for (const Config& cfg : configs) {
    Run b;
    for (int i = 0; i < repeat; ++i) {
      Run r = run_once(f, cfg.options);
      if (i == 0 || r.total_ns < b.total_ns) b = std::move(r);
    }
    best.push_back(std::move(b));
  }
  std::vector<uint8_t> common(f.edges.size(), 1);
  for (const Run& r : best)
    for (size_t i = 0; i < common.size(); ++i) common[i] &= r.samples[i].reason == Reject::None;
  for (size_t c = 0; c < best.size(); ++c) report(f, configs[c], best[c], repeat, common);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> models = {"stanford-bunny", "torus"};
  int torus_n = 199, repeat = 2;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        fmt::print(stderr, "{} needs a value\n", a);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--models") {
      models = split_list(value());
    } else if (a == "--torus-n") {
      torus_n = std::stoi(value());
    } else if (a == "--repeat") {
      repeat = std::max(1, std::stoi(value()));
    } else {
      fmt::print(stderr, "usage: {} [--models a,b,torus] [--torus-n N] [--repeat R]\n", argv[0]);
      return 2;
    }
  }
  for (const std::string& m : models) {
    Mesh mesh;
    std::string name = m;
    if (m == "torus") {
      mesh = make_wrinkled_torus(torus_n);
      name = fmt::format("wrinkled torus n={}", torus_n);
    } else {
      auto path = models_dir() / (m + ".obj");
      if (!std::filesystem::exists(path)) {
        fmt::print(stderr, "skipping {}: {} not found (set BOUNDLOD_MODELS)\n", m, path.string());
        continue;
      }
      mesh = merge_parts(read_scene(path));
    }
    bench_model(prepare(name, std::move(mesh)), repeat);
  }
  return 0;
}
