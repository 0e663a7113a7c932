#pragma once
/// \file
/// The motion tree shared by RRT and DIRT: nodes with their incoming edge, cost-to-come and
/// heuristic, a nearest-neighbour structure over the selectable nodes, the best solution, the
/// anytime record, and the extraction and re-propagation of a plan.
///
/// With a plan improvement policy (the `improve<...>` option, improvement/shortcut.hpp), each
/// iteration may be followed by an improvement round on the best plan; a shorter plan that
/// re-propagates valid into the goal region joins the tree as a new branch (one node per segment,
/// from the deepest node it shares with the old plan), becomes the best solution and enters the
/// anytime record like any other.
///
/// Invariants: node i's id in the nearest-neighbour structure is i (nodes are inserted once, in
/// order); a node's parent chain always reaches the root, even for nodes that were removed, so any
/// node ever added has a valid plan.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include "rogue/base/finite.hpp"
#include "rogue/base/small_vector.hpp"
#include "rogue/expansions/expansion.hpp"
#include "rogue/planners/options.hpp"
#include "rogue/problem/budget.hpp"
#include "rogue/problem/plan_path.hpp"
#include "rogue/problem/problem.hpp"
#include "rogue/problem/solution.hpp"
#include "rogue/propagation/propagator.hpp"
#include "rogue/propagation/replay.hpp"

namespace rogue {

template <class State, class Control>
struct TreeNode {
  State state;
  std::int32_t parent = -1;
  std::int32_t children = 0;  ///< live (not deleted) children
  double cost = 0.0;          ///< g: duration from the root, s
  double heuristic = 0.0;     ///< h: admissible time-to-goal, s
  double radius = 0.0;        ///< DIRT's dominance radius (state metric)
  double guidance = std::numeric_limits<double>::infinity();  ///< expansion's cost-to-go
  unsigned expansions = 0;                ///< how many times this node generated candidates
  bool selectable = true;                 ///< still in the nearest-neighbour structure
  bool deleted = false;                   ///< removed from the tree (a dead leaf)
  SmallVector<Segment<Control>, 1> edge;  ///< from the parent
  std::vector<Candidate<State, Control>> pending;  ///< DIRT: generated, not yet tried
};

namespace detail {

/// State and bookkeeping common to the tree planners, and their construction: a planner inherits
/// this constructor, and its Params (RrtParams, DirtParams) check themselves (`params.check()`,
/// std::invalid_argument naming the field) once the problem has. Not a public API.
template <class ProblemT, class Params, class... Options>
class TreePlannerBase {
 public:
  using Opts = PlannerOptions<Options...>;
  using S = typename ProblemT::SystemType;
  using State = typename ProblemT::State;
  using Control = typename ProblemT::Control;
  using StateMetric = decltype(std::declval<const S&>().state_metric());
  using Nn = typename Opts::NearestStrategy::template type<State, StateMetric>;
  using ExpansionType = typename Opts::Expansion;
  using Propagation = typename Opts::Propagation;
  using PropagatorType = typename Propagation::template type<S, typename ProblemT::ValidityType>;
  using Node = TreeNode<State, Control>;
  using CandidateType = Candidate<State, Control>;
  using SolutionType = Solution<State, Control>;
  using ImproverType = typename Opts::Improver;
  static constexpr bool improves = !std::is_same_v<ImproverType, no_improvement>;
  static_assert(Expansion<ExpansionType, ProblemT, PropagatorType>,
                "rogue: the expansion option does not model rogue::Expansion for this problem");
  static_assert(Propagator<PropagatorType>,
                "rogue: the propagator option does not give a rogue::Propagator for this problem");
  static_assert(NearestNeighbors<Nn, State>,
                "rogue: the nearest strategy does not model rogue::NearestNeighbors");

