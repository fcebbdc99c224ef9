#include "mapping/evaluate.h"

#include <algorithm>
#include <cmath>

#include "mapping/deviation.h"
#include "mapping/neighborhood.h"
#include "mapping/one_to_one.h"
#include "mapping/overlay.h"
#include "mapping/projection.h"
#include "mapping/texture.h"
#include "mapping/tolerances.h"

namespace boundlod::detail {

const char* reject_name(Reject r) {
  switch (r) {
    case Reject::None: return "collapsible";
    case Reject::LinkCondition: return "link condition";
    case Reject::Locked: return "locked vertex";
    case Reject::TooLarge: return "neighbourhood too large";
    case Reject::NoFoldFreeDirection: return "no fold-free direction";
    case Reject::FoldedProjection: return "folded projection";
    case Reject::NotOneToOne: return "not one-to-one";
    case Reject::EmptyKernel: return "empty kernel";
    case Reject::Uncertain: return "uncertain numerics";
    case Reject::SeamTopology: return "seam topology";
  }
  return "?";
}

namespace {

// The local state of one evaluation, by local vertex number (0 = a, 1 = b, 2 + i = ring[i]): the
// caller's buffers (mapping/scratch.h) and what this evaluation found.
struct Local {
  explicit Local(LocalBuffers& b) : nb(b.nb), pos(b.pos), q(b.q), old_boxes(b.old_boxes), sector(b.sector) {}
  EdgeNeighborhood& nb;
  std::vector<Vec3>& pos;
  std::vector<Vec2>& q;
  std::vector<Box>& old_boxes;
  std::vector<int>& sector;  // §6: per old triangle (mapping/texture.h), when attributes are carried
  ProjectionFrame frame;
  double slack = 0, extent = 0, maxabs = 0;
  bool a_border = false, b_border = false;
  const MeshView* view = nullptr;
};

// The minimiser of the sum of squared distances to the planes of the old triangles (a
// memoryless quadric, Lindstrom–Turk style), projected to the plane: a good first guess for the
// 2D position, which the paper leaves free (§3.2). Returns false when the quadric is singular.
bool quadric_hint(const Local& L, Vec2& out) {
  double A[3][3] = {}, bvec[3] = {};
  for (const auto& t : L.nb.old_tris) {
    Vec3 p0 = L.pos[t[0]] - L.frame.origin;
    Vec3 n = cross(L.pos[t[1]] - L.pos[t[0]], L.pos[t[2]] - L.pos[t[0]]);
    double len = length(n);
    if (!(len > 0)) continue;
    Vec3 u = (1.0 / len) * n;
    double w = len, c = dot(u, p0);  // area weight (×2)
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) A[i][j] += w * u[i] * u[j];
      bvec[i] += w * c * u[i];
    }
  }
  double det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) - A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
               A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
  double trace = A[0][0] + A[1][1] + A[2][2];
  if (!(std::fabs(det) > 1e-6 * trace * trace * trace)) return false;
  Vec3 x;
  for (int col = 0; col < 3; ++col) {  // Cramer's rule
    double M[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) M[i][j] = j == col ? bvec[i] : A[i][j];
    x[col] = (M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
              M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0])) /
             det;
  }
  if (length(x) > 4 * L.extent) return false;  // far outside the neighbourhood: not useful
  out = project(L.frame, L.frame.origin + x);
  return true;
}

// How g relates to the constraint polylines: borders (§5.4) and seams (§6, shared borders).
// Interior: g is free. One end on a constraint: g is pinned on it (it is not moved). A
// constraint edge: g is pinned on one end and the other end slides along the polyline onto g's
// new edge towards `to` (borders: by arc length, Bajaj & Schikore's length-parameterised mapping;
// seams: to an exactly representable point of that edge, see slide_along_seam).
struct BorderPlan {
  int fixed = -1;  // local vertex g sits on
  int moved = -1;  // local vertex moved along the polyline
  int to = -1;     // seam: local vertex at the far end of the new seam edge (g, to)
  bool seam = false;
};

