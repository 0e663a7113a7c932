#pragma once
/// \file
/// The other direction: one of our planar Systems and its validity written as an OMPL model, so
/// that OMPL's planners and ours run on the very same dynamics and world (the side-by-side
/// benchmarks, the adapter's overhead).
///
/// The state space is SE2 (x, y, heading: our first three values) times R^(N-3) (the rest, e.g.
/// velocities), with the compound weights of our state metric, so that the adapter's metric over
/// this space is the system's own; PositionProjection (x, y) is its default projection.
/// The control space is R^M with box bounds; control durations are 0.1 to 1 s in steps. The
/// StatePropagator calls system.step for the duration OMPL asks (one propagation step); the
/// validity checker is the system's own bounds (state_admissible) and our validity checker, as in
/// rogue::StepPropagator.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <stdexcept>

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "rogue/concepts/system.hpp"
#include "rogue/ompl/space.hpp"
#include "rogue/systems/unicycle.hpp"

namespace rogue::ompl {

/// Bounds of the OMPL model: the position box, the rest of the state (velocities), controls.
template <int N, int M>
struct PlanarModelBounds {
  Eigen::Vector2d position_lower, position_upper;
  Eigen::Matrix<double, N - 3, 1> rest_lower, rest_upper;
  Eigen::Matrix<double, M, 1> control_lower, control_upper;
};

/// The model bounds of a Unicycle in the box [lower, upper]: its speed and turn-rate limits, and
/// the box around its acceleration limits (the wheel model's diamond inside it is enforced by
/// Unicycle::step).
inline PlanarModelBounds<5, 2> unicycle_model_bounds(const Unicycle& u,
                                                     const Eigen::Vector2d& lower,
                                                     const Eigen::Vector2d& upper) {
  const auto& p = u.params();
  const bool body = p.limits == UnicycleParams::LimitModel::body;
  const double accel = body ? p.max_accel : p.max_wheel_accel;
  const double turn_accel = body ? p.max_turn_accel : 2 * p.max_wheel_accel / p.track_width;
  return {lower,
          upper,
          {-u.max_speed(), -u.max_turn_rate()},
          {u.max_speed(), u.max_turn_rate()},
          {-accel, -turn_accel},
          {accel, turn_accel}};
}

/// The position (x, y) of the SE2 subspace: the default projection of the model's space, which
/// OMPL's KPIECE1 and EST need (a compound of our making has none). Cells of 1/20 of the bounds.
class PositionProjection : public ob::ProjectionEvaluator {
 public:
  explicit PositionProjection(const ob::StateSpace* space) : ob::ProjectionEvaluator(space) {}
  unsigned getDimension() const override { return 2; }
  void project(const ob::State* s, Eigen::Ref<Eigen::VectorXd> out) const override {
    const auto* se2 = s->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(0);
    out[0] = se2->getX();
    out[1] = se2->getY();
  }
  void defaultCellSizes() override {
    const auto& b = space_->as<ob::CompoundStateSpace>()->as<ob::SE2StateSpace>(0)->getBounds();
    cellSizes_ = {(b.high[0] - b.low[0]) / 20.0, (b.high[1] - b.low[1]) / 20.0};
  }
};

/// An ompl::control::SpaceInformation (set up) for system s in validity v. Throws
/// std::invalid_argument when the system's state metric does not weigh x and y alike with a
/// wrapped heading (SE2 could not reproduce it).
template <System S, class V>
oc::SpaceInformationPtr planar_space_information(
    const S& s, const V& v,
    const PlanarModelBounds<StateOf<S>::RowsAtCompileTime, ControlOf<S>::RowsAtCompileTime>& b) {
  constexpr int N = StateOf<S>::RowsAtCompileTime;
  constexpr int M = ControlOf<S>::RowsAtCompileTime;
  static_assert(N >= 3, "rogue::ompl: a planar model needs x, y, heading first");
  const auto metric = s.state_metric();
  const auto& w = metric.weights();
  if (w[0] != w[1] || !metric.wrapped()[2] || metric.wrapped()[0] || metric.wrapped()[1])
    throw std::invalid_argument(std::string(s.name()) +
                                ": the state metric must weigh x and y alike and wrap the heading "
                                "for an SE2 model");
  auto se2 = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds pb(2);
  for (int i = 0; i < 2; ++i) {
    pb.setLow(i, b.position_lower[i]);
    pb.setHigh(i, b.position_upper[i]);
  }
  se2->setBounds(pb);
  // SE2 is itself a compound (R^2 weight 1, SO2 weight 0.5 by default): its weights make ours.
  se2->setSubspaceWeight(0, 1.0);
  se2->setSubspaceWeight(1, w[2] / w[0]);
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(se2, w[0]);
  for (int i = 3; i < N; ++i) {  // one R^1 per value so that each keeps its own weight
    auto r = std::make_shared<ob::RealVectorStateSpace>(1);
    r->setBounds(b.rest_lower[i - 3], b.rest_upper[i - 3]);
    space->addSubspace(r, w[i]);
  }
  space->registerDefaultProjection(std::make_shared<PositionProjection>(space.get()));
  space->lock();
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, M);
  ob::RealVectorBounds cb(M);
  for (int i = 0; i < M; ++i) {
    cb.setLow(i, b.control_lower[i]);
    cb.setHigh(i, b.control_upper[i]);
  }
  controls->setBounds(cb);
  auto si = std::make_shared<oc::SpaceInformation>(space, controls);
  si->setPropagationStepSize(s.time_step());
  // Random controls held 0.1 to 1 s, RandomExpansion's defaults (setMinMaxControlDuration after
  // this call to change them).
  const auto steps = [&](double seconds) {
    return static_cast<unsigned>(std::max(1L, std::lround(seconds / s.time_step())));
  };
  si->setMinMaxControlDuration(steps(0.1), steps(1.0));
  space->setup();  // value locations, needed by the maps below
  auto map = std::make_shared<const StateMap<N>>(space);
  si->setStateValidityChecker([s, v, map](const ob::State* x) {
    const StateOf<S> y = map->to_vector(x);
    return state_admissible(s, y) && v.is_valid(y);
  });
  si->setStatePropagator(
      [s, map](const ob::State* x, const oc::Control* u, double duration, ob::State* out) {
        const double* values = u->as<oc::RealVectorControlSpace::ControlType>()->values;
        ControlOf<S> c;
        for (int i = 0; i < M; ++i) c[i] = values[i];
        map->to_state(s.step(map->to_vector(x), c, duration), out);
      });
  si->setup();
  return si;
}

/// Reached when the position (the first subspace, SE2) is within `radius` of (x, y): our default
/// goal test with the heading ignored. Samples that position at rest, heading 0.
class PositionGoal : public ob::GoalSampleableRegion {
 public:
  PositionGoal(const ob::SpaceInformationPtr& si, double x, double y, double radius)
      : ob::GoalSampleableRegion(si), x_(x), y_(y) {
    setThreshold(radius);
  }
  double distanceGoal(const ob::State* s) const override {
    const auto* se2 = s->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(0);
    return std::hypot(se2->getX() - x_, se2->getY() - y_);
  }
  void sampleGoal(ob::State* s) const override {
    si_->getStateSpace()->copyFromReals(
        s, std::vector<double>(si_->getStateSpace()->getValueLocations().size(), 0.0));
    auto* se2 = s->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(0);
    se2->setXY(x_, y_);
  }
  unsigned maxSampleCount() const override { return 1; }

 private:
  double x_, y_;
};

}  // namespace rogue::ompl
