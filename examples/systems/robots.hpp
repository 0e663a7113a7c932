#pragma once
/// \file
/// The example program's robots, one description each: its name (and the names other tools give
/// it), how to make it for a scenario, what its roadmaps are built with, its goal-reaching
/// controllers (the analytic "pose" law; what its learned policy observes and commands, and the
/// goal task that policy is trained on). The CLI, the suite, training and the tests find a robot
/// here by name (`with_robot`, `with_system`) or by system type (`RobotOf<S>`).
///
/// Adding a robot: write its description below (the members every description has are those of
/// `Treaded` with its bases) and add it to `Robots`. Its shipped policy, if any, is
/// examples/controllers/<name>.weights.

#include <Eigen/Core>
#include <array>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

#include "controllers/mujoco_controllers.hpp"
#include "controllers/mujoco_observations.hpp"
#include "planning/data_dirs.hpp"
#include "planning/roadmap_options.hpp"
#include "rogue/controllers/planar_observation.hpp"
#include "rogue/controllers/policy.hpp"
#include "rogue/controllers/pose_reaching.hpp"
#include "rogue/io/scenario.hpp"
#include "rogue/learning/goal_task.hpp"
#include "rogue/spaces/weighted_metric.hpp"
#include "rogue/systems/car.hpp"
#include "rogue/systems/unicycle.hpp"
#include "systems/mujoco_robots.hpp"

namespace rogue::examples {

/// A policy template from scales: observation entries divided by `obs_scale`, actions in
/// [low, high]. The fingerprint is added by policy_template (controllers/learned.hpp).
inline Policy scaled_policy(const Eigen::VectorXd& obs_scale, const Eigen::VectorXd& low,
                            const Eigen::VectorXd& high) {
  Policy pol;
  pol.obs_offset = Eigen::VectorXd::Zero(obs_scale.size());
  pol.obs_scale = obs_scale.cwiseInverse();
  pol.action_low = low;
  pol.action_high = high;
  return pol;
}

/// What a robot's roadmaps are built with and its policy is trained on, unless a scenario file or
/// the user says otherwise. The decisions (how long each is held, T_max) are the same for both.
struct RobotDefaults {
  double control_period = 1.0;     ///< s: each controller decision is held this long
  double t_max = 10.0;             ///< s: the longest roadmap edge and training episode
  double spacing = 1.0;            ///< m: milestone grid, in x and y
  double z_spacing = 2.0;          ///< m: between a flying robot's grid levels
  double reach_radius = 0.0;       ///< m: roadmap pairs tried; 0: the exact bound
  double min_goal_distance = 1.0;  ///< m: training goals this far away at least
  double max_goal_distance = 5.0;  ///< m: ... and at most
};

/// What the planar vehicles share: a planar world, (x, y, heading) configurations, the paper's
/// roadmap and goal task, the pose-reaching law, a PlanarObservation policy.
template <class S>
struct PlanarRobot {
  using System = S;
  static constexpr bool mujoco_scene = false;  ///< needs a MuJoCo scene (else a planar world)
  static constexpr std::string_view empty_world = "";  ///< MuJoCo robots: their training scene
  static constexpr RobotDefaults defaults{};  ///< the paper's: decisions 1 s, T_max 10 s, 1 m grid
  /// Dynobench's name for the robot, whose model file (models/<name>.yaml) describes it; empty
  /// for robots Dynobench does not have.
  static constexpr std::string_view dynobench_model = "";
  static PoseReaching<S> pose_controller(const S& s) { return PoseReaching<S>(s); }

  using Observation = PlanarObservation<S>;
  using GoalSampler = PlanarGoalSampler;
  static Observation observation(const S&) { return {}; }
  static WeightedMetric<3> goal_metric(const S&) { return se2_metric(1.0, 0.5); }
  /// A policy depends on all of the vehicle's parameters.
  static std::string policy_system_params(const S& s) { return s.describe(); }