Reject prepare(const MeshView& mesh, uint32_t h, PrepareScratch& s, Local& L, bool& used_lp) {
  const Connectivity& c = *mesh.conn;
  if (mesh.locked && ((*mesh.locked)[c.origin(h)] || (*mesh.locked)[c.target(h)])) return Reject::Locked;
  if (!link_condition(c, h, s.link)) return Reject::LinkCondition;
  if (!gather_neighborhood(c, h, s.neighborhood, L.nb)) return Reject::LinkCondition;
  if (static_cast<int>(L.nb.old_tris.size()) > kMaxNeighborhoodTriangles) return Reject::TooLarge;
  L.view = &mesh;
  L.a_border = c.is_border_vertex(L.nb.a);
  L.b_border = c.is_border_vertex(L.nb.b);
  const int nv = 2 + L.nb.ring_size();
  L.pos.resize(nv);
  double maxabs = 0;
  for (int i = 0; i < nv; ++i) {
    L.pos[i] = (*mesh.positions)[L.nb.global(i)];
    maxabs = std::max({maxabs, std::fabs(L.pos[i].x), std::fabs(L.pos[i].y), std::fabs(L.pos[i].z)});
  }
  L.maxabs = maxabs;
  for (uint32_t t : L.nb.old_tri_ids) L.old_boxes.push_back(load((*mesh.boxes)[t]));
  std::vector<Vec3>& normals = s.normals;
  normals.clear();
  for (const auto& t : L.nb.old_tris) normals.push_back(cross(L.pos[t[1]] - L.pos[t[0]], L.pos[t[2]] - L.pos[t[0]]));
  auto frame = find_projection(normals, L.pos[0], s.unit_normals);
  if (!frame) return Reject::NoFoldFreeDirection;
  L.frame = *frame;
  used_lp = frame->margin < kGoodProjectionMargin;
  return Reject::None;
}

// Lemma A.4 for the (positively oriented) fans of a and b: closed fans wind once around their
// vertex, open ones (at a border) sweep certainly less than 2π.
bool fans_once(const Local& L) {
  auto once = [&](const std::vector<int>& fan, int center, bool border) {
    return border ? open_fan_ok(fan_angle_sum(L.nb.old_tris, fan, center, L.q.data()))
                  : fan_winding(L.nb.old_tris, fan, center, L.q.data()) == 1;
  };
  return once(L.nb.fan_a, 0, L.a_border) && once(L.nb.fan_b, 1, L.b_border);
}

// Projects the neighbourhood with the frame's origin at `origin_local` (a pinned g then sits at
// exactly (0, 0) and lifts back to exactly its vertex) and checks the old projection (§4.1, §4.3).
Reject project_old(Local& L, int origin_local) {
  L.frame.origin = L.pos[origin_local];
  const int nv = 2 + L.nb.ring_size();
  L.q.resize(nv);
  double extent2 = 0;  // sqrt is monotone and correctly rounded: one root of the largest square
  for (int i = 0; i < nv; ++i) {
    L.q[i] = project(L.frame, L.pos[i]);
    const Vec3 r = L.pos[i] - L.frame.origin;
    extent2 = std::max(extent2, dot(r, r));
  }
  L.extent = std::sqrt(extent2);
  L.slack = kRelativeSlack * L.extent + kAbsoluteSlack * L.maxabs;
  // Lemma A.3 decided exactly on the projected points: every old triangle positively oriented.
  if (!all_positive(L.nb.old_tris, L.q.data())) return Reject::FoldedProjection;
  // Lemma A.4: the fans of a and b cover their angle space once (open fans at a border).
  if (!fans_once(L)) return Reject::NotOneToOne;
  return Reject::None;
}

// True if an old triangle at local vertex v is a needle in the planar map (or flat): its
// barycentric coordinates would amplify rounding past the slack.
bool needle_at(const Local& L, int v) {
  for (const auto& t : L.nb.old_tris)
    if ((t[0] == v || t[1] == v || t[2] == v) &&
        smallest_angle_sine(L.q[t[0]], L.q[t[1]], L.q[t[2]]) < kMinProjectedSine)
      return true;
  return false;
}

