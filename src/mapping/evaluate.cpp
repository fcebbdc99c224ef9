#include "mapping/evaluate.h"

#include <cmath>

#include "mapping/deviation.h"
#include "mapping/neighborhood.h"
#include "mapping/one_to_one.h"
#include "mapping/overlay.h"
#include "mapping/projection.h"
#include "mapping/tolerances.h"

namespace boundlod {

const char* reject_name(Reject r) {
  switch (r) {
    case Reject::None: return "collapsible";
    case Reject::LinkCondition: return "link condition";
    case Reject::Locked: return "locked vertex";
    case Reject::BorderNotHandled: return "border case not handled";
    case Reject::TooLarge: return "neighbourhood too large";
    case Reject::NoFoldFreeDirection: return "no fold-free direction";
    case Reject::FoldedProjection: return "folded projection";
    case Reject::NotOneToOne: return "not one-to-one";
    case Reject::EmptyKernel: return "empty kernel";
    case Reject::Uncertain: return "uncertain numerics";
  }
  return "?";
}

namespace {

// The local state of one evaluation, by local vertex number (0 = a, 1 = b, 2 + i = ring[i]).
struct Local {
  EdgeNeighborhood nb;
  std::vector<Vec3> pos;
  std::vector<Vec2> q;
  std::vector<Box> old_boxes;
  ProjectionFrame frame;
  double slack = 0, extent = 0;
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
              M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0])) / det;
  }
  if (length(x) > 4 * L.extent) return false;  // far outside the neighbourhood: not useful
  out = project(L.frame, L.frame.origin + x);
  return true;
}

Reject prepare(const MeshView& mesh, uint32_t h, Local& L, bool& used_lp) {
  const Connectivity& c = *mesh.conn;
  if (mesh.locked && ((*mesh.locked)[c.origin(h)] || (*mesh.locked)[c.target(h)])) return Reject::Locked;
  if (!link_condition(c, h)) return Reject::LinkCondition;
  if (c.is_border_edge(h) || c.is_border_vertex(c.origin(h)) || c.is_border_vertex(c.target(h)))
    return Reject::BorderNotHandled;
  if (!gather_interior_neighborhood(c, h, L.nb)) return Reject::LinkCondition;
  if (static_cast<int>(L.nb.old_tris.size()) > kMaxNeighborhoodTriangles) return Reject::TooLarge;
  const int nv = 2 + L.nb.ring_size();
  L.pos.resize(nv);
  double maxabs = 0;
  for (int i = 0; i < nv; ++i) {
    L.pos[i] = (*mesh.positions)[L.nb.global(i)];
    maxabs = std::max({maxabs, std::fabs(L.pos[i].x), std::fabs(L.pos[i].y), std::fabs(L.pos[i].z)});
  }
  thread_local std::vector<Vec3> normals;
  normals.clear();
  for (const auto& t : L.nb.old_tris) normals.push_back(cross(L.pos[t[1]] - L.pos[t[0]], L.pos[t[2]] - L.pos[t[0]]));
  auto frame = find_projection(normals, L.pos[0]);
  if (!frame) return Reject::NoFoldFreeDirection;
  L.frame = *frame;
  used_lp = frame->margin < kGoodProjectionMargin;
  L.q.resize(nv);
  L.extent = 0;
  for (int i = 0; i < nv; ++i) {
    L.q[i] = project(L.frame, L.pos[i]);
    L.extent = std::max(L.extent, length(L.pos[i] - L.frame.origin));
  }
  L.slack = kRelativeSlack * L.extent + kAbsoluteSlack * maxabs;
  // Lemma A.3 decided exactly on the projected points: every old triangle positively oriented.
  if (!all_positive(L.nb.old_tris, L.q.data())) return Reject::FoldedProjection;
  // Lemma A.4: fans of a and b cover the angle space once.
  if (!covers_once(fan_angle_sum(L.nb.old_tris, L.nb.fan_a, 0, L.q.data())) ||
      !covers_once(fan_angle_sum(L.nb.old_tris, L.nb.fan_b, 1, L.q.data())))
    return Reject::NotOneToOne;
  for (uint32_t t : L.nb.old_tri_ids) L.old_boxes.push_back((*mesh.boxes)[t]);
  return Reject::None;
}

// Overlay, height and boxes for one planar position; returns false on numerical doubt.
bool evaluate_position(const Local& L, Vec2 p, const CollapseOptions& options, CollapseEvaluation& out,
                       std::vector<CellPoint>& points) {
  OverlayInput in{&L.nb, &L.frame, L.pos.data(), L.q.data(), p};
  if (!build_overlay(in, points)) return false;
  const Vec3 d = L.frame.d;
  double t = minimise_incremental(points, d);
  if (!std::isfinite(t)) return false;
  thread_local BoxConstraints boxes;
  boxes.build(points, L.old_boxes, L.nb.ring_size());
  if (options.height == HeightRule::MinBoxBound) {
    // The point of type "g in an old triangle" has slope 1: D_g(t) = base + t·d, so g touches the
    // old surface at t = −base·d.
    double t_ground = t;
    for (const CellPoint& cp : points)
      if (cp.generated) t_ground = -dot(cp.base, d);
    t = minimise_box_bound(boxes, d, t, t_ground, L.slack);
  }
  out.bound = boxes.boxes_at(d, t, L.slack, out.new_boxes);
  out.incremental = incremental_deviation(points, d, t);
  out.position = lift(L.frame, p, t);
  out.planar = p;
  return std::isfinite(out.bound);
}

}  // namespace

CollapseEvaluation evaluate_collapse(const MeshView& mesh, uint32_t h, const CollapseOptions& options) {
  CollapseEvaluation result;
  // Scratch reused across evaluations on this thread (evaluation is the hot path: §7.1).
  thread_local Local L;
  L.pos.clear();
  L.q.clear();
  L.old_boxes.clear();
  result.reason = prepare(mesh, h, L, result.used_lp_direction);
  if (!result.ok()) return result;
  Vec2 hint;
  const bool use_hint = options.quadric_hint && quadric_hint(L, hint);
  thread_local std::vector<PlacementCandidate> candidates;
  const Vec2* ring_q = L.q.data() + 2;
  place_in_kernel(L.q[0], L.q[1], ring_q, L.nb.ring_size(), use_hint, hint, options.try_all_candidates, candidates);
  if (candidates.empty()) {
    result.reason = Reject::EmptyKernel;
    return result;
  }
  bool any = false;
  CollapseEvaluation trial;
  thread_local std::vector<CellPoint> points;
  for (const PlacementCandidate& cand : candidates) {
    if (!evaluate_position(L, cand.p, options, trial, points)) continue;
    if (!any || trial.bound < result.bound) {
      if (options.record_overlay) *options.record_overlay = points;
      result.position = trial.position;
      result.planar = trial.planar;
      result.incremental = trial.incremental;
      result.bound = trial.bound;
      result.new_boxes = trial.new_boxes;
      result.candidate = cand.kind;
      any = true;
    }
  }
  if (!any) {
    result.reason = Reject::Uncertain;
    return result;
  }
  result.new_tri_ids = L.nb.new_tri_ids;
  result.direction = L.frame.d;
  return result;
}

}  // namespace boundlod
