// Reading the input of the commands that work on a surface (simplify, lod, pm, measure).
#pragma once

#include <string>

#include "boundlod/mesh.h"

namespace boundlod::cli {

// read_scene, then refuses a file without a single triangle (points or lines only: OBJ `v`/`l`,
// a PLY without faces, ...) with an InputError naming it: there is no surface to simplify or
// measure, and succeeding with an empty output would hide that the input is not what was meant.
Scene read_surface(const std::string& file);

}  // namespace boundlod::cli
