// Determinism: the progressive mesh of a fixed input is a fixed sequence of bits. The hash covers
// every collapse (kept, removed, the position's and the bound's bit patterns) and the recorded
// triangle counts; it is asserted against a recorded constant, and computed twice in one process.
//
// The build uses -ffp-contract=off (no fused multiply-add), so the constants hold across
// compilers and optimisation levels on IEEE-754 hardware. When the simplifier changes on purpose,
// update the constants here and in docs/hardening.md, with the reason in the commit message.
#include <gtest/gtest.h>

#include <bit>
#include <cinttypes>
#include <cstdio>

#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/task_arena.h>

#include "boundlod/generate.h"
#include "boundlod/io.h"
#include "boundlod/measure.h"
#include "boundlod/simplify.h"
#include "support/models.h"

namespace boundlod {
namespace {

// FNV-1a over 64-bit words.
struct Hash {
  uint64_t h = 0xcbf29ce484222325ull;
  void add(uint64_t w) {
    for (int i = 0; i < 8; ++i) {
      h ^= (w >> (8 * i)) & 0xff;
      h *= 0x100000001b3ull;
    }
  }
  void add(double d) { add(std::bit_cast<uint64_t>(d)); }
};

uint64_t hash_progressive_mesh(const ProgressiveMesh& pm) {
  Hash h;
  h.add(static_cast<uint64_t>(pm.base.positions.size()));
  h.add(static_cast<uint64_t>(pm.base.triangles.size()));
  h.add(static_cast<uint64_t>(pm.collapses.size()));
  for (const CollapseRecord& c : pm.collapses) {
    h.add(static_cast<uint64_t>(c.kept));
    h.add(static_cast<uint64_t>(c.removed));
    h.add(c.position.x);
    h.add(c.position.y);
    h.add(c.position.z);
    h.add(c.bound);
  }
  for (uint32_t t : pm.triangles_after) h.add(static_cast<uint64_t>(t));
  return h.h;
}

uint64_t simplify_and_hash(const Mesh& m, uint32_t target) {
  const SimplifyResult r = simplify(m, {.target_triangles = target});
  std::printf("%zu -> %u triangles in %zu collapses, bound %.17g, hash 0x%016" PRIx64 "\n", m.triangles.size(),
              r.triangles, r.pm.collapses.size(), r.bound, hash_progressive_mesh(r.pm));
  return hash_progressive_mesh(r.pm);
}

// The history of these constants is in the git log of this file.
constexpr uint64_t kTorusHash = 0x81e97aca4507a160ull;
constexpr uint64_t kBunnyHash = 0xb77fffea5a175409ull;

TEST(Determinism, WrinkledTorusProgressiveMeshHash) {
  const Mesh m = make_wrinkled_torus(40);
  const uint64_t first = simplify_and_hash(m, 100);
  const uint64_t second = simplify_and_hash(m, 100);
  EXPECT_EQ(first, second) << "two runs in one process differ";
  EXPECT_EQ(first, kTorusHash) << "progressive mesh changed; if intended, update kTorusHash";
}

TEST(Determinism, BunnyProgressiveMeshHash) {
  BOUNDLOD_REQUIRE_MODEL(path, "stanford-bunny.obj");
  const Mesh m = merge_parts(read_scene(path));
  const auto target = static_cast<uint32_t>(m.triangles.size() / 10);
  const uint64_t first = simplify_and_hash(m, target);
  const uint64_t second = simplify_and_hash(m, target);
  EXPECT_EQ(first, second) << "two runs in one process differ";
  EXPECT_EQ(first, kBunnyHash) << "progressive mesh changed; if intended, update kBunnyHash";
}

// Several threads re-evaluate the dirty edges at the top of the queue speculatively and take the
// results in the one-thread order (simplify.cpp, reevaluate_ahead): the collapses and the counters
// must be those of one thread, for both strategies. Four threads are forced, so this runs the
// parallel path on any machine.
TEST(Determinism, OneThreadAndFourGiveTheSameCollapsesAndCounts) {
  const Mesh m = make_wrinkled_torus(40);
  for (Strategy strategy : {Strategy::Lazy, Strategy::Complete}) {
    auto run = [&](int threads) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
      tbb::task_arena arena(threads);
      SimplifyResult r;
      arena.execute([&] { r = simplify(m, {.target_triangles = 100, .strategy = strategy}); });
      return r;
    };
    const SimplifyResult one = run(1), four = run(4);
    EXPECT_EQ(hash_progressive_mesh(one.pm), hash_progressive_mesh(four.pm));
    EXPECT_EQ(one.evaluations, four.evaluations);
    EXPECT_EQ(one.collapses, four.collapses);
    EXPECT_EQ(one.triangles, four.triangles);
  }
}

}  // namespace
}  // namespace boundlod
