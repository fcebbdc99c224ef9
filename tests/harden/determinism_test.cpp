// Determinism: the progressive mesh of a fixed input is a fixed sequence of bits. The hash covers
// every collapse (kept, removed, the position's and the bound's bit patterns) and the recorded
// triangle counts; it is asserted against a recorded constant, and computed twice in one process.
//
// The build uses -ffp-contract=off (no fused multiply-add), so the constants hold across
// compilers and optimisation levels on IEEE-754 hardware. When the simplifier changes on purpose,
// update the constants here and note the change in docs/hardening.md ("Determinism hashes").
#include <gtest/gtest.h>

#include <bit>
#include <cinttypes>
#include <cstdio>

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

// Recorded after the golden-section and projection-margin changes (history in docs/hardening.md).
constexpr uint64_t kTorusHash = 0x1468b4c41cc12981ull;
constexpr uint64_t kBunnyHash = 0xf47a61e53c20fb44ull;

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

}  // namespace
}  // namespace boundlod
