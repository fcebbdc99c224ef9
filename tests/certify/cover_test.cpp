// The cover bound (src/certify/cover.h) against a brute force: a piece P over a generated sheet,
// P sampled on a fine barycentric grid, each sample's exact distance to every triangle of the
// sheet by a linear scan (the referee's closest point). The samples' maximum is ≤ the true
// max over P of d(x, sheet), so a bound below it is wrong. The sheets are made to tempt a wrong
// cover: holes under P, a second layer, folds, fins, duplicated faces, split vertices, rotations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "brute_max.h"
#include "certify/cover.h"
#include "certify/point_triangle.h"
#include "certify/triangle_tree.h"
#include "geom/test_rng.h"
#include "measure/closest_point.h"

namespace boundlod {
namespace {

using geom::test::Rng;

constexpr int kGrid = 20;  // samples per edge of P

double brute_max(const certify::Corners& p, const Mesh& to) { return test::brute_max(p, to, kGrid); }

enum class Sheet { Smooth, Hole, TwoLayers, Fold, Fin, Duplicates, SplitVertices, Count };

// An n × n height field over [0, 1]², bent or broken according to `kind`.
Mesh make_sheet(Rng& rng, Sheet kind, int n, double amplitude) {
  Mesh m;
  const double fx = rng.uniform(0.5, 3), fy = rng.uniform(0.5, 3), jitter = rng.uniform(0, 0.3) / n;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = double(i) / n + (i > 0 && i < n ? rng.uniform(-jitter, jitter) : 0);
      const double y = double(j) / n + (j > 0 && j < n ? rng.uniform(-jitter, jitter) : 0);
      m.positions.push_back({x, y, amplitude * std::sin(fx * x * 6.28) * std::cos(fy * y * 6.28)});
    }
  auto id = [n](int i, int j) { return static_cast<uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (kind == Sheet::Hole && std::abs(i - n / 2) <= 1 && std::abs(j - n / 2) <= 1) continue;
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  const size_t base_count = m.triangles.size();
  if (kind == Sheet::TwoLayers || kind == Sheet::Fold) {
    // A second copy below (a thin plate), or above and only over half (a fold's upper layer).
    const double dz = kind == Sheet::TwoLayers ? -rng.uniform(0.005, 0.05) : rng.uniform(0.01, 0.05);
    const uint32_t shift = static_cast<uint32_t>(m.positions.size());
    for (size_t v = 0; v < shift; ++v) m.positions.push_back(m.positions[v] + Vec3{0, 0, dz});
    for (size_t t = 0; t < base_count; ++t) {
      const Tri& tri = m.triangles[t];
      if (kind == Sheet::Fold && m.positions[tri[0]].x > 0.5) continue;
      m.triangles.push_back({tri[0] + shift, tri[2] + shift, tri[1] + shift});
    }
  }
  if (kind == Sheet::Fin) {
    // Vertical fins standing on interior edges: edges with three faces.
    for (int k = 0; k < 4; ++k) {
      const Tri& t = m.triangles[static_cast<size_t>(rng.integer(0, static_cast<int>(base_count) - 1))];
      const uint32_t top = static_cast<uint32_t>(m.positions.size());
      m.positions.push_back(m.positions[t[0]] + Vec3{0, 0, rng.uniform(0.01, 0.1)});
      m.triangles.push_back({t[0], t[1], top});
    }
  }
  if (kind == Sheet::Duplicates)
    for (int k = 0; k < 6; ++k)
      m.triangles.push_back(m.triangles[static_cast<size_t>(rng.integer(0, static_cast<int>(base_count) - 1))]);
  if (kind == Sheet::SplitVertices) {
    // Every triangle its own corners (a soup): the tree welds equal positions back.
    Mesh soup;
    for (const Tri& t : m.triangles) {
      const uint32_t b = static_cast<uint32_t>(soup.positions.size());
      for (uint32_t v : t) soup.positions.push_back(m.positions[v]);
      soup.triangles.push_back({b, b + 1, b + 2});
    }
    m = soup;
  }
  return m;
}

// A rotation about a random axis, applied to the sheet and the piece alike.
struct Rotation {
  Vec3 r0, r1, r2;
  Vec3 operator()(Vec3 p) const { return {dot(r0, p), dot(r1, p), dot(r2, p)}; }
};

Rotation random_rotation(Rng& rng) {
  const double a = rng.uniform(0, 6.28), b = rng.uniform(0, 6.28), c = rng.uniform(0, 6.28);
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b), cc = std::cos(c),
               sc = std::sin(c);
  return {{ca * cb, ca * sb * sc - sa * cc, ca * sb * cc + sa * sc},
          {sa * cb, sa * sb * sc + ca * cc, sa * sb * cc - ca * sc},
          {-sb, cb * sc, cb * cc}};
}

void rotate_both(Rng& rng, Mesh& sheet, certify::Corners& p) {
  const Rotation r = random_rotation(rng);
  for (Vec3& v : sheet.positions) v = r(v);
  for (Vec3& v : p) v = r(v);
}

double cover_of(const certify::Corners& p, const Mesh& sheet, double tau) {
  const certify::TriangleTree tree(sheet, certify::absolute_error(2.0));
  certify::CoverScratch scratch;
  return certify::cover_upper(p, tree, tau, scratch);
}

TEST(CoverBound, NeverBelowTheBruteForceOverTemptingSheets) {
  Rng rng(2024);
  int proofs = 0, cases = 0, smooth_cases = 0, smooth_proofs = 0;
  std::vector<int> proofs_by_kind(static_cast<size_t>(Sheet::Count), 0);
  for (int round = 0; round < 150; ++round)
    for (int k = 0; k < static_cast<int>(Sheet::Count); ++k) {
      const Sheet kind = static_cast<Sheet>(k);
      const int n = rng.integer(4, 10);
      const double amplitude = rng.uniform(0, 0.04);
      Mesh sheet = make_sheet(rng, kind, n, amplitude);
      // P over the middle of the sheet (near the hole, over the fold's edge), a little tilted.
      const double s = rng.uniform(0.05, 0.35), h = rng.uniform(-0.03, 0.03);
      certify::Corners p{};
      for (size_t c = 0; c < 3; ++c) {
        const double angle = rng.uniform(0, 6.28);
        p[c] = {0.5 + s * std::cos(angle), 0.5 + s * std::sin(angle), h + rng.uniform(-0.01, 0.01)};
      }
      if (round % 2) rotate_both(rng, sheet, p);
      const double truth = brute_max(p, sheet);
      const double tau = truth * rng.uniform(0.8, 3) + 1e-9;
      const double u = cover_of(p, sheet, tau);
      ++cases;
      if (kind == Sheet::Smooth) ++smooth_cases;
      if (!std::isfinite(u)) continue;
      EXPECT_GE(u, truth) << "round " << round << " kind " << k;
      EXPECT_LE(u, tau);
      ++proofs;
      ++proofs_by_kind[static_cast<size_t>(k)];
      if (kind == Sheet::Smooth) ++smooth_proofs;
    }
  EXPECT_EQ(cases, 150 * static_cast<int>(Sheet::Count));
  // It must prove something: most smooth sheets (a tau at least the truth's 0.8 fails some), and
  // some of every kind that can be covered. A hole under P is never covered (its rim is farther
  // than the sheet's heights... only where tau reaches the rim).
  EXPECT_GT(smooth_proofs, smooth_cases / 3);
  EXPECT_GT(proofs_by_kind[static_cast<size_t>(Sheet::SplitVertices)], 10);
  EXPECT_GT(proofs_by_kind[static_cast<size_t>(Sheet::Duplicates)], 10);
  EXPECT_GT(proofs, cases / 5);
}

// Small pieces over a coarse sheet with random kinks, tau just above the truth: the bound must
// come from the region's own corners (P's corners over a triangle, edges crossing P's edges),
// not from all the corners of the large triangles under P.
TEST(CoverBound, SmallPiecesOverKinkedSheetsAreBoundedByTheirRegions) {
  Rng rng(99);
  int proofs = 0;
  const int cases = 3000;
  for (int round = 0; round < cases; ++round) {
    const int n = rng.integer(2, 4);
    Mesh sheet;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) sheet.positions.push_back({double(i) / n, double(j) / n, rng.uniform(-0.3, 0.3)});
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const auto id = [n](int x, int y) { return static_cast<uint32_t>(y * (n + 1) + x); };
        sheet.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        sheet.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    const Vec3 centre{rng.uniform(0.2, 0.8), rng.uniform(0.2, 0.8), 0};
    const double size = rng.uniform(0.02, 0.4);
    certify::Corners p{};
    for (Vec3& v : p) {
      const double angle = rng.uniform(0, 6.28);
      v = centre + Vec3{size * std::cos(angle), size * std::sin(angle), rng.uniform(-0.05, 0.05)};
    }
    // Put P near the sheet: its height follows the sheet's at the centre, up to an offset.
    const Vec3 up{0, 0, 1};
    double base = 0;
    for (const Tri& t : sheet.triangles)
      base += measure::closest_point_on_triangle(centre + Vec3{0, 0, 1}, sheet.positions[t[0]], sheet.positions[t[1]],
                                                 sheet.positions[t[2]])
                  .z;
    base /= static_cast<double>(sheet.triangles.size());
    for (Vec3& v : p) v = v + (base + rng.uniform(-0.02, 0.02)) * up;
    if (round % 2) rotate_both(rng, sheet, p);
    const double truth = brute_max(p, sheet);
    const double u = cover_of(p, sheet, truth * rng.uniform(0.95, 1.5) + 1e-9);
    if (!std::isfinite(u)) continue;
    EXPECT_GE(u, truth) << "round " << round;
    ++proofs;
  }
  EXPECT_GT(proofs, cases / 10);
}

