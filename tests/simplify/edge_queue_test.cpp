// The one-entry-per-edge queue against the obvious version: a std::priority_queue that keeps
// every pushed entry, with a version per edge to skip the superseded ones (what the greedy loop
// did before). Both must pop the same latest entries in the same order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <random>

#include "simplify/edge_queue.h"

namespace boundlod {
using namespace detail;  // internals under test
namespace {

struct Versioned {
  double cost;  // the queue's key, float_below of the cost pushed
  uint16_t remainder;
  uint32_t h, version;
};

// The documented order: key, then remainder, then half-edge id.
bool pops_first(const Versioned& a, const Versioned& b) {
  if (a.cost != b.cost) return a.cost < b.cost;
  if (a.remainder != b.remainder) return a.remainder < b.remainder;
  return a.h < b.h;
}

struct Reference {
  struct Later {  // std::priority_queue pops its largest: "largest" = pops first
    bool operator()(const Versioned& a, const Versioned& b) const { return pops_first(b, a); }
  };
  std::priority_queue<Versioned, std::vector<Versioned>, Later> pq;
  std::vector<uint32_t> version;
  std::vector<uint8_t> queued;

  explicit Reference(size_t n) : version(n, 0), queued(n, 0) {}
  void drop_superseded() {
    while (!pq.empty() && pq.top().version != version[pq.top().h]) pq.pop();
  }
  bool empty() {
    drop_superseded();
    return pq.empty();
  }
};

TEST(EdgeQueue, PopsWhatAQueueOfEveryEntryPopsOnRandomPushesAndReplacements) {
  std::mt19937 rng(7);
  for (int round = 0; round < 200; ++round) {
    const size_t n = 1 + rng() % 300;
    EdgeQueue q(n);
    Reference ref(n);
    // Few distinct costs (and infinity) so that ties by half-edge id are common, and costs within
    // one float of each other (their keys tie: the remainders decide, and the ids where those tie).
    const double one_up = std::nextafter(1.0, 2.0), big = 1e300;
    const double costs[] = {
        0.0, 0.5,   1.0,       one_up, std::nextafter(one_up, 2.0), 1.5,
        2.0, 1e-30, 1.0000001, big,    std::nextafter(big, 0.0),    std::numeric_limits<double>::infinity()};
    constexpr size_t kCosts = sizeof(costs) / sizeof(costs[0]);
    size_t pops = 0;
    for (int op = 0; op < 3000; ++op) {
      if (rng() % 3 != 0) {  // push a new key for an edge (a replacement when it is queued)
        const auto h = static_cast<uint32_t>(rng() % n);
        const double c = rng() % 2 == 0 ? costs[rng() % kCosts] : std::ldexp(static_cast<double>(rng() % 1000), -7);
        const double kept = float_below(c);  // what the queue orders by (docs/memory.md)
        ref.pq.push({kept, remainder_below(c), h, ++ref.version[h]});
        ref.queued[h] = 1;
        q.push({c, h});
        ASSERT_EQ(q.cost(h), kept);
      } else {
        ASSERT_EQ(q.empty(), ref.empty());
        if (q.empty()) continue;
        const QueueEntry a = q.top();
        const Versioned b = ref.pq.top();
        ASSERT_EQ(a.h, b.h) << "round " << round << ", op " << op;
        ASSERT_EQ(a.cost, b.cost);
        q.pop();
        ref.pq.pop();
        ref.queued[a.h] = 0;
        ASSERT_EQ(q.cost(a.h), a.cost);  // kept while not queued
        if (rng() % 4 == 0) {            // and replaced by set_cost
          const double c = costs[rng() % kCosts];
          q.set_cost(a.h, c);
          ASSERT_EQ(q.cost(a.h), float_below(c));
        }
        ++pops;
      }
      size_t queued = 0;
      for (uint8_t x : ref.queued) queued += x;
      ASSERT_EQ(q.size(), queued);  // exactly one entry per queued edge
    }
    while (!ref.empty()) {  // drain: the rest in the same order
      ASSERT_FALSE(q.empty());
      ASSERT_EQ(q.top().h, ref.pq.top().h);
      ASSERT_EQ(q.top().cost, ref.pq.top().cost);
      q.pop();
      ref.pq.pop();
    }
    EXPECT_TRUE(q.empty());
    EXPECT_GT(pops, 0u);
  }
}

// Large enough that the heap gives pages back as it shrinks (release_unused) and then grows into
// them again: the pops still come out in (key, id) order, each entry once, against a sort.
TEST(EdgeQueue, PopsInOrderAfterGivingPagesBackAndGrowingAgain) {
  std::mt19937 rng(3);
  constexpr uint32_t kN = 1u << 21;  // 16 MiB of nodes, several release steps
  EdgeQueue q(kN);
  std::vector<uint32_t> ref;
  const auto cost = [&] { return std::ldexp(static_cast<double>(rng() % 100000), -10) * (1 + 1e-12 * (rng() % 8)); };
  for (uint32_t h = 0; h < kN; ++h) q.push({cost(), h});
  std::vector<uint8_t> popped(kN, 0);
  size_t released_pops = 0;
  for (; released_pops < kN - kN / 8; ++released_pops) {  // down to an eighth: pages go back
    popped[q.top().h] = 1;
    q.pop();
  }
  for (uint32_t h = 0; h < kN; ++h) {  // every popped edge back in: the heap grows into the pages
    if (popped[h]) q.push({cost(), h});
  }
  ASSERT_EQ(q.size(), kN);
  for (uint32_t h = 0; h < kN; ++h) ref.push_back(h);
  std::sort(ref.begin(), ref.end(), [&](uint32_t a, uint32_t b) { return q.pops_before(a, b); });
  for (uint32_t h : ref) {
    ASSERT_FALSE(q.empty());
    ASSERT_EQ(q.top().h, h);
    q.pop();
  }
  EXPECT_TRUE(q.empty());
  EXPECT_GT(released_pops, size_t{1} << 20);
}

// (key, remainder) never contradicts the costs' order, and tells apart costs 2^-38 apart (in the
// float range), which float keys alone tie.
TEST(EdgeQueue, KeyAndRemainderFollowTheCostsTo40Bits) {
  std::mt19937_64 rng(5);
  const auto pair_less = [](double a, double b) {
    const float ka = float_below(a), kb = float_below(b);
    return ka != kb ? ka < kb : remainder_below(a) < remainder_below(b);
  };
  int apart = 0;
  for (int i = 0; i < 20000; ++i) {
    const double c = std::ldexp(static_cast<double>(rng() >> 11), -static_cast<int>(rng() % 160)) * (i % 2 ? 1 : -1);
    const double up = std::nextafter(c, HUGE_VAL), further = c + std::fabs(c) * std::ldexp(1.0, -38);
    EXPECT_FALSE(pair_less(up, c)) << c;
    EXPECT_FALSE(pair_less(further, c)) << c;
    EXPECT_FALSE(float_below(c) < float_below(further) && pair_less(further, c)) << c;
    if (std::fabs(c) > 1e-30 && std::fabs(c) < 1e30) {
      EXPECT_TRUE(pair_less(c, further)) << c;          // 2^-38 apart: distinct
      apart += float_below(c) == float_below(further);  // where the float keys alone tie
    }
  }
  EXPECT_GT(apart, 5000);
}

// The heap's keys: the largest float at or below the cost, so that their order never contradicts
// the costs' (checked against nextafter on the float grid, not a formula).
TEST(EdgeQueue, FloatKeysAreTheLargestFloatAtOrBelowTheCost) {
  std::mt19937_64 rng(11);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> cases = {
      0.0,  -0.0,  1.0,  std::nextafter(1.0, 2.0), 1e-45, 1e-46, 3.4028234663852886e38, 3.5e38, 1e300,
      kInf, -kInf, -1.0, -std::nextafter(1.0, 2.0)};
  for (int i = 0; i < 10000; ++i)
    cases.push_back(std::ldexp(static_cast<double>(rng() >> 11), -static_cast<int>(rng() % 200)));
  for (double c : cases) {
    const float f = float_below(c);
    EXPECT_LE(static_cast<double>(f), c) << c;
    const float up = std::nextafter(f, std::numeric_limits<float>::infinity());
    if (f != std::numeric_limits<float>::infinity()) {
      EXPECT_GT(static_cast<double>(up), c) << c;  // the largest such
    }
  }
  for (size_t i = 1; i < cases.size(); ++i) {  // monotone: a smaller key means a smaller cost
    const double a = cases[i - 1], b = cases[i];
    if (float_below(a) < float_below(b)) {
      EXPECT_LT(a, b);
    }
  }
}

}  // namespace
}  // namespace boundlod
