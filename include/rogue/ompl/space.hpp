#pragma once
/// \file
/// An ompl::control::SpaceInformation seen through our roles: System, validity, goal region and
/// Problem, so that the header-only planners run on an OMPL user's robot unchanged.
///
/// State and Control are fixed-size Eigen vectors of the OMPL state's real values (the order of
/// StateSpace::getValueLocations) and of the RealVectorControlSpace's values; the dimensions are
/// template arguments, checked against the space at construction. OMPL has no configuration map:
/// Config is the first K values (K = N by default: the whole state; K = 3 for x, y, heading of an
/// SE2 space, what a roadmap needs), M(x) their copy and M^-1(q) the state with q there and the
/// other values at 0 (at rest) clamped into their bounds. Planners sample every value uniformly
/// in the state space's bounds. The goal is OMPL's Goal, asked through OmplGoal.
///
/// Supported spaces: state spaces built from RealVectorStateSpace and SO2StateSpace (SE2 and any
/// compound of them; SO2 axes are wrapped in the metric), control space RealVectorControlSpace.
/// Anything else is refused with std::invalid_argument naming the space.
///
/// State copies: a state is converted from OMPL's layout once per integration step (the result of
/// the propagator) and into it once per step for each OMPL call (propagate, isValid, the goal
/// test), into scratch states that every copy of an adapter owns, so copies are safe on separate
/// threads. Nothing is allocated on the planning path.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "rogue/base/random.hpp"
#include "rogue/problem/problem.hpp"
#include "rogue/spaces/weighted_metric.hpp"

namespace rogue::ompl {

namespace ob = ::ompl::base;
namespace oc = ::ompl::control;
// OMPL's logging macros name `ompl::msg`, which inside this namespace means rogue::ompl::msg.
namespace msg = ::ompl::msg;

/// The lower and upper bound and wrap flag of each real value of a state space, in value order.
struct ValueBounds {
  std::vector<double> lower, upper;
  std::vector<bool> wrapped;
};

namespace detail {
inline void collect_bounds(const ob::StateSpace& space, double weight, ValueBounds& out,
                           std::vector<double>& weights) {
  if (const auto* rv = dynamic_cast<const ob::RealVectorStateSpace*>(&space)) {
    const auto& b = rv->getBounds();
    for (std::size_t i = 0; i < b.low.size(); ++i) {
      out.lower.push_back(b.low[i]);
      out.upper.push_back(b.high[i]);
      out.wrapped.push_back(false);
      weights.push_back(weight);
    }
  } else if (dynamic_cast<const ob::SO2StateSpace*>(&space)) {
    out.lower.push_back(-std::numbers::pi);
    out.upper.push_back(std::numbers::pi);
    out.wrapped.push_back(true);
    weights.push_back(weight);
  } else if (const auto* c = dynamic_cast<const ob::CompoundStateSpace*>(&space)) {
    for (unsigned i = 0; i < c->getSubspaceCount(); ++i)
      collect_bounds(*c->getSubspace(i), weight * c->getSubspaceWeight(i), out, weights);
  } else {
    throw std::invalid_argument("rogue::ompl: state space '" + space.getName() +
                                "' is not supported; expected RealVectorStateSpace, "
                                "SO2StateSpace or a compound of them (SE2)");
  }
}
}  // namespace detail

/// Converts between OMPL states of one space and Eigen vectors of its N real values.
template <int N>
class StateMap {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;

  explicit StateMap(ob::StateSpacePtr space) : space_(std::move(space)) {
    const auto& locations = space_->getValueLocations();
    if (static_cast<int>(locations.size()) != N)
      throw std::invalid_argument("rogue::ompl: state space '" + space_->getName() + "' has " +
                                  std::to_string(locations.size()) +
                                  " real values; the adapter was instantiated for " +
                                  std::to_string(N));
    std::vector<double> weights;
    detail::collect_bounds(*space_, 1.0, bounds_, weights);
    if (static_cast<int>(weights.size()) != N)
      throw std::logic_error("rogue::ompl: bounds and value locations disagree");
    std::array<double, N> w{};
    std::array<bool, N> wrapped{};
    for (int i = 0; i < N; ++i) {
      w[i] = weights[i];
      wrapped[i] = bounds_.wrapped[i];
    }
    metric_ = WeightedMetric<N>(w, wrapped);
  }

