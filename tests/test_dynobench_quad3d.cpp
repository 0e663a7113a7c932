// Dynobench's 3-D quadrotors as they are: its two quad3d model files, its twelve quadrotor
// problems (envs/quadrotor_v0: quad3d_v0, envs/quadrotor_v1: quad3d_omplapp), their reference
// solutions replayed through our Quad3d, single steps computed by hand, and the 3-D box world
// against a brute-force oracle.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "rogue/environment/box_world_3d.hpp"
#include "rogue/io/dynobench_quad3d_models.hpp"
#include "rogue/io/dynobench_trajectory.hpp"
#include "rogue/io/dynobench_world_3d.hpp"
#include "rogue/systems/dynobench/quad3d.hpp"
#include "rogue/testing/conformance.hpp"

using namespace rogue;

namespace {

/// A point uniform in [lo, hi]^3, drawn z first: the order in which g++ evaluated the
/// `Eigen::Vector3d(rng.uniform(..), ...)` these tests' seeded figures were measured with (C++
/// leaves it unspecified), now the same under every compiler.
Eigen::Vector3d uniform3(Rng& rng, double lo, double hi) {
  const double z = rng.uniform(lo, hi), y = rng.uniform(lo, hi);
  return Eigen::Vector3d(rng.uniform(lo, hi), y, z);
}

const std::string dyno_dir = std::string(ROGUE_SCENARIO_DIR) + "/dynobench";
const std::string fixture_dir = std::string(ROGUE_TEST_DATA_DIR) + "/dynobench";
const std::array<const char*, 6> problems = {"empty_0_easy", "empty_1_easy",      "quad_one_obs",
                                             "recovery",     "recovery_with_obs", "window"};
/// Each Dynobench robot directory and the model its problems use.
const std::array<std::pair<const char*, const char*>, 2> robot_dirs = {
    {{"quadrotor_v0", "quad3d_v0"}, {"quadrotor_v1", "quad3d_omplapp"}}};

using State = Quad3d::State;
using Control = Quad3d::Control;

Quad3dModel model(const std::string& name) {
  return load_quad3d_model(dyno_dir + "/models/" + name + ".yaml");
}
DynobenchWorld3d problem(const std::string& dir, const std::string& name) {
  return load_dynobench_world_3d(dyno_dir + "/" + dir + "/" + name + ".yaml");
}
DynobenchTrajectory reference(const std::string& dir, const std::string& name) {
  return load_dynobench_trajectory(fixture_dir + "/" + dir + "/" + name +
                                   "/idbastar_v0_solution_v0.yaml");
}

/// How far x is outside the system's velocity bounds (0 inside), as Dynobench's
/// check_x_bounds measures it per component.
double velocity_bound_excess(const Quad3dParams& p, const State& x) {
  double e = 0.0;
  for (int i = 7; i < 10; ++i) e = std::max(e, std::abs(x[i]) - p.max_vel);
  for (int i = 10; i < 13; ++i) e = std::max(e, std::abs(x[i]) - p.max_angular_vel);
  return e;
}
double control_bound_excess(const Quad3d& s, const Control& u) {
  const Control below = s.control_lower() - u, above = u - s.control_upper();
  return std::max(0.0, std::max(below.maxCoeff(), above.maxCoeff()));
}

void check_same(const Quad3dParams& a, const Quad3dParams& b) {
  CHECK(a.name == b.name);
  CHECK(a.control == b.control);
  CHECK(a.mass == b.mass);
  CHECK(a.gravity == b.gravity);
  CHECK(a.inertia == b.inertia);
  CHECK(a.arm_length == b.arm_length);
  CHECK(a.thrust_to_torque == b.thrust_to_torque);
  CHECK(a.max_motor_force == b.max_motor_force);
  CHECK(a.control_lower == b.control_lower);
  CHECK(a.control_upper == b.control_upper);
  CHECK(a.torque_per_unit == b.torque_per_unit);
  CHECK(a.max_vel == b.max_vel);
  CHECK(a.max_angular_vel == b.max_angular_vel);
  CHECK(a.max_acc == b.max_acc);
  CHECK(a.max_angular_acc == b.max_angular_acc);
  CHECK(a.radius == b.radius);
  CHECK(a.time_step == b.time_step);
  CHECK(a.distance_weights == b.distance_weights);
}

const char* const v0_text =
    "distance_weights: [1., .5, .1, .05]\nmax_vel: 4\nmax_angular_vel: 8\nmax_acc: 25\n"
    "max_angular_acc: 20\nmotor_control: true\nm: 0.034\nmax_f: 1.3\narm_length: 0.046\n"
    "t2t: 0.006\nJ_v: [16.571710e-6, 16.655602e-6, 29.261652e-6]\ndt: .01\nsize: [.25]\n"
    "dynamics: quad3d\n";
const char* const ompl_text =
    "distance_weights: [1., .5, .1, .05]\nmax_vel: 4\nmax_angular_vel: 8\nax_acc: 25\n"
    "max_angular_acc: 20\nmotor_control: false\nm: 1.\nJ_v: [1., 1., 1.]\n"
    "u_lb: [0.0, -2., -2., -2.]\nu_ub: [1.5, 2., 2., 2.]\ndt: .01\nsize: [.25]\n"
    "dynamics: quad3d\n";

/// `text` with the line that starts with `key:` replaced by `line` (removed when empty), or
/// `line` appended when no line starts with it.
std::string with_line(std::string text, const std::string& key, const std::string& line) {
  const std::string start = key + ":";
  std::size_t at = text.rfind("\n" + start);
  at = text.compare(0, start.size(), start) == 0 ? 0 : at == std::string::npos ? at : at + 1;
  if (at == std::string::npos) return text + line + "\n";
  const std::size_t end = text.find('\n', at);
  return text.replace(at, end - at + 1, line.empty() ? "" : line + "\n");
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Model files

TEST_CASE("quad3d model files: the shipped ones parse to the presets' values") {
  const Quad3dModel v0 = model("quad3d_v0");
  check_same(v0.params, Quad3dParams::quad3d_v0());
  check_same(v0.params, Quad3dParams{});  // the defaults are quad3d_v0's file
  const Quad3dModel om = model("quad3d_omplapp");
  check_same(om.params, Quad3dParams::quad3d_omplapp());
  CHECK(om.params.control == Quad3dParams::ControlMode::thrust_and_torques);
  // The in-memory texts above are the files (so the malformed variants below start from them).
  check_same(parse_quad3d_model(v0_text, "quad3d_v0.yaml").params, v0.params);
  check_same(parse_quad3d_model(ompl_text, "quad3d_omplapp.yaml").params, om.params);
  CHECK(v0.system().name() == "quad3d_v0");
  CHECK(om.system().name() == "quad3d_omplapp");
  CHECK(v0.distance().weights() == std::array<double, 4>{1.0, 0.5, 0.1, 0.05});
}

TEST_CASE("quad3d model files: a malformed one is refused naming the file and the key") {
  auto fails = [](const char* base, const std::string& key, const std::string& line,
                  const std::string& expect) {
    CAPTURE(key);
    CAPTURE(line);
    try {
      (void)parse_quad3d_model(with_line(base, key, line), "m.yaml");
      FAIL("accepted a model with a bad " << key);
    } catch (const ScenarioError& e) {
      const std::string what = e.what();
      CHECK_MESSAGE(what.find("m.yaml: ") == 0, what);
      CHECK_MESSAGE(what.find(expect) != std::string::npos, what);
    }
  };
  fails(v0_text, "m", "", "m: expected a number > 0, got nothing (the key is missing)");
  fails(v0_text, "m", "m: -0.034", "m: expected a number > 0, got -0.034");
  fails(v0_text, "m", "m: .nan", "m: expected a number > 0, got nan");
  fails(v0_text, "dt", "dt: fast", "dt: expected a number > 0, got 'fast'");
  fails(v0_text, "max_vel", "max_vell: 4", "max_vel: expected a number > 0, got nothing");
  fails(v0_text, "J_v", "J_v: [1e-5, 1e-5]",
        "J_v: expected a list of 3 numbers (Jxx, Jyy, Jzz), got a list of 2 items");
  fails(v0_text, "J_v", "J_v: [1e-5, 0, 1e-5]", "J_v[1]: expected a number > 0, got 0");
  fails(v0_text, "motor_control", "motor_control: maybe",
        "motor_control: expected true or false, got 'maybe'");
  fails(v0_text, "dynamics", "dynamics: quad2d", "dynamics: expected \"quad3d\"");
  fails(v0_text, "shape", "shape: box", "shape: expected \"sphere\"");
  fails(v0_text, "size", "size: [.25, .25, .1]", "size: expected a list of 1 number");
  fails(v0_text, "size", "size: [-.25]", "size[0]: expected a number > 0, got -0.25");
  fails(v0_text, "g", "g: 9.8", "g: expected 9.81 or no g");
  fails(v0_text, "distance_weights", "distance_weights: [1, .5, -.1, .05]",
        "distance_weights[2]: expected a number > 0, got -0.1");
  fails(v0_text, "max_f", "", "max_f: expected a number > 0, got nothing");
  fails(v0_text, "arm_length", "arm_length: 0", "arm_length: expected a number > 0, got 0");
  fails(v0_text, "t2t", "t2t: .inf", "t2t: expected a number > 0, got inf");
  fails(ompl_text, "u_lb", "", "u_lb: expected a list of 4 numbers");
  fails(ompl_text, "u_ub", "u_ub: [1.5, 2., -3., 2.]", "u_ub[2]: expected a number > u_lb[2]");
  fails(ompl_text, "max_angular_acc", "max_angular_acc: -20",
        "max_angular_acc: expected a number > 0");
  // What Dynobench ignores, we ignore: the keys of the other control mode, and g = 9.81.
  CHECK(parse_quad3d_model(with_line(ompl_text, "max_f", "max_f: -5"), "m.yaml").params.mass == 1);
  CHECK(parse_quad3d_model(with_line(v0_text, "g", "g: 9.81"), "m.yaml").params.gravity == 9.81);
  CHECK_THROWS_WITH_AS(load_quad3d_model(dyno_dir + "/models/no_such_model.yaml"),
                       doctest::Contains("no_such_model.yaml"), ScenarioError);
}

TEST_CASE("Quad3dParams::validate refuses what would make the dynamics meaningless") {
  auto refused = [](auto change) {
    Quad3dParams p;
    change(p);
    CHECK_THROWS_AS(Quad3d{p}, std::invalid_argument);
  };
  refused([](Quad3dParams& p) { p.mass = 0; });
  refused([](Quad3dParams& p) { p.inertia[2] = -1; });
  refused([](Quad3dParams& p) { p.time_step = std::nan(""); });
  refused([](Quad3dParams& p) { p.radius = 0; });
  refused([](Quad3dParams& p) { p.distance_weights[1] = -1; });
  refused([](Quad3dParams& p) {
    p = Quad3dParams::quad3d_omplapp();
    p.control_lower[0] = 2.0;  // above control_upper[0] = 1.5
  });
  // The other mode's fields are not looked at.
  Quad3dParams p = Quad3dParams::quad3d_omplapp();
  p.arm_length = -1;
  CHECK_NOTHROW(Quad3d{p});
}

// ---------------------------------------------------------------------------------------------
// Problem files

TEST_CASE("dynobench 3-D problems: every shipped quadrotor problem reads, with its world") {
  struct Expect {
    const char* name;
    std::size_t boxes;
  };
  for (const auto& [dir, model_name] : robot_dirs) {
    const Quad3d s = model(model_name).system();
    for (const std::string name : problems) {
      const std::string where = std::string(dir) + "/" + name;
      CAPTURE(where);
      const DynobenchWorld3d w = problem(dir, name);
      CHECK(w.robot_type == model_name);
      CHECK(w.start.size() == 13);
      CHECK(w.goal.size() == 13);
      const std::size_t expected_boxes = std::string(name) == "window"              ? 4
                                         : std::string(name) == "quad_one_obs"      ? 1
                                         : std::string(name) == "recovery_with_obs" ? 1
                                                                                    : 0;
      CHECK(w.obstacles.size() == expected_boxes);
      const BoxWorld3d world = w.world();
      const Quad3dQuery q = quad3d_query(w, s);
      CHECK(std::abs(q.start.segment<4>(3).norm() - 1.0) < 1e-15);
      // Every start and goal is a valid state of its world (Dynobench's bounds: the centre).
      const BoxWorld3dValidity<Quad3d> valid(world, s);
      CHECK(valid.is_valid(q.start));
      CHECK(valid.is_valid(q.goal));
    }
  }
  // Values, for one problem of each kind.
  const DynobenchWorld3d w = problem("quadrotor_v0", "window");
  CHECK(w.name == "quadrotor_v0-window");
  CHECK(w.min == Eigen::Vector3d(1, 0.5, 1));
  CHECK(w.max == Eigen::Vector3d(5, 5.5, 3));
  CHECK(w.obstacles[2].center == Eigen::Vector3d(2, 3, 2.7));
  CHECK(w.obstacles[2].size == Eigen::Vector3d(2, 0.3, 0.6));
  CHECK(w.start.head<3>() == Eigen::Vector3d(4, 1, 2));
  CHECK(w.goal.head<3>() == Eigen::Vector3d(4, 5, 2));
  // recovery starts upside down with a quaternion 2e-8 short of unit length; read as written,
  // normalised for the model as Dynobench does.
  const DynobenchWorld3d rec = problem("quadrotor_v1", "recovery");
  CHECK(rec.start[3] == -0.9990482);
  const Quad3dQuery rq = quad3d_query(rec, model("quad3d_omplapp").system());
  CHECK(rq.start[3] == doctest::Approx(-0.9990482 / std::hypot(0.9990482, 0.0436194)));
  CHECK(rq.start[3] != -0.9990482);
  // The problems of one robot do not fit the other model.
  CHECK_THROWS_WITH_AS(quad3d_query(rec, model("quad3d_v0").system()),
                       doctest::Contains("robots[0].type: expected 'quad3d_v0'"), ScenarioError);
}

TEST_CASE("dynobench 3-D problems: a malformed one is refused naming the file and the key") {
  const std::string good =
      "environment:\n  min: [0, 0, 0]\n  max: [6, 6, 6]\n  obstacles:\n    - type: box\n"
      "      center: [3, 3, 3]\n      size: [3, 3, 2]\nrobots:\n  - type: quad3d_v0\n"
      "    start: [1, 1, 3, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0]\n"
      "    goal: [5, 5, 3, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0]\n";
  const DynobenchWorld3d ok = parse_dynobench_world_3d(good, "p.yaml");
  CHECK(ok.name == "p");
  CHECK(ok.obstacles.size() == 1);
  auto fails = [&](const std::string& from, const std::string& to, const std::string& expect) {
    std::string text = good;
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
    CAPTURE(text);
    try {
      (void)parse_dynobench_world_3d(text, "p.yaml");
      FAIL("accepted a problem with " << to);
    } catch (const ScenarioError& e) {
      const std::string what = e.what();
      CHECK_MESSAGE(what.find("p.yaml: ") == 0, what);
      CHECK_MESSAGE(what.find(expect) != std::string::npos, what);
    }
  };
  fails("  min: [0, 0, 0]\n", "", "environment.min: expected a list of 3 numbers");
  fails("min: [0, 0, 0]", "min: [0, 0]", "environment.min: expected a list of 3 numbers (x, y, z)");
  fails("max: [6, 6, 6]", "max: [6, 6, 0]",
        "environment.max: expected each coordinate greater than environment.min");
  fails("max: [6, 6, 6]", "max: [6, 6, .nan]", "environment.max[2]: expected a finite number");
  fails("max: [6, 6, 6]", "max: [6, 6, 1e7]", "environment.max: expected coordinates within");
  fails("type: box", "type: sphere", "environment.obstacles[0].type: expected 'box'");
  fails("center: [3, 3, 3]", "center: [3, 3]",
        "environment.obstacles[0].center: expected a list of 3 numbers");
  fails("size: [3, 3, 2]", "size: [3, 0, 2]",
        "environment.obstacles[0].size: expected 3 positive numbers");
  fails("  obstacles:\n    - type: box\n      center: [3, 3, 3]\n      size: [3, 3, 2]\n",
        "  obstacles: 3\n", "environment.obstacles: expected a list of obstacles, got '3'");
  fails("robots:\n", "robots: []\nrobots_:\n", "robots: expected a list of exactly 1 robot");
  fails("    goal: [5, 5, 3, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0]\n",
        "    goal: [5, 5, 3, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0]\n  - type: quad3d_v0\n    start: [1, 1, "
        "1]\n    goal: [1, 1, 1]\n",
        "robots: expected a list of exactly 1 robot {type, start, goal} (multi-robot");
  fails("    start: [1, 1, 3, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0]\n", "",
        "robots[0].start: expected a list of at least 3 numbers");
  fails("type: quad3d_v0", "type: [quad3d_v0]", "robots[0].type: expected a string");
  // The reader takes any state length; the model's query wants 13 and a quaternion.
  fails("environment:", "environment: 1\nx:", "environment: expected a map");
  const Quad3d s;
  auto query_fails = [&](const std::string& from, const std::string& to,
                         const std::string& expect) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    CHECK_THROWS_WITH_AS(quad3d_query(parse_dynobench_world_3d(text, "p.yaml"), s),
                         doctest::Contains(expect.c_str()), ScenarioError);
  };
  query_fails("start: [1, 1, 3, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0]", "start: [1, 1, 3]",
              "p.yaml: robots[0].start: expected 13 numbers");
  query_fails("goal: [5, 5, 3, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0]",
              "goal: [5, 5, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]",
              "p.yaml: robots[0].goal: expected a quaternion (entries 3 to 6) of non-zero length");
  CHECK_THROWS_WITH_AS(load_dynobench_world_3d(dyno_dir + "/quadrotor_v0/no_such.yaml"),
                       doctest::Contains("no_such.yaml"), ScenarioError);
}

// ---------------------------------------------------------------------------------------------
// Reference solutions

namespace {

/// Half a unit in the 6th significant digit of v: the rounding of a number Dynobench writes
/// (its trajectories are printed at the stream's default precision, 6 significant digits).
double print_rounding(double v) {
  return v == 0.0 ? 0.0 : 0.5 * std::pow(10.0, std::floor(std::log10(std::abs(v))) - 5.0);
}

/// The largest ratio, over the steps and the 13 components, between our step's disagreement
/// with the stored next state and what the printing alone can explain: the rounding of the
/// stored next state plus the rounding of the stored state and action carried through the
/// step's Jacobian (first order, central differences). A ratio below 1 says our step IS the one
/// that produced the file, up to the digits it kept.
double rounding_ratio(const Quad3d& s, const std::vector<State>& xs,
                      const std::vector<Control>& us) {
  const double dt = s.time_step();
  double worst = 0.0;
  for (std::size_t k = 0; k < us.size(); ++k) {
    const State& x = xs[k];
    const Control& u = us[k];
    State explained;
    for (int i = 0; i < 13; ++i) explained[i] = print_rounding(xs[k + 1][i]);
    constexpr double h = 1e-6;
    for (int j = 0; j < 13; ++j) {
      State a = x, b = x;
      a[j] += h;
      b[j] -= h;
      explained +=
          ((s.step(a, u, dt) - s.step(b, u, dt)) / (2 * h)).cwiseAbs() * print_rounding(x[j]);
    }
    for (int j = 0; j < 4; ++j) {
      Control a = u, b = u;
      a[j] += h;
      b[j] -= h;
      explained +=
          ((s.step(x, a, dt) - s.step(x, b, dt)) / (2 * h)).cwiseAbs() * print_rounding(u[j]);
    }
    const State error = (s.step(x, u, dt) - xs[k + 1]).cwiseAbs();
    for (int i = 0; i < 13; ++i) worst = std::max(worst, error[i] / (explained[i] + 1e-12));
  }
  return worst;
}

struct Reference {
  std::vector<State> states;
  std::vector<Control> actions;
};
Reference reference_of(const std::string& dir, const std::string& name) {
  const DynobenchTrajectory t = reference(dir, name);
  Reference r;
  REQUIRE(t.states.size() == t.actions.size() + 1);
  for (const auto& x : t.states) {
    REQUIRE(x.size() == 13);
    r.states.push_back(x);
  }
  for (const auto& u : t.actions) {
    REQUIRE(u.size() == 4);
    r.actions.push_back(u);
  }
  return r;
}

}  // namespace

// Measured at commit time (max over each trajectory; "jump" is Dynobench's distance between our
// step from stored x_k with stored u_k and stored x_{k+1}, as its checker computes it):
//
//   problem               quad3d_v0 (steps, jump, open loop)   quad3d_omplapp
//   empty_0_easy          131  8.8e-6  6.6e-6                  80   9.7e-6  5.5e-6
//   empty_1_easy          135  1.0e-5  1.2e-4                  105  9.1e-6  6.3e-6
//   quad_one_obs          299  1.4e-5  9.5e-4                  242  1.4e-5  2.5e-5
//   recovery              261  2.5e-6  2.8e-4                  208  1.8e-6  2.7e-5
//   recovery_with_obs     352  1.0e-5  1.7e-3                  301  1.0e-5  1.9e-4
//   window                249  1.4e-5  5.4e-3                  218  1.4e-5  2.2e-5
//
// Not below 1e-5 everywhere, because Dynobench writes its states and actions with 6 significant
// digits: a position of 3.99826 is only known to 5e-6. So the replay asserts what its checker
// allows (a jump below 0.01, traj_tol) and, sharper, that every component of every step agrees
// to within what that rounding explains (rounding_ratio below 1.25; measured at most 0.991 over
// all twelve trajectories, and 66 to 670 with g = 9.80665 instead of 9.81, a 0.03 % change).
// Open loop, from the first state alone, the 6-digit rounding is amplified by the unstable
// attitude dynamics, most over quad3d_v0's long window flight (5.4e-3 after 249 steps).
TEST_CASE("dynobench reference solutions replay through our quad3d models") {
  for (const auto& [dir, model_name] : robot_dirs) {
    const Quad3dModel m = model(model_name);
    const Quad3d s = m.system();
    const Quad3dDistance dist = m.distance();
    for (const std::string name : problems) {
      const std::string where = std::string(dir) + "/" + name;
      CAPTURE(where);
      const DynobenchWorld3d w = problem(dir, name);
      const Quad3dQuery q = quad3d_query(w, s);
      const Reference ref = reference_of(dir, name);
      const auto& xs = ref.states;
      const auto& us = ref.actions;

      double max_jump = 0.0;
      for (std::size_t k = 0; k < us.size(); ++k)
        max_jump =
            std::max(max_jump, dist.distance(s.step(xs[k], us[k], s.time_step()), xs[k + 1]));
      State x = xs.front();
      double open_loop = 0.0;
      for (std::size_t k = 0; k < us.size(); ++k) {
        x = s.step(x, us[k], s.time_step());
        open_loop = std::max(open_loop, dist.distance(x, xs[k + 1]));
      }
      const double ratio = rounding_ratio(s, xs, us);

      double u_excess = 0.0, x_excess = 0.0, outside = 0.0;
      double clearance = std::numeric_limits<double>::infinity();
      const BoxWorld3d world = w.world();
      const BoxWorld3dValidity<Quad3d> validity(world, s);
      int invalid = 0;
      for (const Control& u : us) u_excess = std::max(u_excess, control_bound_excess(s, u));
      for (const State& y : xs) {
        x_excess = std::max(x_excess, velocity_bound_excess(s.params(), y));
        const Eigen::Vector3d p = y.head<3>();
        outside = std::max({outside, (world.min() - p).maxCoeff(), (p - world.max()).maxCoeff()});
        clearance = std::min(clearance, world.clearance(s.collision_shapes(y)[0]));
        if (!validity.is_valid(y)) ++invalid;
      }
      const double start_distance = dist.distance(xs.front(), q.start);
      const double goal_distance = dist.distance(xs.back(), q.goal);
      MESSAGE(where << ": " << us.size() << " steps, max jump " << max_jump << ", rounding ratio "
                    << ratio << ", open loop " << open_loop << ", start " << start_distance
                    << ", goal " << goal_distance << ", u excess " << u_excess << ", x excess "
                    << x_excess << ", outside world " << outside << ", clearance " << clearance);
      CHECK(max_jump < 0.01);  // Dynobench's traj_tol
      CHECK(ratio < 1.25);     // every component within the 6-digit rounding (comment above)
      CHECK(open_loop < 0.01);
      // The start, to the 6 digits written (recovery's is the normalised quaternion, rounded).
      for (int i = 0; i < 13; ++i)
        CHECK(std::abs(xs.front()[i] - q.start[i]) <= print_rounding(q.start[i]) + 1e-15);
      CHECK(start_distance == 0.0);
      CHECK(goal_distance < 0.03);  // Dynobench's goal_tol
      CHECK(u_excess < 0.01);       // u_bound_tol (measured at most 2.8e-4)
      CHECK(x_excess < 0.01);       // x_bound_tol (measured 0)
      // Positions within the world box (Dynobench's planners bound the position by it) and the
      // sphere clear of every box (measured at least 0.028 m): valid states of our world.
      CHECK(outside <= 0.0);
      CHECK(clearance > 0.0);
      CHECK(invalid == 0);
    }
  }
}

TEST_CASE("the replay check is sharp: a 0.03 % error in g is caught, a wrong model too") {
  const std::string name = "window";
  for (const auto& [dir, model_name] : robot_dirs) {
    const std::string dir_name(dir);  // CAPTURE's lambda cannot capture a structured binding
    CAPTURE(dir_name);
    const Reference ref = reference_of(dir, name);
    Quad3dParams p = model(model_name).params;
    p.gravity = 9.80665;
    CHECK(rounding_ratio(Quad3d(p), ref.states, ref.actions) > 10.0);
  }
  // quad3d_v0's motor forces read as thrust and torques: Dynobench's checker rejects it.
  const Reference ref = reference_of("quadrotor_v0", name);
  const Quad3d wrong(Quad3dParams::quad3d_omplapp());
  double jump = 0.0;
  for (std::size_t k = 0; k < ref.actions.size(); ++k)
    jump = std::max(jump, wrong.dynobench_distance().distance(
                              wrong.step(ref.states[k], ref.actions[k], 0.01), ref.states[k + 1]));
  CHECK(jump > 0.01);
}

// ---------------------------------------------------------------------------------------------
// Single steps by hand (numbers from the equations in systems/dynobench/quad3d.hpp, worked out
// on paper; u_nominal = 0.034 * 9.81 / 4 = 0.083385 N for the Crazyflie)

namespace {
State level_at_rest(double z = 1.0) {
  State x = State::Zero();
  x[2] = z;
  x[6] = 1.0;
  return x;
}
}  // namespace

TEST_CASE("quad3d_v0 by hand: hover, free fall, and each motor pair's torque") {
  const Quad3d s;
  const double dt = 0.01;
  // Hover: four hover forces on a level quadrotor balance gravity.
  const State hover = s.step(level_at_rest(), Control(1, 1, 1, 1), dt);
  CHECK((hover - level_at_rest()).cwiseAbs().maxCoeff() < 1e-15);
  CHECK(s.hover_control() == Control(1, 1, 1, 1));
  // Free fall: v gains -g dt; the position moves only at the next step (explicit Euler).
  State x = s.step(level_at_rest(), Control::Zero(), dt);
  CHECK(x[9] == doctest::Approx(-0.0981).epsilon(1e-12));
  CHECK(x[2] == 1.0);
  x = s.step(x, Control::Zero(), dt);
  CHECK(x[9] == doctest::Approx(-0.1962).epsilon(1e-12));
  CHECK(x[2] == doctest::Approx(1.0 - 0.000981).epsilon(1e-12));

  // Motors 2 and 4 at hover force, 1 and 3 off: half the weight in thrust, no roll or pitch,
  // yaw torque t2t u_nominal (f2 + f4) = 0.006 * 0.083385 * 2 = 0.00100062 N m, so
  // wz = dt * 0.00100062 / 29.261652e-6 = 0.3419560864 rad/s.
  x = s.step(level_at_rest(), Control(0, 1, 0, 1), dt);
  CHECK(x[9] == doctest::Approx(-0.04905).epsilon(1e-12));
  CHECK(x[10] == doctest::Approx(0.0).scale(1.0).epsilon(1e-15));
  CHECK(x[11] == doctest::Approx(0.0).scale(1.0).epsilon(1e-15));
  CHECK(x[12] == doctest::Approx(0.3419560864).epsilon(1e-9));
  // Motors 3 and 4: roll torque a u_nominal (f3 + f4) with a = 0.707106781 * 0.046 =
  // 0.032526911926 m: 0.00542451310 N m, wx = dt * that / 16.571710e-6 = 3.273357488 rad/s.
  x = s.step(level_at_rest(), Control(0, 0, 1, 1), dt);
  CHECK(x[10] == doctest::Approx(3.273357488).epsilon(1e-9));
  CHECK(std::abs(x[11]) < 1e-15);
  CHECK(std::abs(x[12]) < 1e-15);
  // Motors 2 and 3: pitch torque a u_nominal (f2 + f3), wy = dt * 0.00542451310 / 16.655602e-6.
  x = s.step(level_at_rest(), Control(0, 1, 1, 0), dt);
  CHECK(x[11] == doctest::Approx(3.256870032).epsilon(1e-9));
  CHECK(std::abs(x[10]) < 1e-15);
  CHECK(std::abs(x[12]) < 1e-15);
  // The first step changes no attitude (w was 0), and all four cases keep the position.
  CHECK(x.segment<4>(3) == level_at_rest().segment<4>(3));
}

TEST_CASE("quad3d by hand: the quaternion is (x, y, z, w), rotates body to world, w is body") {
  const Quad3d s;
  const double dt = 0.01, r = std::sqrt(0.5);
  // Rolled +90 degrees about x: the body z axis points along world -y, so hover thrust pushes
  // toward -y while gravity pulls down: v = (0, -g dt, -g dt).
  State x = level_at_rest();
  x.segment<4>(3) = Eigen::Vector4d(r, 0, 0, r);
  State n = s.step(x, Control(1, 1, 1, 1), dt);
  CHECK(n[7] == doctest::Approx(0.0).scale(1.0).epsilon(1e-15));
  CHECK(n[8] == doctest::Approx(-0.0981).epsilon(1e-9));
  CHECK(n[9] == doctest::Approx(-0.0981).epsilon(1e-9));
  // Spinning at 2 rad/s about z from level: after dt the attitude is a yaw of 0.02 rad,
  // (0, 0, sin 0.01, cos 0.01); the spin itself is undisturbed (J w parallel to w).
  x = level_at_rest();
  x[12] = 2.0;
  n = s.step(x, Control(1, 1, 1, 1), dt);
  CHECK(n[5] == doctest::Approx(std::sin(0.01)).epsilon(1e-14));
  CHECK(n[6] == doctest::Approx(std::cos(0.01)).epsilon(1e-14));
  CHECK(n[12] == doctest::Approx(2.0).epsilon(1e-14));
  CHECK(s.to_config(n)[3] == doctest::Approx(0.02).epsilon(1e-12));
  // Yawed 90 degrees, rolling at 1 rad/s about the BODY x axis (world y): the attitude turns
  // about world y, q' = (c a, s a, s b, c b) with s = c = sqrt(1/2), a = sin 0.005,
  // b = cos 0.005. (A world-frame w would give (c a, -s a, s b, c b).)
  x = level_at_rest();
  x.segment<4>(3) = Eigen::Vector4d(0, 0, r, r);
  x[10] = 1.0;
  Quad3dParams sym = Quad3dParams::quad3d_omplapp();  // J = I: no gyroscopic change of w
  n = Quad3d(sym).step(x, Control(1, 0, 0, 0), dt);
  const double a = std::sin(0.005), b = std::cos(0.005);
  CHECK(n[3] == doctest::Approx(r * a).epsilon(1e-13));
  CHECK(n[4] == doctest::Approx(r * a).epsilon(1e-13));
  CHECK(n[5] == doctest::Approx(r * b).epsilon(1e-13));
  CHECK(n[6] == doctest::Approx(r * b).epsilon(1e-13));
}

TEST_CASE("quad3d_omplapp by hand: thrust in m g, torques of 20 N m, Euler's equation") {
  const Quad3d s(Quad3dParams::quad3d_omplapp());
  const double dt = 0.01;
  CHECK((s.step(level_at_rest(), s.hover_control(), dt) - level_at_rest()).cwiseAbs().maxCoeff() <
        1e-15);
  // Half the weight in thrust and 0.1 x 20 N m of roll torque on J = 1 kg m^2.
  State n = s.step(level_at_rest(), Control(0.5, 0.1, 0, -0.05), dt);
  CHECK(n[9] == doctest::Approx(-0.04905).epsilon(1e-12));
  CHECK(n[10] == doctest::Approx(0.02).epsilon(1e-12));
  CHECK(n[12] == doctest::Approx(-0.01).epsilon(1e-12));
  // J = diag(1, 2, 3), w = (1, 1, 0), no torque: J wdot = (J w) x w = (1, 2, 0) x (1, 1, 0) =
  // (0, 0, -1), so wz' = -dt / 3 (the torque-free Euler equation (Jx - Jy) wx wy / Jz).
  Quad3dParams p = Quad3dParams::quad3d_omplapp();
  p.inertia = {1.0, 2.0, 3.0};
  State x = level_at_rest();
  x[10] = 1.0;
  x[11] = 1.0;
  n = Quad3d(p).step(x, Control(1, 0, 0, 0), dt);
  CHECK(n[10] == 1.0);
  CHECK(n[11] == 1.0);
  CHECK(n[12] == doctest::Approx(-0.01 / 3.0).epsilon(1e-12));
}

TEST_CASE("Dynobench's quad3d distance by hand") {
  const Quad3dDistance d;  // weights 1, 0.5, 0.1, 0.05 (models/quad3d_*.yaml)
  State a = level_at_rest(0.0), b = level_at_rest(0.0);
  b.head<3>() = Eigen::Vector3d(3, 4, 0);
  b.segment<4>(3) = Eigen::Vector4d(0, 0, std::sqrt(0.5), std::sqrt(0.5));  // yaw 90 degrees
  b[9] = 2.0;
  b[10] = 1.0;
  // 5 m + 0.5 acos(cos 45 degrees) + 0.1 * 2 m/s + 0.05 * 1 rad/s.
  CHECK(d.distance(a, b) == doctest::Approx(5.0 + 0.5 * std::numbers::pi / 4 + 0.2 + 0.05));
  CHECK(d.distance(a, b) == doctest::Approx(d.distance(b, a)));
  // q and -q are one attitude; half-angles below acos(1 - 1e-5) ~ 0.00447 count as none.
  State c = a;
  c.segment<4>(3) = -a.segment<4>(3);
  CHECK(d.distance(a, c) == 0.0);
  c.segment<4>(3) = Eigen::Vector4d(0, 0, std::sin(0.004), std::cos(0.004));
  CHECK(d.distance(a, c) == 0.0);
  c.segment<4>(3) = Eigen::Vector4d(0, 0, std::sin(0.005), std::cos(0.005));
  CHECK(d.distance(a, c) == doctest::Approx(0.5 * 0.005).epsilon(1e-9));
  CHECK_THROWS_AS(Quad3dDistance({1, -1, 0, 0}), std::invalid_argument);
}

TEST_CASE("Quad3d: configurations, bounds, and the System laws") {
  for (const Quad3dParams& p : {Quad3dParams::quad3d_v0(), Quad3dParams::quad3d_omplapp()}) {
    const Quad3d s(p);
    CAPTURE(p.name);
    const ConformanceReport report = check_system(s, {.trials = 200});
    CHECK_MESSAGE(report.ok(), report.str());
    // from_config: level, at rest, with the yaw; to_config reads it back.
    const State x = s.from_config(Eigen::Vector4d(1, 2, 3, 2.5));
    CHECK(x.segment<3>(7).isZero());
    CHECK(x.segment<3>(10).isZero());
    CHECK(x[3] == 0.0);
    CHECK(x[4] == 0.0);
    CHECK(s.to_config(x)[3] == doctest::Approx(2.5));
    CHECK(s.rotate(x.segment<4>(3), Eigen::Vector3d(0, 0, 1)).isApprox(Eigen::Vector3d(0, 0, 1)));
    // The body x axis, rotated into the world, points along the yaw.
    const Eigen::Vector3d heading = s.rotate(x.segment<4>(3), Eigen::Vector3d(1, 0, 0));
    CHECK(heading.isApprox(Eigen::Vector3d(std::cos(2.5), std::sin(2.5), 0)));
    // Velocity bounds are per component, as Dynobench's x_lb/x_ub; they constrain, never clamp.
    State y = x;
    y[7] = p.max_vel;
    y[12] = -p.max_angular_vel;
    CHECK(s.state_in_bounds(y));
    y[8] = p.max_vel + 1e-6;
    CHECK_FALSE(s.state_in_bounds(y));
    y = x;
    y.segment<4>(3) *= 1.001;  // Dynobench's distance refuses a quaternion this long
    CHECK_FALSE(s.state_in_bounds(y));
    y = s.from_config(Eigen::Vector4d(0, 0, 0, 0));
    for (int k = 0; k < 400; ++k) y = s.step(y, Control::Zero(), s.time_step());
    CHECK(y[9] == doctest::Approx(-400 * 0.0981));  // falls past -max_vel: not clamped
    CHECK_FALSE(s.state_in_bounds(y));
    // Control bounds.
    CHECK(s.control_in_bounds(s.hover_control()));
    CHECK_FALSE(s.control_in_bounds(s.control_upper() + Control::Constant(1e-6)));
    CHECK_FALSE(s.control_in_bounds(Control(std::nan(""), 0, 0, 0)));
    CHECK(s.clamp_control(Control::Constant(100)) == s.control_upper());
    // One sphere at the position.
    const auto shapes = s.collision_shapes(x);
    CHECK(shapes[0].center == Eigen::Vector3d(1, 2, 3));
    CHECK(shapes[0].radius == 0.25);
    CHECK(s.describe() !=
          Quad3d(p.name == "quad3d_v0" ? Quad3dParams::quad3d_omplapp() : Quad3dParams::quad3d_v0())
              .describe());
  }
  const Quad3d v0;
  CHECK(v0.control_lower() == Control::Zero());
  CHECK(v0.control_upper() == Control::Constant(1.3));
  CHECK(v0.max_speed() == doctest::Approx(4 * std::sqrt(3.0)));
  CHECK(v0.max_accel() == doctest::Approx(2.3 * 9.81));
  const Quad3d om(Quad3dParams::quad3d_omplapp());
  CHECK(om.control_lower() == Control(0, -2, -2, -2));
  CHECK(om.control_upper() == Control(1.5, 2, 2, 2));
  CHECK(om.max_accel() == doctest::Approx(2.5 * 9.81));
}

// ---------------------------------------------------------------------------------------------
// The 3-D box world

namespace {

/// Points of the closed ball: a grid of spacing `h` over its bounding cube kept inside the ball,
/// and points on its surface (a Fibonacci sphere).
std::vector<Eigen::Vector3d> ball_points(const Sphere& s, double h, int surface) {
  std::vector<Eigen::Vector3d> pts;
  const int n = static_cast<int>(std::ceil(2 * s.radius / h));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k) {
        const Eigen::Vector3d d =
            Eigen::Vector3d(i, j, k) * (2 * s.radius / n) - Eigen::Vector3d::Constant(s.radius);
        if (d.norm() <= s.radius) pts.push_back(s.center + d);
      }
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < surface; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / surface, rho = std::sqrt(1.0 - z * z);
    pts.push_back(s.center + s.radius * Eigen::Vector3d(rho * std::cos(golden * i),
                                                        rho * std::sin(golden * i), z));
  }
  return pts;
}
bool inside(const Eigen::Vector3d& p, const Box3& b) {
  return (p.array() >= b.lo().array()).all() && (p.array() <= b.hi().array()).all();
}

}  // namespace

