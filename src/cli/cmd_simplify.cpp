// `boundlod simplify IN -o OUT (--triangles N | --ratio R | --error E | --error P%)`: one LOD and
// its guaranteed bound, from the library's one call (simplify_scene_with).
#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <string>

#include <unistd.h>

#include "boundlod/error.h"
#include "boundlod/io.h"
#include "boundlod/research.h"
#include "boundlod/simplify.h"
#include "boundlod/stats.h"
#include "chunk/chunker.h"
#include "cli/attribute_options.h"
#include "cli/bound_text.h"
#include "cli/chunked_simplify.h"
#include "cli/commands.h"
#include "cli/error_option.h"
#include "cli/number_options.h"
#include "cli/order_option.h"
#include "cli/output_paths.h"
#include "cli/simplify_report.h"
#include "cli/surface_input.h"
#include "cli/threads.h"

namespace boundlod::cli {
namespace {

struct SimplifyArgs {
  std::string input, output, error, strategy = "lazy", order = "bound";
  uint32_t triangles = 0;
  double ratio = 0;
  bool json = false, box_height = false, weld_parts = false, keep_components = false, no_certify = false;
  AttributeArgs attributes;
  int threads = 0;
  std::string memory;
  uint64_t chunk_triangles = 0;
};

// The budget: --memory, else the machine's physical memory.
uint64_t memory_budget(const SimplifyArgs& args) {
  if (!args.memory.empty()) return parse_memory(args.memory, "--memory");
  return static_cast<uint64_t>(::sysconf(_SC_PHYS_PAGES)) * static_cast<uint64_t>(::sysconf(_SC_PAGESIZE));
}

// The chunk pipeline when forced, or when the input's triangles do not fit the budget in core
// (kSimplifyBytesPerTriangle each, the model the chunker sizes chunks by).
bool run_chunked_if_needed(const SimplifyArgs& args) {
  const uint64_t budget = memory_budget(args);
  if (args.chunk_triangles == 0 && listed_faces(args.input) <= budget / detail::kSimplifyBytesPerTriangle) return false;
  if (!args.attributes.uv_error.empty() || args.weld_parts)
    throw UsageError(
        "simplify: the chunked path (input over --memory, or --chunk-triangles) keeps positions only: "
        "no --uv-error or --weld-parts");
  run_chunked({.input = args.input,
               .output = args.output,
               .error = args.error,
               .triangles = args.triangles,
               .ratio = args.ratio,
               .json = args.json,
               .keep_components = args.keep_components,
               .no_certify = args.no_certify,
               .threads = args.threads,
               .order = order_named(args.order),
               .memory = budget,
               .chunk_triangles = args.chunk_triangles});
  return true;
}

void run(const SimplifyArgs& args) {
  Scene scene = read_surface(args.input);
  if (args.weld_parts) scene = weld_touching_parts(scene);
  const double diagonal = bbox_diagonal(merge_parts(scene));
  SimplifyOptions options{.target_triangles = args.triangles,
                          .certify = !args.no_certify,
                          .strategy = args.strategy == "complete" ? Strategy::Complete : Strategy::Lazy,
                          .order = order_named(args.order),
                          .keep_components = args.keep_components};
  if (!args.error.empty()) options.max_error = error_in_units(parse_error_spec(args.error, "--error"), diagonal);
  // A fraction of the surface that is simplified (stats.h): counting dropped faces made `--ratio
  // 0.5` on a sphere beside a million-face degenerate fan "reach the target" with no collapse.
  if (args.ratio > 0)
    options.target_triangles =
        static_cast<uint32_t>(std::floor(args.ratio * static_cast<double>(surface_triangle_count(scene))));
  apply_attribute_options(args.attributes, args.input, !args.error.empty(), diagonal, scene, options);
  const auto t0 = std::chrono::steady_clock::now();
  const SceneSimplifyResult r = simplify_scene_with(scene, options, {.paper_height = !args.box_height}, args.threads);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Written to its temporary now, put in place after the results are printed: a failure up to
  // then leaves no output. r.bound holds the float32 rounding the writer measures.
  OutputBatch batch;
  const WriteReport written = write_scene(batch, args.output, r.scene);
  if (r.bound > options.max_error)
    fmt::print(stderr,
               "boundlod: warning: {}: the float32 rounding of the positions alone is {}, so the bound {} is above "
               "--error {}\n",
               args.output, rounded_up(written.max_rounding), rounded_up(r.bound), args.error);
  if (r.textured && r.texture_bound > options.max_texture_error)
    fmt::print(stderr,
               "boundlod: warning: {}: the float32 rounding of the positions and UVs puts the texture bound {} above "
               "--uv-error {}\n",
               args.output, rounded_up(r.texture_bound), args.attributes.uv_error);
  print_simplify_report({.input = args.input, .output = args.output, .json = args.json}, scene, r, diagonal, seconds);
  std::fflush(stdout);
  batch.commit();
}

}  // namespace

void add_simplify_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("simplify", "Simplify to one LOD and print its guaranteed error bound");
  static SimplifyArgs args;
  cmd->add_option("IN", args.input, "Input mesh (.obj .ply .off .stl .gltf .glb)")->required();
  cmd->add_option("-o,--output", args.output, "Output mesh (.obj or .ply)")->required();
  cmd->add_option("--triangles", args.triangles, "Target triangle count")
      ->check(whole_in(1, std::numeric_limits<uint32_t>::max()))
      ->excludes(cmd->add_option("--ratio", args.ratio,
                                 "Target fraction of the input's surface triangles (those the simplifier keeps)")
                     ->check(real_in({.lo = 0,
                                      .hi = 1,
                                      .lo_open = true,
                                      .hint = "0 leaves nothing; --triangles 1 asks for the fewest triangles"})));
  cmd->add_option("--error", args.error, "Largest allowed bound: model units, or a % of the bbox diagonal (0.5%)");
  cmd->add_option("--strategy", args.strategy, "Re-evaluation strategy (§7.1)")
      ->check(CLI::IsMember({"lazy", "complete"}));
  add_order_option(cmd, args.order);
  cmd->add_flag("--box-height", args.box_height,
                "Place each vertex at the height minimising its box bound (§5.3) instead of the paper's rule (§5.2)");
  cmd->add_flag(
      "--no-certify", args.no_certify,
      "The mapping bound only: skip certifying the LOD's distance to the input (faster; --error then stops at "
      "the first level the mapping proves, not the coarsest one certified)");
  add_attribute_options(cmd, args.attributes);
  cmd->add_flag("--keep-components", args.keep_components,
                "Keep every connected component and part (by default one may vanish once the bound covers it)");
  cmd->add_flag("--weld-parts", args.weld_parts, "Merge parts that share vertex positions into one surface first");
  add_threads_option(cmd, args.threads);
  cmd->add_option("--memory", args.memory,
                  "Memory budget (4GiB, 512MiB; default: the machine's): an input whose triangles do not fit it "
                  "in core (284 bytes each) is simplified in spatial chunks (docs/chunks.md)");
  cmd->add_option("--chunk-triangles", args.chunk_triangles,
                  "Force the chunked path with at most N triangles per chunk (tests, benchmarks)")
      ->check(whole_in(1, std::numeric_limits<uint32_t>::max()));
  cmd->add_flag("--json", args.json, "Print one JSON object");
  cmd->callback([&ctx] {
    if (!args.triangles && args.ratio <= 0 && args.error.empty() && args.attributes.uv_error.empty())
      throw UsageError("simplify needs --triangles, --ratio, --error or --uv-error");
    require_extension(args.output, {".obj", ".ply"}, "simplify -o");
    check_outputs_are_new({args.input}, {args.output});
    const ThreadLimit limit(args.threads);  // simplify_scene limits itself; this covers the rest
    if (!run_chunked_if_needed(args)) run(args);
    ctx.exit_code = 0;
  });
}

}  // namespace boundlod::cli