// A kinked sheet (flat, then rising past the diagonal x + y = 1) and P from high over the flat
// part down onto the rising one: the farthest point of P is its corner over the flat triangle,
// which its region bound must count (the crossings at the kink are nearer).
TEST(CoverBound, APieceCornerOverATriangleCounts) {
  Mesh sheet;
  sheet.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0.25}};
  sheet.triangles = {{0, 1, 2}, {1, 3, 2}};
  const certify::Corners p{Vec3{0.2, 0.2, 0.2}, Vec3{0.9, 0.5, 0.1}, Vec3{0.5, 0.9, 0.1}};
  const double truth = brute_max(p, sheet);
  EXPECT_NEAR(truth, 0.2, 1e-3);
  const certify::TriangleTree tree(sheet, certify::absolute_error(1.0));
  certify::CoverScratch scratch;
  for (double tau : {0.2005, 0.201, 0.205, 0.2075, 0.25, 0.5}) {
    const double u = certify::cover_upper(p, tree, tau, scratch);
    if (std::isfinite(u)) {
      EXPECT_GE(u, truth) << tau;
    }
  }
  EXPECT_TRUE(std::isfinite(certify::cover_upper(p, tree, 0.5, scratch)));
}

// Flat sheet, P parallel to it at height h: the bound is h to rounding.
TEST(CoverBound, ParallelPieceIsExactlyItsHeightAway) {
  Rng rng(7);
  Mesh sheet = make_sheet(rng, Sheet::Smooth, 6, 0);
  const certify::TriangleTree tree(sheet, certify::absolute_error(1.0));
  certify::CoverScratch scratch;
  const certify::Corners p{Vec3{0.3, 0.3, 0.125}, Vec3{0.7, 0.35, 0.125}, Vec3{0.5, 0.8, 0.125}};
  const double u = certify::cover_upper(p, tree, 0.2, scratch);
  EXPECT_GE(u, 0.125);
  EXPECT_LE(u, 0.125 * (1 + 1e-12));
  EXPECT_EQ(certify::cover_upper(p, tree, 0.12, scratch), HUGE_VAL);  // tau below the truth
}

// A hole under P: every gap from the sheet's corners is h, but the centre of P is farther from
// the sheet (the rim); the parity test must refuse whatever tau allows.
TEST(CoverBound, AHoleUnderThePieceIsNeverCovered) {
  Rng rng(8);
  const Mesh sheet = make_sheet(rng, Sheet::Hole, 10, 0);
  const certify::TriangleTree tree(sheet, certify::absolute_error(1.0));
  certify::CoverScratch scratch;
  const certify::Corners p{Vec3{0.2, 0.2, 0.01}, Vec3{0.8, 0.25, 0.01}, Vec3{0.5, 0.85, 0.01}};
  const double truth = brute_max(p, sheet);
  EXPECT_GT(truth, 0.05);
  for (double tau : {0.011, 0.02, 0.05, 1.0}) {
    const double u = certify::cover_upper(p, tree, tau, scratch);
    if (std::isfinite(u)) {
      EXPECT_GE(u, truth) << tau;
    }
  }
}

}  // namespace
}  // namespace boundlod