TEST_CASE("sphere against boxes: the exact test agrees with sampled points of the sphere") {
  Rng rng(20240220);
  const double h = 0.02;  // grid spacing of the oracle, relative to radii of 0.1 to 0.5
  int collisions = 0, free_cases = 0, grazing = 0;
  for (int trial = 0; trial < 400; ++trial) {
    CAPTURE(trial);
    std::vector<Box3> boxes;
    const int n = 1 + static_cast<int>(rng.uniform(0, 4));
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d centre = uniform3(rng, -1, 1);
      boxes.push_back({centre, uniform3(rng, 0.05, 1)});
    }
    const BoxWorld3d world(Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2), boxes);
    Sphere s{uniform3(rng, -1.5, 1.5), rng.uniform(0.1, 0.5)};
    // Half the cases are near-misses and near-hits: the centre placed a hair's width from the
    // first box's surface plus the radius, in a random direction.
    if (trial % 2 == 0) {
      const Box3& b = boxes.front();
      Eigen::Vector3d dir = uniform3(rng, -1, 1);
      dir.normalize();
      const Eigen::Vector3d on_surface = (b.center + 10 * dir).cwiseMax(b.lo()).cwiseMin(b.hi());
      s.center = on_surface + dir * (s.radius + rng.uniform(-0.05, 0.05));
    }
    bool sampled = false;
    for (const Eigen::Vector3d& p : ball_points(s, h, 2000))
      for (const Box3& b : boxes) sampled = sampled || inside(p, b);
    const bool exact = world.collides(s);
    // A sampled point inside a box is a collision; no collision leaves every point outside.
    if (sampled) CHECK(exact);
    // The oracle can miss only a graze shallower than its resolution.
    if (exact && !sampled) {
      CHECK(world.clearance(s) > -h);
      ++grazing;
    }
    CHECK(exact == (world.clearance(s) <= 0.0));
    CHECK(exact == world.first_collision(s).has_value());
    (exact ? collisions : free_cases) += 1;
    for (std::size_t k = 0; k < boxes.size(); ++k)
      CHECK(overlaps(s, boxes[k]) == (distance_to_box(s.center, boxes[k]) <= s.radius));
  }
  MESSAGE(collisions << " colliding, " << free_cases << " free, " << grazing
                     << " grazes below the oracle's resolution");
  CHECK(collisions > 100);
  CHECK(free_cases > 100);
}

