#pragma once
/// \file
/// Goal regions (GoalRegion models, concepts/goal.hpp): the ball around a goal configuration
/// (every Problem's default), a goal over the full state, and a set of goals.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rogue/base/fingerprint.hpp"
#include "rogue/base/finite.hpp"
#include "rogue/concepts/distance.hpp"
#include "rogue/concepts/goal.hpp"
#include "rogue/concepts/system.hpp"

namespace rogue {

/// The states whose configuration lies within `radius` of a goal configuration:
/// { x : metric.distance(M(x), goal) < radius }, M the system's to_config. The default goal
/// region of a Problem, made from its goal, goal_radius, goal_metric and heuristic_speed.
/// `speed` bounds how fast metric.distance(M(x), goal) can shrink per second, which makes
/// max(0, d - radius) / speed an admissible heuristic. The constructor does not check its
/// numbers: Problem::check() does, naming the Problem's fields.
template <System S, Distance<typename S::Config> Metric>
class ConfigBall {
 public:
  using State = typename S::State;
  using Config = typename S::Config;

  ConfigBall(S system, Metric metric, Config goal, double radius, double speed)
      : system_(std::move(system)),
        metric_(std::move(metric)),
        goal_(std::move(goal)),
        radius_(radius),
        speed_(speed) {}

  bool contains(const State& x) const { return distance(x) < radius_; }
  double distance(const State& x) const { return metric_.distance(system_.to_config(x), goal_); }
  double heuristic(const State& x) const {
    const double d = distance(x) - radius_;
    return d > 0 ? d / speed_ : 0.0;
  }
  std::string describe() const {
    return "d(M(x), " + detail::format_values(goal_) + ") < " + detail::format_double(radius_);
  }
  const Config& goal() const { return goal_; }
  double radius() const { return radius_; }
  double speed() const { return speed_; }

 private:
  S system_;
  Metric metric_;
  Config goal_;
  double radius_;
  double speed_;
};

/// The states within `tolerance` of a goal state under a state metric: Dynobench's goal test
/// (position, heading and velocities weighted, e.g. arriving at rest).
/// `rate` bounds how fast metric.distance(x, state) can shrink per second, which makes
/// max(0, d - tolerance) / rate an admissible heuristic; for a weighted Euclidean metric it is
/// at most the weighted norm of the largest state derivative (speeds for positions,
/// accelerations for velocities).
template <class State, class Metric>
requires Distance<Metric, State>
class StateGoal {
 public:
  /// Throws std::invalid_argument for a non-finite state, tolerance <= 0 or rate <= 0.
  StateGoal(State state, Metric metric, double tolerance, double rate)
      : state_(std::move(state)), metric_(std::move(metric)), tolerance_(tolerance), rate_(rate) {
    checked_finite(state_, "StateGoal: state");
    checked(tolerance_, kPositive, "StateGoal: tolerance");
    checked(rate_, kPositive, "StateGoal: rate");
  }
  bool contains(const State& x) const { return distance(x) < tolerance_; }
  double distance(const State& x) const { return metric_.distance(x, state_); }
  double heuristic(const State& x) const { return std::max(0.0, distance(x) - tolerance_) / rate_; }
  std::string describe() const {
    return "d(x, " + detail::format_values(state_) + ") < " + detail::format_double(tolerance_) +
           " (full state)";
  }
  const State& state() const { return state_; }

 private:
  State state_;
  Metric metric_;
  double tolerance_;
  double rate_;
};

/// Any of several goal regions (all of one type): inside when inside one; the distance and the
/// heuristic are the smallest over the members (a minimum of admissible bounds is admissible).
template <class Region>
class GoalSet {
 public:
  explicit GoalSet(std::vector<Region> members) : members_(std::move(members)) {
    if (members_.empty()) throw std::invalid_argument("GoalSet: no goals");
  }
  template <class State>
  bool contains(const State& x) const {
    return std::any_of(members_.begin(), members_.end(),
                       [&](const Region& r) { return r.contains(x); });
  }
  template <class State>
  double distance(const State& x) const {
    double d = std::numeric_limits<double>::infinity();
    for (const Region& r : members_) d = std::min(d, static_cast<double>(r.distance(x)));
    return d;
  }
  template <class State>
  double heuristic(const State& x) const {
    double h = std::numeric_limits<double>::infinity();
    for (const Region& r : members_) h = std::min(h, static_cast<double>(r.heuristic(x)));
    return h;
  }
  std::string describe() const {
    std::string s = "any of:";
    for (const Region& r : members_) s += " [" + std::string(r.describe()) + "]";
    return s;
  }
  const std::vector<Region>& members() const { return members_; }

 private:
  std::vector<Region> members_;
};

}  // namespace rogue
