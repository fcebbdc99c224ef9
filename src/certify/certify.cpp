// The certifier's driver (include/boundlod/certify.h): both directions share one lower bound L =
// max(h_ab lower, h_ba lower), and the direction whose largest U is larger is split first, so
// the nearer direction is only refined until its U ≤ L + tolerance (what H needs).
#include "boundlod/certify.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "certify/branch_bound.h"
#include "certify/memory.h"
#include "certify/triangle_tree.h"

namespace boundlod {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

struct Setup {
  double abs_error = 0;
  double midpoint_slack = 0;
  // The tolerance is never below this: upper bounds carry abs_error and the midpoints' slack, so
  // identical surfaces have U ≈ abs_error > 0 = L (1024 εM ≈ 2e-13 of the coordinates).
  double tolerance_floor = 0;
};

// m: the largest |coordinate| of both sides (or more).
Setup setup_at(double m) {
  return {.abs_error = certify::absolute_error(m),
          // |fl(½(p + q)) − ½(p + q)| ≤ ε·M per coordinate (the sum's rounding; halving is exact).
          .midpoint_slack = std::nextafter(4 * kEps * m + std::numeric_limits<double>::min(), HUGE_VAL),
          .tolerance_floor = 1024 * kEps * m + std::numeric_limits<double>::min()};
}

Setup setup_for(const Mesh& a, const Mesh& b) { return setup_at(certify::max_abs_coordinate(a, b)); }

double tolerance_at(const CertifyOptions& o, const Setup& s, double lower) {
  const double t = o.tolerance > 0 ? o.tolerance : o.relative_tolerance * lower;
  return std::max(t, s.tolerance_floor);
}

struct Outcome {
  bool converged = true;
  bool exceeded = false;  // a point farther than the limit (or give_up_above) was found
};

double lower_of(const std::vector<certify::Direction*>& dirs) {
  double lower = 0;
  for (const auto* d : dirs) lower = std::max(lower, d->lower());
  return lower;
}

double upper_of(const std::vector<certify::Direction*>& dirs) {
  double upper = 0;
  for (const auto* d : dirs) upper = std::max(upper, d->upper());
  return upper;
}

// Splits the worst triangle of the worse direction until every U is ≤ the threshold: L +
// tolerance, or in decision mode the limit (stopping early when L exceeds it, or in either mode
// give_up_above).
Outcome run(const std::vector<certify::Direction*>& dirs, const CertifyOptions& o, const Setup& s,
            std::optional<double> limit) {
  Outcome out;
  const double give_up = limit ? *limit : o.give_up_above;
  for (;;) {
    const double lower = lower_of(dirs);
    if (lower > give_up) {
      out.exceeded = true;
      return out;
    }
    const double threshold = limit ? *limit : lower + tolerance_at(o, s, lower);
    certify::Direction* worst = nullptr;
    for (auto* d : dirs)
      if (d->top() > threshold && (!worst || d->top() > worst->top())) worst = d;
    if (!worst) {
      // Triangles kept at the depth limit are out of the queue but may still be above it.
      out.converged = upper_of(dirs) <= threshold;
      return out;
    }
    // The budget counts splits only: covers and deferred bounds are at most one per item.
    uint64_t splits = 0;
    for (const auto* d : dirs) splits += d->splits();
    if (splits >= o.max_splits) {
      out.converged = false;
      return out;
    }
    worst->refine_top(threshold);
  }
}

// Value mode; with give_up_above, decision mode after it while the interval holds that limit.
Outcome run_value(const std::vector<certify::Direction*>& dirs, const CertifyOptions& o, const Setup& s) {
  const Outcome out = run(dirs, o, s, std::nullopt);
  if (out.exceeded || !out.converged || !(upper_of(dirs) > o.give_up_above)) return out;
  return run(dirs, o, s, o.give_up_above);
}

CertifiedDistance empty_sides(bool a_has, bool b_has, bool both, double give_up) {
  // A surface is at distance ∞ from an empty one (nothing is near it); empty from anything: 0.
  CertifiedDistance r;
  r.a_to_b_lower = r.a_to_b_upper = a_has ? HUGE_VAL : 0;
  if (both) r.b_to_a_lower = r.b_to_a_upper = b_has ? HUGE_VAL : 0;
  r.lower = std::max(r.a_to_b_lower, r.b_to_a_lower);
  r.upper = std::max(r.a_to_b_upper, r.b_to_a_upper);
  r.exceeded = r.lower > give_up;
  return r;
}

CertifiedDistance result_of(const certify::Direction& ab, const certify::Direction* ba, const Outcome& out) {
  CertifiedDistance r;
  r.a_to_b_lower = ab.lower();
  r.a_to_b_upper = ab.upper();
  r.splits = ab.splits();
  r.queries = ab.queries();
  r.covers = ab.covers();
  if (ba) {
    r.b_to_a_lower = ba->lower();
    r.b_to_a_upper = ba->upper();
    r.splits += ba->splits();
    r.queries += ba->queries();
    r.covers += ba->covers();
  }
  r.lower = std::max(r.a_to_b_lower, r.b_to_a_lower);
  r.upper = std::max(r.a_to_b_upper, r.b_to_a_upper);
  r.converged = out.converged;
  r.exceeded = out.exceeded;
  return r;
}

struct Certified {
  CertifiedDistance distance;
  certify::RunRecord record;
};

// The point of d's L when it exceeds give_up (L > 0: its witness is set).
std::optional<certify::Direction::Witness> gave_up_at(const certify::Direction& d, double give_up) {
  if (!(d.lower() > give_up) || !(d.lower() > 0)) return std::nullopt;
  return d.witness();
}

// What the b → a direction starts from: seeds per triangle of b (empty: none), and whether its
// proofs' supports are kept (a target's memory).
struct BStart {
  std::span<const double> seeds = {};
  bool record_support = false;
};

// b's tree given (built for Setup s); a's (when both directions are wanted) given or built here.
// The b → a direction settles at once what is below a → b's L: the run never stops below it.
Certified certify_directions(const Mesh& a, const certify::TriangleTree& tree_b, const certify::TriangleTree* tree_a,
                             const Mesh& b, const Setup& s, const CertifyOptions& o, bool both,
                             const BStart& b_start = {}) {
  certify::Direction ab(a, tree_b, s.midpoint_slack, {.seeds = o.a_bounds, .give_up = o.give_up_above});
  if (ab.lower() > o.give_up_above) {
    // Decided while its corners were queried: the intervals are not (upper stays +∞).
    CertifiedDistance r;
    r.lower = r.a_to_b_lower = ab.lower();
    r.upper = r.a_to_b_upper = HUGE_VAL;
    r.queries = ab.queries();
    r.exceeded = true;
    Certified c{r, {}};
    c.record.gave_up = gave_up_at(ab, o.give_up_above);
    return c;
  }
  std::optional<certify::TriangleTree> built_a;
  std::optional<certify::Direction> ba;
  std::vector<certify::Direction*> dirs{&ab};
  if (both) {
    if (!tree_a) tree_a = &built_a.emplace(a, s.abs_error);
    ba.emplace(b, *tree_a, s.midpoint_slack,
               certify::Direction::Start{.seeds = b_start.seeds,
                                         .give_up = o.give_up_above,
                                         .settle = ab.lower(),
                                         .record_support = b_start.record_support,
                                         .lazy_seeds = true});
    dirs.push_back(&*ba);
  }
  if (ba && ba->lower() > o.give_up_above) {
    CertifiedDistance r = result_of(ab, nullptr, Outcome{.converged = true, .exceeded = true});  // ab's is whole
    r.b_to_a_lower = ba->lower();
    r.b_to_a_upper = r.upper = HUGE_VAL;
    r.lower = std::max(r.lower, ba->lower());
    r.queries += ba->queries();
    Certified c{r, {}};
    c.record.gave_up = gave_up_at(*ba, o.give_up_above);
    c.record.gave_up_on_b = true;
    c.record.a_uppers = ab.root_uppers();
    return c;
  }
  const CertifiedDistance r = result_of(ab, ba ? &*ba : nullptr, run_value(dirs, o, s));
  Certified c{r, {}};
  c.record.a_uppers = ab.root_uppers();
  if (ba && b_start.record_support) c.record.b_uppers = ba->root_uppers(), c.record.b_support = ba->support();
  if (r.exceeded) c.record.gave_up = gave_up_at(ab, o.give_up_above);
  if (r.exceeded && !c.record.gave_up && ba)
    c.record.gave_up = gave_up_at(*ba, o.give_up_above), c.record.gave_up_on_b = true;
  return c;
}

CertifiedDistance certify_meshes(const Mesh& a, const Mesh& b, const CertifyOptions& o, bool both) {
  if (!o.a_bounds.empty() && o.a_bounds.size() != a.triangles.size())
    throw std::invalid_argument("certify: a_bounds must have one entry per triangle of a");
  const bool a_has = !a.triangles.empty(), b_has = !b.triangles.empty();
  if (!a_has || !b_has) return empty_sides(a_has, b_has, both, o.give_up_above);
  const Setup s = setup_for(a, b);
  return certify_directions(a, certify::TriangleTree(b, s.abs_error), nullptr, b, s, o, both).distance;
}

}  // namespace

