// The .blpm progressive-mesh file: bit-identical round trip, and every kind of damage is an
// InputError that names a byte offset.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <bit>
#include <fstream>
#include <sstream>

#include "boundlod/error.h"
#include "boundlod/generate.h"
#include "boundlod/measure.h"
#include "boundlod/pm_file.h"
#include "boundlod/simplify.h"
#include "io/blpm.h"
#include "lod/lod_test_util.h"
#include "support/blpm_bytes.h"
#include "support/file_bytes.h"
#include "support/models.h"

namespace boundlod {
namespace {

PmFile torus_file() {
  const auto& t = test::simplified_torus(16);
  PmFile f;
  f.parts.push_back({"torus", "steel", {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1}, t.pm});
  f.parts.push_back({"sphere", "", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, test::simplified_sphere().pm});
  return f;
}

bool same_bits(const Vec3& a, const Vec3& b) {
  return std::bit_cast<uint64_t>(a.x) == std::bit_cast<uint64_t>(b.x) &&
         std::bit_cast<uint64_t>(a.y) == std::bit_cast<uint64_t>(b.y) &&
         std::bit_cast<uint64_t>(a.z) == std::bit_cast<uint64_t>(b.z);
}

void expect_identical(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (size_t i = 0; i < a.positions.size(); ++i) ASSERT_TRUE(same_bits(a.positions[i], b.positions[i])) << i;
  EXPECT_EQ(a.triangles, b.triangles);
}

void write_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

TEST(Blpm, RoundTripExtractsBitIdenticalMeshes) {
  const auto dir = test::temp_dir();
  const PmFile original = torus_file();
  write_pm_file(dir / "t.blpm", original);
  const PmFile back = read_pm_file(dir / "t.blpm");
  ASSERT_EQ(back.parts.size(), 2u);
  for (size_t p = 0; p < 2; ++p) {
    const PmPart &a = original.parts[p], &b = back.parts[p];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.material, b.material);
    EXPECT_EQ(a.transform, b.transform);
    EXPECT_EQ(a.pm.vertex_origin, b.pm.vertex_origin);
    EXPECT_EQ(a.pm.triangles_after, b.pm.triangles_after);
    ASSERT_EQ(a.pm.collapses.size(), b.pm.collapses.size());
    for (size_t k = 0; k < a.pm.collapses.size(); ++k) {
      EXPECT_EQ(a.pm.collapses[k].kept, b.pm.collapses[k].kept);
      EXPECT_EQ(a.pm.collapses[k].removed, b.pm.collapses[k].removed);
      EXPECT_TRUE(same_bits(a.pm.collapses[k].position, b.pm.collapses[k].position));
      EXPECT_EQ(std::bit_cast<uint64_t>(a.pm.collapses[k].bound), std::bit_cast<uint64_t>(b.pm.collapses[k].bound));
    }
    const uint32_t n = a.pm.triangles_after.front();
    for (uint32_t target : {n, n / 2, n / 5, n / 17, 1u}) {
      SCOPED_TRACE("part " + std::to_string(p) + " target " + std::to_string(target));
      expect_identical(extract_lod(a.pm, target), extract_lod(b.pm, target));
    }
  }
  // Deterministic bytes: writing what was read gives the same file.
  EXPECT_EQ(detail::encode_blpm(back), test::file_bytes(dir / "t.blpm"));
}

// Two spheres, a small one beside a big one: the small one vanishes (a removal step).
ProgressiveMesh pm_with_removal() {
  Mesh m = make_sphere(12, 24);
  const Mesh small = make_sphere(4, 6);
  const auto base = static_cast<uint32_t>(m.positions.size());
  for (const Vec3& p : small.positions) m.positions.push_back(0.05 * p + Vec3{1.02, 0, 0});
  for (const Tri& t : small.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  return simplify(m, {.target_triangles = 20}).pm;
}

TEST(Blpm, Version4StoresRemovalsAndRefusesBadOnes) {
  const ProgressiveMesh pm = pm_with_removal();
  size_t at = pm.collapses.size();
  for (size_t k = 0; k < pm.collapses.size(); ++k)
    if (is_removal(pm.collapses[k])) at = std::min(at, k);
  ASSERT_LT(at, pm.collapses.size()) << "no removal to store";
  const PmFile file{.parts = {{.name = "two", .material = "", .transform = Part{}.transform, .pm = pm}}};
  const std::string bytes = detail::encode_blpm(file);
  EXPECT_EQ(bytes[4], 4);  // removal records need version 4
  const PmFile back = detail::decode_blpm(bytes, "t.blpm");
  for (size_t steps : {at, at + 1, pm.collapses.size()})
    expect_identical(extract_steps(pm, steps), extract_steps(back.parts[0].pm, steps));
  EXPECT_EQ(detail::encode_blpm(back), bytes);
  // The same records under version 3 are refused (a removal names no vertex), and so is a removal
  // of a component that does not exist.
  std::string old = bytes;
  old[4] = 3;
  ProgressiveMesh bad = pm;
  bad.collapses[at].kept = 7;
  auto refused = [](const std::string& b) {
    try {
      detail::decode_blpm(b, "t.blpm");
    } catch (const InputError&) {
      return true;
    }
    return false;
  };
  EXPECT_TRUE(refused(old));  // the checksum covers the payload only: just the version differs
  EXPECT_TRUE(refused(
      detail::encode_blpm({.parts = {{.name = "two", .material = "", .transform = Part{}.transform, .pm = bad}}})));
  // A file without removals stays version 3.
  EXPECT_EQ(detail::encode_blpm(torus_file())[4], 3);
}

// Every bump of make_uneven_scene a part of its own: parts that may vanish onto the others.
struct VanishingScene {
  Scene scene = make_uneven_scene(4, true);  // 4 spheres and 6 bumps
  PmFile file;
  VanishingScene() {
    for (const Part& p : scene.parts)
      file.parts.push_back(
          {.name = p.name, .material = "", .transform = p.transform, .pm = simplify(p.mesh, {.certify = false}).pm});
    file.part_removals = part_removal_order(scene);
  }
};

bool refused_with(const std::string& bytes, const std::string& what) {
  try {
    detail::decode_blpm(bytes, "t.blpm");
  } catch (const InputError& e) {
    return std::string(e.what()).find(what) != std::string::npos;
  }
  return false;
}

TEST(Blpm, Version5StoresPartRemovalsAndRefusesBadOnes) {
  const VanishingScene v;
  ASSERT_GE(v.file.part_removals.size(), 6u) << "every bump may vanish";
  const std::string bytes = detail::encode_blpm(v.file);
  EXPECT_EQ(bytes[4], 5);  // part removals need version 5
  const PmFile back = detail::decode_blpm(bytes, "t.blpm");
  ASSERT_EQ(back.part_removals.size(), v.file.part_removals.size());
  for (size_t j = 0; j < back.part_removals.size(); ++j) {
    EXPECT_EQ(back.part_removals[j].part, v.file.part_removals[j].part);
    EXPECT_EQ(std::bit_cast<uint64_t>(back.part_removals[j].distance),
              std::bit_cast<uint64_t>(v.file.part_removals[j].distance));
  }
  EXPECT_EQ(detail::encode_blpm(back), bytes);
  // Under version 4 the trailer is bytes after the last part; a version past 5 is unknown.
  std::string old = bytes, future = bytes;
  old[4] = 4, future[4] = 6;
  EXPECT_TRUE(refused_with(old, "after the last part"));
  EXPECT_TRUE(refused_with(future, "this reads 1 to 5"));
  // A part named twice, one that does not exist, a distance that decreases, a transform.
  auto with = [&](auto change) {
    PmFile f = v.file;
    change(f);
    return detail::encode_blpm(f);
  };
  EXPECT_TRUE(refused_with(with([](PmFile& f) { f.part_removals[1].part = f.part_removals[0].part; }), "again"));
  EXPECT_TRUE(refused_with(with([](PmFile& f) { f.part_removals[0].part = 99; }), "of 10"));
  EXPECT_TRUE(refused_with(with([](PmFile& f) { f.part_removals[1].distance = -1; }), "never decrease"));
  EXPECT_TRUE(refused_with(with([](PmFile& f) { f.parts[0].transform[12] = 1; }), "not the identity"));
  PmFile moved = v.file;
  moved.parts[0].transform[12] = 1;
  EXPECT_THROW(write_pm_file(test::temp_dir() / "moved.blpm", moved), UsageError);
  // Without part removals the file is what it was (version 3 here: no component removal either).
  PmFile none = v.file;
  none.part_removals.clear();
  EXPECT_EQ(detail::encode_blpm(none)[4], 3);
}

// extract with a triangle target on a file with part removals: one bound order, parts vanishing
// where cheaper; the level is within its bound of the whole input (the referee), and without the
// removals no part vanishes.
TEST(Blpm, ExtractLetsPartsVanishWithinTheBound) {
  const VanishingScene v;
  const Mesh input = merge_parts(v.scene);
  uint64_t n = 0;
  for (const PmPart& p : v.file.parts) n += p.pm.triangles_after.front();
  PmFile none = v.file;
  none.part_removals.clear();
  for (const uint32_t target : {static_cast<uint32_t>(n / 20), static_cast<uint32_t>(n / 50)}) {
    const FileLevel level = extract_file_level(v.file, {.target_triangles = target});
    const FileLevel kept = extract_file_level(none, {.target_triangles = target});
    const double measured =
        measure_hausdorff(merge_parts(level.scene), input, {.sampling = {.samples = 200000}}).hausdorff;
    std::printf("target %u: %llu triangles, %zu parts vanished, bound %.5g, measured %.5g; kept: %llu, bound %.5g\n",
                target, static_cast<unsigned long long>(level.triangles), level.parts_removed, level.bound, measured,
                static_cast<unsigned long long>(kept.triangles), kept.bound);
    EXPECT_EQ(kept.parts_removed, 0u);
    EXPECT_EQ(level.scene.parts.size() + level.parts_removed, v.scene.parts.size());
    EXPECT_LE(measured, level.bound) << "target " << target;
    if (target == n / 50) {
      EXPECT_GE(level.parts_removed, 1u);
    }
  }
}

TEST(Blpm, EveryCorruptedByteIsAnInputErrorWithAnOffset) {
  const std::string good = detail::encode_blpm(torus_file());
  const size_t stride = std::max<size_t>(1, good.size() / 400);
  for (size_t at = 0; at < good.size(); at += (at < 64 ? 1 : stride)) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x5a);
    try {
      detail::decode_blpm(bad, "t.blpm");
      ADD_FAILURE() << "byte " << at << " corrupted but accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().rfind("byte ", 0), 0u) << e.what();
    }
  }
}