// §5.4 for a border edge: old vertex `moved` slides onto g's new border edge at its arc-length
// position along the old chain. The old mesh with that vertex moved must still be a valid
// (positively oriented, non-overlapping) triangulation: it is the planar map of the collapse.
// At an ear (the moved vertex's one triangle has both of its border edges) the slide flattens
// that triangle onto the new edge: the rounded slid position may still pass the orientation
// test, so a needle or flat triangle at the moved vertex is refused too (the other end's plan,
// which keeps the ear's corner, remains).
bool slide_along_border(Local& L, const BorderPlan& plan) {
  const int m = L.nb.ring_size();
  // keep a: chain a → b → ring[0] becomes a → ring[0]; keep b: ring[m−1] → a → b becomes
  // ring[m−1] → b.
  const int from = plan.fixed == 0 ? 0 : 2 + m - 1;
  const int to = plan.fixed == 0 ? 2 : 1;
  const int mid = plan.moved;
  const double l0 = length(L.pos[mid] - L.pos[from]), l1 = length(L.pos[to] - L.pos[mid]);
  if (!(l0 + l1 > 0)) return false;
  const double s = l0 / (l0 + l1);
  L.q[mid] = L.q[from] + s * (L.q[to] - L.q[from]);
  if (!all_positive(L.nb.old_tris, L.q.data()) || needle_at(L, mid)) return false;
  return fans_once(L);
}

// x rounded to 44 significant bits, so that m·x is exact for any integer m < 2^8.
double to_44_bits(double x) {
  if (x == 0) return 0;
  int e;
  std::frexp(x, &e);
  const double unit = std::ldexp(1.0, e - 44);
  return std::nearbyint(x / unit) * unit;
}

// §6, a seam edge: the old seam polyline fixed → moved → to must become the new seam edge
// g → to *exactly*, so that each side's old and new regions coincide (mapping/texture.h) and no
// sliver of one side maps onto the other. g is at (0, 0) exactly (the frame's origin); `to`'s
// planar image is rounded to 44 bits (any valid planar image defines a valid mapping: the checks
// below are exact on the stored values), and the moved vertex goes to (m/256)·q_to, m the
// arc-length fraction in 256ths — exact, hence exactly on the segment.
bool slide_along_seam(Local& L, const BorderPlan& plan) {
  const Vec2 g = L.q[plan.fixed];
  if (!(g.x == 0 && g.y == 0)) return false;
  Vec2& to = L.q[plan.to];
  to = {to_44_bits(to.x), to_44_bits(to.y)};
  // Keep clear of subnormals, where the products below would round.
  for (double x : {to.x, to.y})
    if (x != 0 && std::fabs(x) < 1e-280) return false;
  const double l0 = length(L.pos[plan.moved] - L.pos[plan.fixed]), l1 = length(L.pos[plan.to] - L.pos[plan.moved]);
  if (!(l0 + l1 > 0)) return false;
  const double m = std::clamp(std::nearbyint(256 * l0 / (l0 + l1)), 1.0, 255.0);
  L.q[plan.moved] = {std::ldexp(m * to.x, -8), std::ldexp(m * to.y, -8)};
  if (!all_positive(L.nb.old_tris, L.q.data())) return false;
  return fans_once(L);
}

// §6: g's corner values and, with UVs, the new triangles' δ and texture bound.
bool carry_attributes(const Local& L, Vec2 p, const BorderPlan& plan, const std::vector<CellPoint>& points,
                      std::vector<int>& uv_slots, CollapseEvaluation& out) {
  const MeshView& m = *L.view;
  AttributeView av{m.conn, m.attributes, m.seams, m.uv_boxes};
  if (!new_corner_values(av, L.nb, L.sector, plan.fixed, L.q.data(), p, points, out.corner_values)) return false;
  out.texture_bound = 0;
  if (m.attributes->layout.uv < 0) return true;
  propagate_uv_boxes(av, L.nb, L.sector, L.q.data(), p, points, out.corner_values, uv_slots, out.new_uv_boxes);
  // New triangle j keeps slot new_tri_ids[j], of the same chart (sectors never cross a seam).
  for (size_t j = 0; j < out.new_boxes.size(); ++j)
    out.texture_bound =
        std::max(out.texture_bound,
                 farthest_corner(out.new_boxes[j]) + (*m.uv_stretch)[L.nb.new_tri_ids[j]].reach(out.new_uv_boxes[j]));
  return true;
}