TEST_CASE("3-D world: touching is a collision, bounds bound the centre (Dynobench's rule)") {
  const Box3 box{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 2, 2)};
  CHECK(overlaps(Sphere{Eigen::Vector3d(1.5, 0, 0), 0.5}, box));  // touches the face x = 1
  CHECK_FALSE(overlaps(Sphere{Eigen::Vector3d(1.5, 0, 0), 0.4999}, box));
  CHECK(overlaps(Sphere{Eigen::Vector3d(1.3, 1.4, 0), 0.5}, box));  // edge: 0.3^2 + 0.4^2 = 0.25
  CHECK_FALSE(overlaps(Sphere{Eigen::Vector3d(1.3, 1.4, 1.1), 0.5}, box));  // corner: 0.26
  CHECK(overlaps(Sphere{Eigen::Vector3d(0.1, 0.2, 0.3), 0.01}, box));       // centre inside
  CHECK(distance_to_box(Eigen::Vector3d(2, 3, 1), box) == doctest::Approx(std::sqrt(5.0)));

  const BoxWorld3d world(Eigen::Vector3d(-1, -1, 0.8), Eigen::Vector3d(1, 1, 3), {});
  const Quad3d s;
  const BoxWorld3dValidity<Quad3d> centre(world, s);
  const BoxWorld3dValidity<Quad3d> whole(world, s, BoundsRule::whole_shape);
  // quadrotor_v0/empty_0_easy's start: z = 1 with a 0.25 m sphere over a floor at 0.8.
  State x = s.from_config(Eigen::Vector4d(0, 0, 1, 0));
  CHECK(centre.is_valid(x));
  CHECK_FALSE(whole.is_valid(x));
  x[2] = 0.8;  // on the floor: inside (closed bounds)
  CHECK(centre.is_valid(x));
  x[2] = 0.79;
  CHECK_FALSE(centre.is_valid(x));
  x[2] = 2.0;
  CHECK(whole.is_valid(x));
  x[7] = std::nan("");
  CHECK_FALSE(centre.is_valid(x));
  CHECK_THROWS_AS(BoxWorld3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 0), {}),
                  std::invalid_argument);
  CHECK_THROWS_AS(BoxWorld3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1),
                             {Box3{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, -1, 1)}}),
                  std::invalid_argument);
  CHECK_FALSE(BoxWorld3d{}.contains(Eigen::Vector3d(0, 0, 0)));
  CHECK_THROWS_AS(BoxWorld3dValidity<Quad3d>(std::shared_ptr<const BoxWorld3d>{}, s),
                  std::invalid_argument);
}