CertifiedDistance certify_hausdorff(const Mesh& a, const Mesh& b, const CertifyOptions& options) {
  return certify_meshes(a, b, options, true);
}

CertifiedDistance certify_one_sided(const Mesh& from, const Mesh& to, const CertifyOptions& options) {
  return certify_meshes(from, to, options, false);
}

namespace {

// Decision form as a measurement: with an infinite tolerance the value run stops at once and the
// decision run (every U ≤ limit, or a point past it) is all the work.
CertifyOptions deciding(double limit, const CertifyOptions& options) {
  CertifyOptions o = options;
  o.tolerance = HUGE_VAL;
  o.give_up_above = limit;
  return o;
}

bool decided_within(const CertifiedDistance& d, double limit) { return !d.exceeded && d.converged && d.upper <= limit; }

}  // namespace

bool certify_within(const Mesh& a, const Mesh& b, double limit, const CertifyOptions& options) {
  if (!(limit >= 0)) return false;
  return decided_within(certify_hausdorff(a, b, deciding(limit, options)), limit);
}

// Its tree is built for coordinates up to twice b's largest: every bound's rounding allowance is
// then that of the larger magnitude, sound for any a within it.
struct CertifyTarget::Data {
  const Mesh& mesh;
  double capacity;
  certify::TriangleTree tree;
  mutable certify::TargetMemory memory;
};