  Vector to_vector(const ob::State* s) const {
    Vector v;
    const auto& locations = space_->getValueLocations();
    for (int i = 0; i < N; ++i) v[i] = *space_->getValueAddressAtLocation(s, locations[i]);
    return v;
  }
  void to_state(const Vector& v, ob::State* s) const {
    const auto& locations = space_->getValueLocations();
    for (int i = 0; i < N; ++i) *space_->getValueAddressAtLocation(s, locations[i]) = v[i];
  }
  const ob::StateSpacePtr& space() const { return space_; }
  const ValueBounds& bounds() const { return bounds_; }
  /// Weighted Euclidean over the values (the compound spaces' weights; SO2 wrapped): the tree's
  /// nearest-neighbour metric, since OMPL's own distance is not decomposable per axis.
  const WeightedMetric<N>& metric() const { return metric_; }

 private:
  ob::StateSpacePtr space_;
  ValueBounds bounds_;
  WeightedMetric<N> metric_;
};

/// An OMPL state owned by one adapter copy; a copy allocates its own (scratch, never shared).
class ScratchState {
 public:
  explicit ScratchState(ob::StateSpacePtr space)
      : space_(std::move(space)), state_(space_->allocState()) {}
  ScratchState(const ScratchState& o) : ScratchState(o.space_) {}
  ScratchState& operator=(const ScratchState& o) {
    if (this != &o) {
      space_->freeState(state_);
      space_ = o.space_;
      state_ = space_->allocState();
    }
    return *this;
  }
  ~ScratchState() { space_->freeState(state_); }
  ob::State* get() const { return state_; }

 private:
  ob::StateSpacePtr space_;
  ob::State* state_;
};

/// As ScratchState, for a control.
class ScratchControl {
 public:
  explicit ScratchControl(oc::ControlSpacePtr space)
      : space_(std::move(space)), control_(space_->allocControl()) {}
  ScratchControl(const ScratchControl& o) : ScratchControl(o.space_) {}
  ScratchControl& operator=(const ScratchControl& o) {
    if (this != &o) {
      space_->freeControl(control_);
      space_ = o.space_;
      control_ = space_->allocControl();
    }
    return *this;
  }
  ~ScratchControl() { space_->freeControl(control_); }
  oc::Control* get() const { return control_; }

 private:
  oc::ControlSpacePtr space_;
  oc::Control* control_;
};

/// Knobs OMPL does not know about.
struct SystemParams {
  /// Upper bound on how fast OMPL's goal distance (GoalRegion::distanceGoal) shrinks per second:
  /// the admissible heuristic is max(0, distanceGoal - threshold) / max_speed. Too small keeps it
  /// admissible but weak; too large makes DIRT's branch and bound unsafe.
  double max_speed = 1.0;
};

/// The System role over an ompl::control::SpaceInformation: step() is one call of OMPL's
/// StatePropagator for the propagation step size.
template <int N, int M, int K = N>
class OmplSystem {
  static_assert(K >= 1 && K <= N, "rogue::ompl: the configuration is the first K <= N values");

 public:
  using State = Eigen::Matrix<double, N, 1>;
  using Control = Eigen::Matrix<double, M, 1>;
  using Config = Eigen::Matrix<double, K, 1>;

