#pragma once
/// \file
/// DIRT: Dominance-Informed Region Trees.
/// Z. Littlefield and K. E. Bekris, "Efficient and Asymptotically Optimal Kinodynamic Motion
/// Planning via Dominance-Informed Regions", IROS 2018.
///
/// Each node has a cost-to-come g, an admissible heuristic h and a dominance radius. Selection
/// samples a state and picks uniformly among the nodes whose region contains the sample (the
/// nearest node's region-holders when none does). A node's first expansion generates a blossom of
/// `blossom` candidates, tried best heuristic first, one per selection; later expansions generate
/// one. A new node's radius starts at its distance to the parent and shrinks to the distance of
/// every neighbour with a better f = g + h; neighbours with a worse f shrink to their distance from
/// it. Branch and bound drops candidates and leaves whose g + h exceeds the best solution. Optional
/// pruning drops a candidate whose region lies inside a better node's region and removes nodes
/// whose region lies inside the new node's (never the best solution's branch). A child whose h,
/// or whose expansion guidance (RoGuE's roadmap cost-to-go), is better than its parent's is
/// expanded next (greedy descent).
///
/// Usage:
///   rogue::Dirt<MyProblem> planner(problem, {.blossom = 5}, rogue::RandomExpansion{}, seed);
///   auto solution = planner.solve({.seconds = 10});  // call again to continue (anytime)

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>

#include "rogue/planners/tree.hpp"

namespace rogue {

struct DirtParams {
  int blossom = 5;       ///< candidates generated at a node's first expansion
  bool pruning = true;   ///< remove dominated nodes and candidates
  /// Answer "which regions contain x" from nearest-neighbour structures split by radius class
  /// instead of one radius query at the largest radius. Same tree, same result, fewer distance
  /// evaluations; off only to check exactly that.
  bool dominance_index = true;
};

namespace detail {

/// The selectable nodes, grouped by dominance radius: class 0 holds radii above `top`, class k
/// radii in (top / 2^k, top / 2^(k-1)], the last class everything smaller. "Which regions contain
/// x" then asks each class for the points within its largest radius: a node's region is small
/// where the tree is dense, so most of the tree is searched with a small radius. Radii only
/// shrink, so a node only moves to smaller classes.
template <class Nn, class Metric, class Nodes>
class DominanceIndex {
 public:
  static constexpr int classes = 8;
  static constexpr double top = 0.5;

  explicit DominanceIndex(const Metric& metric) {
    for (int k = 0; k < classes; ++k) trees_.emplace_back(metric);
    node_of_.resize(classes);
  }

  template <class State>
  void insert(std::int32_t node, const State& x, double radius) {
    if (slot_.size() <= static_cast<std::size_t>(node)) slot_.resize(node + 1, {-1, 0});
    const int k = class_of(radius);
    const auto local = trees_[k].insert(x);
    node_of_[k].push_back(node);
    slot_[node] = {k, local};
  }
  template <class State>
  void shrink(std::int32_t node, const State& x, double radius) {
    const int k = class_of(radius);
    if (slot_[node].first < 0 || k == slot_[node].first) return;
    remove(node);
    insert(node, x, radius);
  }
  void remove(std::int32_t node) {
    auto& [k, local] = slot_[node];
    if (k < 0) return;
    trees_[k].remove(local);
    k = -1;
  }

  /// Appends every indexed node j with distance(x, j) <= radius(j) to `out`.
  template <class State>
  void containing(const State& x, const Nodes& nodes, double max_radius,
                  std::vector<Neighbor>& scratch, std::vector<Neighbor>& out) const {
    for (int k = 0; k < classes; ++k) {
      if (trees_[k].size() == 0) continue;
      const double bound = k == 0 ? max_radius : top / static_cast<double>(1u << (k - 1));
      trees_[k].within(x, bound, scratch);
      for (const auto& nb : scratch) {
        const std::int32_t j = node_of_[k][nb.id];
        if (nb.distance <= nodes[j].radius) out.push_back({static_cast<std::size_t>(j), nb.distance});
      }
    }
  }

 private:
  static int class_of(double radius) {
    int k = 0;
    for (double b = top; k < classes - 1 && radius <= b; b *= 0.5) ++k;
    return k;
  }

