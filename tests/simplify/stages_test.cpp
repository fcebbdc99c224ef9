// Staged greedy runs (GreedyOptions::stages, src/simplify/greedy.h): the loop stops at each stage's
// limit, hands over the progressive mesh so far and runs on when asked. Running on must make the
// very collapses of one run to the last limit (the top edge is put back, not lost), each snapshot
// must be that run's prefix up to its stage, and stopping at a stage must leave exactly that prefix.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "boundlod/generate.h"
#include "boundlod/simplify.h"
#include "simplify/greedy.h"

namespace boundlod {
using namespace detail;  // internals under test
namespace {

void expect_same_record(const CollapseRecord& a, const CollapseRecord& b, size_t k, const char* what) {
  EXPECT_EQ(a.kept, b.kept) << what << " step " << k;
  EXPECT_EQ(a.removed, b.removed) << what << " step " << k;
  EXPECT_EQ(a.position.x, b.position.x) << what << " step " << k;
  EXPECT_EQ(a.position.y, b.position.y) << what << " step " << k;
  EXPECT_EQ(a.position.z, b.position.z) << what << " step " << k;
  EXPECT_EQ(a.bound, b.bound) << what << " step " << k;
  EXPECT_EQ(a.local_bound, b.local_bound) << what << " step " << k;
}

// `pm`'s collapses are the first ones of `full`'s, and its tables match.
void expect_prefix(const ProgressiveMesh& pm, const ProgressiveMesh& full, const char* what) {
  ASSERT_LE(pm.collapses.size(), full.collapses.size()) << what;
  for (size_t k = 0; k < pm.collapses.size(); ++k) expect_same_record(pm.collapses[k], full.collapses[k], k, what);
  ASSERT_EQ(pm.triangles_after.size(), pm.collapses.size() + 1) << what;
  for (size_t k = 0; k < pm.triangles_after.size(); ++k)
    EXPECT_EQ(pm.triangles_after[k], full.triangles_after[k]) << what;
  EXPECT_EQ(pm.base.triangles, full.base.triangles) << what;
  EXPECT_EQ(pm.vertex_origin, full.vertex_origin) << what;
}

void check_stages(const char* name, const Mesh& mesh, bool keep_components) {
  const SimplifyOptions user{.max_error = 0, .keep_components = keep_components};
  // Limits at a few fractions of the bound reached at a quarter of the triangles.
  SimplifyOptions probe = user;
  probe.max_error = HUGE_VAL;
  probe.target_triangles = static_cast<uint32_t>(mesh.triangles.size() / 4);
  const double reach = run_greedy(mesh, {.user = probe}).bound;
  ASSERT_GT(reach, 0) << name;
  SimplifyOptions last = user;
  last.max_error = reach;
  const SimplifyResult full = run_greedy(mesh, {.user = last});
  const std::vector<double> stages{reach / 8, reach / 3};

  std::vector<size_t> seen;
  GreedyOptions staged{.user = last, .stages = stages, .go_on = [&](const ProgressiveMesh& pm) {
                         expect_prefix(pm, full.pm, name);
                         const double stage = stages[seen.size()];
                         const size_t n = pm.collapses.size();
                         EXPECT_LE(n == 0 ? 0.0 : pm.collapses[n - 1].bound, stage) << name;
                         EXPECT_GT(full.pm.collapses.at(n).bound, stage) << name << ": stopped early";
                         seen.push_back(n);
                         return true;
                       }};
  const SimplifyResult r = run_greedy(mesh, staged);
  ASSERT_EQ(seen.size(), 2u) << name;
  EXPECT_GT(seen[0], 0u) << name;
  EXPECT_GT(seen[1], seen[0]) << name;
  EXPECT_EQ(r.pm.collapses.size(), full.pm.collapses.size()) << name;
  expect_prefix(r.pm, full.pm, name);
  EXPECT_EQ(r.stop, full.stop) << name;

  // Stopped at the first stage: that prefix, ended by the limit.
  staged.go_on = [](const ProgressiveMesh&) { return false; };
  const SimplifyResult stopped = run_greedy(mesh, staged);
  EXPECT_EQ(stopped.pm.collapses.size(), seen[0]) << name;
  expect_prefix(stopped.pm, full.pm, name);
  EXPECT_EQ(stopped.stop, StopReason::ErrorLimit) << name;
}

TEST(GreedyStages, RunningOnMakesTheCollapsesOfOneRun) {
  check_stages("torus", make_wrinkled_torus(30), true);
  // Several components that may vanish: removals stop at a stage too.
  Mesh parts = make_sphere(8, 12);
  for (int k = 1; k < 4; ++k) {
    Mesh s = make_sphere(6, 8);
    const auto offset = static_cast<uint32_t>(parts.positions.size());
    for (Vec3 p : s.positions) parts.positions.push_back(0.1 * k * p + Vec3{1.5 * k, 0, 0});
    for (Tri t : s.triangles) parts.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  check_stages("spheres", parts, false);
}

}  // namespace
}  // namespace boundlod