  explicit OmplSystem(oc::SpaceInformationPtr si, SystemParams params = {})
      : si_(std::move(si)),
        map_(si_->getStateSpace()),
        params_(params),
        from_(si_->getStateSpace()),
        to_(si_->getStateSpace()),
        control_(si_->getControlSpace()) {
    const auto* cs = dynamic_cast<const oc::RealVectorControlSpace*>(si_->getControlSpace().get());
    if (!cs)
      throw std::invalid_argument("rogue::ompl: control space '" +
                                  si_->getControlSpace()->getName() +
                                  "' is not supported; expected RealVectorControlSpace");
    if (static_cast<int>(cs->getDimension()) != M)
      throw std::invalid_argument("rogue::ompl: control space '" + cs->getName() + "' has " +
                                  std::to_string(cs->getDimension()) +
                                  " dimensions; the adapter was instantiated for " +
                                  std::to_string(M));
    for (int i = 0; i < M; ++i) {
      control_lower_[i] = cs->getBounds().low[i];
      control_upper_[i] = cs->getBounds().high[i];
    }
    if (!si_->getStatePropagator())
      throw std::invalid_argument("rogue::ompl: the SpaceInformation has no StatePropagator");
    if (!(params_.max_speed > 0) || !std::isfinite(params_.max_speed))
      throw std::invalid_argument("rogue::ompl: SystemParams.max_speed must be finite and > 0");
    const ValueBounds& b = map_.bounds();
    std::array<double, K> w{};
    std::array<bool, K> wrapped{};
    for (int i = 0; i < N; ++i) {
      rest_[i] = std::clamp(0.0, b.lower[i], b.upper[i]);
      if (i < K) {
        w[i] = map_.metric().weights()[i];
        wrapped[i] = b.wrapped[i];
      }
    }
    config_metric_ = WeightedMetric<K>(w, wrapped);
  }

  State step(const State& x, const Control& u, double dt) const {
    map_.to_state(x, from_.get());
    to_control(u, control_.get());
    si_->getStatePropagator()->propagate(from_.get(), control_.get(), dt, to_.get());
    return map_.to_vector(to_.get());
  }
  double time_step() const { return si_->getPropagationStepSize(); }
  Config to_config(const State& x) const { return x.template head<K>(); }
  State from_config(const Config& q) const {
    State x = rest_;
    x.template head<K>() = q;
    return x;
  }

  Control sample_control(Rng& rng) const {
    Control u;
    for (int i = 0; i < M; ++i) u[i] = rng.uniform(control_lower_[i], control_upper_[i]);
    return u;
  }
  bool control_in_bounds(const Control& u) const {
    for (int i = 0; i < M; ++i)
      if (!(u[i] >= control_lower_[i] && u[i] <= control_upper_[i])) return false;
    return true;
  }
  /// q, and the other values uniform in their bounds.
  State sample_state(const Config& q, Rng& rng) const {
    State x;
    x.template head<K>() = q;
    const ValueBounds& b = map_.bounds();
    for (int i = K; i < N; ++i) x[i] = rng.uniform(b.lower[i], b.upper[i]);
    return x;
  }
  WeightedMetric<N> state_metric() const { return map_.metric(); }
  /// The state metric's first K axes.
  WeightedMetric<K> config_metric() const { return config_metric_; }
  double max_speed() const { return params_.max_speed; }
  std::string name() const { return "ompl:" + si_->getStateSpace()->getName(); }

  void to_control(const Control& u, oc::Control* c) const {
    auto* values = c->as<oc::RealVectorControlSpace::ControlType>()->values;
    for (int i = 0; i < M; ++i) values[i] = u[i];
  }
  Control to_vector(const oc::Control* c) const {
    const auto* values = c->as<oc::RealVectorControlSpace::ControlType>()->values;
    Control u;
    for (int i = 0; i < M; ++i) u[i] = values[i];
    return u;
  }
  const StateMap<N>& states() const { return map_; }
  const oc::SpaceInformationPtr& space_information() const { return si_; }

 private:
  oc::SpaceInformationPtr si_;
  StateMap<N> map_;
  SystemParams params_;
  ScratchState from_, to_;
  ScratchControl control_;
  Control control_lower_, control_upper_;
  State rest_;  ///< M^-1's values beyond the configuration
  WeightedMetric<K> config_metric_;
};

/// The validity role: SpaceInformation::isValid (the user's StateValidityChecker).
template <int N>
class OmplValidity {
 public:
  explicit OmplValidity(oc::SpaceInformationPtr si)
      : si_(std::move(si)), map_(si_->getStateSpace()), scratch_(si_->getStateSpace()) {}
  bool is_valid(const Eigen::Matrix<double, N, 1>& x) const {
    map_.to_state(x, scratch_.get());
    return si_->isValid(scratch_.get());
  }

