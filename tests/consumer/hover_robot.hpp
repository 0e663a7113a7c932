#pragma once
// A robot of the consumer's own for rogue::cli (cli_consumer*.cpp): a holonomic point that turns,
// with its own PD controller, described for the program as a planar robot.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include <rogue/cli/robot.hpp>

// The system: position and heading, their rates; accelerations bounded per axis.
struct Hover {
  using State = Eigen::Matrix<double, 6, 1>;  // x, y, theta, vx, vy, omega
  using Control = Eigen::Vector3d;            // ax, ay, alpha
  using Config = Eigen::Vector3d;             // x, y, theta
  static constexpr double kMaxSpeed = 1.0, kMaxTurn = 1.0, kMaxAccel = 1.0;
  State step(const State& s, const Control& u, double dt) const {
    State n = s;
    n.tail<3>() += dt * u.cwiseMax(-kMaxAccel).cwiseMin(kMaxAccel);
    n.segment<2>(3) = n.segment<2>(3).cwiseMax(-kMaxSpeed).cwiseMin(kMaxSpeed);
    n[5] = std::clamp(n[5], -kMaxTurn, kMaxTurn);
    n.head<3>() += dt * n.tail<3>();
    n[2] = rogue::wrap_angle(n[2]);
    return n;
  }
  double time_step() const { return 0.05; }
  Config to_config(const State& s) const { return s.head<3>(); }
  State from_config(const Config& q) const {
    State s = State::Zero();
    s.head<3>() = q;
    return s;
  }
  Control sample_control(rogue::Rng& r) const {
    return Control(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1));
  }
  bool control_in_bounds(const Control& u) const { return u.cwiseAbs().maxCoeff() <= kMaxAccel; }
  State sample_state(const Config& q, rogue::Rng& r) const {
    State s = from_config(q);
    s.tail<3>() << r.uniform(-kMaxSpeed, kMaxSpeed), r.uniform(-kMaxSpeed, kMaxSpeed),
        r.uniform(-kMaxTurn, kMaxTurn);
    return s;
  }
  rogue::EuclideanMetric<6> state_metric() const { return {}; }
  rogue::WeightedMetric<3> config_metric() const { return rogue::se2_metric(1.0, 0.5); }
  double max_speed() const { return std::sqrt(2.0) * kMaxSpeed; }
  double max_turn_rate() const { return kMaxTurn; }
  std::string_view name() const { return "hover"; }
  std::string describe() const { return "hover v=1 w=1 a=1"; }
};

// What rogue's planar world needs of it: its outline from above.
inline rogue::Footprint footprint_of(const Hover&) {
  return rogue::Footprint::disc(0.2);
}

// Its own controller: PD on position and heading toward the configuration it is handed.
struct HoverPd {
  using System = Hover;
  Hover::Control control(const Hover::State& x, const Hover::Config& q) const {
    const Eigen::Vector2d a = 1.5 * (q.head<2>() - x.head<2>()) - 2.0 * x.segment<2>(3);
    const double alpha = 1.5 * rogue::wrap_angle(q[2] - x[2]) - 2.0 * x[5];
    return Hover::Control(a[0], a[1], alpha).cwiseMax(-1.0).cwiseMin(1.0);
  }
  std::string describe() const { return "hover_pd kp=1.5 kd=2"; }
};

// Its description for the program: a planar robot (rogue::cli::PlanarRobot gives the planar
// world, the (x, y, heading) roadmap and the pictures) with its own name, system and controller.
struct HoverRobot : rogue::cli::PlanarRobot<Hover> {
  static constexpr std::string_view name = "hover";
  static constexpr std::array<std::string_view, 0> aliases{};
  static constexpr rogue::cli::RobotDefaults defaults{.control_period = 0.5, .t_max = 6.0};
  // Shortcuts only: the trajectory optimisers would double what this program takes to compile.
  static constexpr bool trajectory_optimization = false;
  static Hover make(const rogue::Scenario&) { return {}; }
  static HoverPd pose_controller(const Hover&) { return {}; }
};

// The program's robot list (cli_consumer*.cpp).
using HoverRobots = rogue::cli::RobotList<HoverRobot>;