TEST_CASE("3-D world: a motion between two free states is checked along the way") {
  // A 0.1 m thin wall at y = 3, as in quadrotor_v0/window; the quadrotor jumps across it.
  const BoxWorld3d world(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(6, 6, 6),
                         {Box3{Eigen::Vector3d(3, 3, 3), Eigen::Vector3d(6, 0.1, 6)}});
  const Quad3d s;
  const BoxWorld3dValidity<Quad3d> v(world, s);
  const State a = s.from_config(Eigen::Vector4d(3, 2.5, 3, 0));
  const State b = s.from_config(Eigen::Vector4d(3, 3.5, 3, 0));
  REQUIRE(v.is_valid(a));
  REQUIRE(v.is_valid(b));
  CHECK_FALSE(v.is_valid_motion(a, b));
  CHECK(v.is_valid_motion(a, s.from_config(Eigen::Vector4d(4, 2.5, 3, 0))));  // along the wall
  CHECK(v.is_valid_motion(a, a));
  // Conservative on random short motions: true only when every densely sampled sphere between
  // the two states is free.
  Rng rng(7);
  const BoxWorld3d cluttered(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(4, 4, 4),
                             {Box3{Eigen::Vector3d(3, 3, 3), Eigen::Vector3d(1, 1, 1)},
                              Box3{Eigen::Vector3d(1, 3, 1), Eigen::Vector3d(0.5, 0.2, 2)},
                              Box3{Eigen::Vector3d(2, 2, 2), Eigen::Vector3d(0.02, 4, 4)}});
  const BoxWorld3dValidity<Quad3d> cv(cluttered, s);
  int accepted = 0, refused = 0, blocked = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Vector3d p = uniform3(rng, 0, 4);
    const State from = s.from_config(Eigen::Vector4d(p.x(), p.y(), p.z(), 0));
    State to = from;
    to.head<3>() += uniform3(rng, -0.6, 0.6);
    if (!cv.is_valid(from) || !cv.is_valid(to)) continue;
    bool all_free = true;
    for (int i = 0; i <= 1000; ++i) {
      State mid = from;
      mid.head<3>() += (to.head<3>() - from.head<3>()) * (i / 1000.0);
      all_free = all_free && cv.is_valid(mid);
    }
    if (!all_free) ++blocked;
    if (cv.is_valid_motion(from, to)) {
      CHECK(all_free);
      ++accepted;
    } else {
      ++refused;
    }
  }
  MESSAGE(accepted << " motions accepted, " << refused << " refused, " << blocked
                   << " of them through an obstacle");
  CHECK(accepted > 100);
  CHECK(blocked > 5);
}
