#include "certify/branch_bound.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/partitioner.h>

#include "certify/hinge.h"
#include "certify/round.h"

namespace boundlod::certify {
namespace {

Vec3 midpoint(Vec3 a, Vec3 b) { return 0.5 * (a + b); }

}  // namespace

namespace {

// The constructor's units of parallel work: blocks of this many triangles of `from`. A block's
// answers depend on the block alone (its queries are hinted by its own previous answer), so the
// result is the same for any number of threads.
constexpr uint32_t kBlock = 2048;

uint32_t blocks_of(size_t triangles) { return static_cast<uint32_t>((triangles + kBlock - 1) / kBlock); }

}  // namespace

Direction::Direction(const Mesh& from, const TriangleTree& to, double midpoint_slack, const Start& start)
    : to_(to),
      midpoint_slack_(midpoint_slack),
      settle_(start.settle),
      record_support_(start.record_support),
      lazy_seeds_(start.lazy_seeds) {
  // Corners first: their distances give L before any triangle is bounded, so seeded triangles
  // already below it need no bound of their own.
  std::vector<Nearest> at(from.positions.size(), Nearest{.lower = -1, .triangle = 0});
  if (!query_corners(from, at, start)) return;  // decided: the caller reads lower() only
  bound_roots(from, at, start);
}

// Each used vertex is queried once, by the first triangle that uses it; L and its witness are the
// blocks' largest, the first block's on a tie (as in one pass in triangle order). Returns false
// once L > give_up (the other blocks then stop early).
bool Direction::query_corners(const Mesh& from, std::vector<Nearest>& at, const Start& start) {
  constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
  const double give_up = start.give_up;
  std::vector<uint32_t> owner(from.positions.size(), kNone);
  for (uint32_t i = 0; i < from.triangles.size(); ++i) {
    // A triangle seeded at or below the start's settle needs no corner of its own, nor a lazy
    // seed's until it is taken (root_item).
    if (!start.seeds.empty() && (start.seeds[i] <= settle_ || (lazy_seeds_ && std::isfinite(start.seeds[i])))) continue;
    for (uint32_t v : from.triangles[i])
      if (owner[v] == kNone) owner[v] = i;
  }
  struct Found {
    double lower = 0;
    Witness witness;
    uint64_t queries = 0;
  };
  std::vector<Found> found(blocks_of(from.triangles.size()));
  std::atomic<bool> decided{false};
  tbb::parallel_for(
      tbb::blocked_range<uint32_t>(0, static_cast<uint32_t>(found.size()), 1),
      [&](const tbb::blocked_range<uint32_t>& r) {
        for (uint32_t b = r.begin(); b != r.end(); ++b) {
          Found& f = found[b];
          const uint32_t end = std::min<uint32_t>((b + 1) * kBlock, from.triangles.size());
          uint32_t hint = 0;
          for (uint32_t i = b * kBlock; i < end && !decided.load(std::memory_order_relaxed); ++i)
            for (uint32_t v : from.triangles[i]) {
              if (owner[v] != i || at[v].lower >= 0) continue;
              at[v] = to_.nearest(from.positions[v], hint);
              hint = at[v].triangle;
              ++f.queries;
              if (!(at[v].lower > f.lower)) continue;
              f.lower = at[v].lower, f.witness = {.point = from.positions[v], .slack = 0, .triangle = i};
              if (f.lower > give_up) decided = true;
            }
        }
      },
      tbb::simple_partitioner());
  for (const Found& f : found) {
    queries_ += f.queries;
    if (f.lower > lower_) lower_ = f.lower, witness_ = f.witness;  // a start point's on a tie
  }
  return !(lower_ > give_up);
}

// Every triangle's U (blocks in parallel; bound_item reads L only), then the heap of those above L.
void Direction::bound_roots(const Mesh& from, const std::vector<Nearest>& at, const Start& start) {
  heap_.resize(from.triangles.size());
  tbb::parallel_for(
      tbb::blocked_range<uint32_t>(0, blocks_of(from.triangles.size()), 1),
      [&](const tbb::blocked_range<uint32_t>& r) {
        for (uint32_t b = r.begin(); b != r.end(); ++b) {
          const uint32_t end = std::min<uint32_t>((b + 1) * kBlock, from.triangles.size());
          for (uint32_t i = b * kBlock; i < end; ++i) heap_[i] = root_item(from, at, start, i);
        }
      },
      tbb::simple_partitioner());
  size_t kept = 0;
  root_upper_.assign(from.triangles.size(), 0);
  if (record_support_)
    for (const Item& item : heap_) record_proof(item);
  for (const Item& item : heap_) {
    if (item.upper <= settled_below())
      settled_ = std::max(settled_, item.upper), root_upper_[item.root] = item.upper;
    else
      heap_[kept++] = item;
  }
  heap_.resize(kept);
  std::make_heap(heap_.begin(), heap_.end(), lower_priority);
}

Direction::Item Direction::root_item(const Mesh& from, const std::vector<Nearest>& at, const Start& start,
                                     uint32_t i) const {
  const Tri& t = from.triangles[i];
  const std::span<const double> seeds = start.seeds;
  Item item{.upper = 0,
            .slack = 0,
            .corners = {from.positions[t[0]], from.positions[t[1]], from.positions[t[2]]},
            .nearest = {at[t[0]].triangle, at[t[1]].triangle, at[t[2]].triangle},
            .candidates = {},
            .candidate_count = 0,
            .depth = 0,
            .root = i};
  if (!seeds.empty() && seeds[i] <= settled_below()) {
    item.upper = seeds[i];  // never split: the driver stops at a threshold ≥ L
    item.candidates[0] = item.nearest[0];
    item.candidate_count = 1;
  } else if (!seeds.empty() && lazy_seeds_ && std::isfinite(seeds[i])) {
    item.upper = seeds[i];
    item.bounded = item.cornered = false;
  } else {
    bound_item(item, {});
    if (!seeds.empty()) item.upper = std::min(item.upper, seeds[i]);
  }
  return item;
}

Nearest Direction::query(Vec3 p, uint32_t hint, double slack, uint32_t root) {
  ++queries_;
  const Nearest n = to_.nearest(p, hint);
  // p is within `slack` of a point of `from`, which is then at least n.lower − slack from `to`.
  if (n.lower - slack > lower_) {
    lower_ = n.lower - slack;
    witness_ = {.point = p, .slack = slack, .triangle = root};
  }
  return n;
}

// U = min over the candidates (the corners' nearest triangles, then `extra`) of the largest
// corner distance, plus the item's slack.
void Direction::bound_item(Item& item, std::span<const uint32_t> extra) const {
  std::array<uint32_t, 3 + kMaxCandidates> pool{};
  size_t n = 0;
  auto add = [&](uint32_t c) {
    if (n < pool.size() && std::find(pool.begin(), pool.begin() + n, c) == pool.begin() + n) pool[n++] = c;
  };
  for (uint32_t c : item.nearest) add(c);
  for (uint32_t c : extra) add(c);
  double best = HUGE_VAL;
  size_t best_at = 0;
  // A bound ≤ L settles the item for good (L only grows): no need for the best candidate then.
  const double settled = settled_below() - item.slack;
  for (size_t k = 0; k < n && !(best < settled); ++k) {
    double worst = 0;
    for (const Vec3& v : item.corners) {
      worst = std::max(worst, to_.upper(v, pool[k]));
      if (worst >= best) break;
    }
    if (worst < best) best = worst, best_at = k;
  }
  item.proof = {best < HUGE_VAL ? pool[best_at] : kNoProof, kNoProof};
  // A piece over an edge of `to` (two candidates sharing it): the hinge bound (hinge.h).
  for (size_t i = 0; i < n && !(best < settled); ++i)
    for (size_t j = i + 1; j < n && !(best < settled); ++j) {
      const double h = hinge_upper(item.corners, to_, pool[i], pool[j], up(2 * midpoint_slack_));
      if (h < best) best = h, item.proof = {pool[i], pool[j]};
    }
  std::swap(pool[0], pool[best_at]);  // the best candidate first: children try it early
  item.candidate_count = static_cast<uint8_t>(std::min<size_t>(n, kMaxCandidates));
  std::copy(pool.begin(), pool.begin() + item.candidate_count, item.candidates.begin());
  item.upper = item.slack > 0 ? up(best + item.slack) : best;
}

// An item whose U ≤ L can never decide the result (every threshold is ≥ L): it is settled, its U
// kept in the maximum `settled_`, and the heap stays small.
void Direction::push(Item item) {
  if (item.upper <= settled_below()) {
    settled_ = std::max(settled_, item.upper);
    root_upper_[item.root] = std::max(root_upper_[item.root], item.upper);
    return;
  }
  heap_.push_back(item);
  std::push_heap(heap_.begin(), heap_.end(), lower_priority);
}

double Direction::upper() const { return std::max({lower_, kept_, settled_, top()}); }

std::vector<double> Direction::root_uppers() const {
  std::vector<double> u = root_upper_;
  for (const Item& item : heap_) u[item.root] = std::max(u[item.root], item.upper);
  return u;
}

// Children: (a, ab, ca), (ab, b, bc), (ca, bc, c) at the corners and (ab, bc, ca) in the middle,
// ab, bc, ca the edges' midpoints.
void Direction::refine_top(double threshold) {
  std::pop_heap(heap_.begin(), heap_.end(), lower_priority);
  Item p = heap_.back();
  heap_.pop_back();
  if (!p.covered && try_cover(p, threshold)) return;
  if (!p.bounded) {
    // Bounded only now: most children are covered at once, and never need this.
    p.bounded = true;
    if (!p.cornered) {
      p.cornered = true;
      for (size_t k = 0; k < 3; ++k)
        last_hint_ = p.nearest[k] = query(p.corners[k], last_hint_, p.slack, p.root).triangle;
    }
    const std::array<uint32_t, kMaxCandidates> inherited = p.candidates;
    const double before = p.upper;
    bound_item(p, std::span<const uint32_t>(inherited.data(), p.candidate_count));
    record_proof(p);
    p.upper = std::min(p.upper, before);
    if (p.upper <= threshold) {
      push(p);
      return;
    }
  }
  if (!p.probed) {
    // The corners' nearest triangles can all be neighbours of the one that holds the interior
    // (ties at shared corners and edges: identical surfaces never converged without this).
    p.probed = true;
    const Vec3 g = (1.0 / 3) * (p.corners[0] + p.corners[1] + p.corners[2]);
    // g is within the item's slack plus its own rounding (≤ 2 midpoint slacks) of the surface.
    const uint32_t ng = query(g, p.nearest[0], up(p.slack + 2 * midpoint_slack_), p.root).triangle;
    const double before = p.upper;
    std::array<uint32_t, kMaxCandidates + 1> extra{};
    extra[0] = ng;
    std::copy(p.candidates.begin(), p.candidates.begin() + p.candidate_count, extra.begin() + 1);
    bound_item(p, std::span<const uint32_t>(extra.data(), p.candidate_count + 1u));
    record_proof(p);
    p.upper = std::min(p.upper, before);
    if (p.upper <= threshold) {
      push(p);
      return;
    }
  }
  split(p);
}

// The cover bound (cover.h) for the whole item at once; it is pushed back when it proves U ≤
// threshold (it is then never taken again: thresholds only grow).
bool Direction::try_cover(Item& item, double threshold) {
  item.covered = true;
  const double u = cover_upper(item.corners, to_, threshold, cover_scratch_);
  if (!(u <= threshold)) return false;
  const double bound = item.slack > 0 ? up(u + item.slack) : u;
  if (!(bound <= threshold) || !(bound < item.upper)) return false;
  item.upper = bound;
  ++covers_;
  // Support: the triangles that may meet P's shadow. The rest of S is proven apart from it
  // (cover.cpp, apart_by_c), so these alone cover it and bound every point over them.
  if (record_support_)
    for (uint32_t c : cover_scratch_.meeting) support_.push_back({.root = item.root, .to = c});
  push(item);
  return true;
}

void Direction::record_proof(const Item& item) {
  if (!record_support_) return;
  for (uint32_t c : item.proof)
    if (c != kNoProof) support_.push_back({.root = item.root, .to = c});
}

void Direction::split(const Item& p) {
  if (p.depth >= kMaxDepth) {
    kept_ = std::max(kept_, p.upper);
    root_upper_[p.root] = std::max(root_upper_[p.root], p.upper);
    return;
  }
  ++splits_;
  const double slack = up(p.slack + midpoint_slack_);
  const Vec3 a = p.corners[0], b = p.corners[1], c = p.corners[2];
  const Vec3 ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
  const uint32_t na = p.nearest[0], nb = p.nearest[1], nc = p.nearest[2];
  const uint32_t nab = query(ab, na, slack, p.root).triangle, nbc = query(bc, nb, slack, p.root).triangle,
                 nca = query(ca, nc, slack, p.root).triangle;
  // A child's points are within δ of its parent's, so the parent's U + δ also holds for it; its
  // own bound waits until it is taken (refine_top).
  const double parent = up(p.upper + midpoint_slack_);
  const std::array<Corners, 4> corners{Corners{a, ab, ca}, Corners{ab, b, bc}, Corners{ca, bc, c}, Corners{ab, bc, ca}};
  const std::array<std::array<uint32_t, 3>, 4> nearest{
      std::array<uint32_t, 3>{na, nab, nca}, {nab, nb, nbc}, {nca, nbc, nc}, {nab, nbc, nca}};
  for (size_t k = 0; k < 4; ++k) {
    push({.upper = parent,
          .slack = slack,
          .corners = corners[k],
          .nearest = nearest[k],
          .candidates = p.candidates,
          .candidate_count = p.candidate_count,
          .depth = static_cast<uint8_t>(p.depth + 1),
          .probed = false,
          .covered = false,
          .bounded = false,
          .cornered = true,
          .root = p.root,
          .proof = p.proof});
  }
}

}  // namespace boundlod::certify
