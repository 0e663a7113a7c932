#pragma once
/// \file
/// Planning with any Dynobench model we have (io/dynobench_check_models.hpp: Unicycle1,
/// CarWithTrailer, Quad2d, Quad2dPole, Acrobot, Quad3d) under exactly the rules its trajectories
/// are judged by: the validity is the checker's (io/dynobench_check.hpp: the model's state and
/// position bounds, its collision shapes against the world's obstacles), the goal region
/// Dynobench's (the full goal state within a tolerance, 0.03, in the model's own distance). A
/// plan that re-propagates as valid under this problem is therefore accepted by `rogue check`:
/// the planner holds every state to the bounds without the checker's 0.01 slack.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "rogue/base/random.hpp"
#include "rogue/io/dynobench_check_models.hpp"
#include "rogue/io/dynobench_report.hpp"
#include "rogue/io/dynobench_sweep.hpp"
#include "rogue/problem/goals.hpp"
#include "rogue/problem/problem.hpp"

namespace rogue {

/// A model's state as the checker judges it, as a ValidityChecker: within the model's bounds
/// (dynobench_bounds, the position entries within the world's rectangle or box), readable
/// (dynobench_state_problem, e.g. a unit quaternion) and its collision shapes free of every
/// obstacle; and a motion between consecutive states as the checker judges it
/// (is_valid_motion: the shapes interpolated at pieces of at most the checker's collision_step,
/// io/dynobench_sweep.hpp, as many as the checker makes). `checks_motion` makes our propagators
/// test every step's motion (propagation/propagator.hpp), so a plan they accept is one the checker
/// accepts.
template <DynobenchCheckModel M, class World>
requires DynobenchCheckWorld<World, M>
class DynobenchValidity {
 public:
  using State = typename M::State;

  /// Throws std::invalid_argument when the model's position has another dimension than the
  /// world.
  DynobenchValidity(std::shared_ptr<const World> world, const M& model)
      : world_(std::move(world)),
        model_(model),
        bounds_(dynobench_bounds(model)),
        // As many pieces as the checker allows a stretch (io/dynobench_check.hpp).
        max_pieces_(std::ceil((world_->max() - world_->min()).norm() / kStep) + 1) {
    if (bounds_.position_size > 0) {
      if (bounds_.position_size != world_->min().size())
        throw std::invalid_argument(
            std::string(model.name()) + ": " + std::to_string(bounds_.position_size) +
            " position bounds for a " + std::to_string(world_->min().size()) + "-D world");
      bounds_.state_lower.head(bounds_.position_size) = world_->min();
      bounds_.state_upper.head(bounds_.position_size) = world_->max();
    }
  }

  bool is_valid(const State& x) const {
    if (!x.allFinite()) return false;
    for (Eigen::Index i = 0; i < x.size(); ++i)
      if (x[i] < bounds_.state_lower[i] || x[i] > bounds_.state_upper[i]) return false;
    if constexpr (requires { dynobench_state_problem(model_, x); })
      if (dynobench_state_problem(model_, x)) return false;
    for (const auto& shape : model_.collision_shapes(x))
      if (dynobench_first_obstacle(*world_, shape)) return false;
    return true;
  }

  /// The checker's test between two consecutive states (both valid states).
  bool is_valid_motion(const State& a, const State& b) const {
    return !detail::dynobench_overlap_between(*world_, model_.collision_shapes(a),
                                              model_.collision_shapes(b), kStep, max_pieces_);
  }
  static constexpr bool checks_motion = true;

  const World& world() const { return *world_; }
  /// The bounds states are held to (the world's on the position entries).
  const DynobenchBounds& bounds() const { return bounds_; }

 private:
  /// The checker's collision step between states.
  static constexpr double kStep = DynobenchTolerances{}.collision_step;

  std::shared_ptr<const World> world_;
  M model_;
  DynobenchBounds bounds_;
  double max_pieces_;
};

/// The problem a Dynobench model plans under: the checker's validity, the model's configuration
/// metric (what the roadmap and RRT's goal bias use), Dynobench's goal over the full state.
template <class M, class World>
using DynobenchModelProblem =
    Problem<M, DynobenchValidity<M, World>, decltype(std::declval<const M&>().config_metric()),
            StateGoal<typename M::State, decltype(std::declval<const M&>().dynobench_distance())>>;

/// An upper bound, estimated, on how fast the model's distance to a fixed state can shrink per
/// second (StateGoal's rate): by the triangle inequality at most d(x, step(x, u)) / dt, whose
/// largest value over states within the bounds and controls within the control box is taken
/// over `samples` seeded draws and given a margin of 25%. Dynobench's distances are weighted sums
/// of group norms (positions, angles, velocities), so this is the weighted sum of each group's
/// largest rate, which the draws near the bounds find.
template <DynobenchCheckModel M>
double dynobench_goal_rate(const M& model, const typename M::Config& sample_lower,
                           const typename M::Config& sample_upper, int samples = 4096) {
  Rng rng(0x9e3779b97f4a7c15ull);
  const auto d = model.dynobench_distance();
  const double dt = model.time_step();
  double rate = 0.0;
  for (int k = 0; k < samples; ++k) {
    typename M::Config q = sample_lower;
    for (Eigen::Index i = 0; i < q.size(); ++i)
      q[i] = rng.uniform(sample_lower[i], sample_upper[i]);
    const typename M::State x = model.sample_state(q, rng);
    const typename M::State next = model.step(x, model.sample_control(rng), dt);
    if (next.allFinite()) rate = std::max(rate, d.distance(x, next) / dt);
  }
  return rate > 0 ? 1.25 * rate : 1.0;
}

/// The problem of planning model `model` from `start` to within `tolerance` of `goal` (full
/// states) in `world`; samples are drawn over `sample_lower`..`sample_upper` (configurations).
/// `goal`'s configuration is what RRT's goal bias samples and RoGuE connects to its roadmap.
/// Throws ScenarioError (via `file`, `key_prefix`) for a start or goal that the checker's rules
/// refuse, so that a query that cannot be solved is refused before planning.
template <DynobenchCheckModel M, class World>
DynobenchModelProblem<M, World> dynobench_model_problem(
    const M& model, std::shared_ptr<const World> world, const typename M::State& start,
    const typename M::State& goal, double tolerance, const typename M::Config& sample_lower,
    const typename M::Config& sample_upper, const std::string& file,
    const std::string& key_prefix) {
  DynobenchValidity<M, World> validity(std::move(world), model);
  auto refuse_invalid = [&](const typename M::State& x, const char* which) {
    if (!model.state_in_bounds(x) || !validity.is_valid(x))
      throw ScenarioError(file, key_prefix + "." + which,
                          "a state within " + std::string(model.name()) +
                              "'s bounds and free of the obstacles, got " +
                              detail::format_values(x));
  };
  refuse_invalid(start, "start");
  refuse_invalid(goal, "goal");
  auto distance = model.dynobench_distance();
  return DynobenchModelProblem<M, World>{
      .system = model,
      .validity = validity,
      .goal_metric = model.config_metric(),
      .start = start,
      .goal = model.to_config(goal),
      .goal_radius = tolerance,
      .sample_lower = sample_lower,
      .sample_upper = sample_upper,
      .heuristic_speed = std::max(model.max_speed(), 1e-9),
      .goal_region = StateGoal<typename M::State, decltype(distance)>(
          goal, distance, tolerance, dynobench_goal_rate(model, sample_lower, sample_upper))};
}

}  // namespace rogue
