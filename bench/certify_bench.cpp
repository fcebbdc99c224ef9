// Certifier speed on bunny LODs beside CGAL's bounded_error_Hausdorff_distance (when built with
// CGAL: bench only, never a library dependency), and the triangles simplify(max_error) reaches
// with and without certification. One line per case (bench/README.md).
//   boundlod_bench_certify [speed|triangles|all] [models for triangles: stanford-bunny,fandisk,rocker-arm,cow,torus]
#include <fmt/core.h>

#include <oneapi/tbb/global_control.h>
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_util.h"
#include "boundlod/certify.h"
#include "boundlod/generate.h"
#include "boundlod/io.h"
#include "boundlod/simplify.h"
#include "boundlod/stats.h"

#ifdef BOUNDLOD_BENCH_CGAL
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#endif

namespace boundlod::bench {
namespace {

// CPU time of this thread: the machine is shared, and one core is the goal's measure.
struct CpuClock {
  using time_point = double;
  static double now() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }
};

double seconds_since(double t) { return CpuClock::now() - t; }

// The least CPU time of BOUNDLOD_BENCH_REPEAT runs (default 1): a shared machine only ever adds.
template <typename F>
double least_time(F&& run) {
  const char* env = std::getenv("BOUNDLOD_BENCH_REPEAT");
  const int repeat = env ? std::max(1, std::atoi(env)) : 1;
  double best = HUGE_VAL;
  for (int i = 0; i < repeat; ++i) {
    const double t0 = CpuClock::now();
    run();
    best = std::min(best, seconds_since(t0));
  }
  return best;
}

#ifdef BOUNDLOD_BENCH_CGAL
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalMesh = CGAL::Surface_mesh<Kernel::Point_3>;

CgalMesh to_cgal(const Mesh& m) {
  std::vector<Kernel::Point_3> points;
  for (const Vec3& p : m.positions) points.emplace_back(p.x, p.y, p.z);
  std::vector<std::vector<std::size_t>> faces;
  for (const Tri& t : m.triangles) faces.push_back({t[0], t[1], t[2]});
  namespace PMP = CGAL::Polygon_mesh_processing;
  PMP::orient_polygon_soup(points, faces);  // duplicates vertices where needed: no face is lost
  CgalMesh out;
  PMP::polygon_soup_to_polygon_mesh(points, faces, out);
  return out;
}

// CGAL returns the lower end; its upper is that plus the error bound (docs/certify.md).
double cgal_upper(const CgalMesh& a, const CgalMesh& b, double error) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  const double ab = PMP::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(a, b, error);
  const double ba = PMP::bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(b, a, error);
  return std::max(ab, ba) + error;
}
#endif

void speed(const Mesh& input) {
  // One core, as the goal is stated (the certifier's fixed cost runs in parallel blocks otherwise).
  const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  const auto n = static_cast<uint32_t>(input.triangles.size());
  const SimplifyResult r = simplify(input, {.target_triangles = n / 200, .certify = false});
  fmt::print("certify speed, bunny {} triangles (both directions, 1 % tolerance, one core)\n", n);
  std::vector<double> levels{50.0, 10.0, 2.0, 0.5};
  if (const char* only = std::getenv("BOUNDLOD_CERTIFY_LEVELS")) {  // e.g. "10,2" while tuning
    levels.clear();
    for (const std::string& l : split_list(only)) levels.push_back(std::stod(l));
  }
  for (double pct : levels) {
    const Level level =
        level_at(r.pm, steps_for_triangles(r.pm, static_cast<uint32_t>(n * pct / 100)), {.certify = false});
    CertifiedDistance d, s, lod_to_input, input_to_lod;
    const double ours = least_time([&] { d = certify_hausdorff(level.mesh, input); });
    // The same with the mapping's per-triangle box bounds as seeds (what level_at does).
    const std::vector<double> seeds = triangle_bounds(r.pm, level.steps);
    const double seeded = least_time([&] { s = certify_hausdorff(level.mesh, input, {.a_bounds = seeds}); });
    const double t_ab = least_time([&] { lod_to_input = certify_one_sided(level.mesh, input); });
    const double t_ba = least_time([&] { input_to_lod = certify_one_sided(input, level.mesh); });
    std::string cgal = "CGAL: not built";
#ifdef BOUNDLOD_BENCH_CGAL
    if (!std::getenv("BOUNDLOD_NO_CGAL")) {  // CGAL takes seconds per pair
      const CgalMesh ca = to_cgal(level.mesh), cb = to_cgal(input);
      const double t0 = CpuClock::now();
      const double cu = cgal_upper(ca, cb, 0.01 * d.lower);
      cgal =
          fmt::format("CGAL upper {:.6g} in {:.3f} s ({:.1f}x ours)", cu, seconds_since(t0), seconds_since(t0) / ours);
    }
#endif
    fmt::print(
        "  {:>4}%  {:>6} tri  mapping {:.6g}  certified [{:.6g}, {:.6g}]  {:.3f} s  {} splits {} covers  seeded {:.3f} "
        "s {} "
        "splits"
        "  (one-sided: LOD->input {:.3f} s {} splits, input->LOD {:.3f} s {} splits)  | {}\n",
        pct, level.triangles, level.mapping_bound, d.lower, d.upper, ours, d.splits, d.covers, seeded, s.splits, t_ab,
        lod_to_input.splits, t_ba, input_to_lod.splits, cgal);
  }
}

// Wall time of the whole call (least of BOUNDLOD_BENCH_REPEAT), all threads as the CLI runs it:
// the simplifier's evaluations and the certifier's fixed cost both use them.
template <typename F>
double least_wall(F&& run) {
  const char* env = std::getenv("BOUNDLOD_BENCH_REPEAT");
  const int repeat = env ? std::max(1, std::atoi(env)) : 1;
  double best = HUGE_VAL;
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    run();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

void triangles(const std::string& name, const Mesh& input) {
  const double diag = bbox_diagonal(input);
  for (double pct : {0.1, 0.5, 2.0}) {
    const double e = pct / 100 * diag;
    SimplifyResult off, on;
    const double t_off = least_wall([&] { off = simplify(input, {.max_error = e, .certify = false}); });
    const double t_on = least_wall([&] { on = simplify(input, {.max_error = e, .certify = true}); });
    fmt::print(
        "  {:<12} E {:>4}%  triangles {:>6} -> {:>6}  bound {:.4g} -> {:.4g}  time {:.2f} s -> {:.2f} s ({:.2f}x)\n",
        name, pct, off.triangles, on.triangles, off.bound, on.bound, t_off, t_on, t_on / t_off);
  }
}

}  // namespace
}  // namespace boundlod::bench

int main(int argc, char** argv) {
  using namespace boundlod;
  const std::string what = argc > 1 ? argv[1] : "all";
  auto load = [](const std::string& file) { return merge_parts(read_scene((bench::models_dir() / file).string())); };
  if (what == "speed" || what == "all") bench::speed(load("stanford-bunny.obj"));
  if (what == "triangles" || what == "all") {
    fmt::print("simplify(max_error = E) without -> with certification (wall time, all threads)\n");
    const std::string models = argc > 2 ? argv[2] : "stanford-bunny,fandisk,rocker-arm,cow,torus";
    for (const std::string& m : bench::split_list(models))
      if (m == "torus")
        bench::triangles("torus", make_wrinkled_torus(100));
      else
        bench::triangles(m, load(m + ".obj"));
  }
  return 0;
}
