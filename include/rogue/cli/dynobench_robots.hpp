#pragma once
/// \file
/// Dynobench's robots as robots of the program (cli/robot.hpp says what a description has): each
/// made from its Dynobench model file (`--model`, else models/<type>.yaml beside the problem,
/// in Dynobench's tree or the shipped one), planning under exactly the rules Dynobench judges its
/// trajectories by (io/dynobench_planning.hpp: the checker's validity, the full goal state
/// within the tolerance in the model's distance), with its analytic goal-reaching controller as
/// the controller RLG and RoGuE hand local goals to, and a roadmap over its configurations.
///
/// - unicycle1 (unicycle1_v0, _v1, _v2) and car1 (car1_v0, the car with a trailer):
///   first-order vehicles, FirstOrderPoseReaching (the car backs its trailer up to a goal close
///   behind), milestones over (x, y, heading);
/// - quad2d (quad2d_v0): the planar rotor, Quad2dReaching, milestones where it hovers level;
/// - quad2dpole (quad2dpole_v0): the planar rotor with a pole, Quad2dPoleSwingUp (the LQR for
///   goals with the pole down; pumping, coast, brake and balance for goals with it up),
///   milestones hovering with the pole down or up;
/// - acrobot (acrobot_v0): AcrobotSwingUp to its two rest configurations, which are its
///   milestones;
/// - quad3d (quad3d_v0, quad3d_omplapp): the Crazyflie-like quadrotor in a 3-D world of boxes,
///   Quad3dReaching, milestones hovering over the (x, y, z) grid.
/// None has a learned policy yet (HasPolicy is false: train refuses them).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <string_view>

#include "rogue/cli/dynobench.hpp"
#include "rogue/cli/robot.hpp"
#include "rogue/controllers/acrobot_swing_up.hpp"
#include "rogue/controllers/first_order_pose.hpp"
#include "rogue/controllers/quad2d_reaching.hpp"
#include "rogue/controllers/quad2dpole_swing_up.hpp"
#include "rogue/controllers/quad3d_reaching.hpp"
#include "rogue/io/dynobench_check_problem.hpp"
#include "rogue/io/dynobench_planning.hpp"

namespace rogue::cli {

/// The system a Dynobench model file describes, required to be an S (its `dynamics` chosen as
/// Dynobench's robot_factory does, io/dynobench_check_problem.hpp). Throws ScenarioError naming
/// the file's `dynamics` when it describes another system.
template <class S>
S load_dynobench_system(const std::string& model_file, std::string_view expected) {
  return with_dynobench_model(model_file, [&](auto model) -> S {
    if constexpr (std::is_same_v<decltype(model), S>) {
      return model;
    } else {
      throw ScenarioError(
          model_file, "dynamics",
          "a model of " + std::string(expected) + ", got one of " + std::string(model.name()));
    }
  });
}

/// What Dynobench's robots share (Self is the description, CRTP): the model file, the checker's
/// validity in the scenario's world, Dynobench's goal, pictures of the world from above.
template <class S, class Self>
struct DynobenchRobot {
  using System = S;
  using Config = typename S::Config;
  using Metric = decltype(std::declval<const S&>().config_metric());
  using World = PlanarWorld;
  static constexpr bool mujoco_scene = false;
  static constexpr std::string_view empty_world = "";
  static constexpr bool ground = true;  ///< configurations start with a planar pose
  /// Shortcuts with the controller only (the trajectory optimisers are not yet measured here).
  static constexpr bool trajectory_optimization = false;
  /// Dynobench's goal (the full state within this distance) is the only goal these robots plan
  /// to: a goal radius, when given, is this tolerance.
  static constexpr double goal_tolerance = DynobenchTolerances{}.goal;  // 0.03

  /// The model of the scenario's robot type (one of Self::aliases; else Self::dynobench_model),
  /// read from sc.model_file or from the model file found for the problem.
  static S make(const Scenario& sc) {
    std::string type(Self::dynobench_model);
    for (std::string_view a : Self::aliases)
      if (sc.robot_type == a) type = sc.robot_type;
    const std::string file =
        sc.model_file.empty() ? dynobench_model_file(sc.file, type) : sc.model_file;
    return load_dynobench_system<S>(file, type);
  }

