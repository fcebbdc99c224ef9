// §6: attributes through the mapping, seams simplified as shared borders, and the texture
// deviation bound — each checked here by code that shares nothing with the simplifier: UV point
// location by brute force over a grid of the original's UV triangles, the Hausdorff referee
// (src/measure), and topology counts (boundlod/stats.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "boundlod/generate.h"
#include "boundlod/io.h"
#include "boundlod/measure.h"
#include "boundlod/research.h"
#include "boundlod/simplify.h"
#include "boundlod/stats.h"
#include "support/models.h"

namespace boundlod {
using namespace detail;  // internals under test
namespace {

// The original's UV layout: which triangles contain a UV point, by a uniform grid of buckets.
class UvLocator {
 public:
  explicit UvLocator(const Mesh& m) : m_(m) {
    lo_ = {1e300, 1e300}, hi_ = {-1e300, -1e300};
    for (const Vec2& u : m.uvs)
      lo_ = {std::min(lo_.x, u.x), std::min(lo_.y, u.y)}, hi_ = {std::max(hi_.x, u.x), std::max(hi_.y, u.y)};
    n_ = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(m.triangles.size()))));
    cells_.resize(static_cast<size_t>(n_) * n_);
    for (uint32_t t = 0; t < m.triangles.size(); ++t) {
      Vec2 a = uv(t, 0), b = uv(t, 1), c = uv(t, 2);
      int x0 = cell(std::min({a.x, b.x, c.x}), lo_.x, hi_.x), x1 = cell(std::max({a.x, b.x, c.x}), lo_.x, hi_.x);
      int y0 = cell(std::min({a.y, b.y, c.y}), lo_.y, hi_.y), y1 = cell(std::max({a.y, b.y, c.y}), lo_.y, hi_.y);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) cells_[static_cast<size_t>(y) * n_ + x].push_back(t);
    }
  }
  // Every original triangle whose UV image contains u (with a relative tolerance for points on
  // shared UV edges), with the 3D point there.
  void locate(Vec2 u, std::vector<Vec3>& points) const {
    points.clear();
    if (u.x < lo_.x - 1e-9 || u.y < lo_.y - 1e-9 || u.x > hi_.x + 1e-9 || u.y > hi_.y + 1e-9) return;
    for (uint32_t t : cells_[static_cast<size_t>(cell(u.y, lo_.y, hi_.y)) * n_ + cell(u.x, lo_.x, hi_.x)]) {
      Vec2 a = uv(t, 0), b = uv(t, 1), c = uv(t, 2);
      const double area = cross(b - a, c - a);
      if (area == 0) continue;
      const double w0 = cross(b - u, c - u) / area, w1 = cross(c - u, a - u) / area, w2 = 1 - w0 - w1;
      if (std::min({w0, w1, w2}) < -1e-9) continue;
      const Tri& v = m_.triangles[t];
      points.push_back(w0 * m_.positions[v[0]] + w1 * m_.positions[v[1]] + w2 * m_.positions[v[2]]);
    }
  }

 private:
  Vec2 uv(uint32_t t, int k) const { return m_.uvs[m_.uv_triangles[t][k]]; }
  int cell(double x, double lo, double hi) const {
    return std::clamp(static_cast<int>((x - lo) / (hi - lo + 1e-300) * n_), 0, n_ - 1);
  }
  const Mesh& m_;
  Vec2 lo_, hi_;
  int n_;
  std::vector<std::vector<uint32_t>> cells_;
};

struct TextureCheck {
  size_t samples = 0, outside = 0, overlapping = 0;
  double worst = 0;  // largest texture deviation found
};

