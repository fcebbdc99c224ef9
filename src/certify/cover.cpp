#include "certify/cover.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "certify/plane.h"
#include "certify/round.h"

namespace boundlod::certify {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = std::numeric_limits<double>::epsilon();

size_t next(size_t i) { return i == 2 ? 0 : i + 1; }

// The piece projected along its own normal, with P's orientation along n known to be +1, and its
// edges made once (SideOf): a point is over P when it is on no edge's negative side.
struct Piece {
  const Corners& p;
  Vec3 n;
  double n_length = 0;
  std::array<SideOf, 3> edges;
  GapsTo over_p;  // gaps along n to P's plane
};

// The shadow of segment [a, b] misses P's: both ends strictly outside one edge of P, or P's
// corners strictly on one side of the segment's line (the separating axes of two convex sets).
bool segment_misses(const Piece& q, Vec3 a, Vec3 b) {
  for (const SideOf& e : q.edges)
    if (e(a) < 0 && e(b) < 0) return true;
  const SideOf line(a, b, q.n);
  const int s0 = line(q.p[0]);
  return s0 != 0 && line(q.p[1]) == s0 && line(q.p[2]) == s0;
}

// c's shadow is apart from P's as computed: all of c's corners outside one edge of P. Unproven
// on purpose, like every choice of S: a c left out wrongly only makes the parity test fail.
bool apart_by_p(const Piece& q, const Corners& w) {
  for (const SideOf& e : q.edges)
    if (e.raw(w[0]) < 0 && e.raw(w[1]) < 0 && e.raw(w[2]) < 0) return true;
  return false;
}

// The same by an edge of c, as computed (unproven, like apart_by_p).
bool apart_by_c_raw(const Piece& q, const Corners& w) {
  for (size_t j = 0; j < 3; ++j) {
    const Vec3 m = cross(q.n, w[next(j)] - w[j]);
    const double sigma = dot(w[next(next(j))] - w[j], m);  // c's orientation along n
    if (sigma == 0) return false;
    if (sigma * dot(q.p[0] - w[j], m) < 0 && sigma * dot(q.p[1] - w[j], m) < 0 && sigma * dot(q.p[2] - w[j], m) < 0)
      return true;
  }
  return false;
}

// The same by an edge of c: all of P's corners strictly on the far side of it.
bool apart_by_c(const Piece& q, const Corners& w) {
  const SideOf first(w[0], w[1], q.n);
  const int sigma = first(w[2]);
  if (sigma == 0) return false;  // c's shadow may be degenerate
  for (size_t j = 0; j < 3; ++j) {
    const SideOf e = j == 0 ? first : SideOf(w[j], w[next(j)], q.n);
    if (e(q.p[0]) == -sigma && e(q.p[1]) == -sigma && e(q.p[2]) == -sigma) return true;
  }
  return false;
}

// The largest gap between P and c over the part of P's shadow that c covers. There the gap is
// |height of c's point over P's plane| (affine over c: at most its largest at c's corners) and
// |height of P's point over c's plane| (affine over P: at most its largest at P's corners).
// `enough`: a value at or below which the caller gains nothing from a smaller one (then P's
// corners are not evaluated).
double gap_bound(const Piece& q, const Corners& w, const GapsTo& over_c, double enough) {
  double c_all = 0, p_all = 0;
  for (size_t k = 0; k < 3; ++k) c_all = std::max(c_all, q.over_p.gap(w[k]));
  if (c_all <= enough) return c_all;
  for (size_t k = 0; k < 3; ++k) p_all = std::max(p_all, over_c.gap(q.p[k]));
  return std::min(c_all, p_all);
}

// The same region's largest gap, from its corners one by one (slower; used when gap_bound is
// above tau): c's corners over P, the points where c's edges cross the lines of P's edges (the
// gap is affine along an edge of c: at a crossing it is the interpolation of its ends' gaps, with
// the crossing's parameter known to an interval from the sides' values), and P's corners over c.
// All gaps here in units of |n| (signed_gap).
double region_gap(const Piece& q, const Corners& w, const GapsTo& over_c) {
  std::array<SignedGap, 3> g{}, h{};  // c's corners over P's plane, P's corners over c's
  for (size_t k = 0; k < 3; ++k) g[k] = q.over_p.signed_gap(w[k]), h[k] = over_c.signed_gap(q.p[k]);
  auto size = [](const SignedGap& x) { return std::fabs(x.value) + x.error; };
  double side_value[3][3], side_error[3][3];
  int c_side[3][3], p_side[3][3];  // c_side[i][k]: c's corner k to P's edge i; p_side[j][i]: P's corner i to c's edge j
  for (size_t i = 0; i < 3; ++i)
    for (size_t k = 0; k < 3; ++k) {
      side_value[i][k] = q.edges[i].value(w[k], side_error[i][k]);
      const double v = side_value[i][k], e = side_error[i][k];
      c_side[i][k] = v > e ? 1 : v < -e ? -1 : 0;
    }
  const std::array<SideOf, 3> c_edges{SideOf(w[0], w[1], q.n), SideOf(w[1], w[2], q.n), SideOf(w[2], w[0], q.n)};
  const int sigma = c_edges[0](w[2]);  // 0: c's shadow may be degenerate, nothing is outside it
  for (size_t j = 0; j < 3; ++j)
    for (size_t i = 0; i < 3; ++i) p_side[j][i] = sigma == 0 ? 0 : sigma * c_edges[j](q.p[i]);
  auto apart = [](int x, int y) { return x == y && x != 0; };
  double best = 0;
  for (size_t k = 0; k < 3; ++k)  // c's corners over P
    if (c_side[0][k] >= 0 && c_side[1][k] >= 0 && c_side[2][k] >= 0) best = std::max(best, size(g[k]));
  for (size_t i = 0; i < 3; ++i)  // P's corners over c
    if (p_side[0][i] >= 0 && p_side[1][i] >= 0 && p_side[2][i] >= 0) best = std::max(best, size(h[i]));
  for (size_t a = 0; a < 3; ++a) {  // c's edge a → a + 1 crossing P's edge i → i + 1
    const size_t b = next(a);
    for (size_t i = 0; i < 3; ++i) {
      if (apart(c_side[i][a], c_side[i][b]) || apart(p_side[a][i], p_side[a][next(i)])) continue;
      if (c_side[i][a] == 0 || c_side[i][b] == 0) {
        best = std::max({best, size(g[a]), size(g[b])});  // anywhere on c's edge
        continue;
      }
      // t = A / (A + B), A and B the distances of the ends to the line (as side values).
      const double va = std::fabs(side_value[i][a]), vb = std::fabs(side_value[i][b]);
      const double ea = side_error[i][a], eb = side_error[i][b];
      const double t_lo = (va - ea) / ((va - ea) + (vb + eb)) * (1 - 4 * kEps);
      const double t_hi = std::min(1.0, (va + ea) / ((va + ea) + (vb - eb)) * (1 + 4 * kEps));
      const double slack =
          std::max(g[a].error, g[b].error) + 4 * kEps * (std::fabs(g[a].value) + std::fabs(g[b].value));
      for (double t : {t_lo, t_hi})
        best = std::max(best, std::fabs(g[a].value + t * (g[b].value - g[a].value)) + slack);
    }
  }
  return up(best * q.n_length * (1 + 4 * kEps));
}

// Every edge bounding an odd number of the kept triangles has a shadow apart from P's.
bool boundary_misses(const Piece& q, const TriangleTree& to, CoverScratch& s) {
  s.edges.clear();
  for (uint32_t c : s.kept) {
    const auto& ids = to.corner_ids(c);
    for (uint32_t j = 0; j < 3; ++j) {
      const uint32_t a = ids[j], b = ids[next(j)];
      s.edges.push_back({.key = (uint64_t{std::min(a, b)} << 32) | std::max(a, b), .slot = 3 * c + j});
    }
  }
  std::sort(s.edges.begin(), s.edges.end(),
            [](const CoverScratch::Edge& x, const CoverScratch::Edge& y) { return x.key < y.key; });
  for (size_t i = 0; i < s.edges.size();) {
    size_t j = i;
    while (j < s.edges.size() && s.edges[j].key == s.edges[i].key) ++j;
    if ((j - i) % 2 == 1) {
      const Corners& w = to.corners(s.edges[i].slot / 3);
      const uint32_t side = s.edges[i].slot % 3;
      if (!segment_misses(q, w[side], w[next(side)])) return false;
    }
    i = j;
  }
  return true;
}

// The number of kept triangles whose shadow holds P's centroid strictly is odd (false too when
// some shadow's border may pass through it). Only those meeting P's shadow can hold it.
bool odd_over_centroid(const Piece& q, const TriangleTree& to, const std::vector<uint32_t>& meeting) {
  const Vec3 t = (1.0 / 3) * (q.p[0] + q.p[1] + q.p[2]);
  for (const SideOf& e : q.edges)
    if (e(t) != 1) return false;
  size_t count = 0;
  for (uint32_t c : meeting) {
    const Corners& w = to.corners(c);
    int pos = 0, neg = 0, zero = 0;
    for (size_t j = 0; j < 3 && !(pos > 0 && neg > 0); ++j) {
      const int o = orient_along(w[j], w[next(j)], t, q.n);
      (o > 0 ? pos : o < 0 ? neg : zero) += 1;
    }
    if (pos > 0 && neg > 0) continue;  // certainly outside
    if (zero > 0) return false;        // on a border, or not known
    ++count;
  }
  return count % 2 == 1;
}

// Cheap and unproven on purpose: it only leaves triangles out of S, which is always sound. True
// when c lies wholly on one side of P's plane, farther than tau from it.
bool beyond_plane(const Piece& q, const Corners& w, double tau) {
  const double scale = tau * q.n_length * (1 + 1e-9);
  const double h0 = dot(w[0] - q.p[0], q.n), h1 = dot(w[1] - q.p[0], q.n), h2 = dot(w[2] - q.p[0], q.n);
  return (h0 > scale && h1 > scale && h2 > scale) || (h0 < -scale && h1 < -scale && h2 < -scale);
}

}  // namespace

