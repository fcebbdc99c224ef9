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

TargetMemory::BSeeds TargetMemory::b_seeds(const Mesh& a) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (b_proven_.empty()) return {.seeds = {}, .generation = b_generation_};
  std::vector<uint8_t> present(a_ids_.size(), 0);
  for (const Tri& t : a.triangles) {
    const auto it = a_ids_.find(key_of(a, t));
    if (it != a_ids_.end()) present[it->second] = 1;
  }
  std::vector<double> seeds(b_proven_.size(), HUGE_VAL);
  for (size_t i = 0; i < b_proven_.size(); ++i) {
    const BProven& p = b_proven_[i];
    // An empty support proves nothing (every finite U was proven with some triangle of a).
    const auto begin = b_support_.begin() + p.begin, end = b_support_.begin() + p.end;
    if (p.begin < p.end && std::all_of(begin, end, [&](uint32_t id) { return present[id] != 0; })) seeds[i] = p.upper;
  }
  return {.seeds = std::move(seeds), .generation = b_generation_};
}

// The new run's bounds replace the old (they are about the latest a). A triangle seeded from the
// old ones keeps their support beside what this run proved for it: its U may still be the seed.
// When another run replaced them meanwhile (concurrent levels of a chain), that support is gone:
// such a triangle is not remembered.
void TargetMemory::remember_b(const TriangleTree& tree_a, const RunRecord& run, const BSeeds& b_seeds) {
  if (run.b_uppers.empty()) return;
  if (a_ids_.size() > kMaxProven) a_ids_.clear(), b_proven_.clear(), b_support_.clear();
  const bool same = b_seeds.generation == b_generation_ && b_seeds.seeds.size() == b_proven_.size();
  constexpr uint32_t kUnset = 0xffffffffu;
  std::vector<uint32_t> slot_id(run.b_support.empty() ? 0 : tree_a.size(), kUnset);
  // Per triangle of b, its ids of a's triangles: this run's supports and its seed's kept ones
  // (bucketed by triangle, each bucket then sorted without repeats).
  const size_t n = run.b_uppers.size();
  std::vector<uint8_t> lost(n, 0);  // seeded, but its seed's support is gone
  std::vector<uint32_t> start(n + 1, 0);
  for (const Direction::Support& s : run.b_support) ++start[s.root + 1];
  for (uint32_t i = 0; i < n && i < b_seeds.seeds.size(); ++i) {
    if (!std::isfinite(b_seeds.seeds[i])) continue;
    if (!same)
      lost[i] = 1;
    else
      start[i + 1] += b_proven_[i].end - b_proven_[i].begin;
  }
  for (size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  std::vector<uint32_t> ids(start[n]), fill(start.begin(), start.end() - 1);
  for (const Direction::Support& s : run.b_support) {
    uint32_t& id = slot_id[s.to];
    if (id == kUnset)
      id = a_ids_.try_emplace(key_of(tree_a.corners(s.to)), static_cast<uint32_t>(a_ids_.size())).first->second;
    ids[fill[s.root]++] = id;
  }
  for (uint32_t i = 0; i < n && i < b_seeds.seeds.size(); ++i)
    if (std::isfinite(b_seeds.seeds[i]) && same)
      for (uint32_t k = b_proven_[i].begin; k < b_proven_[i].end; ++k) ids[fill[i]++] = b_support_[k];
  std::vector<BProven> proven(n);
  std::vector<uint32_t> support;
  support.reserve(ids.size());
  for (size_t i = 0; i < n; ++i) {
    const auto begin = ids.begin() + start[i], end = ids.begin() + start[i + 1];
    if (begin == end || lost[i] || !std::isfinite(run.b_uppers[i])) continue;
    std::sort(begin, end);
    const auto last = std::unique(begin, end);
    proven[i] = {.upper = run.b_uppers[i],
                 .begin = static_cast<uint32_t>(support.size()),
                 .end = static_cast<uint32_t>(support.size() + (last - begin))};
    support.insert(support.end(), begin, last);
  }
  b_proven_ = std::move(proven);
  b_support_ = std::move(support);
  ++b_generation_;
}

void TargetMemory::remember(const Mesh& a, const TriangleTree& tree_a, const RunRecord& run, const BSeeds& b_seeds) {
  const std::lock_guard<std::mutex> lock(mutex_);
  remember_b(tree_a, run, b_seeds);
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
