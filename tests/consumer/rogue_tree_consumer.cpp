// A user's robot that is not SE(2): a 2-D double integrator with its own controller, a roadmap
// from the N-D milestone grid, rogue::RogueTree, a goal over the full state (arrive at rest),
// and the plan written by the library's writer. Only installed rogue headers.
#include <cstdio>
#include <memory>
#include <rogue/io/plan_writer.hpp>
#include <rogue/problem/goals.hpp>
#include <rogue/roadmap/builder.hpp>
#include <rogue/rogue_tree.hpp>

struct DoubleIntegrator {  // state (x, y, vx, vy), control the acceleration, |v|, |a| <= 1
  using State = Eigen::Vector4d;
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
  State from_config(const Config& q) const { return {q[0], q[1], 0, 0}; }
  Control sample_control(rogue::Rng& r) const { return {r.uniform(-1, 1), r.uniform(-1, 1)}; }
  bool control_in_bounds(const Control& u) const { return u.cwiseAbs().maxCoeff() <= 1 + 1e-9; }
  State sample_state(const Config& q, rogue::Rng& r) const {
    return {q[0], q[1], r.uniform(-1, 1), r.uniform(-1, 1)};
  }
  rogue::EuclideanMetric<4> state_metric() const { return {}; }
  rogue::EuclideanMetric<2> config_metric() const { return {}; }
  double max_speed() const { return std::sqrt(2.0); }
  std::string_view name() const { return "double_integrator"; }
};

struct WallWithGap {  // inside [-5, 5]^2, a wall at |x| <= 0.5 below y = 2
  bool is_valid(const DoubleIntegrator::State& s) const {
    const bool inside = s.head<2>().cwiseAbs().maxCoeff() <= 5;
    return inside && !(std::abs(s[0]) <= 0.5 + 0.2 && s[1] <= 2 + 0.2);  // 0.2 m body
  }
};

struct Pd {  // toward q, arriving at rest
  DoubleIntegrator::Control control(const DoubleIntegrator::State& s,
                                    const Eigen::Vector2d& q) const {
    return (2.0 * (q - s.head<2>()) - 2.0 * s.tail<2>()).cwiseMax(-1.0).cwiseMin(1.0);
  }
};

int main() {
  const DoubleIntegrator robot;
  rogue::MilestoneGrid<Eigen::Vector2d> grid;
  grid.axes = {rogue::GridAxis::open(-5, 5, 1), rogue::GridAxis::open(-5, 5, 1)};
  const rogue::RoadmapBuildParams build{.rollout = {.control_period = 0.5, .max_duration = 5}};
  const auto roadmap = std::make_shared<const rogue::Roadmap<Eigen::Vector2d>>(
      rogue::build_roadmap(robot, WallWithGap{}, Pd{}, robot.config_metric(), grid, build));

  using AtRest = rogue::StateGoal<DoubleIntegrator::State, rogue::EuclideanMetric<4>>;
  using Problem = rogue::Problem<DoubleIntegrator, WallWithGap, rogue::EuclideanMetric<2>, AtRest>;
  const Problem problem{.system = robot,
                        .validity = {},
                        .goal_metric = {},
                        .start = {-4, -4, 0, 0},
                        .goal = {4, -4},
                        .sample_lower = {-5, -5},
                        .sample_upper = {5, 5},
                        // |d/dt (x - goal)| <= |(v, a)| <= 2: an admissible heuristic.
                        .goal_region = AtRest({4, -4, 0, 0}, {}, 0.3, 2.0)};
  rogue::RogueTree<Problem, Pd> planner(problem, Pd{}, roadmap, {.connection = build});
  const auto solution = planner.solve({.iterations = 20000});
  rogue::write_plan("plan.csv", robot, solution, problem.describe_goal());
  std::printf(
      "%zu milestones, %zu edges; solved=%d valid=%d cost=%.1f s, ends %.3f from rest "
      "at the goal; wrote plan.csv\n",
      roadmap->num_milestones(), roadmap->num_edges(), solution.solved, solution.valid,
      solution.cost, solution.goal_distance);
  return solution.solved && solution.valid ? 0 : 1;
}