 protected:
  /// Positions scaled by the largest goal distance, sin/cos as they are, the two other state
  /// entries by `rest_bounds`; actions in +-`action_bounds`.
  static Policy planar_policy(const GoalTaskParams& task, const Eigen::Vector2d& rest_bounds,
                              const Eigen::Vector2d& action_bounds) {
    Eigen::VectorXd scale(6);
    scale << task.max_distance, task.max_distance, 1, 1, rest_bounds[0], rest_bounds[1];
    return scaled_policy(scale, -action_bounds, action_bounds);
  }
};

/// Observation (x, y, heading error, v, omega); actions (a, alpha) in the body bounds, or for the
/// wheel model the box around the wheel-acceleration diamond.
struct UnicycleRobot : PlanarRobot<Unicycle> {
  static Policy policy_template(const Unicycle& s, const GoalTaskParams& task) {
    const auto& p = s.params();
    const bool wheels = p.limits == UnicycleParams::LimitModel::wheels;
    const double a = wheels ? p.max_wheel_accel : p.max_accel;
    const double alpha = wheels ? 2.0 * p.max_wheel_accel / p.track_width : p.max_turn_accel;
    return planar_policy(task, {s.max_speed(), s.max_turn_rate()}, {a, alpha});
  }
};

/// The paper's differential-drive vehicle (wheel accelerations bounded).
struct Treaded : UnicycleRobot {
  static constexpr std::string_view name = "treaded";
  static constexpr std::array<std::string_view, 0> aliases{};
  static Unicycle make(const Scenario&) { return Unicycle(UnicycleParams::treaded()); }
};

/// Dynobench's second-order unicycle (unicycle2_v0).
struct Unicycle2 : UnicycleRobot {
  static constexpr std::string_view name = "unicycle2";
  static constexpr std::array<std::string_view, 1> aliases{"unicycle2_v0"};
  static constexpr std::string_view dynobench_model = "unicycle2_v0";
  static Unicycle make(const Scenario&) { return Unicycle(UnicycleParams::unicycle2()); }
};

/// The second-order car (steering rate and acceleration).
struct CarRobot : PlanarRobot<Car> {
  static constexpr std::string_view name = "car";
  static constexpr std::array<std::string_view, 0> aliases{};
  static Car make(const Scenario&) { return Car{}; }
  /// Observation (x, y, heading error, phi, v); actions (steering rate, acceleration).
  static Policy policy_template(const Car& s, const GoalTaskParams& task) {
    const auto& p = s.params();
    return planar_policy(task, {p.max_steering, p.max_speed}, {p.max_steering_rate, p.max_accel});
  }
};

#if ROGUE_HAS_MUJOCO
/// What the MuJoCo robots share: a MuJoCo scene; a policy depends on the robot, not on the scene
/// it was trained in.
template <class S>
struct MujocoRobot {
  using System = S;
  static constexpr bool mujoco_scene = true;
  static constexpr std::string_view dynobench_model = "";
  static std::string policy_system_params(const S& s) {
    return std::string(s.name()) + " robot=" + s.robot_hash();
  }
};

/// The MuSHR-like car. Shorter decisions and T_max than the paper's planar vehicles: it is
/// faster, and slips.
struct MushrRobot : MujocoRobot<Mushr> {
  static constexpr std::string_view name = "mushr";
  static constexpr std::array<std::string_view, 0> aliases{};
  static constexpr std::string_view empty_world = "mujoco/empty_car.xml";
  static constexpr double max_tilt = 1.0;  ///< rad: beyond 57 deg the car is rolling over
  static Mushr make(const Scenario& sc) { return make_mushr(mujoco::Model::load(sc.mujoco_model)); }
  static constexpr RobotDefaults defaults{.control_period = 0.2,
                                          .t_max = 5.0,
                                          .reach_radius = 3.0,
                                          .min_goal_distance = 0.5,
                                          .max_goal_distance = 3.0};
  static MushrPoseReaching pose_controller(const Mushr& s) { return MushrPoseReaching(s); }

