// The referee on sampled regions, for inputs larger than memory (issue 24): the two-sided distance
// between INPUT (streamed, never loaded whole) and OUTPUT (loaded: it fits) measured inside K
// seeded boxes, with the project's referee (measure.h: sample_surface, distance_from_points),
// independent of the simplifier.
//
//   boundlod_bench_region INPUT OUTPUT BOUND [BOXES [TRIANGLES_PER_BOX [SEED]]]
//
// Each box is centred on a random input vertex and sized to hold about TRIANGLES_PER_BOX input
// triangles (default 8 boxes of 200,000). The input is streamed twice: once for the positions and
// the surface area (the box size), once keeping only the triangles that meet a box grown by BOUND
// (plus a margin). Then per box: input points in the box → output triangles meeting the grown box,
// output points in the box → input triangles meeting the grown box.
//
// Why restricting the other side to the grown box is exact for distances ≤ BOUND: a point p in
// the box whose true distance d to the other surface is ≤ BOUND has its nearest point q within
// BOUND of p, so q lies in the box grown by BOUND, and the triangle holding q meets the grown box
// and is kept. The restricted distance is then d itself. When d > BOUND, the restricted distance
// is a distance to a subset, so ≥ d > BOUND: a violation is never hidden, only reported as at
// least as large. So "measured ≤ BOUND" on the regions is exactly the referee's verdict there.
//
// Prints one line per box and a last line: the max over boxes of both one-sided distances, the
// bound, their ratio, seconds and peak RSS. Not a test; bench/chunk_huge.sh runs it.
#include <fmt/core.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "boundlod/io.h"
#include "boundlod/measure.h"
#include "io/stream_mesh.h"

