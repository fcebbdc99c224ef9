#include "simplify/shared_target.h"

#include <algorithm>
#include <limits>

#include "geom/round_up.h"

namespace boundlod::detail {
namespace {

// The bounds the parts' steps reach, and 0, ascending.
std::vector<double> step_bounds(const std::vector<const ProgressiveMesh*>& pms) {
  std::vector<double> bounds{0.0};
  for (const ProgressiveMesh* pm : pms)
    for (const CollapseRecord& c : pm->collapses) bounds.push_back(c.bound);
  std::sort(bounds.begin(), bounds.end());
  bounds.erase(std::unique(bounds.begin(), bounds.end()), bounds.end());
  return bounds;
}

struct Search {
  const std::vector<const ProgressiveMesh*>& pms;
  const std::vector<size_t>& caps;
  const std::vector<double>& bounds;

  size_t steps_at(size_t p, double b) const {
    const size_t k = steps_within(*pms[p], b);
    return caps.empty() ? k : std::min(k, caps[p]);
  }
  // The parts not `gone`, each within b.
  uint64_t triangles_at(double b, const std::vector<uint8_t>& gone) const {
    uint64_t sum = 0;
    for (size_t p = 0; p < pms.size(); ++p)
      if (!gone[p]) sum += pms[p]->triangles_after[steps_at(p, b)];
    return sum;
  }
  // triangles_at is non-increasing in b: the first bound that reaches the target (reached), else
  // the last.
  double smallest(uint64_t target, const std::vector<uint8_t>& gone, bool& reached) const {
    auto it =
        std::partition_point(bounds.begin(), bounds.end(), [&](double b) { return triangles_at(b, gone) > target; });
    reached = it != bounds.end();
    return reached ? *it : bounds.back();
  }
};

}  // namespace

size_t steps_within(const ProgressiveMesh& pm, double b) {
  const auto& c = pm.collapses;
  return static_cast<size_t>(
      std::partition_point(c.begin(), c.end(), [b](const CollapseRecord& r) { return r.bound <= b; }) - c.begin());
}

std::vector<size_t> shared_target_steps(const std::vector<const ProgressiveMesh*>& pms, const std::vector<size_t>& caps,
                                        uint64_t target) {
  return shared_target_with_removals(pms, caps, target, {}).steps;
}

SharedSteps shared_target_with_removals(const std::vector<const ProgressiveMesh*>& pms, const std::vector<size_t>& caps,
                                        uint64_t target, const PartRemovalOrder& removals, size_t removed_before) {
  const std::vector<double> bounds = step_bounds(pms);
  const Search search{.pms = pms, .caps = caps, .bounds = bounds};
  const size_t first = std::min(removed_before, removals.parts.size());
  std::vector<uint8_t> gone(pms.size(), 0);
  for (size_t j = 0; j < first; ++j) gone[removals.parts[j]] = 1;
  bool reached = false;
  double b = search.smallest(target, gone, reached);
  const double base = first ? geom::add_up(b, removals.distance[first - 1]) : b;
  double best = reached ? base : std::numeric_limits<double>::infinity();
  SharedSteps out;
  out.parts_removed = first;
  // With the first j parts of the order gone, the scene costs b_j + D_j (part_removals.h).
  for (size_t j = first + 1; j <= removals.parts.size(); ++j) {
    gone[removals.parts[j - 1]] = 1;
    if (!(removals.distance[j - 1] < best)) break;  // D only grows: no later prefix is cheaper
    bool ok = false;
    const double bj = search.smallest(target, gone, ok);
    const double cost = geom::add_up(bj, removals.distance[j - 1]);
    if (ok && cost < best) best = cost, b = bj, out.parts_removed = j, reached = true;
  }
  std::fill(gone.begin(), gone.end(), 0);
  for (size_t j = 0; j < out.parts_removed; ++j) gone[removals.parts[j]] = 1;
  for (size_t p = 0; p < pms.size(); ++p) out.steps.push_back(gone[p] ? 0 : search.steps_at(p, b));
  return out;
}

}  // namespace boundlod::detail
