// The greedy loop of §3.1 with the lazy evaluation of §7.1.
#include "boundlod/simplify.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include "boundlod/stats.h"
#include "geom/round_up.h"
#include "mapping/evaluate.h"
#include "mesh/connectivity.h"
#include "mesh/split.h"
#include "simplify/attributes.h"
#include "simplify/components.h"
#include "simplify/edge_queue.h"
#include "simplify/greedy.h"
#include "simplify/locality.h"
#include "simplify/quadric.h"

namespace boundlod {

const char* stop_reason_name(StopReason r) {
  switch (r) {
    case StopReason::TargetTriangles: return "reached the target triangle count";
    case StopReason::ErrorLimit: return "the next collapse would exceed the error limit";
    case StopReason::NothingCollapsible: return "no edge can be collapsed with a guaranteed mapping";
  }
  return "?";
}

}  // namespace boundlod

namespace boundlod::detail {
namespace {

constexpr size_t kProgressEvery = 256;  // collapses between SimplifyOptions::progress calls

// Order::Estimate (docs/speed.md, where the alternatives are measured). The key is the larger of
// the box term and the reach term plus kReachShare of the smaller: the sum (1) overestimates, so
// edges wait past their turn (bunny 10 %: 1.6× the bound order's measured distance); the larger
// alone (0) underestimates, so most edges tried go back (10 evaluations per collapse).
constexpr double kReachShare = 0.3;
// An estimated edge whose proven bound comes out above the next key goes back in at that bound,
// unless it is within this factor of it (0.05: 2.7 evaluations per collapse on the bunny; 0.2:
// 1.2, further from the bound order's quality) or within kLateSlackOfDiagonal of the bbox
// diagonal (flat CAD regions, where every key is 0 and every bound a rounding: fandisk took 9
// evaluations per collapse without it; 1e-5 of the diagonal was too much there, 3× the measured
// distance at 50 %).
constexpr double kLateSlack = 0.05;
constexpr double kLateSlackOfDiagonal = 1e-8;

// A step as the loop records it (docs/memory.md): 40 bytes instead of a CollapseRecord's 56. The
// running maxima a record also holds (`bound`, `texture_bound`) are rebuilt from these after the
// run, by the loop's own arithmetic (expand_steps), once the simplifier's arrays are freed.
struct Step {
  uint32_t kept, removed;
  Vec3 position;
  double bound;  // a collapse: its own bound (local_bound); a removal: D(R) of all removed so far
};

struct Steps {
  std::vector<Step> steps;
  std::vector<double> texture;  // texture_bound after each step; empty while every one is 0
};

class Simplifier {
 public:
  Simplifier(const Mesh& mesh, const GreedyOptions& options, std::vector<uint8_t> locked,
             std::vector<uint32_t> component)
      : options_(options.user),
        research_(options.research),
        locked_(std::move(locked)),
        positions_(mesh.positions),
        conn_(build_connectivity(mesh.triangles, mesh.positions.size())),
        boxes_(mesh.triangles.size()),
        flags_(conn_.twin.size(), 0),
        queue_(conn_.twin.size()),
        attrs_(mesh, conn_, options.user) {
    // The queue is ordered by the bound at the paper's height (§5.2), which is cheap, computed
    // without the rounding intervals' second ends: nearly the same bound (see
    // Evaluate.QueueKeyIsTheFullBoundUpToRounding). The collapse itself, when chosen, is
    // evaluated in full. That bound is the one recorded, with the height that minimises it
    // directly unless the paper's is asked for (minimise_box_bound never returns a worse height).
    if (research_.lock_seams && attrs_.active())
      for (uint32_t v = 0; v < locked_.size(); ++v) locked_[v] |= attrs_.seams().on_seam(v);
    eval_options_.height = HeightRule::MinIncremental;
    eval_options_.cost_only = true;
    final_options_.height = research_.paper_height ? HeightRule::MinIncremental : HeightRule::MinBoxBound;
    // No limit needs no room (and inf − inf would be NaN, which no comparison refuses).
    texture_limit_ = options.user.max_texture_error;
    if (options.uv_rounding > 0 && std::isfinite(texture_limit_))
      texture_limit_ -= attrs_.lipschitz() * options.uv_rounding;
    const uint32_t components = component_count(component);
    // Every step removes a triangle, a collapse a vertex, a removal a component.
    max_steps_ = std::min(mesh.triangles.size(), mesh.positions.size() + components);
    if (!options.user.keep_components && components > 1)
      removals_ = std::make_unique<ComponentRemovals>(mesh.positions, mesh.triangles, std::move(component));
    if (cheap_) quadrics_ = vertex_quadrics(conn_, positions_);
    if (options_.order == Order::Estimate) diagonal_ = bbox_diagonal(mesh);
  }