  static auto validity(const Scenario& sc, const S& s) {
    return DynobenchValidity<S, typename Self::World>(Self::world(sc), s);
  }
  /// The planar world (a quadrotor's description gives the 3-D one).
  static std::shared_ptr<const World> world(const Scenario& sc) {
    if (sc.world_3d)
      throw ScenarioError(sc.file, "environment.min",
                          std::string(Self::name) + " plans in a planar world: 2 numbers, got 3");
    return std::make_shared<const World>(sc.world);
  }
  /// Query i with Dynobench's goal: the goal state within goal.radius (0.03 unless given).
  static auto problem(const Scenario& sc, std::size_t i, const S& s, GoalTest goal) {
    const std::string key = query_key(sc, i);
    const auto [start, end] = dynobench_query_states(s, sc, i);
    const auto [lower, upper] = Self::sample_box(sc, s);
    return dynobench_model_problem(s, Self::world(sc), start, end,
                                   goal.radius > 0 ? goal.radius : goal_tolerance, lower, upper,
                                   sc.file, key);
  }
  static std::string goal_test(const GoalTest& goal) {
    return "Dynobench's: the full goal state within " +
           detail::format_double(goal.radius > 0 ? goal.radius : goal_tolerance) +
           " in the model's distance";
  }
  static Metric roadmap_metric(const S& s, const RoadmapOptions&) { return s.config_metric(); }
  static Footprint footprint(const S&) { return Footprint::disc(0.05); }
  static SvgCanvas canvas(const Scenario& sc, const S&) {
    return world_canvas(sc.world,
                        300.0 / std::max(1.0, (sc.world.max() - sc.world.min()).maxCoeff()));
  }

