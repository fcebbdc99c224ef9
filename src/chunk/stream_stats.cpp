#include "chunk/stream_stats.h"

#include <algorithm>
#include <cmath>

#include "io/stream_mesh.h"
#include "mesh/union_find.h"

namespace boundlod::detail {
namespace {

// Per vertex: the position (24 bytes), the union–find (8) and a used flag; nothing per triangle.
class StatsSink : public TriangleSink {
 public:
  void vertices(std::vector<Vec3>&& positions) override {
    positions_ = std::move(positions);
    sets_.reset(positions_.size());
    used_.assign(positions_.size(), 0);
  }
  void triangles(std::span<const Tri> block) override {
    const std::vector<Vec3>& p = positions_;
    for (const Tri& t : block) {
      for (uint32_t v : t) used_[v] = 1;
      sets_.unite(t[0], t[1]);
      sets_.unite(t[0], t[2]);
      const Vec3 n = cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]);
      const bool repeated = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
      if (repeated || (n.x == 0 && n.y == 0 && n.z == 0)) ++stats_.degenerate_triangles;
    }
  }
  // After the stream: the figures over used vertices.
  StreamStats finish() {
    const std::vector<Vec3>& p = positions_;
    Vec3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (uint32_t v = 0; v < used_.size(); ++v) {
      if (!used_[v]) continue;
      ++stats_.vertices;
      stats_.components += sets_.find(v) == v;
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[v][k]), hi[k] = std::max(hi[k], p[v][k]);
    }
    if (stats_.vertices > 0) stats_.bbox_min = lo, stats_.bbox_max = hi, stats_.bbox_diagonal = length(hi - lo);
    return stats_;
  }

 private:
  std::vector<Vec3> positions_;
  DisjointSets sets_;
  std::vector<char> used_;
  StreamStats stats_;
};

}  // namespace

StreamStats stream_stats(const std::filesystem::path& file) {
  StatsSink sink;
  const StreamSummary s = stream_mesh(file, sink);
  StreamStats stats = sink.finish();
  stats.listed_vertices = s.listed_vertices;
  stats.triangles = s.triangles;
  stats.has_uvs = s.has_uvs;
  stats.has_normals = s.has_normals;
  stats.has_colors = s.has_colors;
  return stats;
}

}  // namespace boundlod::detail
