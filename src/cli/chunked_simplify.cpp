// The chunked path of `simplify`: chunk → passes → final mesh, with the report.
#include "cli/chunked_simplify.h"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "boundlod/error.h"
#include "boundlod/io.h"
#include "chunk/chunker.h"
#include "chunk/pipeline.h"
#include "cli/bound_text.h"
#include "cli/error_option.h"
#include "cli/json_text.h"
#include "geom/round_up.h"

namespace boundlod::cli {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

uint64_t ply_faces(std::ifstream& in) {
  std::string line;
  for (int n = 0; n < 100'000 && std::getline(in, line); ++n) {
    if (line.rfind("end_header", 0) == 0) break;
    unsigned long long count = 0;
    if (std::sscanf(line.c_str(), "element face %llu", &count) == 1) return count;
  }
  return 0;
}

uint64_t obj_faces(std::ifstream& in) {
  uint64_t count = 0;
  std::vector<char> block(1 << 20);
  char previous = '\n';
  while (in.read(block.data(), static_cast<std::streamsize>(block.size())) || in.gcount() > 0) {
    const auto n = static_cast<size_t>(in.gcount());
    for (size_t i = 0; i < n; ++i) {
      if (previous == '\n' && block[i] == 'f') ++count;
      previous = block[i];
    }
  }
  return count;
}

// Removes the scratch folder however the run ends.
struct ScratchFolder {
  std::filesystem::path path;
  ~ScratchFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

void print_report(const ChunkedArgs& args, const detail::ChunkReport& chunks, const detail::PipelineReport& r,
                  double diagonal, double seconds) {
  const double relative = diagonal > 0 ? r.bound / diagonal : 0;
  if (args.json) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(detail::pipeline_json(r));
    j["certified_bound"] = number_or_null(r.certified_bound);
    j["bound_relative"] = relative;
    j["bbox_diagonal"] = diagonal;
    j["chunked"] = {{"chunks", chunks.chunks},
                    {"grid", chunks.grid},
                    {"largest_chunk", chunks.largest_chunk},
                    {"border_vertices", chunks.border_vertices}};
    j["seconds"] = seconds;
    j["output"] = args.output;
    fmt::print("{}\n", json_text(j));
    return;
  }
  fmt::print("{} -> {}: {} -> {} triangles in {:.3f} s (chunked: {} chunks, {} passes)\n", args.input, args.output,
             r.input_triangles, r.mesh.triangles.size(), seconds, chunks.chunks, r.passes.size());
  fmt::print("guaranteed bound {} ({}% of the bbox diagonal {:.6g})\n", rounded_up(r.bound),
             rounded_up(100 * relative, 4), diagonal);
  std::string sum;
  for (const auto& p : r.passes) sum += (sum.empty() ? "" : " + ") + rounded_up(p.bound);
  fmt::print("  the smaller of two proofs: the passes' bounds summed {} + float32 rounding {}, certified distance {}\n",
             sum, rounded_up(r.rounding),
             std::isfinite(r.certified_bound) ? rounded_up(r.certified_bound)
             : args.no_certify                ? std::string("not computed (--no-certify)")
                                              : std::string("not computed (the input does not fit --memory)"));
}

}  // namespace

uint64_t parse_memory(const std::string& text, const char* option) {
  size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  const std::string unit = lower(text.substr(used));
  const std::pair<const char*, double> units[] = {{"", 1},         {"b", 1},        {"kib", 0x1p10}, {"mib", 0x1p20},
                                                  {"gib", 0x1p30}, {"tib", 0x1p40}, {"kb", 1e3},     {"mb", 1e6},
                                                  {"gb", 1e9},     {"tb", 1e12}};
  for (const auto& [name, factor] : units)
    if (used > 0 && unit == name && value > 0 && value * factor < 0x1p63) return static_cast<uint64_t>(value * factor);
  throw UsageError(fmt::format("{}: '{}' is not a memory size (such as 4GiB, 512MiB or 2000000000)", option, text));
}

uint64_t listed_faces(const std::string& input) {
  const std::string ext = lower(std::filesystem::path(input).extension().string());
  if (ext != ".ply" && ext != ".obj") return 0;
  std::ifstream in(input, std::ios::binary);
  if (!in) return 0;  // the reader names the problem
  return ext == ".ply" ? ply_faces(in) : obj_faces(in);
}

void run_chunked(const ChunkedArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  const ScratchFolder scratch{std::filesystem::path(args.output + fmt::format(".boundlod-{}", ::getpid()))};
  const int threads = args.threads > 0 ? args.threads : static_cast<int>(std::thread::hardware_concurrency());
  // --memory bounds the process: `threads` tasks run at once, so each chunk (and each task of
  // the plan) gets its share; the pipeline's gate keeps the running tasks within the whole.
  const uint64_t share = args.memory / detail::kTaskBytesPerTriangle / static_cast<uint64_t>(std::max(threads, 1));
  const detail::ChunkReport chunks = detail::chunk_mesh_file(
      args.input, scratch.path / "chunks",
      {.memory_budget = args.memory,
       .max_chunk_triangles = args.chunk_triangles ? args.chunk_triangles : std::max<uint64_t>(share, 1)});
  const nlohmann::json manifest =
      nlohmann::json::parse(std::ifstream(scratch.path / "chunks" / "manifest.json", std::ios::binary));
  Vec3 lo, hi;
  for (int a = 0; a < 3; ++a) lo[a] = manifest["bbox_min"][a], hi[a] = manifest["bbox_max"][a];
  const double diagonal =
      std::sqrt((hi.x - lo.x) * (hi.x - lo.x) + (hi.y - lo.y) * (hi.y - lo.y) + (hi.z - lo.z) * (hi.z - lo.z));
  detail::PipelineOptions options{.target_triangles = args.triangles,
                                  .max_error = std::numeric_limits<double>::infinity(),
                                  .certify = !args.no_certify,
                                  .keep_components = args.keep_components,
                                  .threads = threads,
                                  .order = args.order,
                                  .memory_budget = args.memory,
                                  .concurrent_tasks = static_cast<uint32_t>(std::max(threads, 1))};
  if (!args.error.empty()) options.max_error = error_in_units(parse_error_spec(args.error, "--error"), diagonal);
  if (args.ratio > 0)
    options.target_triangles =
        static_cast<uint32_t>(std::max(1.0, std::floor(args.ratio * static_cast<double>(chunks.triangles))));
  detail::PipelineReport r = detail::run_pipeline(scratch.path / "chunks", scratch.path / "work", options);
  OutputBatch batch;
  Scene scene;
  scene.parts.resize(1);
  scene.parts[0].name = "lod";
  scene.parts[0].mesh = r.mesh;
  const WriteReport written = write_scene(batch, args.output, scene);
  if (written.max_rounding > r.rounding) {  // the writer's own figure wins (it should be the same)
    r.rounding = written.max_rounding;
    r.bound = std::min(r.certified_bound, geom::add_up(r.composed_bound, r.rounding));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  print_report(args, chunks, r, diagonal, seconds);
  std::fflush(stdout);
  batch.commit();
}

}  // namespace boundlod::cli