 protected:
  /// Positions over the world's rectangle, the other configuration entries over +-pi.
  static std::array<Config, 2> pose_box(const Scenario& sc) {
    Config lo = Config::Constant(-std::numbers::pi), hi = Config::Constant(std::numbers::pi);
    lo.template head<2>() = sc.world.min();
    hi.template head<2>() = sc.world.max();
    return {lo, hi};
  }
  /// The planar grid (x, y) `o.spacing` apart over the world, the other entries fixed at
  /// `rest`'s.
  static MilestoneGrid<Config> position_grid(const Scenario& sc, const RoadmapOptions& o,
                                             const Config& rest) {
    MilestoneGrid<Config> g;
    g.axes[0] = GridAxis::open(sc.world.min().x(), sc.world.max().x(), o.spacing);
    g.axes[1] = GridAxis::open(sc.world.min().y(), sc.world.max().y(), o.spacing);
    for (int i = 2; i < MilestoneGrid<Config>::dimension; ++i) g.axes[i] = GridAxis::fixed(rest[i]);
    return g;
  }
};

/// What Dynobench's first-order vehicles share: decisions of 0.5 s (their controls are speeds),
/// the forward, Dubins-like pose law, milestones over (x, y, 8 headings) 0.5 m apart.
template <class S, class Self>
struct FirstOrderDynobenchRobot : DynobenchRobot<S, Self> {
  using Config = typename S::Config;
  using Metric = typename DynobenchRobot<S, Self>::Metric;
  static constexpr RobotDefaults defaults{.control_period = 0.5,
                                          .t_max = 6.0,
                                          .spacing = 0.5,
                                          .min_goal_distance = 0.5,
                                          .max_goal_distance = 2.0,
                                          .eps = 0.2,
                                          .headings = 8};
  static FirstOrderPoseReaching<S> pose_controller(const S& s) {
    return FirstOrderPoseReaching<S>(s);
  }
  static Metric roadmap_metric(const S&, const RoadmapOptions& o) {
    return se2_metric(1.0, o.heading_weight);
  }
  static MilestoneGrid<Config> milestone_grid(const Scenario& sc, const S&,
                                              const RoadmapOptions& o) {
    return se2_grid(sc.world.min(), sc.world.max(), o.spacing, o.headings);
  }
  static std::array<Config, 2> sample_box(const Scenario& sc, const S&) {
    return DynobenchRobot<S, Self>::pose_box(sc);
  }
};

/// Dynobench's first-order unicycles (unicycle1_v0, unicycle1_v1 with a least forward speed,
/// unicycle1_v2 with asymmetric turning).
struct Unicycle1Robot : FirstOrderDynobenchRobot<Unicycle1, Unicycle1Robot> {
  static constexpr std::string_view name = "unicycle1";
  static constexpr std::array<std::string_view, 3> aliases{"unicycle1_v0", "unicycle1_v1",
                                                           "unicycle1_v2"};
  static constexpr std::string_view dynobench_model = "unicycle1_v0";
};

/// Dynobench's car with one trailer (car1_v0), configurations (x, y, heading) with the trailer
/// in line. Its law backs up from further aside than the law's default (FirstOrderPoseParams::
/// reverse_cone): Dynobench's goal is the full state, the trailer in line, and a parking slot is
/// entered backing up (parallelpark_0: 3 of 3 seeds in 8000 iterations with this cone, 2 of 3 in
/// 100000 with the default).
struct Car1Robot : FirstOrderDynobenchRobot<CarWithTrailer, Car1Robot> {
  static constexpr std::string_view name = "car1";
  static constexpr std::array<std::string_view, 1> aliases{"car1_v0"};
  static constexpr std::string_view dynobench_model = "car1_v0";
  static FirstOrderPoseReaching<CarWithTrailer> pose_controller(const CarWithTrailer& s) {
    return FirstOrderPoseReaching<CarWithTrailer>(
        s, {.reverse_cone = 1.0, .reverse_cone_offset = 0.05, .reverse_heading = 1.2});
  }
};

/// The rotors' defaults (quad2d, quad2dpole, quad3d): decisions of one step (their laws are
/// feedback laws for every step) strung into legs of up to 1 s, milestones 0.5 m apart, roadmap
/// pairs tried within 1 m.
inline constexpr RobotDefaults kRotorDefaults{.control_period = 0.01,
                                              .t_max = 3.0,
                                              .spacing = 0.5,
                                              .z_spacing = 0.5,
                                              .reach_radius = 1.0,
                                              .min_goal_distance = 0.5,
                                              .max_goal_distance = 2.0,
                                              .eps = 0.2,
                                              .leg = 1.0};

/// Dynobench's planar rotor (quad2d_v0): its milestones hover level over the (x, z) grid.
struct Quad2dRobot : DynobenchRobot<Quad2d, Quad2dRobot> {
  static constexpr std::string_view name = "quad2d";
  static constexpr std::array<std::string_view, 1> aliases{"quad2d_v0"};
  static constexpr std::string_view dynobench_model = "quad2d_v0";
  static constexpr RobotDefaults defaults = kRotorDefaults;
  static Quad2dReaching pose_controller(const Quad2d& s) { return Quad2dReaching(s); }
  static MilestoneGrid<Config> milestone_grid(const Scenario& sc, const Quad2d&,
                                              const RoadmapOptions& o) {
    return position_grid(sc, o, Config::Zero());
  }
  static std::array<Config, 2> sample_box(const Scenario& sc, const Quad2d&) {
    return pose_box(sc);
  }
};

/// Dynobench's planar rotor with a pole (quad2dpole_v0): Quad2dPoleSwingUp swings the pole up
/// for goals with it upright and is the LQR for goals with it hanging.
struct Quad2dPoleRobot : DynobenchRobot<Quad2dPole, Quad2dPoleRobot> {
  static constexpr std::string_view name = "quad2dpole";
  static constexpr std::array<std::string_view, 1> aliases{"quad2dpole_v0"};
  static constexpr std::string_view dynobench_model = "quad2dpole_v0";
  static constexpr RobotDefaults defaults = kRotorDefaults;
  static Quad2dPoleSwingUp pose_controller(const Quad2dPole& s) { return Quad2dPoleSwingUp(s); }
  /// Hovering level over the (x, z) grid with the pole hanging (0) or upright (pi).
  static MilestoneGrid<Config> milestone_grid(const Scenario& sc, const Quad2dPole&,
                                              const RoadmapOptions& o) {
    MilestoneGrid<Config> g = position_grid(sc, o, Config::Zero());
    g.axes[3] = GridAxis::wrapped_axis(0.0, 2 * std::numbers::pi, 2);  // 0 and pi
    return g;
  }
  static std::array<Config, 2> sample_box(const Scenario& sc, const Quad2dPole& s) {
    auto box = pose_box(sc);
    box[0][2] = -s.params().max_yaw;
    box[1][2] = s.params().max_yaw;
    return box;
  }
};

/// Dynobench's acrobot (acrobot_v0): configurations are its joint angles, its milestones the two
/// rest configurations its swing-up law reaches (hanging, and upright).
struct AcrobotRobot : DynobenchRobot<Acrobot, AcrobotRobot> {
  static constexpr std::string_view name = "acrobot";
  static constexpr std::array<std::string_view, 1> aliases{"acrobot_v0"};
  static constexpr std::string_view dynobench_model = "acrobot_v0";
  static constexpr bool ground = false;
  static constexpr RobotDefaults defaults{.control_period = 0.01,
                                          .t_max = 10.0,
                                          .spacing = std::numbers::pi,
                                          .min_goal_distance = 0.5,
                                          .max_goal_distance = 3.0,
                                          .eps = 0.2,
                                          .leg = 2.0};
  static AcrobotSwingUp pose_controller(const Acrobot& s) { return AcrobotSwingUp(s); }
  static MilestoneGrid<Config> milestone_grid(const Scenario&, const Acrobot&,
                                              const RoadmapOptions&) {
    MilestoneGrid<Config> g;
    // q1 in {0, pi} (an open axis would hold its cells' centres), q2 = 0.
    g.axes = {GridAxis::wrapped_axis(0.0, 2 * std::numbers::pi, 2), GridAxis::fixed(0.0)};
    return g;
  }
  static std::array<Config, 2> sample_box(const Scenario&, const Acrobot&) {
    return {Config::Constant(-std::numbers::pi), Config::Constant(std::numbers::pi)};
  }
};

/// Dynobench's quadrotors (quad3d_v0: motor forces; quad3d_omplapp: thrust and torques) in a
/// 3-D world of boxes: milestones hover at yaw 0 over the (x, y, z) grid; decisions are one
/// step long (its cascade is a feedback law for every step).
struct Quad3dRobot : DynobenchRobot<Quad3d, Quad3dRobot> {
  using World = BoxWorld3d;
  static constexpr std::string_view name = "quad3d";
  static constexpr std::array<std::string_view, 2> aliases{"quad3d_v0", "quad3d_omplapp"};
  static constexpr std::string_view dynobench_model = "quad3d_v0";
  static constexpr bool ground = false;
  static constexpr RobotDefaults defaults = kRotorDefaults;
  static Quad3dReaching pose_controller(const Quad3d& s) { return Quad3dReaching(s); }
  static std::shared_ptr<const World> world(const Scenario& sc) {
    if (!sc.world_3d)
      throw ScenarioError(sc.file, "environment.min",
                          "quad3d flies in a 3-D world: 3 numbers, got 2");
    return sc.world_3d;
  }
  static MilestoneGrid<Config> milestone_grid(const Scenario& sc, const Quad3d&,
                                              const RoadmapOptions& o) {
    const World& w = *world(sc);
    MilestoneGrid<Config> g;
    g.axes[0] = GridAxis::open(w.min().x(), w.max().x(), o.spacing);
    g.axes[1] = GridAxis::open(w.min().y(), w.max().y(), o.spacing);
    g.axes[2] = GridAxis::open(w.min().z(), w.max().z(), o.z_spacing);
    g.axes[3] = GridAxis::fixed(0.0);
    return g;
  }
  static std::array<Config, 2> sample_box(const Scenario& sc, const Quad3d&) {
    const World& w = *world(sc);
    Config lo, hi;
    lo << w.min(), -std::numbers::pi;
    hi << w.max(), std::numbers::pi;
    return {lo, hi};
  }
};

}  // namespace rogue::cli
