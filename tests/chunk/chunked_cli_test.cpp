// `simplify --chunk-triangles N` / `--memory B`: the chunk pipeline from the command line, checked
// against the referee, across thread counts, and for what it leaves on disk.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "boundlod/generate.h"
#include "boundlod/io.h"
#include "boundlod/measure.h"
#include "chunk_test_util.h"
#include "support/cli_run.h"
#include "support/file_bytes.h"

namespace boundlod::test {
namespace {

// --memory is the whole process's, shared by the --threads tasks run at once: 400 kB on one thread
// and 800 kB on two plan the same tasks (the same share each), so the files are the same.
TEST(ChunkedCli, ForcedChunksBoundHoldsAndOutputIsTheSameForTheSameShare) {
  const std::filesystem::path dir = temp_dir();
  const Mesh m = make_wrinkled_torus(50);  // 5,000 triangles
  const auto input = write_variant(dir, "torus", m.positions, faces_of(m), Variant::PlyLittle);
  std::string out[2];
  for (int threads = 1; threads <= 2; ++threads) {
    const auto output = dir / ("out" + std::to_string(threads) + ".ply");
    const CliRun run =
        run_cli(dir, "simplify \"" + input.string() + "\" -o \"" + output.string() +
                         "\" --ratio 0.1 --chunk-triangles 600 --memory " + std::to_string(400 * threads) +
                         "kB --json --threads " + std::to_string(threads));
    ASSERT_EQ(run.exit_code, 0) << run.out;
    const nlohmann::json j = nlohmann::json::parse(run.out);
    EXPECT_GT(j["passes"].size(), 1u);
    EXPECT_GT(j["chunked"]["chunks"].get<int>(), 4);
    uint64_t early = 0;  // collapses before the last pass, borders locked (the budget forces them)
    for (size_t p = 0; p + 1 < j["passes"].size(); ++p)
      for (const auto& g : j["passes"][p]["chunks"]) early += g["task"]["collapses"].get<uint64_t>();
    EXPECT_GT(early, 500u);
    EXPECT_LE(j["triangles"].get<int>(), 500);
    EXPECT_GE(j["triangles"].get<int>(), 490);
    const Mesh lod = read_scene(output).parts[0].mesh;
    EXPECT_EQ(lod.triangles.size(), j["triangles"].get<size_t>());
    const HausdorffResult h = measure_hausdorff(m, lod, {.sampling = {.samples = 200'000}});
    EXPECT_LE(h.hausdorff - 1e-12 * h.bbox_diagonal, j["bound"].get<double>());
    EXPECT_LE(j["bound"].get<double>(), j["composed_bound"].get<double>() + j["rounding"].get<double>() * 2);
    out[threads - 1] = test::file_bytes(output);
  }
  EXPECT_EQ(out[0], out[1]);
  // Nothing but the inputs, the outputs and the captured text is left: the scratch folder is gone.
  size_t entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) entries += e.path().filename() != "stdout.txt";
  EXPECT_EQ(entries, 3u);
}

TEST(ChunkedCli, MemoryBudgetChoosesThePipelineAndBadSizesAreUsageErrors) {
  const std::filesystem::path dir = temp_dir();
  const Mesh m = make_wrinkled_torus(50);
  const auto input = write_variant(dir, "torus", m.positions, faces_of(m), Variant::Obj);
  const std::string base =
      "simplify \"" + input.string() + "\" -o \"" + (dir / "o.obj").string() + "\" --ratio 0.2 --json ";
  // 5,000 triangles × 284 bytes = 1.4 MB: over 1 MiB, chunked; within 1 GiB, in core.
  const CliRun small = run_cli(dir, base + "--memory 1MiB");
  ASSERT_EQ(small.exit_code, 0) << small.out;
  EXPECT_TRUE(nlohmann::json::parse(small.out).contains("passes"));
  std::filesystem::remove(dir / "o.obj");
  const CliRun large = run_cli(dir, base + "--memory 1GiB");
  ASSERT_EQ(large.exit_code, 0) << large.out;
  EXPECT_FALSE(nlohmann::json::parse(large.out).contains("passes"));
  std::filesystem::remove(dir / "o.obj");
  const CliRun bad = run_cli(dir, base + "--memory lots");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.out.find("--memory"), std::string::npos) << bad.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "o.obj"));
}

}  // namespace
}  // namespace boundlod::test
