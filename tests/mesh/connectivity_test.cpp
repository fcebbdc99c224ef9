#include "mesh/connectivity.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <string>

#include "boundlod/generate.h"

namespace boundlod {
using namespace detail;  // internals under test
namespace {

// V − E + F over the alive part of the mesh.
int euler_characteristic(const Connectivity& c) {
  std::set<uint32_t> verts;
  std::set<std::pair<uint32_t, uint32_t>> edges;
  int faces = 0;
  for (uint32_t t = 0; t < c.tri_alive.size(); ++t) {
    if (!c.tri_alive[t]) continue;
    ++faces;
    for (uint32_t h = 3 * t; h < 3 * t + 3; ++h) {
      verts.insert(c.origin(h));
      edges.insert(std::minmax(c.origin(h), c.target(h)));
    }
  }
  return static_cast<int>(verts.size()) - static_cast<int>(edges.size()) + faces;
}

int border_edge_count(const Connectivity& c) {
  int n = 0;
  for (uint32_t h = 0; h < c.twin.size(); ++h) n += c.tri_alive[tri_of(h)] && c.twin[h] == kNone;
  return n;
}

// Collapses random link-condition-passing edges until none is left, validating every step.
void collapse_until_stuck(const Mesh& m, uint64_t seed) {
  Connectivity c = build_connectivity(m.triangles, m.positions.size());
  ASSERT_EQ(validate_connectivity(c), "");
  const int chi = euler_characteristic(c);
  const bool has_border = border_edge_count(c) > 0;
  uint64_t state = seed;
  bool progress = true;
  LinkScratch scratch;
  while (progress) {
    progress = false;
    const auto nh = static_cast<uint32_t>(c.he_vertex.size());
    for (uint32_t i = 0; i < nh; ++i) {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      uint32_t h = static_cast<uint32_t>((state >> 33) % nh);
      if (!c.tri_alive[tri_of(h)] || !link_condition(c, h, scratch)) continue;
      collapse_edge(c, h);
      progress = true;
      ASSERT_EQ(validate_connectivity(c), "") << "after collapsing half-edge " << h;
      ASSERT_EQ(euler_characteristic(c), chi);
      ASSERT_EQ(border_edge_count(c) > 0, has_border);
    }
  }
  // Stuck means minimal: a tetrahedron for a sphere, a single triangle for a disc.
  if (chi == 2) {
    EXPECT_EQ(c.alive_triangles, 4u);
  }
  if (chi == 1) {
    EXPECT_EQ(c.alive_triangles, 1u);
  }
}

TEST(Connectivity, RandomCollapsesKeepTheSphereASphere) { collapse_until_stuck(make_sphere(10, 14), 1); }
TEST(Connectivity, RandomCollapsesKeepTheTorusATorus) { collapse_until_stuck(make_wrinkled_torus(12), 2); }
TEST(Connectivity, RandomCollapsesKeepTheDiscADisc) { collapse_until_stuck(make_grid(9), 3); }
TEST(Connectivity, RandomCollapsesOnTerrain) { collapse_until_stuck(make_terrain(12), 4); }

TEST(Connectivity, RejectsNonManifoldEdge) {
  Mesh fins = make_fins(3, 3);
  EXPECT_THROW(build_connectivity(fins.triangles, fins.positions.size()), std::invalid_argument);
}

// The construction by a map of directed edges, scanning the triangles in order: the first error
// it meets, or "" with every half-edge's twin.
std::string reference_scan(const std::vector<Tri>& tris, size_t vertices, std::vector<uint32_t>& twin) {
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> directed;
  for (size_t t = 0; t < tris.size(); ++t) {
    const Tri& tri = tris[t];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
      return "triangle " + std::to_string(t) + " repeats a vertex";
    for (int k = 0; k < 3; ++k) {
      if (tri[k] >= vertices) return "triangle " + std::to_string(t) + " index out of range";
      const uint32_t a = tri[k], b = tri[(k + 1) % 3];
      if (!directed.emplace(std::make_pair(a, b), static_cast<uint32_t>(3 * t + k)).second)
        return "edge " + std::to_string(a) + "-" + std::to_string(b) +
               " is non-manifold or inconsistently oriented (triangle " + std::to_string(t) + ")";
    }
  }
  twin.assign(3 * tris.size(), kNone);
  for (size_t h = 0; h < twin.size(); ++h) {
    const Tri& tri = tris[h / 3];
    auto it = directed.find({tri[(h % 3 + 1) % 3], tri[h % 3]});
    if (it != directed.end()) twin[h] = it->second;
  }
  return "";
}

// Torus meshes with random damage (turned, repeated, degenerate, out-of-range and re-pointed
// triangles): the same twins, or the same first error, as the reference scan.
TEST(Connectivity, BuildsWhatAMapOfDirectedEdgesBuildsAndFailsWhereItFails) {
  std::mt19937 rng(5);
  int built = 0, edge_errors = 0, other_errors = 0;
  for (int round = 0; round < 300; ++round) {
    const Mesh m = make_wrinkled_torus(4 + static_cast<int>(rng() % 5));
    std::vector<Tri> tris = m.triangles;
    const auto n = static_cast<uint32_t>(m.positions.size());
    const int damage = static_cast<int>(rng() % 4);
    for (int d = 0; d < damage; ++d) {
      Tri& t = tris[rng() % tris.size()];
      switch (rng() % 5) {
        case 0: std::swap(t[1], t[2]); break;
        case 1: tris.push_back(tris[rng() % tris.size()]); break;
        case 2: t[1] = t[0]; break;
        case 3: t[2] = n + rng() % 3; break;
        default: t[0] = static_cast<uint32_t>(rng() % n); break;
      }
    }
    std::vector<uint32_t> twin;
    const std::string expected = reference_scan(tris, n, twin);
    std::string got;
    Connectivity c;
    try {
      c = build_connectivity(tris, n);
    } catch (const std::invalid_argument& e) {
      got = e.what();
    }
    if (expected.empty() && got.rfind("vertex ", 0) == 0) {  // the fan check after the twins
      ++other_errors;
      continue;
    }
    ASSERT_EQ(got, expected) << "round " << round;
    if (expected.empty()) {
      ASSERT_EQ(c.twin, twin) << "round " << round;
      ++built;
    } else {
      edge_errors += expected.rfind("edge ", 0) == 0;
      other_errors += expected.rfind("edge ", 0) != 0;
    }
  }
  EXPECT_GT(built, 30);  // each kind of outcome happened
  EXPECT_GT(edge_errors, 30);
  EXPECT_GT(other_errors, 30);
}

TEST(Connectivity, RejectsNonManifoldVertex) {
  // Two triangles touching at vertex 0 only (a bowtie).
  std::vector<Tri> tris = {{0, 1, 2}, {0, 3, 4}};
  EXPECT_THROW(build_connectivity(tris, 5), std::invalid_argument);
}

TEST(Connectivity, LinkConditionRejectsTetrahedronEdge) {
  std::vector<Tri> tet = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
  Connectivity c = build_connectivity(tet, 4);
  LinkScratch scratch;
  for (uint32_t h = 0; h < 12; ++h) EXPECT_FALSE(link_condition(c, h, scratch));
}

TEST(Connectivity, LinkConditionRejectsInteriorEdgeBetweenBorderVertices) {
  // A strip of two triangles per side: the diagonal 0-2 joins two border vertices.
  std::vector<Tri> quad = {{0, 1, 2}, {0, 2, 3}};
  Connectivity c = build_connectivity(quad, 4);
  LinkScratch scratch;
  EXPECT_FALSE(link_condition(c, find_halfedge(c, 0, 2), scratch));
  EXPECT_TRUE(link_condition(c, find_halfedge(c, 0, 1), scratch));
}

TEST(Connectivity, LinkConditionRejectsIsolatedTriangle) {
  std::vector<Tri> one = {{0, 1, 2}};
  Connectivity c = build_connectivity(one, 3);
  LinkScratch scratch;
  for (uint32_t h = 0; h < 3; ++h) EXPECT_FALSE(link_condition(c, h, scratch));
}

TEST(Connectivity, ValenceCountsEdges) {
  Mesh grid = make_grid(2);  // 3×3 vertices; the centre (4) is interior
  Connectivity c = build_connectivity(grid.triangles, grid.positions.size());
  EXPECT_EQ(valence(c, 4), 6);
  EXPECT_TRUE(c.is_border_vertex(0));
  EXPECT_FALSE(c.is_border_vertex(4));
}

}  // namespace
}  // namespace boundlod