  // The progressive mesh without its base and its steps (the caller sets them: take_steps).
  // begin, then run_to each limit in turn (ascending), then finish. run_to returns true when it
  // stopped at the limit (a larger one continues as one run to it would have: bound order only).
  void begin(SimplifyResult& result);
  bool run_to(double limit, SimplifyResult& result);
  void finish(SimplifyResult& result) const;
  const Steps& steps() const { return steps_; }
  Steps take_steps() { return std::move(steps_); }

 private:
  MeshView view() const {
    MeshView v{&conn_, &positions_, &boxes_, &locked_};
    attrs_.fill(v);
    return v;
  }
  void report_progress() const {
    if (options_.progress) options_.progress({.triangles = conn_.alive_triangles, .bound = bound_});
  }
  bool cancelled() const { return options_.cancel && options_.cancel->load(std::memory_order_relaxed); }
  uint32_t canonical(uint32_t h) const { return conn_.twin[h] != kNone && conn_.twin[h] < h ? conn_.twin[h] : h; }
  void evaluate_all();
  double cheap_key(uint32_t h);
  double estimated_bound(uint32_t h, Vec3 p);
  void push_cheap(uint32_t h);
  bool later_than_next(double bound);
  // A queued entry is its edge's latest (simplify/edge_queue.h), so it is current unless the
  // edge is gone or another half-edge now stands for it.
  bool current(const QueueEntry& e) const { return conn_.tri_alive[tri_of(e.h)] && canonical(e.h) == e.h; }
  bool flag(uint32_t h, uint8_t f) const { return (flags_[h] & f) != 0; }
  void set_flag(uint32_t h, uint8_t f, bool on) {
    flags_[h] = static_cast<uint8_t>(on ? flags_[h] | f : flags_[h] & ~f);
  }
  void unique_affected();
  double cost_of(const MeshView& v, uint32_t h, EvalScratch& scratch) const;
  void costs_of(const std::vector<uint32_t>& edges);
  void evaluate_and_push(uint32_t h);
  void push_evaluated(uint32_t h, double cost);
  void reevaluate_ahead(const QueueEntry& first);
  void evaluate_now(const std::vector<uint32_t>& edges);
  void collapse(const CollapseEvaluation& ev, SimplifyResult& result);
  bool next_collapse(CollapseEvaluation& ev, QueueEntry& entry);
  double with_removed(double mapping) const;
  void remove_component(uint32_t c, SimplifyResult& result);
  void touch_around(uint32_t v);
  void mark_dirty(uint32_t h);