  std::vector<Nn> trees_;
  std::vector<std::vector<std::int32_t>> node_of_;
  std::vector<std::pair<int, std::size_t>> slot_;  ///< per node: class (-1: not indexed), local id
};

}  // namespace detail

template <class ProblemT, class... Options>
class Dirt : public detail::TreePlannerBase<ProblemT, Options...> {
  using Base = detail::TreePlannerBase<ProblemT, Options...>;

 public:
  using typename Base::CandidateType;
  using typename Base::ExpansionType;
  using typename Base::SolutionType;
  using typename Base::State;

  explicit Dirt(ProblemT problem, DirtParams params = {}, ExpansionType expansion = {},
                std::uint64_t seed = 1)
      : Base(std::move(problem), std::move(expansion), seed), params_(params) {
    if (params_.blossom < 1) throw std::invalid_argument("DirtParams.blossom must be >= 1");
    if (params_.dominance_index) index_.insert(0, this->nodes_[0].state, this->nodes_[0].radius);
  }

  /// Grows the tree until the budget is spent; returns the best plan so far, re-propagated.
  SolutionType solve(const Budget& budget) {
    const detail::Stopwatch clock;
    const auto it0 = this->stats_.iterations;
    const auto steps0 = this->propagator_.dynamics_steps();
    while (!this->budget_exhausted(budget, clock, it0, steps0)) iterate(clock);
    this->sync_stats(clock.seconds());
    this->elapsed_ = this->stats_.seconds;
    return this->make_solution();
  }

 private:
  double f(std::int32_t i) const { return this->nodes_[i].cost + this->nodes_[i].heuristic; }

  /// Every selectable node whose region contains x, in `out`, ascending by id.
  void regions_containing(const State& x, std::vector<Neighbor>& out) {
    out.clear();
    if (params_.dominance_index) {
      index_.containing(x, this->nodes_, max_radius_, scratch_neighbors_, out);
    } else {
      this->nn_.within(x, max_radius_, scratch_neighbors_);
      for (const auto& nb : scratch_neighbors_)
        if (nb.distance <= this->nodes_[nb.id].radius) out.push_back(nb);
    }
    // The structures return neighbours in their own order; sorting makes every choice depend on
    // the seed only, not on the nearest-neighbour strategy.
    std::sort(out.begin(), out.end(), [](const Neighbor& a, const Neighbor& b) { return a.id < b.id; });
  }

  /// Uniform choice among the selectable nodes whose region contains `x`; -1 when none does.
  std::int32_t pick_dominating(const State& x) {
    regions_containing(x, holders_);
    if (holders_.empty()) return -1;
    return static_cast<std::int32_t>(holders_[static_cast<std::size_t>(
        this->rng_.uniform_int(0, static_cast<std::int64_t>(holders_.size()) - 1))].id);
  }

  std::int32_t select() {
    const State sample = this->problem_.sample_state(this->rng_);
    if (const std::int32_t i = pick_dominating(sample); i >= 0) return i;
    const auto nearest = this->nn_.nearest(sample);
    const auto n = static_cast<std::int32_t>(nearest->id);
    if (const std::int32_t i = pick_dominating(this->nodes_[n].state); i >= 0) return i;
    return n;
  }

  void iterate(const detail::Stopwatch& clock) {
    ++this->stats_.iterations;
    if (this->nn_.size() == 0) return;  // everything was pruned away: nothing left to grow
    const std::int32_t parent = greedy_next_ >= 0 ? greedy_next_ : select();
    greedy_next_ = -1;
    auto& node = this->nodes_[parent];
    if (node.pending.empty()) {
      const int count = node.expansions == 0 ? params_.blossom : 1;
      this->expansion_.expand(this->problem_,
                              ExpansionRequest<State>{node.state, node.expansions, count},
                              this->rng_, this->propagator_, node.pending);
      ++node.expansions;
      for (auto& c : node.pending) c.sort_key = this->problem_.heuristic(c.end);
      // Best (smallest heuristic) last, so candidates are popped best first.
      std::stable_sort(node.pending.begin(), node.pending.end(),
                       [](const CandidateType& a, const CandidateType& b) {
                         return a.sort_key > b.sort_key;
                       });
    }
    while (!this->nodes_[parent].pending.empty()) {
      CandidateType c = std::move(this->nodes_[parent].pending.back());
      this->nodes_[parent].pending.pop_back();
      if (try_add(parent, c, clock)) break;
    }
  }

