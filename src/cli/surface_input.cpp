#include "cli/surface_input.h"

#include "boundlod/error.h"
#include "boundlod/io.h"

namespace boundlod::cli {

Scene read_surface(const std::string& file) {
  Scene scene = read_scene(file);
  size_t triangles = 0;
  for (const Part& p : scene.parts) triangles += p.mesh.triangles.size();
  if (triangles == 0)
    throw InputError(file, "", "no triangles (" + std::to_string(scene.parts.size()) +
                                   " part(s)): points or lines only are not a surface");
  return scene;
}

}  // namespace boundlod::cli