  SimplifyOptions options_;
  ResearchOptions research_;
  // Order::Quadric and Estimate: the queue holds cheap keys (cheap_key), and only the edge on top
  // is evaluated, once, in full (next_collapse). Order::Bound: the §7.1 queue of bounds.
  bool cheap_ = options_.order != Order::Bound;
  std::vector<Quadric> quadrics_;   // per vertex, with cheap_: its quadric (summed on collapse)
  std::vector<uint32_t> key_ring_;  // estimated_bound's
  double diagonal_ = 0;             // of the input, with Order::Estimate (kLateSlackOfDiagonal)
  bool limited_ = false;            // with cheap_: an edge was skipped because its bound exceeded max_error
  std::vector<uint8_t> locked_;
  CollapseOptions eval_options_, final_options_;
  // The evaluations' buffers (mapping/scratch.h): one for this thread's evaluations, one per
  // worker for the parallel ones (kept across batches, so each thread allocates them once).
  EvalScratch scratch_;
  tbb::enumerable_thread_specific<EvalScratch> worker_scratch_;
  std::vector<Vec3> positions_;
  Connectivity conn_;
  std::vector<StoredBox> boxes_;  // rounded outward: mapping/stored_box.h
  // Per half-edge, one byte of flags (docs/memory.md): kDirty (lazy strategy: needs
  // re-evaluation before use), kExactKey (Order::Estimate: its key is its proven bound), kSeen
  // (collapse: already in affected_; cleared again before the collapse returns).
  static constexpr uint8_t kDirty = 1, kExactKey = 2, kSeen = 4;
  std::vector<uint8_t> flags_;
  // One entry per edge: its latest, with the last evaluated bound per half-edge (queue_.cost,
  // infinity: not collapsible) (simplify/edge_queue.h).
  EdgeQueue queue_;
  std::vector<uint32_t> affected_, ring_;
  std::vector<QueueEntry> ahead_;      // reevaluate_ahead: dirty entries taken off the queue
  std::vector<uint32_t> ahead_edges_;  // their half-edges
  std::vector<double> batch_cost_;     // costs_of: the costs of the edges given
  std::vector<uint32_t> immediate_;    // collapse: non-collapsible edges to look at again now
  int concurrency_ = 1;
  uint64_t evaluations_ = 0, final_evaluations_ = 0;
  double bound_ = 0, texture_bound_ = 0;
  double texture_limit_ = 0;  // max_texture_error less the room kept for the UVs' rounding
  AttributeState attrs_;      // §6: per-corner attributes and seams (src/simplify/attributes.h)
  // Components that may vanish (null with keep_components or one component), and D(R) of those
  // removed so far: the bound of a step is its mapping bound plus D (simplify/components.h).
  std::unique_ptr<ComponentRemovals> removals_;
  double removed_bound_ = 0;
  double total_bound_ = 0;  // the running maximum of mapping bound + D, as recorded
  size_t max_steps_ = 0;    // at most this many steps (run reserves them)
  Steps steps_;
  void record(const Step& step) {
    if (texture_bound_ != 0 || !steps_.texture.empty()) {
      steps_.texture.resize(steps_.steps.size(), 0.0);  // the steps before had none
      steps_.texture.push_back(texture_bound_);
    }
    steps_.steps.push_back(step);
  }
};

// Every edge once, before the first collapse: independent evaluations of one unchanging mesh, so
// they run in parallel (a quarter of all evaluations of a full run); the queue is then filled in
// edge order, so the result does not depend on the number of threads.
void Simplifier::evaluate_all() {
  const auto n = static_cast<uint32_t>(conn_.twin.size());
  if (cheap_) {
    for (uint32_t h = 0; h < n; ++h)
      if (canonical(h) == h) push_cheap(h);
    return;
  }
  const MeshView v = view();
  tbb::parallel_for(tbb::blocked_range<uint32_t>(0, n, 512), [&](const tbb::blocked_range<uint32_t>& r) {
    EvalScratch& scratch = worker_scratch_.local();
    for (uint32_t h = r.begin(); h < r.end(); ++h) {
      // TBB hands out chunks far larger than the grain size: look every 64 edges.
      if (h % 64 == 0 && cancelled()) return;  // the run is thrown away below
      // Each h is written by one thread only, and none is queued yet.
      if (canonical(h) == h) queue_.set_cost(h, cost_of(v, h, scratch));
    }
  });
  for (uint32_t h = 0; h < n; ++h) {
    if (canonical(h) != h) continue;
    ++evaluations_;
    queue_.requeue(h);
  }
}

// The cheap key of h: its quadric error (Order::Quadric), or the bound estimated at the
// quadric's choice of position (Order::Estimate).
double Simplifier::cheap_key(uint32_t h) {
  Vec3 p;
  const double q = quadric_key(conn_, positions_, quadrics_, locked_, h, &p);
  return options_.order == Order::Quadric || !std::isfinite(q) ? q : estimated_bound(h, p);
}

// What the evaluation's bound would be with the new vertex at p, roughly: the new boxes hold the
// old ones moved by the offsets between the surfaces (§4.3), so the largest box bound (eq. 8) of
// the triangles at either end plus the farthest of their planes from p (the incremental
// deviation's usual size, §5.2).
double Simplifier::estimated_bound(uint32_t h, Vec3 p) {
  double box = 0, reach = 0;
  for (uint32_t v : {conn_.origin(h), conn_.target(h)}) {
    outgoing_halfedges(conn_, v, key_ring_);
    for (uint32_t g : key_ring_) {
      const uint32_t t = tri_of(g);
      box = std::max(box, farthest_corner(load(boxes_[t])));
      const Vec3 p0 = positions_[conn_.he_vertex[3 * t]];
      const Vec3 n = cross(positions_[conn_.he_vertex[3 * t + 1]] - p0, positions_[conn_.he_vertex[3 * t + 2]] - p0);
      const double len = length(n);
      if (len > 0) reach = std::max(reach, std::fabs(dot(n, p - p0)) / len);
    }
  }
  return std::max(box, reach) + kReachShare * std::min(box, reach);
}

// With cheap_: h gets its key now (no dirty marks, the key costs less than a check).
void Simplifier::push_cheap(uint32_t h) {
  set_flag(h, kDirty | kExactKey, false);
  queue_.push({cheap_key(h), h});
}

// The queue key of h: its bound, or infinity when it cannot be collapsed now.
double Simplifier::cost_of(const MeshView& v, uint32_t h, EvalScratch& scratch) const {
  CollapseEvaluation ev = evaluate_collapse(v, h, eval_options_, scratch);
  return ev.ok() ? ev.bound : std::numeric_limits<double>::infinity();
}

// batch_cost_[i] = cost of edges[i], all against the same mesh: in parallel when there are
// several threads and several edges.
void Simplifier::costs_of(const std::vector<uint32_t>& edges) {
  batch_cost_.resize(edges.size());
  const MeshView v = view();
  if (concurrency_ < 2 || edges.size() < 2) {
    for (size_t i = 0; i < edges.size(); ++i) batch_cost_[i] = cost_of(v, edges[i], scratch_);
    return;
  }
  tbb::parallel_for(size_t{0}, edges.size(), size_t{1},
                    [&](size_t i) { batch_cost_[i] = cost_of(v, edges[i], worker_scratch_.local()); });
}

void Simplifier::evaluate_and_push(uint32_t h) { push_evaluated(h, cost_of(view(), h, scratch_)); }

// Edges that cannot be collapsed now stay in the queue at infinite cost: if a later collapse
// nearby marks them dirty, they are looked at again once everything finite has gone.
void Simplifier::push_evaluated(uint32_t h, double cost) {
  set_flag(h, kDirty, false);
  ++evaluations_;
  queue_.push({cost, h});
}

// Several threads, and `first` (just popped) is dirty: the dirty entries right behind it are
// re-evaluated together, speculatively, against the same mesh; then the results are taken in
// the order the one-at-a-time loop would have taken them. That loop pops the next entry only
// while its key comes before every cost re-evaluated so far (else the smallest of those is clean
// on top and is collapsed); from the first entry that fails this, the results are dropped and
// the entries go back unchanged. The collapses, their order and the counters are therefore
// exactly those of one thread; only the dropped evaluations are extra work.
void Simplifier::reevaluate_ahead(const QueueEntry& first) {
  ahead_.assign(1, first);
  ahead_edges_.assign(1, first.h);
  const size_t limit = 4 * static_cast<size_t>(concurrency_);
  while (!queue_.empty() && ahead_.size() < limit) {
    const QueueEntry next = queue_.top();
    if (!current(next)) {
      queue_.pop();  // stale: the loop would drop it too
      continue;
    }
    if (!flag(next.h, kDirty)) break;
    ahead_.push_back(next);
    ahead_edges_.push_back(next.h);
    queue_.pop();
  }
  costs_of(ahead_edges_);
  // Compared by the queue's own order (key and remainder, simplify/edge_queue.h): an entry not
  // yet re-pushed at its popped cost, `best` at its new one.
  uint32_t best = kNone;  // the smallest taken so far
  size_t i = 0;
  for (; i < ahead_.size(); ++i) {
    if (i > 0 && !queue_.pops_before(ahead_[i].h, best)) break;  // `best` would pop first
    push_evaluated(ahead_[i].h, batch_cost_[i]);
    if (i == 0 || queue_.pops_before(ahead_[i].h, best)) best = ahead_[i].h;
  }
  for (; i < ahead_.size(); ++i) queue_.requeue(ahead_[i].h);  // unchanged
}

// Edges evaluated against one unchanging mesh (together, see costs_of), then pushed in order.
void Simplifier::evaluate_now(const std::vector<uint32_t>& edges) {
  costs_of(edges);
  for (size_t i = 0; i < edges.size(); ++i) push_evaluated(edges[i], batch_cost_[i]);
}

// §7.1: the edge keeps its last known cost in the queue but must be re-evaluated before use. A
// fresh entry is pushed because the old one may already have been popped and dropped (an edge
// that was not collapsible when it last reached the top).
void Simplifier::mark_dirty(uint32_t h) {
  // An edge that could not be collapsed has no meaningful queue position: find out now whether
  // the change made it collapsible (otherwise it would wait behind every finite entry).
  if (queue_.cost(h) == std::numeric_limits<double>::infinity()) {
    immediate_.push_back(h);  // evaluated by the caller, together with the others
    return;
  }
  if (flag(h, kDirty)) return;
  set_flag(h, kDirty, true);
  queue_.requeue(h);
}

// Edges whose neighbourhood includes a triangle at v: every edge at v or at one of its neighbours.
void Simplifier::touch_around(uint32_t v) {
  outgoing_halfedges(conn_, v, ring_);
  for (uint32_t g : ring_) {
    affected_.push_back(canonical(g));           // v → x
    affected_.push_back(canonical(prev_he(g)));  // y → v (the only way to reach a border's last edge)
  }
}

// Each edge of affected_ once, in first-seen order (the order does not matter: the queue's order
// is total and the evaluations all see the same mesh). A flag bit instead of a sort: no branches
// to mispredict; one bit instead of a 32-bit stamp per half-edge (docs/memory.md).
void Simplifier::unique_affected() {
  size_t n = 0;
  for (uint32_t e : affected_) {
    affected_[n] = e;
    n += !flag(e, kSeen);
    flags_[e] |= kSeen;
  }
  affected_.resize(n);
  for (uint32_t e : affected_) set_flag(e, kSeen, false);
}

void Simplifier::collapse(const CollapseEvaluation& ev, SimplifyResult& result) {
  const uint32_t h = ev.collapse_he;  // the evaluator orients it: its origin survives
  const uint32_t a = conn_.origin(h), b = conn_.target(h);
  collapse_edge(conn_, h);
  if (cheap_) add_to(quadrics_[a], quadrics_[b]);  // GH: the merged vertex answers for both
  positions_[a] = ev.position;
  for (size_t j = 0; j < ev.new_tri_ids.size(); ++j) boxes_[ev.new_tri_ids[j]] = store_outward(ev.new_boxes[j]);
  bound_ = std::max(bound_, ev.bound);
  texture_bound_ = std::max(texture_bound_, ev.texture_bound);
  attrs_.apply(conn_, ev, a, result.pm);
  total_bound_ = std::max(total_bound_, with_removed(bound_));
  record({.kept = a, .removed = b, .position = ev.position, .bound = ev.bound});
  result.pm.triangles_after.push_back(conn_.alive_triangles);
  if (research_.heavy_checks) {
    std::string problem = validate_around(conn_, a);
    if (!problem.empty()) throw std::logic_error("connectivity invalid after collapse: " + problem);
  }
  // Everything within one ring of the new vertex's neighbours changed its neighbourhood.
  affected_.clear();
  outgoing_halfedges(conn_, a, ring_);
  std::vector<uint32_t> around = ring_;
  touch_around(a);
  for (uint32_t g : around) touch_around(conn_.target(g));
  if (conn_.is_border_vertex(a)) touch_around(conn_.origin(prev_he(around.back())));
  unique_affected();
  if (cheap_) {  // every key near a changed; an edge refused before is tried again (as §7.1 does)
    for (uint32_t e : affected_) push_cheap(e);
    return;
  }
  immediate_.clear();
  for (uint32_t e : affected_) {
    if (options_.strategy == Strategy::Complete) {
      immediate_.push_back(e);
    } else {
      mark_dirty(e);
    }
  }
  evaluate_now(immediate_);
}

// Pops until the top of the queue is a clean edge whose full evaluation holds (§7.1); false when
// the queue runs out. `entry` is the popped entry, to push back if the step taken is a removal.
bool Simplifier::next_collapse(CollapseEvaluation& ev, QueueEntry& entry) {
  while (!queue_.empty()) {
    if (cancelled()) throw Cancelled();
    entry = queue_.top();
    queue_.pop();
    const uint32_t h = entry.h;
    if (!current(entry)) continue;
    if (flag(h, kDirty)) {  // §7.1: re-evaluate, put back, pick again
      if (concurrency_ > 1)
        reevaluate_ahead(entry);
      else
        evaluate_and_push(h);
      continue;
    }
    if (entry.cost == std::numeric_limits<double>::infinity()) continue;  // clean and not collapsible
    // The entry is clean, so its cost is current; the evaluation itself (position, boxes) is not
    // stored per edge, so it is recomputed for the collapse (counted apart from the evaluations).
    ++final_evaluations_;
    ev = evaluate_collapse(view(), h, final_options_, scratch_);
    // The full evaluation can find a doubt the key's did not: carrying the attributes (§6), or
    // the high ends of the crossings' rounding intervals, which the key leaves out
    // (OverlayInput::key_only). The edge is then not collapsible until a collapse nearby.
    if (!ev.ok()) {
      queue_.set_cost(h, std::numeric_limits<double>::infinity());
      continue;
    }
    if (options_.order == Order::Estimate && !flag(h, kExactKey) && later_than_next(ev.bound)) {
      // Estimated too low: back in at its proven bound, which is now its key until a change nearby.
      set_flag(h, kExactKey, true);
      queue_.push({ev.bound, h});
      continue;
    }
    return true;
  }
  return false;
}

// Whether an edge whose bound is `bound` would come after the next current entry of the queue.
bool Simplifier::later_than_next(double bound) {
  while (!queue_.empty() && !current(queue_.top())) queue_.pop();
  return !queue_.empty() && (1 + kLateSlack) * queue_.top().cost + kLateSlackOfDiagonal * diagonal_ < bound;
}

// A mapping bound plus D(R) of the removed components, rounded up (exact without removals).
double Simplifier::with_removed(double mapping) const {
  return removed_bound_ > 0 ? geom::add_up(mapping, removed_bound_) : mapping;
}

// Component c vanishes whole (its current triangles die; it shares no vertex with the rest of
// the split mesh, so the others' connectivity is untouched): a step of the continuum whose
// bound is the mapping bound so far plus the new D(R) (simplify/components.h).
void Simplifier::remove_component(uint32_t c, SimplifyResult& result) {
  removed_bound_ = removals_->remove(c);
  for (uint32_t t : removals_->triangles_of(c)) {
    if (!conn_.tri_alive[t]) continue;
    conn_.tri_alive[t] = 0;
    --conn_.alive_triangles;
    for (uint32_t k = 0; k < 3; ++k) conn_.vertex_he[conn_.he_vertex[3 * t + k]] = kNone;
  }
  total_bound_ = std::max(total_bound_, with_removed(bound_));
  record({.kept = c, .removed = kComponentRemoved, .position = {}, .bound = removed_bound_});
  result.pm.triangles_after.push_back(conn_.alive_triangles);
  if (attrs_.active()) {  // no corner changes
    if (result.pm.corner_begin.empty()) result.pm.corner_begin.push_back(0);
    result.pm.corner_begin.push_back(static_cast<uint32_t>(result.pm.corner_updates.size()));
  }
}

void Simplifier::begin(SimplifyResult& result) {
  // Reserved once (docs/memory.md): a doubling vector holds its records twice while it grows, and
  // the pages of the reserve that no record reaches are never touched.
  steps_.steps.reserve(max_steps_);
  result.pm.triangles_after.reserve(max_steps_ + 1);
  result.pm.triangles_after.push_back(conn_.alive_triangles);
  concurrency_ = static_cast<int>(
      std::min<size_t>(tbb::this_task_arena::max_concurrency(),
                       tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)));
  evaluate_all();
  report_progress();
}

bool Simplifier::run_to(double limit, SimplifyResult& result) {
  result.stop = StopReason::NothingCollapsible;
  CollapseEvaluation ev;
  QueueEntry top{};
  while (true) {
    if (cancelled()) throw Cancelled();
    if (conn_.alive_triangles <= options_.target_triangles) {
      result.stop = StopReason::TargetTriangles;
      break;
    }
    const bool have = next_collapse(ev, top);
    const double collapse_total = have ? with_removed(std::max(bound_, ev.bound)) : HUGE_VAL;
    // One bound order: the best removal goes first when the bound after it is no larger than
    // after the best collapse (a removal's cost is its bound).
    if (removals_ && removals_->any_candidate()) {
      const uint32_t c = removals_->best_candidate().first;
      const double removal_total = geom::add_up(bound_, removals_->trial(c));
      // With cheap_, a removal over the limit is not the end: smaller collapses may still follow.
      if (removal_total <= collapse_total && !(cheap_ && removal_total > limit)) {
        if (removal_total > limit) {
          if (have) queue_.requeue(top.h);  // still current: a larger limit takes it next
          result.stop = StopReason::ErrorLimit;
          break;
        }
        if (have) queue_.requeue(top.h);  // still current: the removal does not touch its neighbourhood
        remove_component(c, result);
        continue;
      }
    }
    if (!have) {
      if (limited_) result.stop = StopReason::ErrorLimit;
      break;
    }
    if (collapse_total > limit) {
      if (cheap_) {
        // Not in bound order: this edge alone is over the limit (until a collapse nearby).
        limited_ = true;
        queue_.set_cost(top.h, std::numeric_limits<double>::infinity());
        continue;
      }
      queue_.requeue(top.h);  // still current and clean: a larger limit collapses it next
      result.stop = StopReason::ErrorLimit;
      break;
    }
    if (attrs_.has_uvs() && std::max(texture_bound_, ev.texture_bound) > texture_limit_) {
      // The queue is ordered by the geometric bound, so this edge alone is skipped (until a
      // collapse nearby marks it again) rather than ending the run.
      queue_.set_cost(top.h, std::numeric_limits<double>::infinity());
      continue;
    }
    collapse(ev, result);
    if (steps_.steps.size() % kProgressEvery == 0) report_progress();
  }
  if (queue_.empty() && conn_.alive_triangles <= options_.target_triangles) result.stop = StopReason::TargetTriangles;
  return result.stop == StopReason::ErrorLimit && !cheap_;
}

void Simplifier::finish(SimplifyResult& result) const {
  if (research_.heavy_checks) {
    std::string problem = validate_connectivity(conn_);
    if (!problem.empty()) throw std::logic_error("connectivity invalid at the end: " + problem);
  }
  result.triangles = conn_.alive_triangles;
  result.bound = total_bound_;
  result.texture_bound = texture_bound_;
  result.uv_lipschitz = attrs_.lipschitz();
  result.evaluations = cheap_ ? final_evaluations_ : evaluations_;
  result.collapses = steps_.steps.size();
}

// The records of the steps, with the running maxima as the loop computed them: mapping bound
// bound_ = max of the collapses' bounds, total = max of bound_ + D(R) (with_removed).
void expand_steps(const Steps& s, ProgressiveMesh& pm) {
  pm.collapses.reserve(s.steps.size());
  double bound = 0, removed = 0, total = 0;
  for (size_t k = 0; k < s.steps.size(); ++k) {
    const Step& step = s.steps[k];
    const double texture = s.texture.empty() ? 0.0 : s.texture[k];
    const bool removal = step.removed == kComponentRemoved;
    if (removal)
      removed = step.bound;
    else
      bound = std::max(bound, step.bound);
    total = std::max(total, removed > 0 ? geom::add_up(bound, removed) : bound);
    if (removal)
      pm.collapses.push_back({step.kept, kComponentRemoved, {}, total, texture});
    else
      pm.collapses.push_back({step.kept, step.removed, step.position, total, texture, step.bound});
  }
}

}  // namespace

