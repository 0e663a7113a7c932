#pragma once
/// \file
/// Dynobench's bounds of each of its models we have, for the checker (io/dynobench_check.hpp):
/// the table there, from each model's constructor in quimortiz/dynobench (src/unicycle1.cpp,
/// src/car.cpp, src/planar_rotor.cpp, src/planar_rotor_pole.cpp, src/acrobot.cpp,
/// src/quadrotor.cpp); the quadrotor's extra layout rule (a unit quaternion, as its
/// so3_distance demands) and its problems' normalised quaternions (Problem::read_from_yaml);
/// the 3-D world's collision tests; and the check of a 3-D problem. With this header
/// Unicycle1, CarWithTrailer, Quad2d, Quad2dPole, Acrobot and Quad3d are DynobenchCheckModels.
/// Apart from io/dynobench_check.hpp so that what plans with unicycle2 (the program's planning
/// units) does not compile the other models.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include "rogue/environment/box_world_3d.hpp"
#include "rogue/io/dynobench_check.hpp"
#include "rogue/io/dynobench_trajectory.hpp"
#include "rogue/io/dynobench_world_3d.hpp"
#include "rogue/systems/dynobench/acrobot.hpp"
#include "rogue/systems/dynobench/car1.hpp"
#include "rogue/systems/dynobench/quad2d.hpp"
#include "rogue/systems/dynobench/quad2dpole.hpp"
#include "rogue/systems/dynobench/quad3d.hpp"
#include "rogue/systems/dynobench/unicycle1.hpp"