  explicit TreePlannerBase(ProblemT problem, Params params = {}, ExpansionType expansion = {},
                           std::uint64_t seed = 1, ImproverType improver = {})
      : params_(params),
        problem_((problem.check(), std::move(problem))),
        expansion_(std::move(expansion)),
        improver_(std::move(improver)),
        propagator_(problem_.system, problem_.validity),
        metric_(problem_.system.state_metric()),
        nn_(metric_),
        rng_(seed),
        improver_rng_(improver_seed(seed)) {
    add_node(problem_.start, -1, {}, 0.0);
    params_.check();
  }

  const ProblemT& problem() const { return problem_; }
  const std::vector<Node>& nodes() const { return nodes_; }
  const PlannerStats& stats() const { return stats_; }
  const ExpansionType& expansion_strategy() const { return expansion_; }
  const ImproverType& improver() const { return improver_; }
  bool has_solution() const { return best_goal_ >= 0; }

  /// Counts `seconds` spent preparing this query before the tree grew (RogueTree's connection and
  /// wavefront) as online time, the way a user waiting for a plan sees it: stats().seconds and
  /// the anytime record (hence time_to_first_solution) include it, and the next solve()'s
  /// wall-clock budget is charged with it. Throws std::invalid_argument unless finite and >= 0.
  void count_preparation(double seconds) {
    checked(seconds, kNonNegative, "preparation seconds");
    elapsed_ += seconds;
    uncharged_preparation_ += seconds;
    stats_.preparation_seconds += seconds;
    stats_.seconds = elapsed_;
  }
  double best_cost() const {
    return has_solution() ? nodes_[best_goal_].cost : std::numeric_limits<double>::infinity();
  }

 protected:
  std::int32_t add_node(const State& x, std::int32_t parent,
                        const SmallVector<Segment<Control>, 1>& edge, double edge_cost) {
    Node& n = nodes_.emplace_back();
    n.state = x;
    n.parent = parent;
    n.edge = edge;
    n.cost = parent >= 0 ? nodes_[parent].cost + edge_cost : 0.0;
    n.heuristic = problem_.heuristic(x);
    if constexpr (GuidedExpansion<ExpansionType, State>) n.guidance = expansion_.guidance(x);
    const auto id = static_cast<std::int32_t>(nodes_.size() - 1);
    if (parent >= 0) ++nodes_[parent].children;
    [[maybe_unused]] const std::size_t nn_id = nn_.insert(x);
    ++stats_.nodes_added;
    ++stats_.nodes_alive;
    const double d = problem_.goal_distance(x);
    if (d < closest_distance_) {
      closest_distance_ = d;
      closest_node_ = id;
    }
    return id;
  }

  /// Takes a node out of the nearest-neighbour structure; it stays in the tree.
  void deselect(std::int32_t i) {
    if (!nodes_[i].selectable) return;
    nodes_[i].selectable = false;
    nn_.remove(static_cast<std::size_t>(i));
    --stats_.nodes_alive;
  }

  /// Deletes i if it is a childless, unselectable leaf off the best branch, then its ancestors
  /// while they become such leaves.
  void delete_dead_leaves(std::int32_t i) {
    while (i > 0 && nodes_[i].children == 0 && !nodes_[i].selectable && !on_best_branch(i) &&
           !nodes_[i].deleted) {
      Node& n = nodes_[i];
      n.deleted = true;
      n.pending.clear();
      n.pending.shrink_to_fit();
      const std::int32_t p = n.parent;
      --nodes_[p].children;
      i = p;
    }
  }

  bool on_best_branch(std::int32_t i) const {
    for (std::int32_t j = best_goal_; j >= 0; j = nodes_[j].parent)
      if (j == i) return true;
    return false;
  }

  /// Records node i as the new best solution when it is in the goal region and cheaper.
  bool consider_goal(std::int32_t i, const Stopwatch& clock) {
    if (!problem_.in_goal(nodes_[i].state)) return false;
    if (has_solution() && !(nodes_[i].cost < best_cost())) return false;
    best_goal_ = i;
    record_improvement(improvements_, {elapsed_ + clock.seconds(), stats_.iterations,
                                       propagator_.dynamics_steps(), nodes_[i].cost});
    return true;
  }

