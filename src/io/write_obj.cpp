// OBJ writer: one `o` per part, float32 positions printed with %.9g (9 significant digits read
// back as the same float), vt / vn when present, usemtl when the part has a material.
#include <cstdio>

#include "io/readers.h"
#include "io/write_common.h"

namespace boundlod::detail {
namespace {

// OBJ indices are global and 1-based; each part's arrays start after the previous part's.
struct Offsets {
  size_t v = 1, vt = 1, vn = 1;
};

void write_corner(std::FILE* out, size_t v, const size_t* vt, const size_t* vn) {
  if (vt && vn) std::fprintf(out, " %zu/%zu/%zu", v, *vt, *vn);
  else if (vt) std::fprintf(out, " %zu/%zu", v, *vt);
  else if (vn) std::fprintf(out, " %zu//%zu", v, *vn);
  else std::fprintf(out, " %zu", v);
}

void write_part(std::FILE* out, const Part& part, Offsets& base, double& max_rounding) {
  const Mesh& m = part.mesh;
  std::fprintf(out, "o %s\n", part.name.empty() ? "part" : part.name.c_str());
  if (!part.material.empty()) std::fprintf(out, "usemtl %s\n", part.material.c_str());
  const bool bake = !is_identity(part.transform);
  for (const Vec3& p : m.positions) {
    const FloatPoint f = round_to_float(bake ? to_scene(part.transform, p) : p, max_rounding);
    std::fprintf(out, "v %.9g %.9g %.9g\n", static_cast<double>(f.x), static_cast<double>(f.y), static_cast<double>(f.z));
  }
  if (m.has_uvs())
    for (const Vec2& t : m.uvs) std::fprintf(out, "vt %.9g %.9g\n", t.x, t.y);
  if (m.has_normals())
    for (const Vec3& n : m.normals) std::fprintf(out, "vn %.9g %.9g %.9g\n", n.x, n.y, n.z);
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    std::fputc('f', out);
    for (size_t k = 0; k < 3; ++k) {
      const size_t vt = m.has_uvs() ? base.vt + m.uv_triangles[t][k] : 0;
      const size_t vn = m.has_normals() ? base.vn + m.normal_triangles[t][k] : 0;
      write_corner(out, base.v + m.triangles[t][k], m.has_uvs() ? &vt : nullptr, m.has_normals() ? &vn : nullptr);
    }
    std::fputc('\n', out);
  }
  base.v += m.positions.size();
  if (m.has_uvs()) base.vt += m.uvs.size();
  if (m.has_normals()) base.vn += m.normals.size();
}

}  // namespace

WriteReport write_obj(std::FILE* out, const Scene& scene) {
  WriteReport report;
  std::fprintf(out, "# written by boundlod\n");
  Offsets base;
  for (const Part& part : scene.parts) write_part(out, part, base, report.max_rounding);
  return report;
}

}  // namespace boundlod::detail