namespace rogue {

/// Dynobench's x_lb / x_ub and u_lb / u_ub of each model (io/dynobench_check.hpp's table).
inline DynobenchBounds dynobench_bounds(const Unicycle1& s) {
  DynobenchBounds b = DynobenchBounds::unbounded(3, 2, 2);
  b.control_lower = s.control_lower();
  b.control_upper = s.control_upper();
  return b;
}
inline DynobenchBounds dynobench_bounds(const CarWithTrailer& s) {
  DynobenchBounds b = DynobenchBounds::unbounded(4, 2, 2);
  b.control_lower = s.control_lower();
  b.control_upper = s.control_upper();
  return b;
}
inline DynobenchBounds dynobench_bounds(const Quad2d& s) {
  const Quad2dParams& p = s.params();
  DynobenchBounds b = DynobenchBounds::unbounded(6, 2, 2);
  b.symmetric_state(3, 2, p.max_vel);
  b.symmetric_state(5, 1, p.max_angular_vel);
  b.control_lower.setZero();
  b.control_upper.setConstant(p.max_thrust);
  return b;
}
inline DynobenchBounds dynobench_bounds(const Quad2dPole& s) {
  const Quad2dPoleParams& p = s.params();
  DynobenchBounds b = DynobenchBounds::unbounded(8, 2, 2);
  b.symmetric_state(2, 1, p.max_yaw);
  b.symmetric_state(4, 2, p.max_vel);
  b.symmetric_state(6, 2, p.max_angular_vel);
  b.control_lower.setZero();
  b.control_upper.setConstant(p.max_thrust);
  return b;
}
inline DynobenchBounds dynobench_bounds(const Acrobot& s) {
  const AcrobotParams& p = s.params();
  DynobenchBounds b = DynobenchBounds::unbounded(4, 1, 0);
  b.symmetric_state(2, 2, p.max_angular_vel);
  b.control_lower.setConstant(-p.max_torque);
  b.control_upper.setConstant(p.max_torque);
  return b;
}
inline DynobenchBounds dynobench_bounds(const Quad3d& s) {
  const Quad3dParams& p = s.params();
  DynobenchBounds b = DynobenchBounds::unbounded(13, 4, 3);
  b.symmetric_state(7, 3, p.max_vel);
  b.symmetric_state(10, 3, p.max_angular_vel);
  b.control_lower = s.control_lower();
  b.control_upper = s.control_upper();
  return b;
}

/// What, besides its length and finiteness, makes a quad3d state unreadable for Dynobench: a
/// quaternion (entries 3 to 6) more than 1e-5 from unit length, which its so3_distance refuses.
inline std::optional<std::string> dynobench_state_problem(const Quad3d&, const Quad3d::State& x) {
  const double norm = x.segment<4>(3).norm();
  if (std::abs(norm - 1.0) <= 1e-5) return std::nullopt;
  return "its quaternion (entries 3 to 6) has length " + detail::format_double(norm) +
         " (expected within 1e-5 of 1, as Dynobench's so3_distance requires)";
}
/// A quad3d problem's start or goal as Dynobench's Problem::read_from_yaml makes it: the
/// quaternion normalised (recovery.yaml's start is 2e-8 short of unit length).
inline std::optional<std::string> dynobench_normalize_problem_state(const Quad3d&,
                                                                    Quad3d::State& x) {
  const double norm = x.segment<4>(3).norm();
  if (!(norm > 1e-9))
    return "expected a quaternion (entries 3 to 6) of non-zero length, got " +
           detail::format_values(x.segment<4>(3));
  x.segment<4>(3) /= norm;
  return std::nullopt;
}

/// The 3-D world's collision tests for the checker (a sphere against the obstacle boxes).
inline std::optional<std::size_t> dynobench_first_obstacle(const BoxWorld3d& world,
                                                           const Sphere& s) {
  return world.first_collision(s);
}
inline std::string dynobench_obstacle_text(const BoxWorld3d& world, std::size_t k) {
  const Box3& b = world.boxes()[k];
  return "obstacle " + std::to_string(k) + " (centre " + detail::format_values(b.center) +
         ", size " + detail::format_values(b.size) + ")";
}
inline std::string_view dynobench_shape_name(const Sphere&) {
  return "sphere";
}
/// A sphere's interpolation between two states (io/dynobench_sweep.hpp): its centre along the
/// segment.
inline double dynobench_shape_motion(const Sphere& a, const Sphere& b) {
  return (b.center - a.center).norm();
}
inline Sphere dynobench_shape_between(const Sphere& a, const Sphere& b, double s) {
  return Sphere{a.center + s * (b.center - a.center), a.radius};
}

/// The world a model's trajectories are checked in: a PlanarWorld for planar shapes, a
/// BoxWorld3d for spheres.
template <DynobenchCheckModel M>
using DynobenchWorldOf = std::conditional_t<DynobenchPlanarModel<M>, PlanarWorld, BoxWorld3d>;

static_assert(DynobenchCheckModel<Unicycle1>);
static_assert(DynobenchCheckModel<CarWithTrailer>);
static_assert(DynobenchCheckModel<Quad2d>);
static_assert(DynobenchCheckModel<Quad2dPole>);
static_assert(DynobenchCheckModel<Acrobot>);
static_assert(DynobenchCheckModel<Quad3d> && !DynobenchPlanarModel<Quad3d>);
static_assert(DynobenchCheckWorld<PlanarWorld, CarWithTrailer>);
static_assert(DynobenchCheckWorld<PlanarWorld, Acrobot>);
static_assert(DynobenchCheckWorld<BoxWorld3d, Quad3d>);

/// check_dynobench_trajectory for query i of a scenario with a 3-D world (Scenario::world_3d,
/// read by load_scenario): its world, the query's start and goal. Throws ScenarioError for a
/// planar scenario, a bad query index or a start or goal of the wrong length.
template <DynobenchCheckModel M>
requires(!DynobenchPlanarModel<M>) DynobenchReport
    check_dynobench_trajectory(const M& model, const Scenario& scenario, std::size_t i,
                               const DynobenchTrajectory& t, const DynobenchTolerances& tol = {}) {
  if (!scenario.world_3d)
    throw ScenarioError(scenario.file, "environment.min",
                        std::string(model.name()) + " is checked in a 3-D world: 3 numbers, got 2");
  const auto [start, goal] = dynobench_query_states(model, scenario, i);
  return check_dynobench_trajectory(model, *scenario.world_3d, start, goal, t, tol);
}

/// check_dynobench_trajectory for a 3-D Dynobench problem (io/dynobench_world_3d.hpp): its world
/// and its robot's start and goal. Throws ScenarioError for a start or goal of the wrong length.
template <DynobenchCheckModel M>
requires(!DynobenchPlanarModel<M>) DynobenchReport
    check_dynobench_trajectory(const M& model, const DynobenchWorld3d& problem,
                               const DynobenchTrajectory& t, const DynobenchTolerances& tol = {}) {
  return check_dynobench_trajectory(
      model, problem.world(),
      dynobench_problem_state(model, problem.file, "robots[0].start", problem.start),
      dynobench_problem_state(model, problem.file, "robots[0].goal", problem.goal), t, tol);
}

}  // namespace rogue