namespace {

// The mesh the loop simplifies: the input without the attributes not asked for, cut into
// manifold surfaces, and its locked vertices.
struct Prepared {
  Mesh mesh;
  SplitStats split;
};

// The input without the attributes not asked for (mapping/seams.h: the others constrain the
// collapses).
Mesh with_asked_attributes(const Mesh& input, const SimplifyOptions& options) {
  Mesh mesh = input;
  if (!options.keep_uvs) mesh.uvs.clear(), mesh.uv_triangles.clear();
  if (!options.keep_normals) mesh.normals.clear(), mesh.normal_triangles.clear();
  if (!options.keep_colors) mesh.colors.clear(), mesh.color_triangles.clear();
  return mesh;
}

Prepared prepare(const Mesh& input, const SimplifyOptions& options) {
  Prepared p{.mesh = with_asked_attributes(input, options), .split = {}};
  Mesh& mesh = p.mesh;
  // The paper's split into manifold surfaces (§8); see mesh/split.h. Going beyond it, the
  // junction vertices are locked so that the pieces stay joined there.
  // A face with a repeated vertex is a segment (or a point), not surface: it is dropped. Its
  // vertices are locked so that, when the segment lies along an edge of the surface (welding
  // makes such faces from slivers), that edge stays and the bound still covers it. A segment
  // that touches no proper triangle is not covered (docs/design.md).
  std::vector<uint8_t> on_degenerate(mesh.positions.size(), 0);
  for (const Tri& t : mesh.triangles)
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      on_degenerate[t[0]] = on_degenerate[t[1]] = on_degenerate[t[2]] = 1;
  p.split = make_manifold(mesh);
  for (size_t v = 0; v < on_degenerate.size(); ++v) p.split.junction[v] |= on_degenerate[v];
  return p;
}

// Before the loop: the setup's temporaries (split, renumbering, connectivity) are freed by now,
// but glibc keeps the pages of freed blocks below its mmap threshold (which grows up to 32 MB as
// large blocks are freed), and the loop's own arrays mostly come from fresh mappings: without
// this, those pages stay resident through the whole run. After it, likewise for the simplifier's
// arrays, which the records, the base and the caller's encoding would not reuse (docs/memory.md).
void release_free_memory() {
#ifdef __GLIBC__
  malloc_trim(0);
#endif
}

// The progressive mesh of the steps so far, as run_greedy makes it at the end (a copy: the run
// goes on). `prepared`: the split mesh when it is the base, null when the base is the input.
ProgressiveMesh so_far(const Simplifier& s, const ProgressiveMesh& partial, const Renumbering& order, const Mesh& input,
                       const SimplifyOptions& options, const Prepared* prepared) {
  ProgressiveMesh pm = partial;
  expand_steps(s.steps(), pm);
  restore_numbering(pm, order);
  if (prepared) {
    pm.base = prepared->mesh;
    pm.vertex_origin = prepared->split.origin;
  } else {
    pm.base = with_asked_attributes(input, options);
    pm.vertex_origin.resize(pm.base.positions.size());
    std::iota(pm.vertex_origin.begin(), pm.vertex_origin.end(), 0u);
  }
  return pm;
}

// The loop to max_error, stopping on the way at each stage while go_on, shown the progressive
// mesh so far (`snapshot`), says to run on (bound order only: GreedyOptions::stages).
void run_stages(Simplifier& s, SimplifyResult& r, const GreedyOptions& greedy,
                const std::function<ProgressiveMesh()>& snapshot) {
  const double limit = greedy.user.max_error;
  if (greedy.user.order == Order::Bound && greedy.go_on)
    for (double stage : greedy.stages) {
      if (!(stage < limit)) break;
      if (!s.run_to(stage, r) || !greedy.go_on(snapshot())) return;
    }
  s.run_to(limit, r);
}

}  // namespace