namespace {

using boundlod::Mesh;
using boundlod::Tri;
using boundlod::Vec3;

struct Box {
  Vec3 lo, hi;
  bool contains(Vec3 p) const {
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
  }
  // The triangle's bounding box meets this one: a superset of the triangles that meet it, which
  // keeps the argument above (more of the other surface can only be nearer, never farther than true).
  bool meets(Vec3 a, Vec3 b, Vec3 c) const {
    return std::max({a.x, b.x, c.x}) >= lo.x && std::min({a.x, b.x, c.x}) <= hi.x &&
           std::max({a.y, b.y, c.y}) >= lo.y && std::min({a.y, b.y, c.y}) <= hi.y &&
           std::max({a.z, b.z, c.z}) >= lo.z && std::min({a.z, b.z, c.z}) <= hi.z;
  }
  Box grown(double d) const { return {lo - Vec3{d, d, d}, hi + Vec3{d, d, d}}; }
};

double area(Vec3 a, Vec3 b, Vec3 c) { return 0.5 * boundlod::length(boundlod::cross(b - a, c - a)); }

// Pass 1: the positions and the total area.
struct Survey : boundlod::detail::TriangleSink {
  std::vector<Vec3> positions;
  double area_sum = 0;
  uint64_t triangles_seen = 0;
  void vertices(std::vector<Vec3>&& p) override { positions = std::move(p); }
  void triangles(std::span<const Tri> block) override {
    for (const Tri& t : block) area_sum += area(positions[t[0]], positions[t[1]], positions[t[2]]);
    triangles_seen += block.size();
  }
};

// A mesh gathered triangle by triangle, its vertices shared by global id.
struct Gathered {
  Mesh mesh;
  std::unordered_map<uint32_t, uint32_t> local;
  void add(const Tri& t, const std::vector<Vec3>& positions) {
    Tri r;
    for (int k = 0; k < 3; ++k) {
      const auto [it, fresh] = local.emplace(t[k], static_cast<uint32_t>(mesh.positions.size()));
      if (fresh) mesh.positions.push_back(positions[t[k]]);
      r[k] = it->second;
    }
    mesh.triangles.push_back(r);
  }
};

// Pass 2: per box, the input triangles meeting its grown box.
struct Gather : boundlod::detail::TriangleSink {
  const std::vector<Box>& grown;
  std::vector<Vec3> positions;
  std::vector<Gathered> parts;
  explicit Gather(const std::vector<Box>& g) : grown(g), parts(g.size()) {}
  void vertices(std::vector<Vec3>&& p) override { positions = std::move(p); }
  void triangles(std::span<const Tri> block) override {
    for (const Tri& t : block)
      for (size_t b = 0; b < grown.size(); ++b)
        if (grown[b].meets(positions[t[0]], positions[t[1]], positions[t[2]])) parts[b].add(t, positions);
  }
};

Mesh triangles_meeting(const Mesh& m, const Box& box) {
  Gathered g;
  for (const Tri& t : m.triangles)
    if (box.meets(m.positions[t[0]], m.positions[t[1]], m.positions[t[2]])) g.add(t, m.positions);
  return g.mesh;
}

// The largest distance from the samples of `from` inside `box` to `to`; the count of those samples.
std::pair<double, size_t> one_side(const Mesh& from, const Box& box, const Mesh& to) {
  std::vector<Vec3> points = boundlod::sample_surface(from, {.samples = 0, .seed = 7});
  std::erase_if(points, [&](Vec3 p) { return !box.contains(p); });
  if (points.empty()) return {0.0, 0};
  if (to.triangles.empty()) return {HUGE_VAL, points.size()};
  return {boundlod::distance_from_points(points, to).max, points.size()};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4 || argc > 7) {
    std::fprintf(stderr, "usage: %s INPUT OUTPUT BOUND [BOXES [TRIANGLES_PER_BOX [SEED]]]\n", argv[0]);
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  const double bound = std::stod(argv[3]);
  const int boxes = argc > 4 ? std::stoi(argv[4]) : 8;
  const double per_box = argc > 5 ? std::stod(argv[5]) : 200'000;
  const uint64_t seed = argc > 6 ? std::stoull(argv[6]) : 1;
  Survey survey;
  boundlod::detail::stream_mesh(argv[1], survey);
  if (survey.positions.empty() || survey.triangles_seen == 0)
    return std::fprintf(stderr, "%s: no triangles\n", argv[1]), 1;
  // A box through a surface holds about (2h)² of its area: h from the mean area per triangle.
  const double half = 0.5 * std::sqrt(per_box * survey.area_sum / static_cast<double>(survey.triangles_seen));
  Vec3 lo = survey.positions[0], hi = lo;
  for (Vec3 p : survey.positions) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const double diagonal = boundlod::length(hi - lo);
  std::mt19937_64 random(seed);
  std::vector<Box> box, grown;
  // The margin: the float32 reading of both files and the referee's own rounding, far below BOUND.
  const double reach = bound * (1 + 1e-9) + 1e-9 * diagonal;
  for (int b = 0; b < boxes; ++b) {
    const Vec3 c = survey.positions[random() % survey.positions.size()];
    box.push_back({c - Vec3{half, half, half}, c + Vec3{half, half, half}});
    grown.push_back(box.back().grown(reach));
  }
  survey.positions = {};
  Gather gather(grown);
  boundlod::detail::stream_mesh(argv[1], gather);
  gather.positions = {};
  Mesh output;  // every part's triangles (the chunked path writes one)
  for (const auto& part : boundlod::read_scene(argv[2]).parts) {
    const auto base = static_cast<uint32_t>(output.positions.size());
    output.positions.insert(output.positions.end(), part.mesh.positions.begin(), part.mesh.positions.end());
    for (const Tri& t : part.mesh.triangles) output.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  double worst_in = 0, worst_out = 0;
  for (int b = 0; b < boxes; ++b) {
    const Mesh& in = gather.parts[b].mesh;
    const Mesh out = triangles_meeting(output, grown[b]);
    const auto [in_to_out, in_points] = one_side(in, box[b], out);
    const auto [out_to_in, out_points] = one_side(out, box[b], in);
    worst_in = std::max(worst_in, in_to_out), worst_out = std::max(worst_out, out_to_in);
    fmt::print("box {} input {} triangles ({} points) -> {:.6g}; output {} triangles ({} points) -> {:.6g}\n", b,
               in.triangles.size(), in_points, in_to_out, out.triangles.size(), out_points, out_to_in);
  }
  const double measured = std::max(worst_in, worst_out);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  fmt::print(
      "regions {} half_side {:.6g} input_to_output {:.6g} output_to_input {:.6g} measured {:.6g} bound {:.6g} "
      "ratio {:.3f} time {:.1f} s peak_rss {:.0f} MiB\n",
      boxes, half, worst_in, worst_out, measured, bound, measured / bound,
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), usage.ru_maxrss / 1024.0);
  return measured <= bound ? 0 : 3;
}