  bool budget_exhausted(const Budget& b, const Stopwatch& clock, std::uint64_t it0,
                        std::uint64_t steps0) const {
    if (b.stop_at_first_solution && has_solution()) return true;
    if (b.stop_when && b.stop_when()) return true;
    if (stats_.iterations - it0 >= b.iterations) return true;
    if (propagator_.dynamics_steps() - steps0 >= b.dynamics_steps) return true;
    return clock.seconds() >= b.seconds;
  }

  void sync_stats(double seconds) {
    stats_.dynamics_steps = propagator_.dynamics_steps();
    stats_.controller_calls = stats_.improvement_controller_calls;
    if constexpr (requires { expansion_.controller_calls(); })
      stats_.controller_calls += expansion_.controller_calls();
    stats_.seconds = elapsed_ + seconds;
  }

  /// Runs `iterate(clock)`, each time followed by the improvement policy's round (which calls
  /// `on_new_best()` when it made the best solution cheaper), until the budget is spent; returns
  /// the best plan so far, re-propagated. Shared by every tree planner's solve().
  template <class Iterate, class OnNewBest>
  SolutionType run(const Budget& budget, Iterate&& iterate, OnNewBest&& on_new_best) {
    checked(budget.seconds, kNonNegativeOrUnlimited, "Budget.seconds");  // NaN would never stop
    Budget charged = budget;  // the preparation not yet charged to a budget is spent time
    charged.seconds -= std::exchange(uncharged_preparation_, 0.0);
    return run_charged(charged, std::forward<Iterate>(iterate),
                       std::forward<OnNewBest>(on_new_best));
  }
  template <class Iterate>
  SolutionType run(const Budget& budget, Iterate&& iterate) {
    return run(budget, std::forward<Iterate>(iterate), [] {});
  }

  template <class Iterate, class OnNewBest>
  SolutionType run_charged(const Budget& budget, Iterate&& iterate, OnNewBest&& on_new_best) {
    const Stopwatch clock;
    const auto it0 = stats_.iterations;
    const auto steps0 = propagator_.dynamics_steps();
    const auto no_limit = std::numeric_limits<std::uint64_t>::max();
    blossom_stop_ = {
        &clock, budget.seconds,
        budget.dynamics_steps > no_limit - steps0 ? no_limit : steps0 + budget.dynamics_steps};
    while (!budget_exhausted(budget, clock, it0, steps0)) {
      iterate(clock);
      if constexpr (improves)
        if (improve_best(clock)) on_new_best();
    }
    blossom_stop_ = {};  // it pointed at this call's stopwatch
    sync_stats(clock.seconds());
    elapsed_ = stats_.seconds;
    return make_solution();
  }

  /// One improvement round on the best plan when the policy asks for one; true when it made the
  /// best solution cheaper.
  bool improve_best(const Stopwatch& clock) {
    if (!has_solution()) return false;
    const int attempts = improver_.attempts(best_goal_ != improved_goal_, stats_.iterations);
    if (attempts <= 0) return false;
    improved_goal_ = best_goal_;
    PlanPath<State, Control> path;
    std::vector<std::int32_t> owners;
    best_path(path, owners);
    if (!improver_.improve(problem_, propagator_, improver_rng_, path, attempts, stats_))
      return false;
    // Returned only when re-propagated valid: checked before the tree adopts it, with a fresh
    // propagator, exactly as make_solution checks what it returns.
    SolutionType check;
    check.solved = true;
    check.plan = path.segments;
    validate_solution<Propagation>(problem_, path.states.back(), check);
    if (!check.valid) {
      ++stats_.improvements_rejected;
      return false;
    }
    const bool better = consider_goal(splice(path, owners), clock);
    improved_goal_ = best_goal_;
    return better;
  }