// Random points of every LOD triangle: their UV, located in the original's UV layout, gives the
// original's point with the same texture coordinates; its distance to the LOD point is the
// texture deviation there. Where the layout overlaps itself, the nearest candidate is taken.
TextureCheck measure_texture_deviation(const Mesh& lod, const Mesh& original, int per_triangle, uint64_t seed) {
  UvLocator loc(original);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  TextureCheck out;
  std::vector<Vec3> found;
  for (size_t t = 0; t < lod.triangles.size(); ++t)
    for (int s = 0; s < per_triangle; ++s) {
      double r1 = U(rng), r2 = U(rng);
      if (r1 + r2 > 1) r1 = 1 - r1, r2 = 1 - r2;
      const double w[3] = {1 - r1 - r2, r1, r2};
      Vec3 x{};
      Vec2 u{};
      for (int k = 0; k < 3; ++k) {
        x = x + w[k] * lod.positions[lod.triangles[t][k]];
        u = u + w[k] * lod.uvs[lod.uv_triangles[t][k]];
      }
      loc.locate(u, found);
      ++out.samples;
      if (found.empty()) {
        ++out.outside;
        continue;
      }
      out.overlapping += found.size() > 1;
      double best = 1e300;
      for (const Vec3& p : found) best = std::min(best, length(p - x));
      out.worst = std::max(out.worst, best);
    }
  return out;
}

// Every UV value of the LOD lies in the original's UV charts.
size_t uvs_outside_charts(const Mesh& lod, const Mesh& original) {
  UvLocator loc(original);
  std::vector<Vec3> found;
  size_t outside = 0;
  for (const Vec2& u : lod.uvs) {
    loc.locate(u, found);
    outside += found.empty();
  }
  return outside;
}

// No crack: every seam edge of the LOD is shared by two triangles (positions welded across it),
// so no border appears that the input did not have.
void expect_welded(const Mesh& lod, const Mesh& input, const char* name) {
  const MeshStats a = compute_stats(lod), b = compute_stats(input);
  EXPECT_EQ(a.border_loops, b.border_loops) << name << ": a seam opened a crack";
  if (b.border_edges == 0) {
    EXPECT_EQ(a.border_edges, 0u) << name;
  }
  EXPECT_EQ(a.euler_characteristic, b.euler_characteristic) << name;
}

// The UV seams are still there: some LOD vertex has corners with different UVs.
bool has_uv_seam(const Mesh& lod) {
  std::vector<int64_t> first(lod.positions.size(), -1);
  for (size_t t = 0; t < lod.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      int64_t& f = first[lod.triangles[t][k]];
      const uint32_t uv = lod.uv_triangles[t][k];
      if (f < 0)
        f = uv;
      else if (!(lod.uvs[static_cast<size_t>(f)] == lod.uvs[uv]))
        return true;
    }
  return false;
}

struct LevelFigures {
  uint32_t triangles;
  double bound, measured, texture_bound, texture_measured, locked_bound;
};

LevelFigures check_textured_level(const char* name, const Mesh& input, double fraction, int per_triangle, bool heavy) {
  const auto target = static_cast<uint32_t>(input.triangles.size() * fraction);
  SimplifyResult r = simplify_with(input, {.target_triangles = target, .keep_uvs = true}, {.heavy_checks = heavy});
  SimplifyResult locked = simplify_with(input, {.target_triangles = target, .keep_uvs = true}, {.lock_seams = true});
  Mesh lod = extract_steps(r.pm, r.pm.collapses.size());
  EXPECT_TRUE(lod.has_uvs());
  EXPECT_TRUE(has_uv_seam(lod)) << name;
  const HausdorffResult h = measure_hausdorff(lod, input, {.sampling = {.samples = 200000}});
  EXPECT_LE(h.hausdorff, r.bound) << name << " at " << fraction;
  expect_welded(lod, input, name);
  EXPECT_EQ(uvs_outside_charts(lod, input), 0u) << name << ": a UV left the input's charts";
  const TextureCheck tc = measure_texture_deviation(lod, input, per_triangle, 7);
  EXPECT_LE(tc.worst, r.texture_bound) << name << " at " << fraction;
  EXPECT_TRUE(std::isfinite(r.texture_bound));
  std::printf(
      "%-6s %5.1f%%  %5u tris  bound %.4g  measured %.4g | texture bound %.4g  measured %.4g (%zu samples, %zu "
      "outside the charts, %zu in overlapping UVs, L %.4g) | seams locked: %u tris, bound %.4g\n",
      name, 100 * fraction, r.triangles, r.bound, h.hausdorff, r.texture_bound, tc.worst, tc.samples, tc.outside,
      tc.overlapping, r.uv_lipschitz, locked.triangles, locked.bound);
  // Locked seams either stop early or end with a larger bound.
  EXPECT_TRUE(locked.triangles > r.triangles || r.bound < locked.bound) << name;
  return {r.triangles, r.bound, h.hausdorff, r.texture_bound, tc.worst, locked.bound};
}

