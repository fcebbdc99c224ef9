// The "--error E" / "--error P%" convention shared by simplify, lod and extract.
#pragma once

#include <string>

#include "boundlod/mesh.h"

namespace boundlod::cli {

struct ErrorSpec {
  double value;  // model units, or a percentage of the bbox diagonal when `percent`
  bool percent;
};

// Parses "0.01" or "0.5%"; throws UsageError naming `option` on anything else (negative, NaN, junk).
ErrorSpec parse_error_spec(const std::string& text, const char* option);

// The limit in model units for a mesh whose bbox diagonal is `diagonal`.
inline double error_in_units(const ErrorSpec& e, double diagonal) { return e.percent ? e.value / 100 * diagonal : e.value; }

// An upper bound on how far writing float32 moves a point whose coordinates are at most
// `largest_abs` in absolute value (per axis): 2^-24 of each, plus half the smallest subnormal float.
double float32_reserve(Vec3 largest_abs);

// An upper bound on how far writing float32 moves any vertex of an LOD within `limit` of `mesh`,
// known before simplifying (0 when `limit` is infinite). `--error` steps back along the
// progressive mesh instead (lod.h steps_within_written); this is for limits the simplifier must
// know in advance: `--uv-error`, which skips edges rather than stopping.
double float32_rounding_reserve(const Mesh& mesh, double limit);

// The same for a part that OBJ or PLY write with `transform` baked into the positions: the
// rounding of the scene coordinates (limit in scene units) plus the evaluation error of baking
// (io/write_common.h). `part_mesh` is in the part's coordinates; `stretch` = transform_stretch.
double baked_rounding_reserve(const Mesh& part_mesh, const std::array<double, 16>& transform, double stretch,
                              double limit);

}  // namespace boundlod::cli