 private:
  oc::SpaceInformationPtr si_;
  StateMap<N> map_;
  ScratchState scratch_;
};

/// The GoalRegion role over OMPL's Goal: contains is Goal::isSatisfied; the distance is
/// GoalRegion::distanceGoal (or the distance isSatisfied reports for other goals); the heuristic
/// is max(0, distance - threshold) / max_speed for a GoalRegion, 0 (admissible, uninformed)
/// otherwise.
template <int N>
class OmplGoal {
 public:
  OmplGoal(ob::GoalPtr goal, ob::StateSpacePtr space, double max_speed)
      : goal_(std::move(goal)),
        region_(dynamic_cast<const ob::GoalRegion*>(goal_.get())),
        map_(space),
        scratch_(space),
        max_speed_(max_speed) {
    if (!goal_) throw std::invalid_argument("rogue::ompl: the problem definition has no goal");
  }
  bool contains(const Eigen::Matrix<double, N, 1>& x) const {
    map_.to_state(x, scratch_.get());
    return goal_->isSatisfied(scratch_.get());
  }
  double distance(const Eigen::Matrix<double, N, 1>& x) const {
    map_.to_state(x, scratch_.get());
    if (region_) return region_->distanceGoal(scratch_.get());
    double d = std::numeric_limits<double>::infinity();
    goal_->isSatisfied(scratch_.get(), &d);
    return d;
  }
  double heuristic(const Eigen::Matrix<double, N, 1>& x) const {
    if (!region_) return 0.0;
    return std::max(0.0, distance(x) - region_->getThreshold()) / max_speed_;
  }
  std::string describe() const {
    return region_ ? "OMPL GoalRegion: distanceGoal(x) <= " +
                         rogue::detail::format_double(region_->getThreshold())
                   : std::string("OMPL Goal::isSatisfied(x)");
  }

 private:
  ob::GoalPtr goal_;
  const ob::GoalRegion* region_;
  StateMap<N> map_;
  ScratchState scratch_;
  double max_speed_;
};

template <int N, int M, int K = N>
using OmplProblem = Problem<OmplSystem<N, M, K>, OmplValidity<N>, WeightedMetric<K>, OmplGoal<N>>;

/// Our Problem for an OMPL start state and goal. `goal` (the configuration RRT's goal bias
/// samples and RoGuE connects to its roadmap) is that of a sample of a GoalSampleableRegion, else
/// the start's.
template <int N, int M, int K = N>
OmplProblem<N, M, K> make_problem(const oc::SpaceInformationPtr& si, const ob::State* start,
                                  const ob::GoalPtr& goal, SystemParams params = {}) {
  OmplSystem<N, M, K> system(si, params);
  const StateMap<N>& map = system.states();
  OmplProblem<N, M, K> p{system,
                         OmplValidity<N>(si),
                         system.config_metric(),
                         map.to_vector(start),
                         system.to_config(map.to_vector(start)),
                         1.0,
                         {},
                         {},
                         params.max_speed,
                         OmplGoal<N>(goal, si->getStateSpace(), params.max_speed)};
  if (const auto* sampleable = dynamic_cast<const ob::GoalSampleableRegion*>(goal.get());
      sampleable && sampleable->canSample()) {
    ScratchState g(si->getStateSpace());
    sampleable->sampleGoal(g.get());
    p.goal = system.to_config(map.to_vector(g.get()));
  }
  const ValueBounds& b = map.bounds();
  for (int i = 0; i < K; ++i) {
    p.sample_lower[i] = b.lower[i];
    p.sample_upper[i] = b.upper[i];
  }
  return p;
}

}  // namespace rogue::ompl