TEST(Textures, WrinkledTorusSeamsSimplifyAsSharedBorders) {
  // The u = 0 and v = 0 circles are seams; they cross at one seam corner.
  const Mesh torus = make_wrinkled_torus(40);
  for (double f : {0.1, 0.02}) {
    LevelFigures lf = check_textured_level("torus", torus, f, 40, true);
    EXPECT_LE(lf.triangles, static_cast<uint32_t>(torus.triangles.size() * f));
  }
}

TEST(Textures, SpotKeepsItsTextureWithinTheBounds) {
  BOUNDLOD_REQUIRE_MODEL(path, "spot/spot_triangulated.obj");
  const Mesh spot = read_scene(path.string()).parts.at(0).mesh;
  for (double f : {0.1, 0.02}) {
    check_textured_level("spot", spot, f, f > 0.05 ? 40 : 200, true);
  }
}

TEST(Textures, UvErrorCapHolds) {
  const Mesh torus = make_wrinkled_torus(30);
  SimplifyResult free = simplify(torus, {.target_triangles = 100, .keep_uvs = true});
  const double cap = 0.5 * free.texture_bound;
  SimplifyResult capped = simplify(torus, {.target_triangles = 100, .keep_uvs = true, .max_texture_error = cap});
  EXPECT_LE(capped.texture_bound, cap);
  EXPECT_GT(capped.triangles, free.triangles);
  for (const CollapseRecord& c : capped.pm.collapses) EXPECT_LE(c.texture_bound, cap);
}

TEST(Textures, ExtractedLevelsCarryTheCornerUpdates) {
  // Any level of the continuum: positions welded, UVs per corner, and the same as the final mesh
  // at the last level.
  const Mesh torus = make_wrinkled_torus(20);
  SimplifyResult r = simplify(torus, {.target_triangles = 60, .keep_uvs = true});
  ASSERT_EQ(r.pm.corner_begin.size(), r.pm.collapses.size() + 1);
  for (size_t k = 0; k <= r.pm.collapses.size(); k += 37) {
    Mesh lod = extract_steps(r.pm, k);
    ASSERT_EQ(lod.uv_triangles.size(), lod.triangles.size());
    expect_welded(lod, torus, "torus(20)");
    EXPECT_EQ(uvs_outside_charts(lod, torus), 0u);
  }
}

}  // namespace
}  // namespace boundlod

namespace boundlod {
namespace {

TEST(Normals, CreaseEdgesSplitTheNormals) {
  // Two triangles folded along the edge (0, 1): flat → one normal per vertex; folded by 90° → the
  // edge is a crease at 60° and its two vertices get one normal per side.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}};
  set_crease_normals(m, 60);
  EXPECT_EQ(m.normals.size(), 4u);
  m.positions[3] = {0.5, 0, 1};
  set_crease_normals(m, 60);
  EXPECT_EQ(m.normals.size(), 6u);
  set_crease_normals(m, 120);
  EXPECT_EQ(m.normals.size(), 4u);
}

TEST(Normals, NormalsAndColoursFollowTheMapping) {
  Mesh torus = make_wrinkled_torus(30);
  set_crease_normals(torus, 60);
  // Colours from the UVs: their seams are the UV seams.
  for (const Vec2& u : torus.uvs) torus.colors.push_back({u.x, u.y, 0.5, 1});
  torus.color_triangles = torus.uv_triangles;
  SimplifyResult r =
      simplify_with(torus, {.target_triangles = 180, .keep_uvs = true, .keep_normals = true, .keep_colors = true},
                    {.heavy_checks = true});
  Mesh lod = extract_steps(r.pm, r.pm.collapses.size());
  ASSERT_TRUE(lod.has_normals() && lod.has_colors());
  EXPECT_LE(lod.triangles.size(), 180u);
  recompute_normals(lod);
  for (const Vec3& n : lod.normals) EXPECT_NEAR(length(n), 1.0, 1e-12);
  for (const Vec4& c : lod.colors) {
    EXPECT_GE(std::min({c.x, c.y}), 0.0);
    EXPECT_LE(std::max({c.x, c.y}), 1.0);
  }
  // Recomputed normals point outwards: away from the tube's centre circle.
  for (size_t t = 0; t < lod.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = lod.positions[lod.triangles[t][k]];
      const double rxy = std::hypot(p.x, p.y);
      const Vec3 centre{p.x / rxy, p.y / rxy, 0};
      EXPECT_GT(dot(lod.normals[lod.normal_triangles[t][k]], p - centre), 0.0);
    }
  expect_welded(lod, torus, "torus(30) with normals and colours");
  EXPECT_LE(measure_hausdorff(lod, torus, {.sampling = {.samples = 100000}}).hausdorff, r.bound);
}

}  // namespace
}  // namespace boundlod

