// Micro-benchmarks of the geometric kernel: filtered predicates and the simplifier's small LPs,
// on the sizes an edge neighbourhood produces (~10-40 constraints).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "geom/lp.h"
#include "geom/predicates.h"

namespace {

using namespace boundlod;
using namespace boundlod::geom;

struct Rng {
  uint64_t s;
  double uniform() {
    uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return double((z ^ (z >> 31)) >> 11) * 0x1p-53 * 2 - 1;
  }
};

void BM_Orient2d(benchmark::State& state) {
  Rng r{1};
  std::vector<Vec2> p(3 * 1024);
  for (Vec2& v : p) v = {r.uniform(), r.uniform()};
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(orient2d(p[i], p[i + 1], p[i + 2]));
    i = (i + 3) % (p.size() - 2);
  }
}
BENCHMARK(BM_Orient2d);

void BM_Orient3d(benchmark::State& state) {
  Rng r{2};
  std::vector<Vec3> p(4 * 1024);
  for (Vec3& v : p) v = {r.uniform(), r.uniform(), r.uniform()};
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(orient3d(p[i], p[i + 1], p[i + 2], p[i + 3]));
    i = (i + 4) % (p.size() - 3);
  }
}
BENCHMARK(BM_Orient3d);

void BM_SignOfDot(benchmark::State& state) {
  Rng r{3};
  std::vector<Vec3> p(2 * 1024);
  for (Vec3& v : p) v = {r.uniform(), r.uniform(), r.uniform()};
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sign_of_dot(p[i], p[i + 1]));
    i = (i + 2) % (p.size() - 1);
  }
}
BENCHMARK(BM_SignOfDot);

void BM_FindDirectionMaxMargin(benchmark::State& state) {
  Rng r{4};
  const int n = static_cast<int>(state.range(0));
  std::vector<Vec3> normals(n);
  for (Vec3& v : normals) {
    v = {0.5 * r.uniform(), 0.5 * r.uniform(), 1};
    v = (1 / length(v)) * v;
  }
  uint64_t seed = 0;
  for (auto _ : state) benchmark::DoNotOptimize(find_direction_max_margin(normals.data(), n, seed++));
}
BENCHMARK(BM_FindDirectionMaxMargin)->Arg(12)->Arg(40);

void BM_FindPolygonKernelPoint(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<Vec2> ring(n);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n, rad = i % 2 ? 1.0 : 0.7;
    ring[i] = {rad * std::cos(a), rad * std::sin(a)};
  }
  uint64_t seed = 0;
  for (auto _ : state) benchmark::DoNotOptimize(find_polygon_kernel_point(ring.data(), n, seed++));
}
BENCHMARK(BM_FindPolygonKernelPoint)->Arg(8)->Arg(24);

void BM_MinimaxLp(benchmark::State& state) {
  Rng r{5};
  const int n = static_cast<int>(state.range(0));
  std::vector<double> m(n), b(n);
  for (int k = 0; k < n; ++k) m[k] = 0.5 + 0.5 * r.uniform(), b[k] = r.uniform();
  uint64_t seed = 0;
  for (auto _ : state) benchmark::DoNotOptimize(minimize_max_abs_affine(m.data(), b.data(), n, seed++));
}
BENCHMARK(BM_MinimaxLp)->Arg(16)->Arg(64);

void BM_MinimaxEnvelope(benchmark::State& state) {
  Rng r{5};
  const int n = static_cast<int>(state.range(0));
  std::vector<double> m(n), b(n);
  for (int k = 0; k < n; ++k) m[k] = 0.5 + 0.5 * r.uniform(), b[k] = r.uniform();
  for (auto _ : state) benchmark::DoNotOptimize(minimize_max_abs_affine_envelope(m.data(), b.data(), n));
}
BENCHMARK(BM_MinimaxEnvelope)->Arg(16)->Arg(64);

}  // namespace

BENCHMARK_MAIN();