  using Observation = MushrObservation;
  using GoalSampler = PlanarGoalSampler;
  static Observation observation(const Mushr& s) { return MushrObservation(s); }
  static WeightedMetric<3> goal_metric(const Mushr&) { return se2_metric(1.0, 0.5); }
  /// Positions by the largest goal distance, speeds by 1 m/s, yaw rate by 2.5 rad/s, the rack by
  /// its range; actions are the servo targets (steering angle, speed).
  static Policy policy_template(const Mushr& s, const GoalTaskParams& task) {
    Eigen::VectorXd scale(8);
    scale << task.max_distance, task.max_distance, 1, 1, 1, 1, 2.5, 0.38;
    return scaled_policy(scale, s.control_lower(), s.control_upper());
  }
};

/// The X2-like quadrotor: unstable between decisions, so they are short (0.05 s); its milestones
/// are a 3-D grid, its goals points in space.
struct X2Robot : MujocoRobot<X2> {
  static constexpr std::string_view name = "x2";
  static constexpr std::array<std::string_view, 0> aliases{};
  static constexpr std::string_view empty_world = "mujoco/empty_quadrotor.xml";
  static constexpr double max_tilt = std::numbers::pi / 2;  ///< beyond it, upside down
  static X2 make(const Scenario& sc) { return make_x2(mujoco::Model::load(sc.mujoco_model)); }
  static constexpr RobotDefaults defaults{.control_period = 0.05,
                                          .t_max = 5.0,
                                          .spacing = 2.0,
                                          .z_spacing = 2.0,
                                          .max_goal_distance = 4.0};
  static X2PositionControl pose_controller(const X2& s) { return X2PositionControl(s); }