// Overlay, height and boxes for one planar position; returns false on numerical doubt. The
// overlay is left in s.points.
bool evaluate_position(const Local& L, Vec2 p, const BorderPlan& plan, const CollapseOptions& options,
                       PositionScratch& s, CollapseEvaluation& out) {
  std::vector<CellPoint>& points = s.points;
  OverlayInput in{&L.nb,
                  &L.frame,
                  L.pos.data(),
                  L.q.data(),
                  p,
                  plan.fixed,
                  plan.moved,
                  -1,
                  options.exhaustive_crossings,
                  options.cost_only};
  if (plan.moved >= 0 && !plan.seam) in.moved_new_tri = plan.fixed == 0 ? 0 : L.nb.new_count() - 1;
  // A seam's moved vertex lies exactly on the new edge (g, to), between two new triangles.
  if (plan.seam) in.moved_new_tri = plan.to - 2 < L.nb.new_count() ? plan.to - 2 : plan.to - 3;
  if (!build_overlay(in, points)) return false;
  const Vec3 d = L.frame.d;
  double t = 0;  // a pinned g stays on its vertex: the frame's origin
  if (plan.fixed < 0) {
    t = minimise_incremental(points, d, s.envelope);
    if (!std::isfinite(t)) return false;
  }
  if (plan.fixed < 0 && options.height == HeightRule::MinBoxBound) {
    BoxConstraints& boxes = s.boxes;
    boxes.build(points, L.old_boxes, L.nb.new_count());
    // The point "g in an old triangle" has slope 1: D_g(t) = base + t·d, so g touches the old
    // surface at t = −base·d.
    double t_ground = t;
    for (const CellPoint& cp : points)
      if (cp.generated) t_ground = -dot(cp.base, d);
    t = minimise_box_bound(boxes, d, t, t_ground, L.slack);
  }
  std::vector<Box>& new_boxes = options.cost_only ? s.key_boxes : out.new_boxes;
  out.bound = propagate_boxes(points, d, t, L.old_boxes, L.nb.new_count(), L.slack, new_boxes);
  if (options.cost_only) return std::isfinite(out.bound);
  out.incremental = incremental_deviation(points, d, t);
  out.position = plan.fixed >= 0 ? L.pos[plan.fixed] : lift(L.frame, p, t);
  out.planar = p;
  if (L.view->attributes && !carry_attributes(L, p, plan, points, s.uv_slots, out)) return false;
  return std::isfinite(out.bound);
}

// Keeps `trial` in `best` if it is the first or has a smaller bound.
void keep_better(const CollapseEvaluation& trial, Candidate kind, const CollapseOptions& options,
                 const std::vector<CellPoint>& points, bool& any, CollapseEvaluation& best) {
  if (any && !(trial.bound < best.bound)) return;
  if (options.record_overlay) *options.record_overlay = points;
  best.position = trial.position;
  best.planar = trial.planar;
  best.incremental = trial.incremental;
  best.bound = trial.bound;
  best.new_boxes = trial.new_boxes;
  best.corner_values = trial.corner_values;
  best.new_uv_boxes = trial.new_uv_boxes;
  best.texture_bound = trial.texture_bound;
  best.candidate = kind;
  any = true;
}

// §5.4 and §6: g pinned on one end (and, for a constraint edge, the other end sliding along it).
void evaluate_border(Local& L, const std::vector<BorderPlan>& plans, const CollapseOptions& options, PositionScratch& s,
                     CollapseEvaluation& result, bool& any) {
  CollapseEvaluation trial;
  for (const BorderPlan& plan : plans) {
    if (project_old(L, plan.fixed) != Reject::None) continue;
    if (plan.moved >= 0 && !(plan.seam ? slide_along_seam(L, plan) : slide_along_border(L, plan))) continue;
    const Vec2 p = L.q[plan.fixed];
    if (!new_fan_valid(p, L.q.data() + 2, L.nb.ring_size(), L.nb.closed)) continue;
    if (!evaluate_position(L, p, plan, options, s, trial)) continue;
    const bool better = !any || trial.bound < result.bound;
    keep_better(trial, plan.fixed == 0 ? Candidate::KeepA : Candidate::KeepB, options, s.points, any, result);
    if (better) {
      result.direction = L.frame.d;
      result.origin = L.frame.origin;
      result.moved = plan.moved;
      if (plan.moved >= 0) result.moved_to = L.q[plan.moved];
    }
  }
}

}  // namespace

