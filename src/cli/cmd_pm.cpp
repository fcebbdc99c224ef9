// `boundlod pm IN -o OUT.blpm [--triangles N] [--error E]`: every part's whole progressive mesh
// (base mesh + every collapse with its bound) as one .blpm file (docs/blpm.md).
#include <fmt/core.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "boundlod/error.h"
#include "boundlod/io.h"
#include "boundlod/pm_file.h"
#include "boundlod/simplify.h"
#include "cli/bound_text.h"
#include "cli/commands.h"
#include "cli/json_text.h"
#include "cli/number_options.h"
#include "cli/order_option.h"
#include "cli/output_paths.h"
#include "cli/progress.h"
#include "cli/surface_input.h"
#include "cli/threads.h"

namespace boundlod::cli {
namespace {

struct PmArgs {
  std::string input, output, order = "bound";
  uint32_t triangles = 0;
  double error = std::numeric_limits<double>::infinity();
  bool json = false, quiet = false, keep_components = false;
  int threads = 0;
};

void run(const PmArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  Scene scene = read_surface(args.input);
  PmFile file;
  file.parts.resize(scene.parts.size());
  Progress bar("pm: simplify", scene.parts.size(), args.quiet ? Verbosity::Quiet : Verbosity::Normal);
  tbb::parallel_for(size_t{0}, scene.parts.size(), [&](size_t i) {
    Part& part = scene.parts[i];
    PmPart& out = file.parts[i];
    out.name = part.name;
    out.material = part.material;
    out.transform = part.transform;
    if (part.mesh.triangles.empty()) {
      out.pm.base = part.mesh;
      out.pm.triangles_after = {0};
    } else {
      // The continuum as the mappings prove it (certification picks levels, at extraction).
      SimplifyOptions so{.target_triangles = args.triangles, .max_error = args.error, .certify = false};
      so.keep_components = args.keep_components;
      so.order = order_named(args.order);
      // §6: the file stores them (docs/blpm.md, version 2). In place, not on a copy (docs/memory.md):
      // only the normals change, and part_removal_order below reads positions and triangles.
      keep_all_attributes(part.mesh, so);
      out.pm = simplify(part.mesh, so).pm;
    }
    bar.advance(1, part.name);
  });
  bar.finish();
  // Whole parts may vanish onto the others at extraction (docs/blpm.md, version 5).
  if (!args.keep_components) file.part_removals = part_removal_order(scene);
  // Memory (docs/memory.md): each part's base is its own copy by now, so the scene as read goes
  // before the file is encoded (the end of the run's peak: base, records and the encoding).
  scene = {};
  write_pm_file(args.output, file);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (args.json) {
    nlohmann::ordered_json parts = nlohmann::ordered_json::array();
    for (const PmPart& p : file.parts)
      parts.push_back({{"name", p.name},
                       {"triangles", p.pm.triangles_after.front()},
                       {"coarsest_triangles", p.pm.triangles_after.back()},
                       {"collapses", p.pm.collapses.size()},
                       {"coarsest_bound", bound_after(p.pm, p.pm.collapses.size())}});
    fmt::print("{}\n", json_text(nlohmann::ordered_json{{"output", args.output},
                                                        {"seconds", seconds},
                                                        {"part_removals", file.part_removals.size()},
                                                        {"parts", parts}}));
  } else if (!args.quiet) {
    fmt::print("{} -> {}: {} part(s) in {:.2f} s\n", args.input, args.output, file.parts.size(), seconds);
    for (const PmPart& p : file.parts)
      fmt::print("  {}: {} -> {} triangles in {} collapses, coarsest bound {}\n", p.name, p.pm.triangles_after.front(),
                 p.pm.triangles_after.back(), p.pm.collapses.size(),
                 rounded_up(bound_after(p.pm, p.pm.collapses.size())));
  }
}

}  // namespace

void add_pm_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("pm", "Store the whole progressive mesh (every collapse and bound) as .blpm");
  static PmArgs args;
  cmd->add_option("IN", args.input, "Input mesh (.obj .ply .off .stl .gltf .glb)")->required();
  cmd->add_option("-o,--output", args.output, "Output .blpm file")->required();
  cmd->add_option("--triangles", args.triangles,
                  "Stop the continuum at this many triangles per part (default: "
                  "as far as the simplifier goes)")
      ->check(whole_in(0, std::numeric_limits<uint32_t>::max()));
  cmd->add_option("--error", args.error, "Stop the continuum before the bound exceeds this (model units)")
      ->check(real_in({.lo = 0, .hi = std::numeric_limits<double>::infinity(), .infinity_ok = true}));
  cmd->add_flag("--keep-components", args.keep_components,
                "Keep every connected component and part (by default one may vanish once the bound covers it)");
  add_order_option(cmd, args.order);
  cmd->add_flag("--json", args.json, "Print one JSON object");
  cmd->add_flag("--quiet", args.quiet, "No progress bar and no summary");
  add_threads_option(cmd, args.threads);
  cmd->callback([&ctx] {
    require_extension(args.output, {".blpm"}, "pm -o");
    check_outputs_are_new({args.input}, {args.output});
    const ThreadLimit limit(args.threads);
    run(args);
    ctx.exit_code = 0;
  });
}

}  // namespace boundlod::cli