TEST(Blpm, EveryTruncationIsAnInputError) {
  const auto dir = test::temp_dir();
  const std::string good = detail::encode_blpm(torus_file());
  for (size_t n : {size_t{0}, size_t{3}, size_t{31}, size_t{32}, size_t{33}, good.size() / 2, good.size() - 1}) {
    write_bytes(dir / "cut.blpm", good.substr(0, n));
    EXPECT_THROW(read_pm_file(dir / "cut.blpm"), InputError) << n << " bytes";
  }
  try {
    detail::decode_blpm(good.substr(0, good.size() - 9), "cut.blpm");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "byte 16");
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

TEST(Blpm, HeaderProblemsNameTheirField) {
  std::string good = detail::encode_blpm(torus_file());
  std::string magic = good;
  magic[0] = 'X';
  std::string version = good;
  version[4] = 6;  // the first version this does not read
  auto where = [](const std::string& bytes) {
    try {
      detail::decode_blpm(bytes, "t.blpm");
    } catch (const InputError& e) {
      return e.where();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(where(magic), "byte 0");
  EXPECT_EQ(where(version), "byte 4");
  std::string checksum = good;
  checksum[40] = static_cast<char>(checksum[40] ^ 1);
  EXPECT_EQ(where(checksum), "byte 24");
}

// Damage that a valid checksum does not catch (a buggy writer): caught by the structural checks.
TEST(Blpm, BadIndicesAndHugeCountsAreRejectedBeforeUse) {
  PmFile f = torus_file();
  PmFile bad_index = f;
  bad_index.parts[0].pm.base.triangles[5][1] = 1u << 30;
  EXPECT_THROW(detail::decode_blpm(detail::encode_blpm(bad_index), "t"), InputError);
  PmFile bad_collapse = f;
  bad_collapse.parts[1].pm.collapses[0].removed = bad_collapse.parts[1].pm.collapses[0].kept;
  EXPECT_THROW(detail::decode_blpm(detail::encode_blpm(bad_collapse), "t"), InputError);
  PmFile bad_bound = f;
  bad_bound.parts[0].pm.collapses.back().bound = -1;
  EXPECT_THROW(detail::decode_blpm(detail::encode_blpm(bad_bound), "t"), InputError);

  // A triangle count of 2^32 − 1 with a matching checksum: refused by size, nothing allocated.
  std::string bytes = detail::encode_blpm(f);
  const size_t name_len = 5, material_len = 5;
  const size_t counts = 32 + 4 + name_len + 4 + material_len + 128 + 4;
  for (int i = 0; i < 4; ++i) bytes[counts + static_cast<size_t>(i)] = static_cast<char>(0xff);
  test::reseal_blpm(bytes);
  try {
    detail::decode_blpm(bytes, "t");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

TEST(Blpm, Fnv1a64MatchesTheReferenceVectors) {
  EXPECT_EQ(detail::fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(detail::fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(detail::fnv1a64("foobar"), 0x85944171f73967e8ull);
}

// Version 2 stores the attributes (§6): a textured progressive mesh extracts the same UVs after a
// round trip, and version-1 files (no attribute block) are still read.
TEST(Blpm, Version2KeepsAttributesAndVersion1IsStillRead) {
  PmFile f;
  SimplifyResult r = simplify(make_wrinkled_torus(16), {.target_triangles = 80, .keep_uvs = true});
  f.parts.push_back({"torus", "", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, r.pm});
  const PmFile back = detail::decode_blpm(detail::encode_blpm(f), "t.blpm");
  for (size_t k : {size_t{0}, r.pm.collapses.size() / 2, r.pm.collapses.size()}) {
    const Mesh a = extract_steps(r.pm, k), b = extract_steps(back.parts[0].pm, k);
    ASSERT_TRUE(b.has_uvs());
    EXPECT_EQ(a.uv_triangles, b.uv_triangles);
    ASSERT_EQ(a.uvs.size(), b.uvs.size());
    for (size_t i = 0; i < a.uvs.size(); ++i) EXPECT_TRUE(a.uvs[i] == b.uvs[i]);
    EXPECT_EQ(texture_bound_after(r.pm, k), texture_bound_after(back.parts[0].pm, k));
  }
  // Version 3 keeps each collapse's local bound (≤ its bound, and smaller somewhere).
  bool smaller = false;
  for (size_t k = 0; k < r.pm.collapses.size(); ++k) {
    EXPECT_EQ(back.parts[0].pm.collapses[k].local_bound, r.pm.collapses[k].local_bound);
    EXPECT_LE(r.pm.collapses[k].local_bound, r.pm.collapses[k].bound);
    smaller = smaller || r.pm.collapses[k].local_bound < r.pm.collapses[k].bound;
  }
  EXPECT_TRUE(smaller);
  // Version-2 and version-1 files: the local bounds cut off (unknown: the bound stands in), then
  // also the attribute block.
  PmFile plain;
  plain.parts.push_back({"torus", "", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, test::simplified_torus(16).pm});
  std::string v3 = detail::encode_blpm(plain);
  const size_t collapses = plain.parts[0].pm.collapses.size();
  std::string v2 = v3.substr(0, v3.size() - 8 * collapses);
  v2[4] = 2;
  test::reseal_blpm(v2);
  const PmFile two = detail::decode_blpm(v2, "v2.blpm");
  for (const CollapseRecord& c : two.parts[0].pm.collapses) EXPECT_EQ(c.local_bound, HUGE_VAL);
  std::string v1 = v2.substr(0, v2.size() - (4 + 8 * collapses + 4));
  v1[4] = 1;
  test::reseal_blpm(v1);
  const PmFile old = detail::decode_blpm(v1, "v1.blpm");
  EXPECT_EQ(old.parts[0].pm.collapses.size(), collapses);
  EXPECT_EQ(extract_steps(old.parts[0].pm, 10).triangles, extract_steps(plain.parts[0].pm, 10).triangles);
  // triangle_bounds falls back to each collapse's bound: never below what version 3 gives.
  const std::vector<double> known = triangle_bounds(plain.parts[0].pm, 10),
                            fallback = triangle_bounds(old.parts[0].pm, 10);
  ASSERT_EQ(known.size(), fallback.size());
  for (size_t i = 0; i < known.size(); ++i) EXPECT_LE(known[i], fallback[i]);
}

}  // namespace
}  // namespace boundlod
