// `boundlod extract IN.blpm -o OUT (--triangles N | --error E[%])`: any level of the stored
// continuum, as .obj or .ply, with its guaranteed bound (float32 rounding included) in scene
// units: a part's transform is baked into the file, so its bounds are carried by the stretch.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "boundlod/error.h"
#include "boundlod/io.h"
#include "boundlod/pm_file.h"
#include "cli/bound_text.h"
#include "cli/commands.h"
#include "cli/error_option.h"
#include "cli/json_text.h"
#include "cli/number_options.h"
#include "cli/output_paths.h"

namespace boundlod::cli {
namespace {

struct ExtractArgs {
  std::string input, output, error;
  uint32_t triangles = 0;
  bool has_triangles = false, json = false, quiet = false, no_certify = false;
};

void run(const ExtractArgs& args) {
  const PmFile file = read_pm_file(args.input);
  FileLevelOptions options{.target_triangles = args.has_triangles ? std::max(args.triangles, 1u) : 0,
                           .certify = !args.no_certify};
  // --error in scene units, or P% of each part's bbox diagonal in the scene (what `measure` compares).
  const ErrorSpec e = args.error.empty() ? ErrorSpec{HUGE_VAL, false} : parse_error_spec(args.error, "--error");
  if (e.percent) options.max_error_of_diagonal = e.value / 100;
  if (!e.percent) options.max_error = e.value;
  const FileLevel level = extract_file_level(file, options);
  // Put in place after the results are printed: a failure up to then leaves no output.
  OutputBatch batch;
  const WriteReport written = write_scene(batch, args.output, level.scene);
  if (level.over_limit)
    fmt::print(stderr,
               "boundlod: warning: {}: the float32 rounding of the positions alone is {}, so the bound {} is above "
               "--error {}\n",
               args.output, rounded_up(written.max_rounding), rounded_up(level.bound), args.error);
  if (args.json)
    fmt::print("{}\n", json_text({{"input", args.input},
                                  {"output", args.output},
                                  {"input_triangles", level.input_triangles},
                                  {"triangles", level.triangles},
                                  {"parts_removed", level.parts_removed},
                                  {"bound", level.bound},
                                  {"mapping_bound", level.mapping_bound},
                                  {"certified_bound", number_or_null(level.certified_bound)}}));
  else if (!args.quiet)
    fmt::print("{} -> {}: {} -> {} triangles{}, guaranteed bound {}\n", args.input, args.output, level.input_triangles,
               level.triangles,
               level.parts_removed ? fmt::format(" ({} parts vanished onto the others)", level.parts_removed) : "",
               rounded_up(level.bound));
  std::fflush(stdout);
  batch.commit();
}

}  // namespace

void add_extract_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("extract", "Rebuild one LOD from a .blpm progressive mesh");
  static ExtractArgs args;
  cmd->add_option("IN", args.input, "Input .blpm file")->required();
  cmd->add_option("-o,--output", args.output, "Output mesh (.obj or .ply)")->required();
  auto* tri = cmd->add_option("--triangles", args.triangles, "Target triangle count (shared by the parts)")
                  ->check(whole_in(0, std::numeric_limits<uint32_t>::max()));
  auto* err = cmd->add_option("--error", args.error,
                              "Largest bound: scene units, or % of each part's bbox diagonal in the scene");
  tri->excludes(err);
  cmd->add_flag("--json", args.json, "Print one JSON object");
  cmd->add_flag("--quiet", args.quiet, "Print nothing");
  cmd->add_flag("--no-certify", args.no_certify,
                "The mapping bound only: no certification (faster; with --error, the level the mapping proves)");
  cmd->callback([&ctx, tri] {
    args.has_triangles = tri->count() > 0;
    if (!args.has_triangles && args.error.empty()) throw UsageError("extract needs --triangles or --error");
    require_extension(args.output, {".obj", ".ply"}, "extract -o");
    check_outputs_are_new({args.input}, {args.output});
    run(args);
    ctx.exit_code = 0;
  });
}

}  // namespace boundlod::cli