namespace {

bool on_seam(const MeshView& m, uint32_t v) { return m.seams && m.seams->on_seam(v); }
bool constrained(const MeshView& m, uint32_t v) { return m.conn->is_border_vertex(v) || on_seam(m, v); }
bool pinned(const MeshView& m, uint32_t v) { return m.seams && m.seams->pinned[v]; }

// The ways to collapse h (§5.4, §6); empty when the constraints forbid it.
std::vector<BorderPlan> constraint_plans(const MeshView& m, const Local& L, uint32_t h) {
  const Connectivity& c = *m.conn;
  const uint32_t a = c.origin(h), b = c.target(h);
  std::vector<BorderPlan> plans;
  if (c.is_border_edge(h)) {
    for (BorderPlan p : {BorderPlan{0, 1}, BorderPlan{1, 0}})
      if (!pinned(m, L.nb.global(p.moved))) plans.push_back(p);
  } else if (m.seams && m.seams->seam[h]) {
    for (BorderPlan p : {BorderPlan{0, 1}, BorderPlan{1, 0}}) {
      const uint32_t kept = L.nb.global(p.fixed), moved = L.nb.global(p.moved);
      if (pinned(m, moved)) continue;
      const uint32_t to = other_seam_neighbor(c, *m.seams, moved, kept);
      const auto it = std::find(L.nb.ring.begin(), L.nb.ring.end(), to);
      if (it == L.nb.ring.end()) continue;
      p.to = 2 + static_cast<int>(it - L.nb.ring.begin());
      p.seam = true;
      plans.push_back(p);
    }
  } else if (constrained(m, a) && !constrained(m, b)) {
    plans.push_back({0, -1});
  } else if (constrained(m, b) && !constrained(m, a)) {
    plans.push_back({1, -1});  // only a border edge's end can be b here (h was oriented)
  }
  return plans;
}

}  // namespace

CollapseEvaluation evaluate_collapse(const MeshView& mesh, uint32_t h, const CollapseOptions& options,
                                     EvalScratch& scratch) {
  CollapseEvaluation result;
  const Connectivity& c = *mesh.conn;
  // An edge off the constraints with one end on a border or seam collapses onto that end; orient
  // h so that the constrained end is a (the kept vertex of collapse_edge).
  if (!c.is_border_edge(h) && !(mesh.seams && mesh.seams->seam[h]) && !constrained(mesh, c.origin(h)) &&
      constrained(mesh, c.target(h)))
    h = c.twin[h];
  result.collapse_he = h;
  Local L(scratch.local);
  L.pos.clear();
  L.q.clear();
  L.old_boxes.clear();
  result.reason = prepare(mesh, h, scratch.prepare, L, result.used_lp_direction);
  if (!result.ok()) return result;
  if (mesh.attributes)
    old_sectors({mesh.conn, mesh.attributes, mesh.seams, mesh.uv_boxes}, L.nb, scratch.sectors, L.sector);
  bool any = false;
  if (constrained(mesh, L.nb.a) || constrained(mesh, L.nb.b)) {
    const std::vector<BorderPlan> plans = constraint_plans(mesh, L, h);
    // Two constrained ends joined off the constraints: a pure border pair is refused by the link
    // condition already; with a seam it would join two polylines (or cut one short).
    if (plans.empty() && !c.is_border_edge(h) && !(mesh.seams && mesh.seams->seam[h])) {
      result.reason = Reject::SeamTopology;
      return result;
    }
    evaluate_border(L, plans, options, scratch.position, result, any);
    if (!any)
      result.reason = Reject::EmptyKernel;
    else if (!options.cost_only)
      result.new_tri_ids = L.nb.new_tri_ids;
    return result;
  }
  if ((result.reason = project_old(L, 0)) != Reject::None) return result;
  Vec2 hint;
  const bool use_hint = options.quadric_hint && quadric_hint(L, hint);
  std::vector<PlacementCandidate>& candidates = scratch.candidates;
  const Vec2* ring_q = L.q.data() + 2;
  place_in_kernel(L.q[0], L.q[1], ring_q, L.nb.ring_size(), use_hint, hint, options.try_all_candidates, candidates);
  if (candidates.empty()) {
    result.reason = Reject::EmptyKernel;
    return result;
  }
  CollapseEvaluation trial;
  for (const PlacementCandidate& cand : candidates) {
    if (!evaluate_position(L, cand.p, BorderPlan{}, options, scratch.position, trial)) continue;
    keep_better(trial, cand.kind, options, scratch.position.points, any, result);
  }
  if (!any) {
    result.reason = Reject::Uncertain;
    return result;
  }
  if (!options.cost_only) result.new_tri_ids = L.nb.new_tri_ids;
  result.direction = L.frame.d;
  result.origin = L.frame.origin;
  return result;
}

}  // namespace boundlod::detail
