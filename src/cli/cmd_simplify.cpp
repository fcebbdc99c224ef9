// `boundlod simplify IN -o OUT (--triangles N | --ratio R | --error E | --error P%)`: one LOD and
// its guaranteed bound.
#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "boundlod/error.h"
#include "boundlod/io.h"
#include "boundlod/measure.h"
#include "boundlod/simplify.h"
#include "boundlod/stats.h"
#include "cli/commands.h"
#include "cli/error_option.h"
#include "cli/threads.h"

namespace boundlod::cli {
namespace {

struct SimplifyArgs {
  std::string input, output, error, strategy = "lazy";
  uint32_t triangles = 0;
  double ratio = 0;
  bool json = false, paper_height = false, weld_parts = false, keep_uvs = false;
  int threads = 0;
};

void run(const SimplifyArgs& args) {
  Scene scene = read_scene(args.input);
  if (args.weld_parts) scene = weld_touching_parts(scene);
  const Mesh all = merge_parts(scene);
  const auto input_triangles = static_cast<uint32_t>(all.triangles.size());
  const double diagonal = bbox_diagonal(all);
  SimplifyOptions options;
  options.max_error = args.error.empty() ? std::numeric_limits<double>::infinity()
                                         : error_in_units(parse_error_spec(args.error, "--error"), diagonal);
  if (args.triangles) options.target_triangles = args.triangles;
  if (args.ratio > 0) options.target_triangles = static_cast<uint32_t>(std::floor(args.ratio * input_triangles));
  options.strategy = args.strategy == "complete" ? Strategy::Complete : Strategy::Lazy;
  options.paper_height = args.paper_height;
  options.keep_uvs = args.keep_uvs;

  auto t0 = std::chrono::steady_clock::now();
  SceneSimplifyResult r = simplify_scene(scene, options, args.threads);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  Scene out;
  out.materials = scene.materials;
  uint32_t triangles = 0;
  uint64_t evaluations = 0, collapses = 0;
  StopReason stop = StopReason::TargetTriangles;
  for (size_t k = 0; k < scene.parts.size(); ++k) {
    Part part = scene.parts[k];
    part.mesh = extract_steps(r.parts[k].pm, r.parts[k].pm.collapses.size());
    part.transform = Part{}.transform;  // read_scene applied it to the positions
    triangles += r.parts[k].triangles;
    evaluations += r.parts[k].evaluations;
    collapses += r.parts[k].collapses;
    // The scene stopped for the "weakest" reason among its parts.
    if (r.parts[k].stop != StopReason::TargetTriangles) stop = r.parts[k].stop;
    out.parts.push_back(std::move(part));
  }
  WriteReport written = write_scene(args.output, out);
  // The file holds float32 positions: the rounding is part of the distance to the input.
  const double bound = r.bound + written.max_rounding;
  const double relative = diagonal > 0 ? bound / diagonal : 0;
  if (args.json) {
    nlohmann::ordered_json parts = nlohmann::ordered_json::array();
    for (size_t k = 0; k < scene.parts.size(); ++k)
      parts.push_back({{"name", scene.parts[k].name},
                       {"input_triangles", scene.parts[k].mesh.triangles.size()},
                       {"triangles", r.parts[k].triangles},
                       {"bound", r.parts[k].bound + written.max_rounding},
                       {"stop_reason", stop_reason_name(r.parts[k].stop)}});
    nlohmann::ordered_json j{{"input_triangles", input_triangles}, {"triangles", triangles},
                             {"bound", bound},                     {"bound_relative", relative},
                             {"bbox_diagonal", diagonal},          {"stop_reason", stop_reason_name(stop)},
                             {"seconds", seconds},                 {"evaluations", evaluations},
                             {"collapses", collapses},             {"output", args.output},
                             {"parts", parts}};
    fmt::print("{}\n", j.dump(2));
  } else {
    fmt::print("{} -> {}: {} -> {} triangles in {:.3f} s ({} part{})\n", args.input, args.output, input_triangles,
               triangles, seconds, scene.parts.size(), scene.parts.size() == 1 ? "" : "s");
    fmt::print("guaranteed bound {:.6g} ({:.4g}% of the bbox diagonal {:.6g})\n", bound, 100 * relative, diagonal);
    fmt::print("stopped: {} ({} collapses, {} evaluations)\n", stop_reason_name(stop), collapses, evaluations);
  }
}

}  // namespace

void add_simplify_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("simplify", "Simplify to one LOD and print its guaranteed error bound");
  static SimplifyArgs args;
  cmd->add_option("IN", args.input, "Input mesh (.obj .ply .off .stl .gltf .glb)")->required();
  cmd->add_option("-o,--output", args.output, "Output mesh (.obj or .ply)")->required();
  auto* tri = cmd->add_option("--triangles", args.triangles, "Target triangle count");
  auto* ratio = cmd->add_option("--ratio", args.ratio, "Target fraction of the input's triangles")
                    ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--error", args.error, "Largest allowed bound: model units, or a % of the bbox diagonal (0.5%)");
  tri->excludes(ratio);
  cmd->add_option("--strategy", args.strategy, "Re-evaluation strategy (§7.1)")
      ->check(CLI::IsMember({"lazy", "complete"}));
  cmd->add_flag("--paper-height", args.paper_height, "Place vertices by the paper's incremental rule (§5.2)");
  cmd->add_flag("--keep-uvs", args.keep_uvs,
                "Carry texture coordinates through the mapping (UV-seam vertices are kept fixed)");
  cmd->add_flag("--weld-parts", args.weld_parts, "Merge parts that share vertex positions into one surface first");
  add_threads_option(cmd, args.threads);
  cmd->add_flag("--json", args.json, "Print one JSON object");
  cmd->callback([&ctx] {
    if (!args.triangles && args.ratio <= 0 && args.error.empty())
      throw UsageError("simplify needs --triangles, --ratio or --error");
    const ThreadLimit limit(args.threads);  // simplify_scene limits itself; this covers the rest
    run(args);
    ctx.exit_code = 0;
  });
}

}  // namespace boundlod::cli
