#pragma once
/// \file
/// The goal-reaching task a controller is trained and judged on: start at rest, a goal some
/// metres away, an empty world, T_max to enter the eps-ball of the goal. One definition for the
/// trainer (learning/sac_her.hpp) and for evaluation (`rogue controller eval`), so a policy is
/// judged on the task it was trained for.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rogue/base/fingerprint.hpp"
#include "rogue/base/random.hpp"
#include "rogue/base/steps.hpp"
#include "rogue/concepts/controller.hpp"
#include "rogue/concepts/distance.hpp"
#include "rogue/concepts/evaluation_episodes.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/environment/empty_world.hpp"
#include "rogue/propagation/propagator.hpp"

namespace rogue {

struct GoalTaskParams {
  double control_period = 1.0;  ///< a decision is held this long, s
  double max_duration = 10.0;   ///< T_max, s
  double goal_radius = 0.5;     ///< eps: reached = inside B(goal, eps) in the goal metric
  double min_distance = 1.0;    ///< goal position this far from the start at least, m
  double max_distance = 5.0;    ///< ... and at most

  RolloutParams rollout() const {
    return {
        .control_period = control_period, .max_duration = max_duration, .goal_radius = goal_radius};
  }
  /// Decisions per episode.
  int horizon() const {
    return at_least_one_step(max_duration, control_period, "GoalTaskParams.max_duration");
  }
  void validate() const {
    if (!(control_period > 0) || !(max_duration >= control_period) || !(goal_radius > 0) ||
        !(min_distance >= 0) || !(max_distance >= min_distance) || !std::isfinite(max_duration) ||
        !std::isfinite(max_distance))
      throw std::invalid_argument(
          "goal task: need control_period > 0, max_duration >= control_period, goal_radius > 0, "
          "0 <= min_distance <= max_distance, all finite");
    horizon();  // at most 1e8 decisions (base/steps.hpp)
  }
  void describe(Fingerprint& fp) const {
    fp.set("control_period", control_period);
    fp.set("max_duration", max_duration);
    fp.set("eps", goal_radius);
    fp.set("goal_distance", detail::format_values(Eigen::Vector2d(min_distance, max_distance)));
  }
};

/// Planar goals: the robot at rest at the origin with a random heading; the goal at a distance
/// uniform in [min_distance, max_distance], in a uniform direction, with a uniform heading. For any
/// System whose configuration is (x, y, heading).
struct PlanarGoalSampler {
  template <System S>
  std::pair<typename S::State, typename S::Config> sample(const S& system, const GoalTaskParams& p,
                                                          Rng& rng) const {
    typename S::Config start(0.0, 0.0, rng.angle());
    const double r = rng.uniform(p.min_distance, p.max_distance), bearing = rng.angle();
    typename S::Config goal(r * std::cos(bearing), r * std::sin(bearing), rng.angle());
    return {system.from_config(start), goal};
  }
};

/// Goals in space for a flying robot whose configuration is (x, y, z): at rest at (0, 0,
/// start_height), the goal at a distance uniform in [min_distance, max_distance] in a uniform
/// azimuth and an elevation uniform in [-max_elevation, max_elevation] (so it stays off the floor).
struct SpatialGoalSampler {
  double start_height = 3.0;   ///< m
  double max_elevation = 0.5;  ///< rad
  template <System S>
  std::pair<typename S::State, typename S::Config> sample(const S& system, const GoalTaskParams& p,
                                                          Rng& rng) const {
    const typename S::Config start(0.0, 0.0, start_height);
    const double r = rng.uniform(p.min_distance, p.max_distance), azimuth = rng.angle();
    const double elevation = rng.uniform(-max_elevation, max_elevation);
    const typename S::Config goal =
        start + r * typename S::Config(std::cos(elevation) * std::cos(azimuth),
                                       std::cos(elevation) * std::sin(azimuth),
                                       std::sin(elevation));
    return {system.from_config(start), goal};
  }
};

/// How a controller did on the goal task.
struct ControllerEvaluation {
  int episodes = 0;
  int reached = 0;
  double median_time_to_reach = std::numeric_limits<double>::quiet_NaN();  ///< over reached, s
  double success_rate() const { return episodes ? static_cast<double>(reached) / episodes : 0.0; }
};

/// The evaluation of `episodes` runs, `times` holding the durations of those that reached.
inline ControllerEvaluation evaluation_of(int episodes, std::vector<double> times) {
  ControllerEvaluation e;
  e.episodes = episodes;
  e.reached = static_cast<int>(times.size());
  if (!times.empty()) {
    std::sort(times.begin(), times.end());
    const std::size_t n = times.size();
    e.median_time_to_reach = n % 2 ? times[n / 2] : 0.5 * (times[n / 2 - 1] + times[n / 2]);
  }
  return e;
}

/// Runs `controller` from `episodes` sampled starts toward their goals through StepPropagator's
/// rollout (exactly how the roadmap builder and the RoGuE expansion run it), in an empty world.
/// Seeded: the same seed draws the same goals, whatever the controller.
template <class Propagation = state_check, System S, class C, class Metric,
          class Sampler = PlanarGoalSampler>
requires Controller<C, S> && Distance<Metric, typename S::Config> ControllerEvaluation
evaluate_controller(const S& system, C controller, const Metric& metric, const GoalTaskParams& task,
                    int episodes, std::uint64_t seed, const Sampler& sampler = {}) {
  typename Propagation::template type<S, EmptyWorld> prop(system, EmptyWorld{});
  Rng rng(seed);
  std::vector<double> times;
  for (int i = 0; i < episodes; ++i) {
    const auto [x0, goal] = sampler.sample(system, task, rng);
    const auto r = prop.rollout(x0, controller, goal, metric, task.rollout());
    if (r.reached) times.push_back(r.duration);
  }
  return evaluation_of(episodes, std::move(times));
}

}  // namespace rogue
