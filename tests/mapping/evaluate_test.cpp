// The collapse evaluator against brute force: for every collapsible edge of several generated
// meshes, thousands of random points of the new neighbourhood are mapped back to the old one by
// planar point location written here (not the overlay's code), and
//  - their distance never exceeds the computed incremental deviation (eq. 3), which is attained
//    at the arg-max cell vertex;
//  - the old point lies in the new point's propagated box, for zero and for random old boxes
//    (containment, eq. 9).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "boundlod/generate.h"
#include "boundlod/simplify.h"
#include "boundlod/stats.h"
#include "mapping/evaluate.h"
#include "mapping/frame.h"
#include "mapping/one_to_one.h"
#include "mesh/connectivity.h"

namespace boundlod {
using namespace detail;  // internals under test
namespace {

// A random box around the origin, as the simplifier stores boxes (floats, mapping/stored_box.h).
StoredBox random_box(std::mt19937_64& rng, std::uniform_real_distribution<double>& side) {
  const Box b{.lo = {-side(rng), -side(rng), -side(rng)}, .hi = {side(rng), side(rng), side(rng)}};
  return store_outward(b);
}

struct PlanarTri {
  std::array<Vec2, 3> q;
  std::array<Vec3, 3> x;
  uint32_t id;
};

// Barycentric coordinates of x in planar triangle t.
std::array<double, 3> bary(const PlanarTri& t, Vec2 x) {
  double area = cross(t.q[1] - t.q[0], t.q[2] - t.q[0]);
  double w0 = cross(t.q[1] - x, t.q[2] - x) / area, w1 = cross(t.q[2] - x, t.q[0] - x) / area;
  return {w0, w1, 1 - w0 - w1};
}

// Brute-force point location: the triangle in which x is "most inside".
int locate(const std::vector<PlanarTri>& tris, Vec2 x) {
  int best = -1;
  double best_min = -1e300;
  for (int i = 0; i < static_cast<int>(tris.size()); ++i) {
    auto w = bary(tris[i], x);
    double mn = std::min({w[0], w[1], w[2]});
    if (mn > best_min) best_min = mn, best = i;
  }
  return best_min > -1e-9 ? best : -1;
}

Vec3 at(const PlanarTri& t, Vec2 x) {
  auto w = bary(t, x);
  return w[0] * t.x[0] + w[1] * t.x[1] + w[2] * t.x[2];
}

bool in_box(Vec3 v, const Box& b, double tol) {
  for (int i = 0; i < 3; ++i)
    if (v[i] < b.lo[i] - tol || v[i] > b.hi[i] + tol) return false;
  return true;
}

struct Stats {
  int evaluated = 0, collapsible = 0, samples = 0;
  double worst_ratio = 0;  // max sampled deviation / computed incremental deviation
};

// Checks one collapsible edge; returns false (with a gtest failure) on a violation.
void check_collapse(const Mesh& mesh, const Connectivity& c, const std::vector<StoredBox>& boxes, uint32_t h,
                    const CollapseEvaluation& ev, const std::vector<CellPoint>& overlay, std::mt19937_64& rng,
                    Stats& stats) {
  (void)h;
  const uint32_t a = c.origin(ev.collapse_he), b = c.target(ev.collapse_he);
  ProjectionFrame f = make_frame(ev.origin, ev.direction);
  // §5.4: on a border edge one end slides along the border; check independently that its image
  // is on g's border edge at the arc-length fraction of the old chain, then map through it.
  const uint32_t moved_vertex = ev.moved == 0 ? a : (ev.moved == 1 ? b : kNone);
  if (moved_vertex != kNone) {
    const uint32_t kept = moved_vertex == a ? b : a;
    // The chain kept → moved → next (keep a) or prev → moved → kept (keep b), by border walk.
    uint32_t other = kNone;
    if (kept == a) {
      other = c.target(c.vertex_he[b]);  // b's outgoing border edge b → w_b
    } else {
      std::vector<uint32_t> fan;
      outgoing_halfedges(c, a, fan);
      other = c.origin(prev_he(fan.back()));  // a's incoming border edge w_a → a
    }
    Vec3 pk = mesh.positions[kept], pm = mesh.positions[moved_vertex], po = mesh.positions[other];
    double l_near = kept == a ? length(pm - pk) : length(pm - po);
    double l_far = kept == a ? length(po - pm) : length(pk - pm);
    Vec2 from = kept == a ? project(f, pk) : project(f, po), to = kept == a ? project(f, po) : project(f, pk);
    Vec2 expect = from + (l_near / (l_near + l_far)) * (to - from);
    ASSERT_NEAR(ev.moved_to.x, expect.x, 1e-12 * (1 + length(to - from)));
    ASSERT_NEAR(ev.moved_to.y, expect.y, 1e-12 * (1 + length(to - from)));
  }
  std::vector<PlanarTri> olds, news;
  std::vector<uint32_t> ring;
  double extent = 0;
  for (uint32_t v : {a, b}) {
    outgoing_halfedges(c, v, ring);
    for (uint32_t g : ring) {
      uint32_t t = tri_of(g);
      if (v == b && (c.he_vertex[3 * t] == a || c.he_vertex[3 * t + 1] == a || c.he_vertex[3 * t + 2] == a)) continue;
      PlanarTri pt{{}, {}, t}, nt{{}, {}, t};
      bool dies = false;
      for (int k = 0; k < 3; ++k) {
        uint32_t u = c.he_vertex[3 * t + k];
        pt.x[k] = mesh.positions[u];
        pt.q[k] = u == moved_vertex ? ev.moved_to : project(f, pt.x[k]);
        extent = std::max(extent, length(pt.x[k] - mesh.positions[a]));
        bool moved = u == a || u == b;
        nt.x[k] = moved ? ev.position : pt.x[k];
        nt.q[k] = moved ? ev.planar : pt.q[k];
      }
      int moved = 0;
      for (int k = 0; k < 3; ++k) moved += c.he_vertex[3 * t + k] == a || c.he_vertex[3 * t + k] == b;
      dies = moved == 2;
      olds.push_back(pt);
      if (!dies) news.push_back(nt);
    }
  }
  ASSERT_EQ(news.size(), ev.new_tri_ids.size());
  const double tol = 1e-9 * extent;
  std::uniform_real_distribution<double> u01(0, 1);
  double worst = 0;
  for (const PlanarTri& nt : news) {
    int j = static_cast<int>(std::find(ev.new_tri_ids.begin(), ev.new_tri_ids.end(), nt.id) - ev.new_tri_ids.begin());
    ASSERT_LT(j, static_cast<int>(ev.new_tri_ids.size()));
    for (int s = 0; s < 60; ++s) {
      double r1 = u01(rng), r2 = u01(rng);
      if (r1 + r2 > 1) r1 = 1 - r1, r2 = 1 - r2;
      Vec2 x = nt.q[0] + r1 * (nt.q[1] - nt.q[0]) + r2 * (nt.q[2] - nt.q[0]);
      Vec3 n = nt.x[0] + r1 * (nt.x[1] - nt.x[0]) + r2 * (nt.x[2] - nt.x[0]);
      int k = locate(olds, x);
      ASSERT_GE(k, 0) << "a point of the new neighbourhood is outside the old one";
      Vec3 o = at(olds[k], x);
      worst = std::max(worst, length(n - o));
      // eq. 9: for every point z of the old box, the original point o + z lies in n + new box.
      const Box ob = load(boxes[olds[k].id]);
      for (int corner = 0; corner < 8; ++corner) {
        Vec3 z{corner & 1 ? ob.hi.x : ob.lo.x, corner & 2 ? ob.hi.y : ob.lo.y, corner & 4 ? ob.hi.z : ob.lo.z};
        ASSERT_TRUE(in_box(o + z - n, ev.new_boxes[j], tol)) << "box containment fails at a sample";
      }
      ++stats.samples;
    }
  }
  ASSERT_LE(worst, ev.incremental + tol) << "sampled deviation exceeds the incremental bound";
  if (ev.incremental > 0) stats.worst_ratio = std::max(stats.worst_ratio, worst / ev.incremental);
  // The bound is attained: brute force at the arg-max cell vertex gives the computed maximum.
  const CellPoint* arg = nullptr;
  double best = -1;
  Vec3 d = ev.direction;
  // The overlay's t: the generated vertex's height along d above its planar position.
  double t = dot(ev.position - lift(f, ev.planar, 0), d);
  for (const CellPoint& p : overlay) {
    double v = length(p.base + (p.slope * t) * d);
    if (v > best) best = v, arg = &p;
  }
  ASSERT_NE(arg, nullptr);
  EXPECT_NEAR(best, ev.incremental, tol);
  int kn = locate(news, arg->where), ko = locate(olds, arg->where);
  if (kn >= 0 && ko >= 0) {
    EXPECT_NEAR(length(at(news[kn], arg->where) - at(olds[ko], arg->where)), best, 1e-6 * extent);
  }
}

Stats check_mesh(const Mesh& mesh, bool random_boxes, uint64_t seed) {
  Connectivity c = build_connectivity(mesh.triangles, mesh.positions.size());
  std::vector<StoredBox> boxes(mesh.triangles.size());
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> side(0, 0.01);
  if (random_boxes)
    for (StoredBox& b : boxes) b = random_box(rng, side);
  MeshView view{&c, &mesh.positions, &boxes};
  EvalScratch scratch;
  Stats stats;
  std::vector<CellPoint> overlay;
  for (uint32_t h = 0; h < c.twin.size(); ++h) {
    if (c.twin[h] == kNone || c.twin[h] < h) continue;
    CollapseOptions opt;
    opt.record_overlay = &overlay;
    CollapseEvaluation ev = evaluate_collapse(view, h, opt, scratch);
    ++stats.evaluated;
    if (!ev.ok()) continue;
    ++stats.collapsible;
    check_collapse(mesh, c, boxes, h, ev, overlay, rng, stats);
    if (::testing::Test::HasFatalFailure()) return stats;
  }
  return stats;
}

Mesh jitter(Mesh m, double amount, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-amount, amount);
  for (Vec3& p : m.positions) p = p + Vec3{u(rng), u(rng), u(rng)};
  return m;
}

void report(const char* name, const Stats& s) {
  std::printf("%s: %d edges, %d collapsible, %d samples, max sampled/computed deviation %.6f\n", name, s.evaluated,
              s.collapsible, s.samples, s.worst_ratio);
}

TEST(Evaluate, OverlayAndBoxesHoldOnTerrainAgainstBruteForce) {
  Stats s = check_mesh(make_terrain(20, 0.2, 3), false, 1);
  report("terrain", s);
  EXPECT_GT(s.collapsible, s.evaluated / 2);
}

TEST(Evaluate, OverlayAndBoxesHoldOnJitteredSphereWithRandomBoxes) {
  Stats s = check_mesh(jitter(make_sphere(16, 24), 0.02, 5), true, 2);
  report("sphere", s);
  EXPECT_GT(s.collapsible, s.evaluated / 2);
}

TEST(Evaluate, OverlayAndBoxesHoldOnWrinkledTorus) {
  Stats s = check_mesh(jitter(make_wrinkled_torus(24), 0.01, 7), true, 3);
  report("torus", s);
  EXPECT_GT(s.collapsible, s.evaluated / 2);
}

TEST(Evaluate, OverlayAndBoxesHoldOnCoarseMeshes) {
  // Few, wide triangles per neighbourhood: long crossings, edges sweeping most of a ring.
  Stats s = check_mesh(extract_lod(simplify(make_wrinkled_torus(30), {.target_triangles = 120}).pm, 120), true, 8);
  report("coarse torus", s);
  Stats t = check_mesh(extract_lod(simplify(make_terrain(20, 0.2, 3), {.target_triangles = 60}).pm, 60), true, 9);
  report("coarse terrain", t);
  EXPECT_GT(s.collapsible + t.collapsible, 50);
}

// High-valence poles: a pole edge's ring has more than 32 vertices at 40 segments (the sorted
// duplicate check of the neighbourhood), and more than 64 triangles at 70 (not collapsed).
TEST(Evaluate, HighValencePolesHoldAndOversizedNeighbourhoodsAreRefused) {
  const Mesh wide = jitter(make_sphere(6, 40), 0.002, 21);
  Stats s = check_mesh(wide, true, 22);
  report("sphere with 40-valent poles", s);
  EXPECT_GT(s.collapsible, s.evaluated / 2);
  Connectivity c = build_connectivity(wide.triangles, wide.positions.size());
  std::vector<StoredBox> boxes(wide.triangles.size());
  MeshView view{&c, &wide.positions, &boxes};
  EvalScratch scratch;
  int pole_edges = 0, pole_collapsible = 0;
  for (uint32_t h = 0; h < c.twin.size(); ++h) {
    if (valence(c, c.origin(h)) != 40) continue;
    ++pole_edges;
    pole_collapsible += evaluate_collapse(view, h, {}, scratch).ok();
  }
  EXPECT_EQ(pole_edges, 80);  // the 40 half-edges out of each pole
  EXPECT_GT(pole_collapsible, 0);

  const Mesh wider = make_sphere(6, 70);
  Connectivity c2 = build_connectivity(wider.triangles, wider.positions.size());
  std::vector<StoredBox> boxes2(wider.triangles.size());
  MeshView view2{&c2, &wider.positions, &boxes2};
  int refused = 0;
  for (uint32_t h = 0; h < c2.twin.size(); ++h) {
    if (valence(c2, c2.origin(h)) != 70) continue;
    EXPECT_EQ(evaluate_collapse(view2, h, {}, scratch).reason, Reject::TooLarge);
    ++refused;
  }
  EXPECT_EQ(refused, 140);
}

TEST(Evaluate, PaperHeightRuleAlsoHolds) {
  Mesh m = make_terrain(12, 0.3, 9);
  Connectivity c = build_connectivity(m.triangles, m.positions.size());
  std::vector<StoredBox> boxes(m.triangles.size());
  MeshView view{&c, &m.positions, &boxes};
  EvalScratch scratch;
  std::mt19937_64 rng(4);
  Stats s;
  std::vector<CellPoint> overlay;
  for (uint32_t h = 0; h < c.twin.size(); ++h) {
    if (c.twin[h] == kNone || c.twin[h] < h) continue;
    CollapseOptions opt{.height = HeightRule::MinIncremental, .record_overlay = &overlay};
    CollapseEvaluation paper = evaluate_collapse(view, h, opt, scratch);
    if (!paper.ok()) continue;
    check_collapse(m, c, boxes, h, paper, overlay, rng, s);
    if (HasFatalFailure()) return;
    // Minimising the box bound directly is never worse than the paper's height.
    CollapseEvaluation direct = evaluate_collapse(view, h, {}, scratch);
    ASSERT_TRUE(direct.ok());
    EXPECT_LE(direct.bound, paper.bound * (1 + 1e-12));
  }
}

// The overlay only tests the spokes within each old edge's angular sweep around g: it must find
// exactly the crossings that testing every old/new edge pair finds.
TEST(Evaluate, AngularSweepFindsEveryCrossingThatExhaustiveSearchFinds) {
  int compared = 0, points = 0;
  // Coarse meshes too: few, wide wedges, where an edge's sweep spans most of the ring.
  const Mesh coarse = extract_lod(simplify(make_wrinkled_torus(24), {.target_triangles = 60}).pm, 60);
  const Mesh coarse_sphere =
      extract_lod(simplify(jitter(make_sphere(12, 18), 0.03, 14), {.target_triangles = 40}).pm, 40);
  for (const Mesh& m : {make_terrain(16, 0.3, 11), jitter(make_sphere(12, 18), 0.03, 12),
                        jitter(make_wrinkled_torus(16), 0.02, 13), coarse, coarse_sphere, make_sphere(3, 4)}) {
    Connectivity c = build_connectivity(m.triangles, m.positions.size());
    std::vector<StoredBox> boxes(m.triangles.size());
    MeshView view{&c, &m.positions, &boxes};
    EvalScratch scratch;
    std::vector<CellPoint> fast, slow;
    for (uint32_t h = 0; h < c.twin.size(); ++h) {
      if (c.twin[h] == kNone || c.twin[h] < h) continue;
      for (bool all : {false, true}) {  // all: every candidate position, the midpoint on a–b too
        CollapseOptions opt{.try_all_candidates = all, .record_overlay = &fast};
        CollapseEvaluation a = evaluate_collapse(view, h, opt, scratch);
        opt.record_overlay = &slow;
        opt.exhaustive_crossings = true;
        CollapseEvaluation b = evaluate_collapse(view, h, opt, scratch);
        ASSERT_EQ(a.reason, b.reason);
        if (!a.ok()) continue;
        ASSERT_EQ(a.bound, b.bound);
        ASSERT_EQ(fast.size(), slow.size());
        for (size_t i = 0; i < fast.size(); ++i) {
          ASSERT_EQ(fast[i].where.x, slow[i].where.x);
          ASSERT_EQ(fast[i].where.y, slow[i].where.y);
          ASSERT_EQ(fast[i].new_mask, slow[i].new_mask);
        }
        ++compared, points += static_cast<int>(fast.size());
      }
    }
  }
  std::printf("%d collapses, %d cell points identical\n", compared, points);
  EXPECT_GT(compared, 3000);
}

// The queue's key (cost_only) leaves out the high end of each crossing's rounding interval
// (OverlayInput::key_only): on every edge of these meshes, with zero and with random old boxes,
// it must agree with the full evaluation at the same height rule on whether the edge collapses,
// never exceed its bound (its points are a subset, at the same height), and fall short of it by
// rounding only. Borders are included (the terrain), and coarse meshes with long crossings.
TEST(Evaluate, QueueKeyIsTheFullBoundUpToRounding) {
  const Mesh coarse = extract_lod(simplify(make_wrinkled_torus(24), {.target_triangles = 60}).pm, 60);
  int compared = 0, with_crossings = 0;
  double worst = 0;
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> side(0, 0.01);
  for (const Mesh& m : {make_terrain(16, 0.3, 11), jitter(make_sphere(12, 18), 0.03, 12),
                        jitter(make_wrinkled_torus(16), 0.02, 13), coarse}) {
    const double diagonal = bbox_diagonal(m);
    Connectivity c = build_connectivity(m.triangles, m.positions.size());
    for (bool random_boxes : {false, true}) {
      std::vector<StoredBox> boxes(m.triangles.size());
      if (random_boxes)
        for (StoredBox& b : boxes) b = random_box(rng, side);
      MeshView view{&c, &m.positions, &boxes};
      EvalScratch scratch;
      std::vector<CellPoint> overlay;
      for (uint32_t h = 0; h < c.twin.size(); ++h) {
        if (c.twin[h] != kNone && c.twin[h] < h) continue;
        CollapseOptions full_opt{.height = HeightRule::MinIncremental, .record_overlay = &overlay};
        const CollapseEvaluation full = evaluate_collapse(view, h, full_opt, scratch);
        const CollapseEvaluation key =
            evaluate_collapse(view, h, {.height = HeightRule::MinIncremental, .cost_only = true}, scratch);
        ASSERT_EQ(key.reason, full.reason) << "edge " << h;
        if (!full.ok()) continue;
        ASSERT_LE(key.bound, full.bound) << "edge " << h;
        worst = std::max(worst, (full.bound - key.bound) / diagonal);
        ASSERT_LE(full.bound - key.bound, 1e-12 * diagonal) << "edge " << h;
        ++compared;
        with_crossings +=
            std::any_of(overlay.begin(), overlay.end(), [](const CellPoint& p) { return !p.representative; });
      }
    }
  }
  std::printf("%d edges, %d with a crossing's second end; largest shortfall %.3g of the diagonal\n", compared,
              with_crossings, worst);
  EXPECT_GT(compared, 3000);
  EXPECT_GT(with_crossings, compared / 2);
}

TEST(Evaluate, BorderCollapsesHoldAgainstBruteForce) {
  // A terrain and a jittered grid: every edge at the border is collapsed either onto its border
  // end or (a border edge) with the other end sliding along the border (§5.4).
  Stats s = check_mesh(jitter(make_terrain(14, 0.3, 5), 0.01, 3), true, 8);
  report("terrain+border", s);
  Stats g = check_mesh(jitter(make_grid(10), 0.02, 4), true, 9);
  report("grid+border", g);
  EXPECT_GT(s.collapsible, s.evaluated / 2);
}

void expect_identical(const CollapseEvaluation& x, const CollapseEvaluation& y, uint32_t h) {
  ASSERT_EQ(x.reason, y.reason) << "edge " << h;
  ASSERT_EQ(x.collapse_he, y.collapse_he) << "edge " << h;
  if (!x.ok()) return;
  ASSERT_EQ(x.bound, y.bound) << "edge " << h;
  ASSERT_EQ(x.incremental, y.incremental) << "edge " << h;
  ASSERT_EQ(x.texture_bound, y.texture_bound) << "edge " << h;
  ASSERT_EQ(x.position, y.position) << "edge " << h;
  ASSERT_EQ(x.new_tri_ids, y.new_tri_ids) << "edge " << h;
  ASSERT_EQ(x.corner_values, y.corner_values) << "edge " << h;
  ASSERT_EQ(x.new_boxes.size(), y.new_boxes.size()) << "edge " << h;
  for (size_t j = 0; j < x.new_boxes.size(); ++j) {
    ASSERT_EQ(x.new_boxes[j].lo, y.new_boxes[j].lo) << "edge " << h;
    ASSERT_EQ(x.new_boxes[j].hi, y.new_boxes[j].hi) << "edge " << h;
  }
  ASSERT_EQ(x.new_uv_boxes.size(), y.new_uv_boxes.size()) << "edge " << h;
  for (size_t j = 0; j < x.new_uv_boxes.size(); ++j) {
    ASSERT_EQ(x.new_uv_boxes[j].lo, y.new_uv_boxes[j].lo) << "edge " << h;
    ASSERT_EQ(x.new_uv_boxes[j].hi, y.new_uv_boxes[j].hi) << "edge " << h;
  }
}

// The scratch (mapping/scratch.h) only saves allocations: every edge evaluated with one scratch
// reused in edge order, one reused in reverse order and a fresh one gives bit-identical results,
// so the simplifier's output cannot depend on which thread's scratch an evaluation gets. A
// terrain (borders), a jittered sphere and a torus with UVs (seams, sectors, UV boxes).
TEST(Evaluate, ScratchCarriesNothingBetweenEvaluations) {
  int collapsible = 0, with_uvs = 0;
  for (const Mesh& m :
       {jitter(make_terrain(12, 0.3, 5), 0.01, 3), jitter(make_sphere(10, 14), 0.03, 6), make_wrinkled_torus(14)}) {
    const Connectivity c = build_connectivity(m.triangles, m.positions.size());
    const CornerAttributes attrs = gather_corner_attributes(m, true, false, false);
    const SeamState seams = classify_seams(c, attrs);
    const std::vector<ChartStretch> stretch = chart_stretch(m, c);
    std::vector<StoredBox> boxes(m.triangles.size());
    std::vector<UvBox> uv_boxes(m.triangles.size());
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> side(0, 0.01);
    for (StoredBox& b : boxes) b = random_box(rng, side);
    for (UvBox& b : uv_boxes) b = {{-side(rng), -side(rng)}, {side(rng), side(rng)}};
    MeshView view{&c, &m.positions, &boxes};
    if (m.has_uvs())
      view.attributes = &attrs, view.seams = &seams, view.uv_boxes = &uv_boxes, view.uv_stretch = &stretch;
    const auto n = static_cast<uint32_t>(c.twin.size());
    for (const CollapseOptions& opt :
         {CollapseOptions{}, CollapseOptions{.height = HeightRule::MinIncremental, .cost_only = true}}) {
      EvalScratch forward, backward;
      std::vector<CollapseEvaluation> reused(n);
      for (uint32_t h = 0; h < n; ++h) reused[h] = evaluate_collapse(view, h, opt, forward);
      for (uint32_t h = n; h-- > 0;) {
        expect_identical(reused[h], evaluate_collapse(view, h, opt, backward), h);
        EvalScratch fresh;
        expect_identical(reused[h], evaluate_collapse(view, h, opt, fresh), h);
        if (HasFatalFailure()) return;
        collapsible += reused[h].ok();
        with_uvs += reused[h].ok() && !reused[h].new_uv_boxes.empty();
      }
    }
  }
  EXPECT_GT(collapsible, 1000);
  EXPECT_GT(with_uvs, 100);
}

// A closed fan around the edge (0, 1) with the ring given in the plane z = height(i).
Mesh edge_fan(const std::vector<Vec3>& ring_a, const std::vector<Vec3>& ring_b, Vec3 a, Vec3 b) {
  // ring_a: c, x1, ..., d (ccw around a); ring_b: y1, ..., yk strictly between d and c (ccw around b).
  Mesh m;
  m.positions = {a, b};
  for (Vec3 p : ring_a) m.positions.push_back(p);
  for (Vec3 p : ring_b) m.positions.push_back(p);
  const auto na = static_cast<uint32_t>(ring_a.size()), nr = static_cast<uint32_t>(m.positions.size() - 2);
  m.triangles.push_back({0, 1, 2});  // (a, b, c)
  for (uint32_t i = 0; i + 1 < na; ++i) m.triangles.push_back({0, 2 + i, 3 + i});
  m.triangles.push_back({0, 1 + na, 1});  // (a, d, b)
  for (uint32_t i = na - 1; i < nr; ++i) m.triangles.push_back({1, 2 + i, 2 + (i + 1) % nr});
  return m;
}

TEST(Evaluate, FoldedNeighbourhoodHasNoDirection) {
  // Two triangles of a's fan folded flat back over their neighbours: their normals point
  // straight down while the others point straight up, so no direction is within 90° of all.
  Mesh m = edge_fan({{0.5, 0.5, 0}, {-0.5, 0.5, 0}, {-0.5, -0.5, 0}, {0.5, -0.5, 0}}, {{1.5, -0.5, 0}, {1.5, 0.5, 0}},
                    {0, 0, 0}, {1, 0, 0});
  m.positions[3] = {0.6, 0.2, 0};  // x1 pulled across c: (a, c, x1) and (a, x1, x2) flip
  Connectivity c = build_connectivity(m.triangles, m.positions.size());
  std::vector<StoredBox> boxes(m.triangles.size());
  MeshView view{&c, &m.positions, &boxes};
  EvalScratch scratch;
  CollapseEvaluation ev = evaluate_collapse(view, find_halfedge(c, 0, 1), {}, scratch);
  EXPECT_EQ(ev.reason, Reject::NoFoldFreeDirection) << reject_name(ev.reason);
}

TEST(Evaluate, FlatFanIsCollapsibleWithZeroError) {
  Mesh m = edge_fan({{0.5, 0.6, 0}, {-0.6, 0.5, 0}, {-0.6, -0.5, 0}, {0.5, -0.6, 0}}, {{1.6, -0.5, 0}, {1.6, 0.5, 0}},
                    {0, 0, 0}, {1, 0, 0});
  Connectivity c = build_connectivity(m.triangles, m.positions.size());
  std::vector<StoredBox> boxes(m.triangles.size());
  MeshView view{&c, &m.positions, &boxes};
  EvalScratch scratch;
  CollapseEvaluation ev = evaluate_collapse(view, find_halfedge(c, 0, 1), {}, scratch);
  ASSERT_TRUE(ev.ok()) << reject_name(ev.reason);
  EXPECT_LT(ev.bound, 1e-7);  // only the rounding slack
  EXPECT_NEAR(ev.position.z, 0, 1e-12);
}

// Figure A.5: a polygon that winds twice around p. Every triangle (p, w_i, w_i+1) is positively
// oriented, so p passes the kernel test, but the fan covers the angle space twice (4π).
TEST(OneToOne, TwiceCoveredFanOfFigureA5IsRejected) {
  std::vector<Vec2> pentagram;
  for (int i = 0; i < 5; ++i) {
    double ang = 2 * std::numbers::pi * (2 * i) / 5.0;  // 0°, 144°, 288°, 72°, 216°
    pentagram.push_back({std::cos(ang), std::sin(ang)});
  }
  EXPECT_FALSE(new_fan_valid({0, 0}, pentagram.data(), 5));
  std::vector<Vec2> pentagon;
  for (int i = 0; i < 5; ++i) {
    double ang = 2 * std::numbers::pi * i / 5.0;
    pentagon.push_back({std::cos(ang), std::sin(ang)});
  }
  EXPECT_TRUE(new_fan_valid({0, 0}, pentagon.data(), 5));
}

// The winding count of a fan (half-open ray crossings) against the sum of its angles (atan2), on
// random positively oriented fans that wind 1, 2 or 3 times, some with vertices exactly on the ray.
TEST(OneToOne, FanWindingMatchesAngleSumOnRandomFans) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u01(0, 1);
  int checked = 0, once = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const int k = 1 + trial % 3, m = 3 * k + static_cast<int>(u01(rng) * 6);
    const Vec2 c{u01(rng) - 0.5, u01(rng) - 0.5};
    // m angle steps in (0, π), summing to 2πk: random weights, rejected if a step reaches π.
    std::vector<double> w(m);
    double total = 0;
    for (double& x : w) total += (x = 0.05 + u01(rng));
    std::vector<Vec2> q{c};
    double ang = trial % 7 == 0 ? 0 : u01(rng) * 6.3;  // every 7th fan starts on the ray
    bool ok = true;
    for (int j = 0; j < m; ++j) {
      const double r = 0.1 + u01(rng);
      q.push_back({c.x + r * std::cos(ang), c.y + r * std::sin(ang)});
      if (trial % 7 == 0 && j == 0) q.back().y = c.y;
      const double step = 2 * std::numbers::pi * k * w[j] / total;
      ok = ok && step < 0.95 * std::numbers::pi;
      ang += step;
    }
    std::vector<std::array<int, 3>> tris;
    std::vector<int> fan;
    for (int j = 0; j < m; ++j) tris.push_back({0, 1 + j, 1 + (j + 1) % m}), fan.push_back(j);
    if (!ok || !all_positive(tris, q.data())) continue;
    const double sum = fan_angle_sum(tris, fan, 0, q.data());
    ASSERT_EQ(fan_winding(tris, fan, 0, q.data()), static_cast<int>(std::lround(sum / (2 * std::numbers::pi))));
    ASSERT_EQ(fan_winding(tris, fan, 0, q.data()), k);
    ASSERT_EQ(
        new_fan_valid(c, q.data() + 1, m), k == 1 && [&] {
          for (int j = 0; j < m; ++j)
            if (smallest_angle_sine(c, q[1 + j], q[1 + (j + 1) % m]) < 1e-6) return false;
          return true;
        }());
    ++checked, once += k == 1;
  }
  std::printf("%d fans checked, %d winding once\n", checked, once);
  EXPECT_GT(checked, 10000);
}

TEST(OneToOne, NearDegenerateFanIsNeverAccepted) {
  // p exactly on the line through two ring vertices: orientation zero → uncertain → rejected.
  std::vector<Vec2> square = {{1, -1}, {1, 1}, {-1, 1}, {-1, -1}};
  EXPECT_FALSE(new_fan_valid({1, 0}, square.data(), 4));
  // Within one ulp of the edge, outside: never accepted.
  EXPECT_FALSE(new_fan_valid({std::nextafter(1.0, 2.0), 0}, square.data(), 4));
  EXPECT_TRUE(new_fan_valid({0.5, 0}, square.data(), 4));
}

}  // namespace
}  // namespace boundlod