  /// The best plan with its state at every segment boundary; owners[k] is the tree node that
  /// ends at boundary k, -1 inside a multi-segment edge (whose states are re-propagated).
  void best_path(PlanPath<State, Control>& path, std::vector<std::int32_t>& owners) {
    std::vector<std::int32_t> chain;
    for (std::int32_t j = best_goal_; j > 0; j = nodes_[j].parent) chain.push_back(j);
    std::reverse(chain.begin(), chain.end());
    path.clear();
    path.states.push_back(nodes_[0].state);
    path.steps.push_back(0);
    owners.assign(1, 0);
    for (const std::int32_t j : chain) {
      const auto& edge = nodes_[j].edge;
      for (std::size_t k = 0; k < edge.size(); ++k) {
        const bool last = k + 1 == edge.size();
        const State x =
            last ? nodes_[j].state
                 : propagator_.apply(path.states.back(), edge[k].control, edge[k].steps).end;
        path.push(edge[k], x);
        owners.push_back(last ? j : -1);
      }
    }
    path.unchanged_prefix = path.segments.size();
  }

  /// Adds `path` to the tree below the deepest node it shares with the plan `owners` was made
  /// for, one node per new segment; returns the node at its end.
  std::int32_t splice(const PlanPath<State, Control>& path,
                      const std::vector<std::int32_t>& owners) {
    std::size_t k = path.unchanged_prefix;
    while (owners[k] < 0) --k;  // owners[0] is the root
    std::int32_t parent = owners[k];
    const double dt = problem_.system.time_step();
    for (std::size_t i = k; i < path.segments.size(); ++i) {
      SmallVector<Segment<Control>, 1> edge;
      edge.push_back(path.segments[i]);
      parent = add_node(path.states[i + 1], parent, edge, path.segments[i].steps * dt);
    }
    return parent;
  }

  /// The best plan (or the approximate one), re-propagated and checked.
  SolutionType make_solution() const {
    SolutionType s;
    s.stats = stats_;
    s.improvements = improvements_;
    const std::int32_t end = has_solution() ? best_goal_ : closest_node_;
    s.solved = has_solution();
    s.approximate = !s.solved && end > 0;
    std::vector<std::int32_t> chain;
    for (std::int32_t j = end; j > 0; j = nodes_[j].parent) chain.push_back(j);
    std::reverse(chain.begin(), chain.end());
    for (const std::int32_t j : chain)
      for (const auto& seg : nodes_[j].edge) s.plan.push_back(seg);
    s.cost = nodes_[end].cost;
    validate_solution<Propagation>(problem_, nodes_[end].state, s);
    return s;
  }

  Params params_;
  ProblemT problem_;
  ExpansionType expansion_;
  [[no_unique_address]] ImproverType improver_;
  PropagatorType propagator_;
  StateMetric metric_;
  Nn nn_;
  Rng rng_;
  /// The improver's own generator: a round that keeps nothing leaves the tree's random sequence,
  /// hence the tree, exactly as without the option.
  Rng improver_rng_;
  /// A seed for improver_rng_ unrelated to the tree's (a SplitMix64 step of the planner's seed).
  static std::uint64_t improver_seed(std::uint64_t seed) {
    std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::vector<Node> nodes_;
  PlannerStats stats_;
  std::vector<Improvement> improvements_;
  std::int32_t best_goal_ = -1;
  std::int32_t improved_goal_ = -1;  ///< the best goal node of the last improvement round
  std::int32_t closest_node_ = 0;
  double closest_distance_ = std::numeric_limits<double>::infinity();
  double elapsed_ = 0.0;                ///< seconds spent in preparation and earlier solve() calls
  double uncharged_preparation_ = 0.0;  ///< preparation seconds no solve() budget has paid yet
  std::vector<CandidateType> scratch_;
  std::vector<Neighbor> neighbors_;
  BlossomStop blossom_stop_;  ///< the running solve()'s budget, for the expansions' blossoms
};

}  // namespace detail
}  // namespace rogue
