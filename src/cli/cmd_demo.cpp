// `boundlod demo`: the main job on a built-in example, no files needed.
#include <fmt/core.h>

#include "boundlod/generate.h"
#include "cli/commands.h"

namespace boundlod::cli {

void add_demo_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("demo", "Run the pipeline on the built-in wrinkled torus");
  static int resolution = 100;
  cmd->add_option("--resolution", resolution, "Torus grid resolution (2·n² triangles)")->check(CLI::Range(8, 2000));
  cmd->callback([&ctx] {
    Mesh torus = make_wrinkled_torus(resolution);
    fmt::print("wrinkled torus: {} vertices, {} triangles\n", torus.positions.size(), torus.triangles.size());
    ctx.exit_code = 0;
  });
}

}  // namespace boundlod::cli