  /// Adds candidate c below parent unless it collided, is bounded or dominated.
  bool try_add(std::int32_t parent, const CandidateType& c, const detail::Stopwatch& clock) {
    auto& st = this->stats_;
    if (!c.valid) {
      ++st.candidates_invalid;
      return false;
    }
    const double cost = this->nodes_[parent].cost + c.duration;
    const double f_new = cost + c.sort_key;
    if (this->has_solution() && f_new > this->best_cost()) {
      ++st.candidates_bounded;
      return false;
    }
    double radius = this->metric_.distance(c.end, this->nodes_[parent].state);
    gather_neighbours(c.end, radius);
    for (const auto& nb : this->neighbors_)
      if (f_new > f(static_cast<std::int32_t>(nb.id))) radius = std::min(radius, nb.distance);
    if (params_.pruning) {
      for (const auto& nb : this->neighbors_) {
        const auto j = static_cast<std::int32_t>(nb.id);
        if (f_new > f(j) && radius + nb.distance < this->nodes_[j].radius) {
          ++st.candidates_pruned;
          return false;  // the new region lies inside a better node's region
        }
      }
    }
    const std::int32_t id = this->add_node(c.end, parent, c.segments, c.duration);
    this->nodes_[id].radius = radius;
    if (params_.dominance_index) index_.insert(id, c.end, radius);
    max_radius_ = std::max(max_radius_, radius);
    const double f_id = f(id);
    for (const auto& nb : this->neighbors_) {
      const auto j = static_cast<std::int32_t>(nb.id);
      if (f_id < f(j)) {
        auto& other = this->nodes_[j];
        if (nb.distance < other.radius) {
          other.radius = nb.distance;
          if (params_.dominance_index) index_.shrink(j, other.state, other.radius);
        }
        if (params_.pruning && other.radius + nb.distance < radius && !this->on_best_branch(j)) {
          deselect(j);
          this->delete_dead_leaves(j);
        }
      }
    }
    const auto& p = this->nodes_[parent];
    const auto& n = this->nodes_[id];
    if (n.heuristic < p.heuristic || n.guidance < p.guidance) greedy_next_ = id;
    if (this->consider_goal(id, clock)) branch_and_bound();
    return true;
  }

  /// The nodes a new node at x can interact with, in neighbors_: those within its initial radius
  /// (they can shrink it, or lie inside it) and those whose region contains x (they shrink to it,
  /// or contain it). Without the index: everything within max(radius, largest radius).
  void gather_neighbours(const State& x, double radius) {
    auto& out = this->neighbors_;
    if (!params_.dominance_index) {
      this->nn_.within(x, std::max(radius, max_radius_), out);
      return;
    }
    this->nn_.within(x, radius, out);
    regions_containing(x, holders_);
    if (seen_.size() < this->nodes_.size() + 1) seen_.resize(this->nodes_.size() + 1, 0);
    ++stamp_;
    for (const auto& nb : out) seen_[nb.id] = stamp_;
    for (const auto& nb : holders_)
      if (seen_[nb.id] != stamp_) out.push_back(nb);
  }

  void deselect(std::int32_t i) {
    Base::deselect(i);
    if (params_.dominance_index) index_.remove(i);
  }

  /// After a better solution: deselect every node with g + h above the best cost and delete the
  /// leaves among them (bottom-up, so whole dead branches go).
  void branch_and_bound() {
    const double bound = this->best_cost();
    auto& nodes = this->nodes_;
    for (std::int32_t i = static_cast<std::int32_t>(nodes.size()) - 1; i > 0; --i) {
      if (nodes[i].deleted || !(f(i) > bound) || i == this->best_goal_) continue;
      deselect(i);
      this->delete_dead_leaves(i);
    }
    if (greedy_next_ >= 0 && !nodes[greedy_next_].selectable) greedy_next_ = -1;
  }

  DirtParams params_;
  double max_radius_ = 0.0;
  std::int32_t greedy_next_ = -1;
  detail::DominanceIndex<typename Base::Nn, typename Base::StateMetric,
                         std::vector<typename Base::Node>>
      index_{this->metric_};
  std::vector<Neighbor> holders_, scratch_neighbors_;
  std::vector<std::uint32_t> seen_;
  std::uint32_t stamp_ = 0;
};

}  // namespace rogue
