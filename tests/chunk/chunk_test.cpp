// Chunking on disk, checked by brute force against the input read whole.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "chunk/chunk_file.h"
#include "chunk/chunker.h"
#include "chunk_test_util.h"
#include "support/file_bytes.h"

namespace boundlod::test {
namespace {

nlohmann::json manifest_of(const std::filesystem::path& dir) {
  return nlohmann::json::parse(test::file_bytes(dir / "manifest.json"));
}

// Two components far apart (a torus and a sphere) so the grid has empty cells as well.
Mesh two_components() {
  Mesh m = make_wrinkled_torus(40);
  const Mesh s = make_sphere(20, 30);
  const auto base = static_cast<uint32_t>(m.positions.size());
  for (const Vec3& p : s.positions) m.positions.push_back({p.x + 4, p.y, 0.5 * p.z});
  for (const Tri& t : s.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  return m;
}

constexpr uint64_t kCap = 400;

TEST(Chunks, EveryTriangleInExactlyOneChunkAndPositionsBitForBit) {
  const std::filesystem::path dir = temp_dir();
  const Mesh m = two_components();
  const auto input = write_variant(dir, "two", m.positions, faces_of(m), Variant::PlyLittle);
  const auto out = dir / "chunks";
  const detail::ChunkReport r = detail::chunk_mesh_file(input, out, {.memory_budget = 0, .max_chunk_triangles = kCap});
  EXPECT_EQ(r.triangles, m.triangles.size());
  EXPECT_GE(r.chunks, m.triangles.size() / kCap);  // the cap forced many chunks
  EXPECT_LE(r.largest_chunk, kCap);

  const nlohmann::json manifest = manifest_of(out);
  ASSERT_EQ(manifest["chunks"].size(), r.chunks);
  std::vector<Corners> from_chunks;
  uint64_t total = 0;
  for (const auto& entry : manifest["chunks"]) {
    const std::string bytes = test::file_bytes(out / entry["file"].get<std::string>());
    EXPECT_EQ(bytes.size(), entry["bytes"].get<uint64_t>());
    const detail::Chunk c = detail::decode_chunk("chunk", bytes);
    EXPECT_EQ(c.triangles.size(), entry["triangles"].get<uint64_t>());
    EXPECT_LE(c.triangles.size(), kCap);
    EXPECT_TRUE(std::is_sorted(c.global_ids.begin(), c.global_ids.end()));
    for (size_t i = 0; i < c.positions.size(); ++i)
      EXPECT_EQ(std::memcmp(&c.positions[i], &m.positions[c.global_ids[i]], sizeof(Vec3)), 0);
    for (const Tri& t : c.triangles) {
      from_chunks.push_back(corners(c.positions, t));
      // Its centroid lies in the chunk's grid cell (up to rounding at the cell's faces).
      for (int k = 0; k < 3; ++k) {
        const double lo = manifest["bbox_min"][k], hi = manifest["bbox_max"][k];
        const double n = manifest["grid"][k], i = entry["cell"][k], side = (hi - lo) / n;
        const double centroid = (c.positions[t[0]][k] + c.positions[t[1]][k] + c.positions[t[2]][k]) / 3;
        EXPECT_GE(centroid, lo + i * side - 1e-12);
        EXPECT_LE(centroid, lo + (i + 1) * side + 1e-12);
      }
    }
    total += c.triangles.size();
  }
  EXPECT_EQ(total, m.triangles.size());
  std::vector<Corners> expected = corner_list(m.positions, m.triangles);
  std::sort(expected.begin(), expected.end());
  std::sort(from_chunks.begin(), from_chunks.end());
  EXPECT_TRUE(from_chunks == expected);  // as multisets: each input triangle in exactly one chunk
  EXPECT_FALSE(std::filesystem::exists(out / "triangles.spill"));
  for (const auto& e : std::filesystem::directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(Chunks, BorderIsExactlyTheVerticesOfMoreThanOneChunk) {
  const std::filesystem::path dir = temp_dir();
  const Mesh m = two_components();
  const auto input = write_variant(dir, "two", m.positions, faces_of(m), Variant::PlyBig);
  const auto out = dir / "chunks";
  detail::chunk_mesh_file(input, out, {.memory_budget = 0, .max_chunk_triangles = kCap});
  const nlohmann::json manifest = manifest_of(out);
  // Brute force: for every input triangle, the chunk that holds it (by its corner positions).
  std::map<Corners, uint32_t> chunk_of;
  for (uint32_t id = 0; id < manifest["chunks"].size(); ++id) {
    const detail::Chunk c = detail::read_chunk_file(out / manifest["chunks"][id]["file"].get<std::string>());
    for (const Tri& t : c.triangles) chunk_of[corners(c.positions, t)] = id;
  }
  std::map<uint32_t, std::set<uint32_t>> users;
  for (const Tri& t : m.triangles)
    for (uint32_t v : t) users[v].insert(chunk_of.at(corners(m.positions, t)));
  std::map<uint32_t, std::vector<uint32_t>> expected;
  for (const auto& [v, ids] : users)
    if (ids.size() > 1) expected[v] = {ids.begin(), ids.end()};
  std::map<uint32_t, std::vector<uint32_t>> listed;
  for (const auto& b : manifest["border"])
    listed[b["vertex"].get<uint32_t>()] = b["chunks"].get<std::vector<uint32_t>>();
  EXPECT_GT(expected.size(), 100u);
  EXPECT_TRUE(listed == expected);
}

TEST(Chunks, SameInputGivesByteIdenticalFilesInEveryVariant) {
  const std::filesystem::path dir = temp_dir();
  const Mesh m = two_components();
  std::map<std::string, std::string> reference;
  for (Variant v : kVariants) {
    SCOPED_TRACE(variant_name(v));
    const auto input = write_variant(dir, "same", m.positions, faces_of(m), v);
    for (int run = 0; run < 2; ++run) {
      const auto out = dir / ("out-" + std::to_string(run) + variant_name(v));
      detail::chunk_mesh_file(input, out, {.memory_budget = 0, .max_chunk_triangles = kCap});
      std::map<std::string, std::string> files;
      for (const auto& e : std::filesystem::directory_iterator(out))
        if (e.path().extension() == ".bin") files[e.path().filename().string()] = test::file_bytes(e.path());
      if (reference.empty()) reference = files;
      EXPECT_GT(files.size(), 1u);
      EXPECT_TRUE(files == reference);
    }
  }
}

TEST(Chunks, BudgetSizesTheChunks) {
  const std::filesystem::path dir = temp_dir();
  const Mesh m = make_wrinkled_torus(40);
  const auto input = write_variant(dir, "torus", m.positions, faces_of(m), Variant::PlyLittle);
  const uint64_t budget = 500 * detail::kSimplifyBytesPerTriangle;
  const detail::ChunkReport r =
      detail::chunk_mesh_file(input, dir / "c", {.memory_budget = budget, .max_chunk_triangles = 0});
  EXPECT_LE(r.largest_chunk, 500u);
  EXPECT_GE(r.chunks, m.triangles.size() / 500);
  const detail::ChunkReport whole =
      detail::chunk_mesh_file(input, dir / "w", {.memory_budget = uint64_t{1} << 30, .max_chunk_triangles = 0});
  EXPECT_EQ(whole.chunks, 1u);
  EXPECT_EQ(whole.border_vertices, 0u);
}

TEST(Chunks, BadInputIsReadScenesErrorAndLeavesNoFiles) {
  const std::filesystem::path dir = temp_dir();
  const Mesh m = make_wrinkled_torus(10);
  const std::string ply = ply_bytes(m.positions, faces_of(m), Variant::PlyLittle);
  const auto input = write_file(dir, "cut.ply", ply.substr(0, ply.size() - 50));
  const auto out = dir / "c";
  const std::string expected = read_error(input);
  try {
    detail::chunk_mesh_file(input, out, {.memory_budget = 0, .max_chunk_triangles = kCap});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.what(), expected);
  }
  EXPECT_TRUE(std::filesystem::is_empty(out));
}

TEST(ChunkFile, TruncatedOrInconsistentChunkIsAnError) {
  const std::filesystem::path dir = temp_dir();
  detail::Chunk c{.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, .global_ids = {4, 7, 9}, .triangles = {{0, 1, 2}}};
  const std::string bytes = detail::encode_chunk(c);
  const detail::Chunk back = detail::decode_chunk("c", bytes);
  EXPECT_TRUE(back.positions == c.positions && back.global_ids == c.global_ids && back.triangles == c.triangles);
  EXPECT_THROW(detail::decode_chunk("c", bytes.substr(0, bytes.size() - 1)), InputError);
  std::string magic = bytes;
  magic[7] = '0';
  EXPECT_THROW(detail::decode_chunk("c", magic), InputError);
  std::string bad = bytes;
  bad[bad.size() - 4] = 3;  // a local index past the vertices
  EXPECT_THROW(detail::decode_chunk("c", bad), InputError);
}

}  // namespace
}  // namespace boundlod::test
