#include "simplify_input.h"

#include <algorithm>
#include <cmath>

namespace boundlod::fuzz {

SimplifyInput decode_simplify_input(const uint8_t* data, size_t size) {
  SimplifyInput in;
  if (size < 2) return in;
  const size_t n = 3 + data[0] % 62;
  in.complete = data[1] & 1;
  in.paper_height = data[1] & 2;
  in.target_quarter = (data[1] >> 2) & 3;
  size_t p = 2;
  for (size_t v = 0; v < n && p + 3 <= size; ++v, p += 3)
    in.mesh.positions.push_back({double(data[p] & 15), double(data[p + 1] & 15), double(data[p + 2] & 15)});
  const auto nv = static_cast<uint32_t>(in.mesh.positions.size());
  if (nv < 3) return in;
  for (; p + 3 <= size && in.mesh.triangles.size() < kMaxTriangles; p += 3)
    in.mesh.triangles.push_back({data[p] % nv, data[p + 1] % nv, data[p + 2] % nv});
  return in;
}

std::string encode_simplify_input(const Mesh& mesh, uint8_t options) {
  const size_t n = std::min(mesh.positions.size(), kMaxVertices);
  std::string out;
  out.push_back(static_cast<char>(n - 3));
  out.push_back(static_cast<char>(options));
  Vec3 lo = mesh.positions[0], hi = mesh.positions[0];
  for (size_t v = 0; v < n; ++v)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], mesh.positions[v][k]);
      hi[k] = std::max(hi[k], mesh.positions[v][k]);
    }
  double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1e-30});
  for (size_t v = 0; v < n; ++v)
    for (int k = 0; k < 3; ++k)
      out.push_back(static_cast<char>(std::lround(15 * (mesh.positions[v][k] - lo[k]) / extent)));
  size_t kept = 0;
  for (const Tri& t : mesh.triangles) {
    if (t[0] >= n || t[1] >= n || t[2] >= n) continue;
    if (++kept > kMaxTriangles) break;
    for (uint32_t v : t) out.push_back(static_cast<char>(v));
  }
  return out;
}

}  // namespace boundlod::fuzz