  using Observation = X2Observation;
  using GoalSampler = SpatialGoalSampler;
  static Observation observation(const X2& s) { return X2Observation(s); }
  static WeightedMetric<3> goal_metric(const X2& s) { return s.config_metric(); }
  /// Positions by the largest goal distance, speeds by 2.5 m/s, rates by 3 rad/s; each rotor's
  /// thrust in [1.5, 5] N, a box centred on hover, so that exploration starts near hovering (the
  /// full [0, 5] N box centres on 2.5 N, below hover, and the untrained policy falls and flips).
  static Policy policy_template(const X2&, const GoalTaskParams& task) {
    Eigen::VectorXd scale(15);
    scale << task.max_distance, task.max_distance, task.max_distance, 1, 1, 1, 1, 1, 1, 2.5, 2.5,
        2.5, 3, 3, 3;
    return scaled_policy(scale, Eigen::VectorXd::Constant(4, kX2Hover - 1.75),
                         Eigen::VectorXd::Constant(4, kX2Hover + 1.75));
  }
};
#endif

/// Every robot the example programs know, in the order they are listed to users.
using Robots = std::tuple<Treaded, Unicycle2, CarRobot
#if ROGUE_HAS_MUJOCO
                          ,
                          MushrRobot, X2Robot
#endif
                          >;

/// True when `name` is robot R's name or one of its aliases.
template <class R>
bool is_called(std::string_view name) {
  if (name == R::name) return true;
  for (std::string_view a : R::aliases)
    if (name == a) return true;
  return false;
}

/// "treaded, unicycle2 (or unicycle2_v0), car (planar worlds); mushr, x2 (MuJoCo scenes)".
inline std::string system_names() {
  std::string planar, mujoco;
  std::apply(
      [&](auto... robot) {
        auto add = [&](auto r) {
          using R = decltype(r);
          std::string& list = R::mujoco_scene ? mujoco : planar;
          if (!list.empty()) list += ", ";
          list += R::name;
          for (std::string_view a : R::aliases) list += " (or " + std::string(a) + ")";
        };
        (add(robot), ...);
      },
      Robots{});
#if ROGUE_HAS_MUJOCO
  return planar + " (planar worlds); " + mujoco + " (MuJoCo scenes)";
#else
  return planar + " (this build has no MuJoCo: its robots are unavailable)";
#endif
}

/// Calls f with the description (a value of type R) of the robot called `name`; throws
/// std::invalid_argument naming the known robots for an unknown name.
template <std::size_t I = 0, class F>
decltype(auto) with_robot(std::string_view name, F&& f) {
  if constexpr (I == std::tuple_size_v<Robots>) {
    throw std::invalid_argument("unknown system '" + std::string(name) +
                                "' (expected one of: " + system_names() + ")");
    return f(std::tuple_element_t<0, Robots>{});  // unreachable: gives the return type
  } else {
    using R = std::tuple_element_t<I, Robots>;
    if (is_called<R>(name)) return f(R{});
    return with_robot<I + 1>(name, std::forward<F>(f));
  }
}

/// True when `name` names a robot of this build.
inline bool is_known_robot(std::string_view name) {
  return std::apply([&](auto... r) { return (is_called<decltype(r)>(name) || ...); }, Robots{});
}

/// True when `name` is a robot that needs a MuJoCo scene (false for unknown names).
inline bool is_mujoco_system(std::string_view name) {
  return std::apply(
      [&](auto... r) {
        return ((is_called<decltype(r)>(name) && decltype(r)::mujoco_scene) || ...);
      },
      Robots{});
}

template <class S, class List>
struct robot_of_impl {};  // not a robot's system: no `type`
template <class S, class R, class... Rs>
struct robot_of_impl<S, std::tuple<R, Rs...>>
    : std::conditional_t<std::is_same_v<S, typename R::System>, std::type_identity<R>,
                         robot_of_impl<S, std::tuple<Rs...>>> {};

/// The description of the first robot whose system type is S (treaded for Unicycle: what depends
/// on the type only, such as the policy template, is shared by the robots of one type).
template <class S>
using RobotOf = typename robot_of_impl<S, Robots>::type;

/// The name of the robot called `name` (an alias gives the robot's own name).
inline std::string robot_name(std::string_view name) {
  return with_robot(name, [](auto r) { return std::string(decltype(r)::name); });
}

/// The robot a scenario file asks for (`robots[0].type`, e.g. Dynobench's unicycle2_v0), refused
/// when this build does not know it.
inline std::string scenario_robot(const Scenario& sc) {
  if (!is_known_robot(sc.robot_type))
    throw ScenarioError(
        sc.file, "robots[0].type",
        "unknown robot type '" + sc.robot_type + "' (expected one of: " + system_names() + ")");
  return robot_name(sc.robot_type);
}

/// The goal task a robot's policy is trained and evaluated on (eps 0.5, as the roadmap's).
inline GoalTaskParams goal_task(const RobotDefaults& d) {
  return {.control_period = d.control_period,
          .max_duration = d.t_max,
          .goal_radius = 0.5,
          .min_distance = d.min_goal_distance,
          .max_distance = d.max_goal_distance};
}

/// The goal task of the robot called `name`.
inline GoalTaskParams goal_task_for(std::string_view name) {
  return with_robot(name, [](auto r) { return goal_task(decltype(r)::defaults); });
}

/// The roadmap options of a robot's defaults (the rest as RoadmapOptions has them).
inline RoadmapOptions roadmap_options(const RobotDefaults& d) {
  RoadmapOptions o;
  o.control_period = d.control_period;
  o.t_max = d.t_max;
  o.spacing = d.spacing;
  o.z_spacing = d.z_spacing;
  o.reach_radius = d.reach_radius;
  return o;
}

/// Calls f with the system called `name` for scenario sc: a planar system for a planar world, a
/// MuJoCo system made from the scenario's MuJoCo scene. Throws ScenarioError when the two do not
/// match (a planar system would ignore a MuJoCo scene's obstacles) and std::invalid_argument for
/// an unknown name.
template <class F>
decltype(auto) with_system(const std::string& name, const Scenario& sc, F&& f) {
  return with_robot(name, [&](auto robot) -> decltype(auto) {
    using R = decltype(robot);
    const bool mujoco_scene = !sc.mujoco_model.empty();
    if (R::mujoco_scene && !mujoco_scene)
      throw ScenarioError(sc.file, "mujoco_model",
                          "system '" + name +
                              "' needs a MuJoCo scene, and this scenario is a planar "
                              "world (try maze, terrain, friction or pillars)");
    if (!R::mujoco_scene && mujoco_scene)
      throw ScenarioError(sc.file, "mujoco_model",
                          "this scenario is a MuJoCo scene (" + sc.mujoco_model +
                              "); plan with a MuJoCo robot, not the planar system '" + name + "'");
    return f(R::make(sc));
  });
}

/// Calls f with the system called `name` in its empty world: the planar systems as they are, the
/// MuJoCo ones in the flat empty scene their controllers are trained in.
template <class F>
decltype(auto) with_system(const std::string& name, F&& f) {
  return with_robot(name, [&](auto robot) -> decltype(auto) {
    using R = decltype(robot);
    Scenario empty;
    empty.file = "(empty world)";
    if constexpr (R::mujoco_scene)
      empty.mujoco_model = scenario_dir() + "/" + R::empty_world.data();
    return f(R::make(empty));
  });
}

}  // namespace rogue::examples