double cover_upper(const Corners& piece, const TriangleTree& to, double tau, CoverScratch& s) {
  const Plane plane = plane_of(piece);
  const Vec3 n = plane.normal;
  const double n_length = length_up(n);
  const Piece q{.p = piece,
                .n = n,
                .n_length = n_length,
                .edges = {SideOf(piece[0], piece[1], n), SideOf(piece[1], piece[2], n), SideOf(piece[2], piece[0], n)},
                .over_p = GapsTo(plane, n, n_length)};
  if (q.edges[0](piece[2]) != 1) return kInf;
  // The triangles with points over P within tau along n: in the box of P moved by ±tau·n̂. Any
  // subset of `to` gives a sound bound; a neighbour left out shares only edges whose shadows miss
  // P's (they would be over P within tau otherwise).
  Vec3 lo = piece[0], hi = piece[0];
  for (const Vec3& p : piece)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  for (int k = 0; k < 3; ++k) {
    const double margin = tau * (std::fabs(n[k]) / q.n_length + 1e-6);
    lo[k] -= margin, hi[k] += margin;
  }
  s.candidates.clear();
  s.kept.clear();
  s.meeting.clear();
  to.collect(lo, hi, s.candidates);
  double upper = 0;
  for (uint32_t c : s.candidates) {
    const Corners& w = to.corners(c);
    // Apart by an edge of P: left out, its edges (if they bound S) miss P by that same edge.
    // Apart by an edge of c is worth trying only for a c larger than P (smaller ones near P
    // are mostly over it): measured 7 % fewer instructions at 10 % of the bunny's triangles.
    if (beyond_plane(q, w, tau) || apart_by_p(q, w) || (to.plane(c).normal_length > q.n_length && apart_by_c_raw(q, w)))
      continue;
    const GapsTo over_c(to.plane(c), q.n, q.n_length);
    double g = gap_bound(q, w, over_c, upper);
    if (!(g <= tau)) g = std::min(g, region_gap(q, w, over_c));
    if (g <= tau) {
      upper = std::max(upper, g);
      s.meeting.push_back(c);  // it may meet P's shadow: counted, and tried at the centroid
    } else if (!apart_by_c(q, w)) {
      return kInf;  // a triangle of the sheet too far somewhere over P: no cover within tau
    }
    s.kept.push_back(c);
  }
  if (!boundary_misses(q, to, s) || !odd_over_centroid(q, to, s.meeting)) return kInf;
  return upper;
}

}  // namespace boundlod::certify
