#include "certify/memory.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace boundlod::certify {
namespace {

constexpr size_t kMaxGaveUp = 8;
constexpr size_t kMaxProven = size_t{1} << 20;  // entries (~100 MB at most); cleared beyond

TargetMemory::Key key_of(const Corners& t) {
  Corners c = t;
  std::sort(c.begin(), c.end(), [](const Vec3& x, const Vec3& y) {
    return x.x != y.x ? x.x < y.x : x.y != y.y ? x.y < y.y : x.z < y.z;
  });
  return {c[0].x, c[0].y, c[0].z, c[1].x, c[1].y, c[1].z, c[2].x, c[2].y, c[2].z};
}

Corners corners_of(const Mesh& m, const Tri& t) { return {m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]}; }

TargetMemory::Key key_of(const Mesh& m, const Tri& t) { return key_of(corners_of(m, t)); }

bool has_triangle(const TriangleTree& tree, const Corners& t, std::vector<uint32_t>& scratch) {
  Vec3 lo = t[0], hi = t[0];
  for (const Vec3& p : t)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  scratch.clear();
  tree.collect(lo, hi, scratch);
  const TargetMemory::Key key = key_of(t);
  return std::any_of(scratch.begin(), scratch.end(), [&](uint32_t c) { return key_of(tree.corners(c)) == key; });
}

}  // namespace

size_t TargetMemory::KeyHash::operator()(const Key& k) const {
  uint64_t h = 1469598103934665603ull;  // FNV-1a over the coordinates' bits
  for (double x : k) h = (h ^ std::bit_cast<uint64_t>(x)) * 1099511628211ull;
  return static_cast<size_t>(h ^ (h >> 29));
}

double TargetMemory::witnessed_lower(const TriangleTree& tree_a, const TriangleTree& tree_b) {
  const std::lock_guard<std::mutex> lock(mutex_);
  double lower = 0;
  std::vector<uint32_t> scratch;
  for (const GaveUp& w : gave_up_) {
    if (!w.on_b && !has_triangle(tree_a, w.triangle, scratch)) continue;
    const TriangleTree& other = w.on_b ? tree_a : tree_b;
    lower = std::max(lower, other.nearest(w.point, 0).lower - w.slack);
  }
  return lower;
}

std::vector<double> TargetMemory::seeds(const Mesh& a, std::span<const double> given) {
  std::vector<double> seeds(a.triangles.size(), HUGE_VAL);
  if (!given.empty()) std::copy(given.begin(), given.end(), seeds.begin());
  const std::lock_guard<std::mutex> lock(mutex_);
  if (proven_.empty()) return seeds;
  for (size_t i = 0; i < a.triangles.size(); ++i) {
    const auto it = proven_.find(key_of(a, a.triangles[i]));
    if (it != proven_.end()) seeds[i] = std::min(seeds[i], it->second);
  }
  return seeds;
}

void TargetMemory::remember(const Mesh& a, const RunRecord& run) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (run.gave_up) {
    const Mesh& from = run.gave_up_on_b ? b_ : a;
    gave_up_.insert(gave_up_.begin(), {.on_b = run.gave_up_on_b,
                                       .triangle = corners_of(from, from.triangles[run.gave_up->triangle]),
                                       .point = run.gave_up->point,
                                       .slack = run.gave_up->slack});
    if (gave_up_.size() > kMaxGaveUp) gave_up_.pop_back();
  }
  if (proven_.size() + run.a_uppers.size() > kMaxProven) proven_.clear();
  for (size_t i = 0; i < run.a_uppers.size(); ++i) {
    if (!std::isfinite(run.a_uppers[i])) continue;
    auto [it, added] = proven_.try_emplace(key_of(a, a.triangles[i]), run.a_uppers[i]);
    if (!added) it->second = std::min(it->second, run.a_uppers[i]);
  }
}

}  // namespace boundlod::certify