SimplifyResult run_greedy(const Mesh& input, const GreedyOptions& greedy) {
  const SimplifyOptions& options = greedy.user;
  auto p = std::make_unique<Prepared>(prepare(input, options));
  // Memory (docs/memory.md): the simplifier keeps its own renumbered copy, so the prepared mesh
  // (the progressive mesh's base) lives through the run only when the split changed it. A split
  // that changed nothing (a clean manifold input: no triangle dropped, turned or renumbered, no
  // vertex added) leaves the base the input itself, copied again after the run.
  const bool split_is_identity =
      p->mesh.positions.size() == input.positions.size() && p->mesh.triangles == input.triangles;
  // Locked vertices (the chunk pipeline's borders) join the junctions: never collapsed.
  if (!greedy.locked.empty())
    for (size_t v = 0; v < p->split.origin.size(); ++v)
      if (p->split.origin[v] < greedy.locked.size()) p->split.junction[v] |= greedy.locked[p->split.origin[v]];
  // Simplified in Morton order for memory locality, recorded in the caller's (simplify/locality.h).
  Renumbering order = spatial_order(p->mesh);
  if (options.cancel && options.cancel->load(std::memory_order_relaxed))
    throw Cancelled();  // before the next long step
  std::unique_ptr<Simplifier> s;
  {
    // Components are labelled on the caller's numbering (removal steps name them so); the
    // simplifier's triangles follow the renumbering. The renumbered copy is a temporary.
    std::vector<uint32_t> component = label_components(p->mesh.triangles, p->mesh.positions.size(), p->split.origin);
    std::vector<uint32_t> renumbered_component(component.size());
    for (size_t t = 0; t < component.size(); ++t) renumbered_component[t] = component[order.tri_old[t]];
    component = {};
    std::vector<uint8_t> locked = renumbered_flags(p->split.junction, order);
    p->split.junction = {};
    const Mesh mesh = renumbered(p->mesh, order);
    if (split_is_identity) p.reset();
    order.vertex_new = {};  // restore_numbering reads vertex_old, and tri_old for corner updates
    if (!mesh.has_uvs() && !mesh.has_normals() && !mesh.has_colors()) order.tri_old = {};
    s = std::make_unique<Simplifier>(mesh, greedy, std::move(locked), std::move(renumbered_component));
  }
  release_free_memory();
  SimplifyResult r;
  s->begin(r);
  run_stages(*s, r, greedy,
             [&] { return so_far(*s, r.pm, order, input, options, split_is_identity ? nullptr : p.get()); });
  s->finish(r);
  Steps steps = s->take_steps();
  s.reset();
  release_free_memory();  // the simplifier's arrays, before the records and the base are made
  expand_steps(steps, r.pm);
  steps = {};
  release_free_memory();
  restore_numbering(r.pm, order);
  order = {};
  if (split_is_identity) {
    r.pm.base = with_asked_attributes(input, options);
    r.pm.vertex_origin.resize(r.pm.base.positions.size());
    std::iota(r.pm.vertex_origin.begin(), r.pm.vertex_origin.end(), 0u);  // what the split's would be
  } else {
    r.pm.base = std::move(p->mesh);
    r.pm.vertex_origin = std::move(p->split.origin);
  }
  return r;
}

}  // namespace boundlod::detail