CertifyTarget::CertifyTarget(const Mesh& b) {
  const double capacity = 2 * certify::max_abs_coordinate(b, b);
  data_.reset(new Data{.mesh = b,
                       .capacity = capacity,
                       .tree = certify::TriangleTree(b, setup_at(capacity).abs_error),
                       .memory = certify::TargetMemory(b)});
}
CertifyTarget::~CertifyTarget() = default;
const Mesh& CertifyTarget::mesh() const { return data_->mesh; }

bool certify_within(const Mesh& a, const CertifyTarget& b, double limit, const CertifyOptions& options) {
  if (!(limit >= 0)) return false;
  return decided_within(certify_hausdorff(a, b, deciding(limit, options)), limit);
}

// What earlier runs against b found (certify/memory.h) is tried first, and this run's is kept.
CertifiedDistance certify_hausdorff(const Mesh& a, const CertifyTarget& b, const CertifyOptions& options) {
  const CertifyTarget::Data& d = *b.data_;
  if (a.triangles.empty() || d.mesh.triangles.empty() || certify::max_abs_coordinate(a, a) > d.capacity)
    return certify_hausdorff(a, d.mesh, options);
  if (!options.a_bounds.empty() && options.a_bounds.size() != a.triangles.size())
    throw std::invalid_argument("certify: a_bounds must have one entry per triangle of a");
  const Setup s = setup_at(d.capacity);
  const certify::TriangleTree tree_a(a, s.abs_error);
  if (std::isfinite(options.give_up_above)) {
    const double lower = d.memory.witnessed_lower(tree_a, d.tree);
    if (lower > options.give_up_above) {
      CertifiedDistance r;
      r.lower = lower;
      r.upper = HUGE_VAL;
      r.exceeded = true;
      return r;
    }
  }
  const std::vector<double> seeds = d.memory.seeds(a, options.a_bounds);
  const certify::TargetMemory::BSeeds b_seeds = d.memory.b_seeds(a);
  CertifyOptions seeded = options;
  seeded.a_bounds = seeds;
  const Certified c =
      certify_directions(a, d.tree, &tree_a, d.mesh, s, seeded, true, {.seeds = b_seeds.seeds, .record_support = true});
  d.memory.remember(a, tree_a, c.record, b_seeds);
  return c.distance;
}

}  // namespace boundlod
