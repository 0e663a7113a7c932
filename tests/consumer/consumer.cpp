// A user's program: their own System (a 2-D double integrator), rogue's planner, no rogue examples.
#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <string_view>

#include <rogue/planners/dirt.hpp>
#include <rogue/spaces/weighted_metric.hpp>

struct PointMass {
  using State = Eigen::Vector4d;  // x, y, vx, vy
  using Control = Eigen::Vector2d;
  using Config = Eigen::Vector2d;
  State step(const State& s, const Control& u, double dt) const {
    State n = s;
    n.head<2>() += dt * s.tail<2>();
    n.tail<2>() = (s.tail<2>() + dt * u).cwiseMax(-1.0).cwiseMin(1.0);
    return n;
  }
  double time_step() const { return 0.1; }
  Config to_config(const State& s) const { return s.head<2>(); }
  State from_config(const Config& q) const { return State(q[0], q[1], 0, 0); }
  Control sample_control(rogue::Rng& r) const {
    return Control(r.uniform(-1, 1), r.uniform(-1, 1));
  }
  bool control_in_bounds(const Control& u) const { return u.cwiseAbs().maxCoeff() <= 1.0; }
  State sample_state(const Config& q, rogue::Rng& r) const {
    return State(q[0], q[1], r.uniform(-1, 1), r.uniform(-1, 1));
  }
  rogue::EuclideanMetric<4> state_metric() const { return {}; }
  rogue::EuclideanMetric<2> config_metric() const { return {}; }
  double max_speed() const { return std::sqrt(2.0); }
  std::string_view name() const { return "point_mass"; }
};

struct OpenBox {
  bool is_valid(const PointMass::State& s) const {
    return std::abs(s[0]) <= 5 && std::abs(s[1]) <= 5;
  }
};

int main() {
  rogue::Problem<PointMass, OpenBox> problem{.system = {},
                                             .validity = {},
                                             .goal_metric = {},
                                             .start = PointMass::State(-4, -4, 0, 0),
                                             .goal = {4, 4},
                                             .goal_radius = 0.5,
                                             .sample_lower = {-5, -5},
                                             .sample_upper = {5, 5},
                                             .heuristic_speed = std::sqrt(2.0)};
  rogue::Dirt<decltype(problem)> planner(problem);
  const auto solution = planner.solve({.iterations = 20000});
  std::printf("solved=%d valid=%d cost=%.2f\n", solution.solved, solution.valid, solution.cost);
  return solution.solved && solution.valid ? 0 : 1;
}