// Brute force for one collapse at a time (like tests/mapping/evaluate_test.cpp for the geometric
// boxes): on every collapsible edge of a textured torus — interior, onto a seam, along a seam —
// random points of every new triangle are located in the old neighbourhood by linear search, and
// the UV offset there, moved by every corner of the old triangle's (random) UV box, must lie in
// the new triangle's UV box. A wrong side (sector), a wrong corner value at g or a slide that is
// not exactly on the seam shows up as an offset of the seam's UV jump.
#include "mapping/evaluate.h"
#include "mapping/frame.h"
#include "mapping/texture.h"

namespace boundlod {
namespace {

struct UvTri {
  std::array<Vec2, 3> q, uv;
  uint32_t id;
};

std::array<double, 3> bary(const UvTri& t, Vec2 x) {
  const double area = cross(t.q[1] - t.q[0], t.q[2] - t.q[0]);
  const double w0 = cross(t.q[1] - x, t.q[2] - x) / area, w1 = cross(t.q[2] - x, t.q[0] - x) / area;
  return {w0, w1, 1 - w0 - w1};
}

Vec2 uv_at(const UvTri& t, Vec2 x) {
  const auto w = bary(t, x);
  return w[0] * t.uv[0] + w[1] * t.uv[1] + w[2] * t.uv[2];
}

TEST(Textures, UvBoxesHoldOnEveryCollapseAgainstBruteForce) {
  const Mesh mesh = make_wrinkled_torus(14);
  const Connectivity c = build_connectivity(mesh.triangles, mesh.positions.size());
  const CornerAttributes attrs = gather_corner_attributes(mesh, true, false, false);
  const SeamState seams = classify_seams(c, attrs);
  const std::vector<ChartStretch> stretch = chart_stretch(mesh, c);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u01(0, 1);
  std::vector<StoredBox> boxes(mesh.triangles.size());
  std::vector<UvBox> uv_boxes(mesh.triangles.size());
  for (UvBox& b : uv_boxes) b = {{-0.01 * u01(rng), -0.01 * u01(rng)}, {0.01 * u01(rng), 0.01 * u01(rng)}};
  const std::vector<uint8_t> locked(mesh.positions.size(), 0);
  MeshView view{&c, &mesh.positions, &boxes, &locked};
  EvalScratch scratch;
  view.attributes = &attrs, view.seams = &seams, view.uv_boxes = &uv_boxes, view.uv_stretch = &stretch;
  int collapsible = 0, seam_slides = 0, pinned = 0;
  size_t samples = 0;
  for (uint32_t h = 0; h < c.twin.size(); ++h) {
    if (c.twin[h] != kNone && c.twin[h] < h) continue;
    const CollapseEvaluation ev = evaluate_collapse(view, h, {}, scratch);
    if (!ev.ok()) continue;
    ++collapsible;
    seam_slides += ev.moved >= 0;
    const uint32_t a = c.origin(ev.collapse_he), b = c.target(ev.collapse_he);
    pinned += ev.position == mesh.positions[a] || ev.position == mesh.positions[b];
    const uint32_t moved_vertex = ev.moved == 0 ? a : (ev.moved == 1 ? b : kNone);
    const ProjectionFrame f = make_frame(ev.origin, ev.direction);
    std::vector<UvTri> olds, news;
    std::vector<uint32_t> fan;
    for (uint32_t v : {a, b}) {
      outgoing_halfedges(c, v, fan);
      for (uint32_t g : fan) {
        const uint32_t t = tri_of(g);
        if (std::any_of(olds.begin(), olds.end(), [t](const UvTri& o) { return o.id == t; })) continue;
        UvTri ot{{}, {}, t}, nt{{}, {}, t};
        int at_ends = 0;
        const size_t j = std::find(ev.new_tri_ids.begin(), ev.new_tri_ids.end(), t) - ev.new_tri_ids.begin();
        for (int k = 0; k < 3; ++k) {
          const uint32_t u = c.he_vertex[3 * t + k];
          ot.q[k] = u == moved_vertex ? ev.moved_to : project(f, mesh.positions[u]);
          ot.uv[k] = attrs.uv(3 * t + k);
          const bool end = u == a || u == b;
          at_ends += end;
          nt.q[k] = end ? ev.planar : ot.q[k];
          if (end && j < ev.new_tri_ids.size())
            nt.uv[k] = {ev.corner_values[2 * j], ev.corner_values[2 * j + 1]};
          else
            nt.uv[k] = ot.uv[k];
        }
        olds.push_back(ot);
        if (at_ends == 1) news.push_back(nt);
      }
    }
    ASSERT_EQ(news.size(), ev.new_tri_ids.size());
    for (const UvTri& nt : news) {
      const size_t j = std::find(ev.new_tri_ids.begin(), ev.new_tri_ids.end(), nt.id) - ev.new_tri_ids.begin();
      const UvBox& nb = ev.new_uv_boxes[j];
      for (int s = 0; s < 40; ++s) {
        double r1 = u01(rng), r2 = u01(rng);
        if (r1 + r2 > 1) r1 = 1 - r1, r2 = 1 - r2;
        const Vec2 x = nt.q[0] + r1 * (nt.q[1] - nt.q[0]) + r2 * (nt.q[2] - nt.q[0]);
        int best = -1;
        double best_min = -1e300;
        for (int k = 0; k < static_cast<int>(olds.size()); ++k) {
          const auto w = bary(olds[k], x);
          if (std::min({w[0], w[1], w[2]}) > best_min) best_min = std::min({w[0], w[1], w[2]}), best = k;
        }
        ASSERT_GT(best_min, -1e-9) << "a point of the new neighbourhood is outside the old one";
        const Vec2 off = uv_at(olds[best], x) - uv_at(nt, x);
        // The torus's UV triangles are 1/14 wide and its seams jump by 1: a value from the wrong
        // side of a seam (at g, or through a sliver of the other side) would show here.
        ASSERT_LT(length(off), 0.25) << "edge " << a << "-" << b << " moved " << ev.moved;
        const UvBox& ob = uv_boxes[olds[best].id];
        for (int corner = 0; corner < 4; ++corner) {
          const Vec2 z{(corner & 1 ? ob.hi.x : ob.lo.x) + off.x, (corner & 2 ? ob.hi.y : ob.lo.y) + off.y};
          ASSERT_TRUE(z.x >= nb.lo.x - 1e-9 && z.x <= nb.hi.x + 1e-9 && z.y >= nb.lo.y - 1e-9 && z.y <= nb.hi.y + 1e-9)
              << "UV box containment fails: edge " << a << "-" << b << " moved " << ev.moved << " offset " << off.x
              << " " << off.y;
        }
        ++samples;
      }
    }
  }
  std::printf("UV boxes: %d collapsible edges (%d slides along a seam, %d pinned), %zu samples\n", collapsible,
              seam_slides, pinned, samples);
  EXPECT_GT(seam_slides, 10);
  EXPECT_GT(collapsible, 300);
}

}  // namespace
}  // namespace boundlod
