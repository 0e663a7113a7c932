// Dynobench's first-order planar vehicles as they are: the model files of unicycle1_v0, v1, v2
// and car1_v0, their problems with reference solutions replayed through our systems, hand-
// computed steps, the collision shapes, and the pose-reaching controller's measured reach.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "rogue/controllers/first_order_pose.hpp"
#include "rogue/environment/empty_world.hpp"
#include "rogue/environment/planar_world.hpp"
#include "rogue/io/dynobench_firstorder_models.hpp"
#include "rogue/io/dynobench_trajectory.hpp"
#include "rogue/io/scenario.hpp"
#include "rogue/propagation/propagator.hpp"
#include "rogue/systems/dynobench/car1.hpp"
#include "rogue/systems/dynobench/unicycle1.hpp"

using namespace rogue;

namespace {

const std::string dyno_dir = std::string(ROGUE_SCENARIO_DIR) + "/dynobench";
const std::string fixture_dir = std::string(ROGUE_TEST_DATA_DIR) + "/dynobench";

std::string model_path(const std::string& model) {
  return dyno_dir + "/models/" + model + ".yaml";
}
Scenario problem_file(const std::string& robot, const std::string& problem) {
  return load_scenario(dyno_dir + "/" + robot + "/" + problem + ".yaml");
}
DynobenchTrajectory reference(const std::string& robot, const std::string& problem) {
  return load_dynobench_trajectory(fixture_dir + "/" + robot + "/" + problem +
                                   "/idbastar_v0_solution_v0.yaml");
}

/// Largest componentwise difference, the angle components the shorter way round.
template <class V>
double max_difference(const V& a, const V& b) {
  double worst = std::max(std::abs(a[0] - b[0]), std::abs(a[1] - b[1]));
  for (int i = 2; i < a.size(); ++i)
    worst = std::max(worst, std::abs(angle_difference(a[i], b[i])));
  return worst;
}

/// How far v lies outside [lo, hi] (0 inside), over all entries.
template <class V>
double bound_violation(const V& v, const V& lo, const V& hi) {
  double worst = 0.0;
  for (int i = 0; i < v.size(); ++i) worst = std::max({worst, v[i] - hi[i], lo[i] - v[i]});
  return worst;
}

/// What replaying one reference solution measured.
struct Replay {
  double per_step = 0.0;      ///< max |step(x_k, u_k) - x_{k+1}|, componentwise
  double open_loop = 0.0;     ///< max |x_k - replayed x_k| from x_0, componentwise
  double max_jump = 0.0;      ///< Dynobench's max_jump: per-step error in its distance
  double control_out = 0.0;   ///< largest violation of our control bounds
  double position_out = 0.0;  ///< largest violation of the world rectangle by (x, y)
  double start_distance = 0.0, goal_distance = 0.0;  ///< in Dynobench's distance
  int collisions = 0;  ///< states where one of our placed shapes overlaps an obstacle
};

template <class S, class D>
Replay replay(const S& s, const D& distance, const Scenario& sc, const DynobenchTrajectory& t) {
  using State = typename S::State;
  using Control = typename S::Control;
  REQUIRE(t.states.size() == t.actions.size() + 1);
  Replay r;
  const double dt = s.time_step();
  State open = State(t.states[0]);
  for (std::size_t k = 0; k < t.actions.size(); ++k) {
    const State x(t.states[k]), next(t.states[k + 1]);
    const Control u(t.actions[k]);
    const State stepped = s.step(x, u, dt);
    r.per_step = std::max(r.per_step, max_difference(stepped, next));
    r.max_jump = std::max(r.max_jump, distance.distance(stepped, next));
    open = s.step(open, u, dt);
    r.open_loop = std::max(r.open_loop, max_difference(open, next));
    r.control_out =
        std::max(r.control_out, bound_violation(u, s.control_lower(), s.control_upper()));
  }
  for (const auto& row : t.states) {
    const State x(row);
    r.position_out = std::max(r.position_out, bound_violation(Eigen::Vector2d(x[0], x[1]),
                                                              Eigen::Vector2d(sc.world.min()),
                                                              Eigen::Vector2d(sc.world.max())));
    bool hit = false;
    for (const PlacedShape& shape : s.collision_shapes(x))
      hit = hit || sc.world.first_collision(shape.footprint, shape.pose).has_value();
    r.collisions += hit ? 1 : 0;
  }
  r.start_distance = distance.distance(State(t.states.front()), start_state(sc, 0, s));
  r.goal_distance = distance.distance(State(t.states.back()), goal_state(sc, 0, s));
  return r;
}

std::string summary(const char* name, const Replay& r) {
  char b[320];
  std::snprintf(b, sizeof b,
                "%s: per-step %.3g, open-loop %.3g, max_jump %.3g, controls out %.3g, position out "
                "%.3g, start %.3g, goal %.3g, collisions %d",
                name, r.per_step, r.open_loop, r.max_jump, r.control_out, r.position_out,
                r.start_distance, r.goal_distance, r.collisions);
  return b;
}

/// Every reference solution's replay must hold what Dynobench's checker demands, and more: the
/// per-step error is the files' rounding (6 significant digits), not a model difference.
void check_replay(const std::string& name, const Replay& r, double open_loop_bound) {
  CHECK_MESSAGE(r.per_step < 1e-5, summary(name.c_str(), r));
  CHECK_MESSAGE(r.open_loop < open_loop_bound, summary(name.c_str(), r));
  CHECK(r.max_jump < 0.01);  // Dynobench's max_jump tolerance (far below it: see per_step)
  CHECK(r.control_out < 0.01);
  CHECK(r.position_out < 0.01);
  CHECK(r.start_distance == 0.0);  // the first state is the problem's start
  CHECK(r.goal_distance < 0.03);
  CHECK(r.collisions == 0);
}

/// The unicycle1 model file text, with the line for `key` replaced (removed when `line` is
/// empty).
std::string unicycle1_text_with(const std::string& key, const std::string& line) {
  const std::vector<std::pair<std::string, std::string>> lines = {
      {"dynamics", "dynamics: \"unicycle1\""},
      {"max_vel", "max_vel: 0.5"},
      {"min_vel", "min_vel: 0.25"},
      {"max_angular_vel", "max_angular_vel: 0.5"},
      {"min_angular_vel", "min_angular_vel: -0.25"},
      {"size", "size: [.5, .25]"},
      {"distance_weights", "distance_weights: [1, .5]"},
      {"shape", "shape: \"box\""},
      {"dt", "dt: .1"}};
  std::string text;
  for (const auto& [k, l] : lines) text += (k == key ? line : l) + "\n";
  return text;
}

std::string car1_text_with(const std::string& key, const std::string& line) {
  const std::vector<std::pair<std::string, std::string>> lines = {
      {"distance_weights", "distance_weights: [1, 0.5, 0.5]"},
      {"num_trailers", "num_trailers: 1"},
      {"dt", "dt: 0.1"},
      {"l", "l: 0.25"},
      {"max_vel", "max_vel: 0.5"},
      {"min_vel", "min_vel: -0.1"},
      {"max_steering_abs", "max_steering_abs: 1.047198 # PI / 3"},
      {"shape", "shape: box"},
      {"shape_trailer", "shape_trailer: box"},
      {"size", "size: [.5, .25]"},
      {"size_trailer", "size_trailer: [.3, .25]"},
      {"hitch_lengths", "hitch_lengths: [.5]"},
      {"max_angular_vel", "max_angular_vel: 10"},
      {"dynamics", "dynamics: car_with_trailers"}};
  std::string text;
  for (const auto& [k, l] : lines) text += (k == key ? line : l) + "\n";
  return text;
}

template <class Parse>
void refused(Parse parse, const std::string& text, const std::string& expect) {
  try {
    (void)parse(text, "m.yaml");
    FAIL("accepted a model that should fail with: " << expect);
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    CHECK_MESSAGE(what.find("m.yaml: ") == 0, what);
    CHECK_MESSAGE(what.find(expect) != std::string::npos, what);
  }
}

}  // namespace

TEST_CASE("dynobench unicycle1: the shipped model files parse to the presets") {
  const std::pair<const char*, Unicycle1Params> models[] = {
      {"unicycle1_v0", Unicycle1Params::v0()},
      {"unicycle1_v1", Unicycle1Params::v1()},
      {"unicycle1_v2", Unicycle1Params::v2()}};
  for (const auto& [name, preset] : models) {
    const std::string model_name = name;  // CAPTURE's lambda cannot capture a structured binding
    CAPTURE(model_name);
    const Unicycle1Params p = load_unicycle1_model(model_path(name));
    CHECK(p.name == name);
    CHECK(p.name == preset.name);
    CHECK(p.min_vel == preset.min_vel);
    CHECK(p.max_vel == preset.max_vel);
    CHECK(p.min_angular_vel == preset.min_angular_vel);
    CHECK(p.max_angular_vel == preset.max_angular_vel);
    CHECK(p.body_length == preset.body_length);
    CHECK(p.body_width == preset.body_width);
    CHECK(p.time_step == preset.time_step);
    CHECK(p.distance_weights == preset.distance_weights);
    CHECK(Unicycle1(p).describe() == Unicycle1(preset).describe());
    CHECK(Unicycle1(p).name() == name);
  }
  // The values themselves, as the files say them (not only preset == file).
  const Unicycle1Params v2 = Unicycle1Params::v2();
  CHECK(v2.min_vel == 0.25);
  CHECK(v2.max_vel == 0.5);
  CHECK(v2.min_angular_vel == -0.25);
  CHECK(v2.max_angular_vel == 0.5);
  CHECK(Unicycle1Params::v1().min_angular_vel == -0.5);
  CHECK(Unicycle1Params::v0().min_vel == -0.5);
  CHECK(v2.body_length == 0.5);
  CHECK(v2.body_width == 0.25);
  CHECK(v2.distance_weights == std::array<double, 2>{1.0, 0.5});
}

TEST_CASE("dynobench car1: the shipped model file parses to the preset") {
  const CarWithTrailerParams p = load_car1_model(model_path("car1_v0"));
  const CarWithTrailerParams d = CarWithTrailerParams::car1_v0();
  CHECK(p.name == "car1_v0");
  CHECK(p.wheelbase == 0.25);
  CHECK(p.hitch_length == 0.5);
  CHECK(p.min_vel == -0.1);
  CHECK(p.max_vel == 0.5);
  CHECK(p.max_steering == 1.047198);
  CHECK(p.max_angular_vel == 10.0);
  CHECK(p.max_hitch_angle == std::numbers::pi / 4);  // not in the file: Dynobench's default
  CHECK(p.car_length == 0.5);
  CHECK(p.car_width == 0.25);
  CHECK(p.trailer_length == 0.3);
  CHECK(p.trailer_width == 0.25);
  CHECK(p.time_step == 0.1);
  CHECK(p.distance_weights == std::array<double, 3>{1.0, 0.5, 0.5});
  CHECK(CarWithTrailer(p).describe() == CarWithTrailer(d).describe());
  CHECK(d.distance_weights == p.distance_weights);
  // The optional hitch limit Dynobench also reads.
  const auto with_limit = parse_car1_model(car1_text_with("dt", "dt: 0.1\ndiff_max_abs: 0.5"), "m");
  CHECK(with_limit.max_hitch_angle == 0.5);
}

TEST_CASE("dynobench unicycle1 and car1 model files: errors name the file and the key") {
  auto uni = [](const std::string& text, const std::string& label) {
    return parse_unicycle1_model(text, label);
  };
  refused(uni, unicycle1_text_with("dt", ""), "dt: expected a number > 0, got nothing");
  refused(uni, unicycle1_text_with("max_vel", "max_vell: 0.5"),
          "max_vel: expected a number > 0, got nothing (the key is missing)");
  refused(uni, unicycle1_text_with("min_vel", "min_vel: 0.6"),
          "min_vel: expected a number < max_vel = 0.5, got 0.6");
  refused(uni, unicycle1_text_with("min_angular_vel", "min_angular_vel: .nan"),
          "min_angular_vel: expected a finite number, got .nan");
  refused(uni, unicycle1_text_with("dynamics", "dynamics: unicycle2"),
          "dynamics: expected \"unicycle1\"");
  refused(uni, unicycle1_text_with("shape", "shape: sphere"), "shape: expected \"box\"");
  refused(uni, unicycle1_text_with("size", "size: [0.5]"),
          "size: expected a list of 2 numbers (length, width), got a list of 1");
  refused(uni, unicycle1_text_with("size", "size: [0.5, -1]"),
          "size[1]: expected a number > 0, got -1");
  refused(uni, unicycle1_text_with("distance_weights", "distance_weights: [1, -0.5]"),
          "distance_weights[1]: expected a number > 0, got -0.5");
  refused(uni, unicycle1_text_with("max_vel", "max_vel: fast"),
          "max_vel: expected a number > 0, got 'fast'");
  refused(uni, "[1, 2]", "expected a YAML map of model parameters");

  auto car = [](const std::string& text, const std::string& label) {
    return parse_car1_model(text, label);
  };
  refused(car, car1_text_with("l", ""), "l: expected a number > 0, got nothing");
  refused(car, car1_text_with("hitch_lengths", "hitch_lengths: [.5, .5]"),
          "hitch_lengths: expected a list of 1 number (num_trailers: 1), got a list of 2");
  refused(car, car1_text_with("num_trailers", "num_trailers: 2"),
          "num_trailers: expected 1 (Dynobench implements one trailer), got 2");
  refused(car, car1_text_with("max_steering_abs", "max_steering_abs: 2"),
          "max_steering_abs: expected a number in (0, 1.5707963267948966), got 2");
  refused(car, car1_text_with("size_trailer", "size_trailer: [.3, 0]"),
          "size_trailer[1]: expected a number > 0, got 0");
  refused(car, car1_text_with("shape_trailer", "shape_trailer: sphere"),
          "shape_trailer: expected \"box\"");
  refused(car, car1_text_with("dynamics", "dynamics: car2"),
          "dynamics: expected \"car_with_trailers\"");
  refused(car, car1_text_with("distance_weights", "distance_weights: [1, 0.5]"),
          "distance_weights: expected a list of 3 numbers");
  refused(car, car1_text_with("min_vel", "min_vel: 0.5"),
          "min_vel: expected a number < max_vel = 0.5, got 0.5");
  refused(car, car1_text_with("dt", "dt: 0.1\ndiff_max_abs: 4"),
          "diff_max_abs: expected a number in (0, 3.141592653589793], got 4");
  CHECK_THROWS_WITH_AS(load_car1_model(dyno_dir + "/models/no_such_model.yaml"),
                       doctest::Contains("no_such_model.yaml"), ScenarioError);
}

TEST_CASE("dynobench unicycle1 reference solutions replay through our step") {
  // Measured (max over each solution; errors componentwise in m and rad; max_jump and the goal
  // distance in Dynobench's distance):
  //   problem                      per-step  open-loop  max_jump  goal distance
  //   unicycle1_v0/bugtrap_0       9.5e-6    5.3e-6     1.3e-5    3.5e-5
  //   unicycle1_v0/kink_0          8.7e-6    5.1e-6     1.1e-5    1.0e-4
  //   unicycle1_v0/parallelpark_0  6.6e-6    5.0e-6     6.6e-6    9.6e-4
  //   unicycle1_v1/kink_0          9.6e-6    5.0e-6     1.1e-5    7.6e-5
  //   unicycle1_v2/wall_0          9.7e-6    5.2e-6     1.1e-5    1.2e-5
  // Controls: none outside our bounds (v1 and v2 sit on their minimum speed 0.25 for long
  // stretches). The files print 6 significant digits, so x_k and x_{k+1} are each rounded by up
  // to 5e-6 for coordinates between 1 and 10: the per-step error is that rounding, not a model
  // difference (a wrong sign, a missing wrap or a swapped control would be 1e-2 or more).
  const std::pair<const char*, const char*> problems[] = {{"unicycle1_v0", "bugtrap_0"},
                                                          {"unicycle1_v0", "kink_0"},
                                                          {"unicycle1_v0", "parallelpark_0"},
                                                          {"unicycle1_v1", "kink_0"},
                                                          {"unicycle1_v2", "wall_0"}};
  for (const auto& [robot, problem] : problems) {
    const std::string name = std::string(robot) + "/" + problem;
    CAPTURE(name);
    const Unicycle1 s(load_unicycle1_model(model_path(robot)));
    const Scenario sc = problem_file(robot, problem);
    CHECK(sc.robot_type == robot);
    const Replay r = replay(s, s.dynobench_distance(), sc, reference(robot, problem));
    check_replay(name, r, 1e-5);
  }
}

TEST_CASE("dynobench car1 reference solutions replay through our step") {
  // Measured (componentwise, m and rad; max_jump and the goal distance in Dynobench's
  // distance; the hitch angle |wrap(theta0 - theta1)|, limit pi/4 = 0.785):
  //   problem                  per-step  open-loop  max_jump  goal     max hitch angle
  //   car1_v0/bugtrap_0        9.6e-6    6.4e-6     1.5e-5    7.8e-5   0.536
  //   car1_v0/kink_0           9.7e-6    2.1e-5     1.3e-5    7.4e-4   0.790 (32 states past)
  //   car1_v0/parallelpark_0   7.8e-6    6.3e-6     8.2e-6    9.5e-3   0.816 (11 states past)
  // Controls: the steering reaches 1.0472 in kink_0 and parallelpark_0, 2e-6 past the file's
  // max_steering_abs 1.047198 (the solutions print pi/3 to 6 digits): within Dynobench's 0.01.
  // Per step the error is the files' 6-digit rounding, as for the unicycles. Open loop, kink_0
  // drifts to 2.1e-5: its long tight turns (tan(phi) / l up to 6.9 per metre) turn the actions'
  // own rounding (5e-7 in phi) into heading, and heading into position, over 143 steps; Dynobench
  // checks per step (max_jump < 0.01 in its distance), which holds with three orders of magnitude
  // to spare. So the open-loop bound is 5e-5 for the car.
  const CarWithTrailer s(load_car1_model(model_path("car1_v0")));
  for (const char* problem : {"bugtrap_0", "kink_0", "parallelpark_0"}) {
    CAPTURE(problem);
    const Scenario sc = problem_file("car1_v0", problem);
    CHECK(sc.robot_type == "car1_v0");
    const DynobenchTrajectory t = reference("car1_v0", problem);
    const Replay r = replay(s, s.dynobench_distance(), sc, t);
    check_replay(std::string("car1_v0/") + problem, r, 5e-5);
    // The hitch limit (pi/4) is Dynobench's model's (check_state, the optimiser's constraint)
    // but not its checker's: its own solutions exceed it in kink_0 and parallelpark_0 (see
    // car1.hpp). Measured here so that the report stays true.
    double hitch = 0.0;
    int outside = 0;
    for (const auto& row : t.states) {
      const CarWithTrailer::State x(row);
      hitch = std::max(hitch, std::abs(CarWithTrailer::hitch_angle(x)));
      outside += s.state_in_bounds(x) ? 0 : 1;
    }
    CHECK_MESSAGE(hitch < 0.82, std::string(problem), ": max hitch angle ", hitch, ", ", outside,
                  " states past pi/4");
    if (std::string(problem) == "bugtrap_0") CHECK(outside == 0);
    // With the limit lifted to pi (Dynobench's checker's view) every state is in bounds.
    CarWithTrailerParams loose = s.params();
    loose.max_hitch_angle = std::numbers::pi;
    const CarWithTrailer unlimited(loose);
    for (const auto& row : t.states) CHECK(unlimited.state_in_bounds(CarWithTrailer::State(row)));
  }
}

TEST_CASE("dynobench unicycle1: one step by hand") {
  const Unicycle1 s(Unicycle1Params::v0());
  // Heading pi/2, v = 0.5, omega = 0.2 for 0.1 s: 5 cm up, 0.02 rad more.
  const Unicycle1::State n = s.step({1.0, 2.0, std::numbers::pi / 2}, {0.5, 0.2}, 0.1);
  CHECK(n[0] == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(n[1] == doctest::Approx(2.05).epsilon(1e-12));
  CHECK(n[2] == doctest::Approx(1.5907963267948966).epsilon(1e-12));
  // Heading 30 degrees, backwards at 0.4 m/s for 0.1 s: (-0.04 cos 30, -0.04 sin 30).
  const Unicycle1::State b = s.step({0.0, 0.0, std::numbers::pi / 6}, {-0.4, 0.0}, 0.1);
  CHECK(b[0] == doctest::Approx(-0.034641016151377546));
  CHECK(b[1] == doctest::Approx(-0.02));
  // Turning through pi wraps: 3.1 + 0.05 = 3.15 -> 3.15 - 2 pi.
  const Unicycle1::State w = s.step({0.0, 0.0, 3.1}, {0.0, 0.5}, 0.1);
  CHECK(w[2] == doctest::Approx(3.15 - 2 * std::numbers::pi));
  CHECK(w[0] == 0.0);
  // Zero duration is the identity; the config is the state.
  const Unicycle1::State x(0.3, -0.2, 1.0);
  CHECK(s.step(x, {0.5, 0.5}, 0.0) == x);
  CHECK(s.to_config(x) == x);
  CHECK(s.from_config({1, 2, 3 * std::numbers::pi})[2] == doctest::Approx(-std::numbers::pi));
  // Bounds: v2 turns right at half the rate and never stops.
  const Unicycle1 v2(Unicycle1Params::v2());
  CHECK(v2.control_in_bounds({0.25, -0.25}));
  CHECK_FALSE(v2.control_in_bounds({0.25, -0.3}));
  CHECK_FALSE(v2.control_in_bounds({0.2, 0.0}));
  CHECK(v2.clamp_control({0.0, -1.0}) == Unicycle1::Control(0.25, -0.25));
  CHECK(v2.max_speed() == 0.5);
  CHECK(v2.max_turn_rate() == 0.5);
  CHECK(v2.max_travel_from_rest(1.0) == doctest::Approx(0.5));
  Rng rng(3);
  for (int i = 0; i < 200; ++i) CHECK(v2.control_in_bounds(v2.sample_control(rng)));
  // Dynobench's distance: a sum, 1 m + 0.5 x 0.5 rad.
  CHECK(s.dynobench_distance().distance({0, 0, 3.0}, {1, 0, 3.0 + 0.5 - 2 * std::numbers::pi}) ==
        doctest::Approx(1.25));
  // The body: one 0.5 x 0.25 box at the pose.
  const auto shapes = s.collision_shapes(Unicycle1::State(1, 2, 0.3));
  CHECK(shapes[0].footprint.length() == 0.5);
  CHECK(shapes[0].footprint.width() == 0.25);
  CHECK(shapes[0].pose.x == 1.0);
  CHECK(shapes[0].pose.theta == 0.3);
  CHECK_THROWS_AS(Unicycle1([] {
                    Unicycle1Params p;
                    p.min_vel = 0.6;
                    return p;
                  }()),
                  std::invalid_argument);
}

TEST_CASE("dynobench car1: two steps by hand, the trailer uses the old car heading") {
  const CarWithTrailer s;
  // tan(phi) = 0.25: the car turns at v / l tan(phi) = 0.5 / 0.25 x 0.25 = 0.5 rad/s.
  const CarWithTrailer::Control u(0.5, std::atan(0.25));
  const CarWithTrailer::State a = s.step({0, 0, 0, 0}, u, 0.1);
  CHECK(a[0] == doctest::Approx(0.05));
  CHECK(a[1] == doctest::Approx(0.0));
  CHECK(a[2] == doctest::Approx(0.05));
  CHECK(a[3] == doctest::Approx(0.0));  // sin(0 - 0) = 0: the trailer has not turned yet
  const CarWithTrailer::State b = s.step(a, u, 0.1);
  CHECK(b[0] == doctest::Approx(0.05 + 0.05 * 0.9987502603949663));  // cos(0.05)
  CHECK(b[1] == doctest::Approx(0.05 * 0.04997916927067833));        // sin(0.05)
  CHECK(b[2] == doctest::Approx(0.1));
  // 0.1 x (0.5 / 0.5) sin(0.05 - 0): the car's heading before the step (0.05), not after (0.1).
  CHECK(b[3] == doctest::Approx(0.004997916927067833));
  // Config: the car's pose; from_config puts the trailer in line.
  CHECK(s.to_config(b) == Eigen::Vector3d(b[0], b[1], b[2]));
  CHECK(s.from_config({1, 2, 0.7}) == CarWithTrailer::State(1, 2, 0.7, 0.7));
  // The hitch limit, strictly as Dynobench's check_state.
  CHECK(s.state_in_bounds({0, 0, 0.78, 0}));
  CHECK_FALSE(s.state_in_bounds({0, 0, std::numbers::pi / 4, 0}));
  // The angle is wrapped: -3 - 3 = -6 rad is 0.28 rad the short way round.
  CHECK(s.state_in_bounds({0, 0, -3.0, 3.0}));
  CHECK_FALSE(s.state_in_bounds({0, 0, 3.0, -2.0}));  // 5 rad is -1.28 rad
  Rng rng(5);
  for (int i = 0; i < 200; ++i) CHECK(s.state_in_bounds(s.sample_state({0, 0, rng.angle()}, rng)));
  CHECK(s.control_in_bounds({-0.1, -1.047198}));
  CHECK_FALSE(s.control_in_bounds({-0.11, 0.0}));
  CHECK(s.max_speed() == 0.5);
  CHECK(s.max_turn_rate() == doctest::Approx(0.5 * std::tan(1.047198) / 0.25));
  // Dynobench's distance: 0.5 m + 0.5 x 0.2 + 0.5 x 0.4.
  CHECK(s.dynobench_distance().distance({0, 0, 0.1, 0.2}, {0.3, 0.4, -0.1, -0.2}) ==
        doctest::Approx(0.8));
  // The shapes: the car at its pose, the trailer d = 0.5 m behind along theta1.
  const auto shapes = s.collision_shapes(CarWithTrailer::State(1, 2, 0.0, std::numbers::pi / 2));
  CHECK(shapes[0].pose.x == 1.0);
  CHECK(shapes[0].pose.y == 2.0);
  CHECK(shapes[0].pose.theta == 0.0);
  CHECK(shapes[0].footprint.length() == 0.5);
  CHECK(shapes[0].footprint.width() == 0.25);
  CHECK(shapes[1].pose.x == doctest::Approx(1.0));
  CHECK(shapes[1].pose.y == doctest::Approx(1.5));
  CHECK(shapes[1].pose.theta == doctest::Approx(std::numbers::pi / 2));
  CHECK(shapes[1].footprint.length() == doctest::Approx(0.3));
  CHECK(shapes[1].footprint.width() == 0.25);
  CHECK(std::string(shapes[1].body) == "trailer");
}

TEST_CASE("dynobench car1: the trailer placement is what the reference solutions avoid") {
  // The parallel-parking solution squeezes between two boxes: with the trailer placed ahead of
  // the hitch instead of behind it, some of its states collide. (A check that the collision test
  // above can fail.)
  const CarWithTrailer s;
  const Scenario sc = problem_file("car1_v0", "parallelpark_0");
  const DynobenchTrajectory t = reference("car1_v0", "parallelpark_0");
  int wrong_hits = 0;
  for (const auto& row : t.states) {
    const CarWithTrailer::State x(row);
    const Pose2 ahead{x[0] + 0.5 * std::cos(x[3]), x[1] + 0.5 * std::sin(x[3]), x[3]};
    wrong_hits += sc.world.first_collision(Footprint::rectangle(0.3, 0.25), ahead) ? 1 : 0;
  }
  CHECK(wrong_hits > 0);
}

namespace {

struct ReachStats {
  double rate = 0.0;       ///< fraction of the 50 goals reached
  double mean_time = 0.0;  ///< mean duration of the reaching rollouts, s
  double mean_path = 0.0;  ///< mean planned path time at the start of those, s
  int invalid = 0;         ///< rollouts that left the state bounds (the car's hitch limit)
};

/// FirstOrderPoseReaching driving `s` from 50 seeded random poses to 50 random goal poses in a
/// 6 x 6 m empty world, within eps of the goal pose in se2_metric(1, 0.5), holding each control
/// for `period` (the controller told the same period and eps), in at most 60 s. `bent`: the
/// car's trailer starts at a random angle within its limit (sample_state), else in line. Every
/// control must be within bounds (the propagator throws otherwise).
template <class S>
ReachStats reach(const S& s, double period, double eps, bool bent) {
  const FirstOrderPoseReaching<S> c(s, {.control_period = period, .goal_radius = eps});
  StepPropagator<S, EmptyWorld> prop(s, EmptyWorld{});
  const RolloutParams rp{.control_period = period, .max_duration = 60.0, .goal_radius = eps};
  const auto metric = se2_metric(1.0, 0.5);
  Rng rng(20240220);
  ReachStats st;
  int reached = 0;
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d start(rng.uniform(0, 6), rng.uniform(0, 6), rng.angle());
    const Eigen::Vector3d goal(rng.uniform(0, 6), rng.uniform(0, 6), rng.angle());
    const auto x0 = bent ? s.sample_state(start, rng) : s.from_config(start);
    auto controller = c;
    const auto r = prop.rollout(x0, controller, goal, metric, rp);
    if (r.reached) {
      ++reached;
      st.mean_time += r.duration;
      st.mean_path += c.path_time(start, goal);
    }
    st.invalid += r.valid ? 0 : 1;
  }
  st.rate = reached / 50.0;
  if (reached > 0) {
    st.mean_time /= reached;
    st.mean_path /= reached;
  }
  return st;
}

}  // namespace

TEST_CASE("first-order pose reaching: 50 random starts and goals in an empty world") {
  struct Row {
    const char* model;
    bool bent;  // car: trailer starts at a random angle
    double period, eps, at_least;
  };
  // Measured: every row 100% but the car's 1 s holds into a 3 cm ball, 86% (the table is in
  // controllers/first_order_pose.hpp); at_least leaves room for harmless retuning, not for a
  // controller that orbits.
  std::vector<Row> rows;
  for (const char* model : {"unicycle1_v0", "unicycle1_v1", "unicycle1_v2", "car1_v0"})
    for (const double period : {1.0, 0.1})
      for (const double eps : {0.5, 0.1, 0.03}) {
        const bool hardest = std::string(model) == "car1_v0" && period == 1.0 && eps == 0.03;
        rows.push_back({model, false, period, eps, hardest ? 0.8 : 0.9});
      }
  for (const double period : {1.0, 0.1}) rows.push_back({"car1_v0", true, period, 0.1, 0.9});
  for (const Row& row : rows) {
    const std::string model = row.model;
    const ReachStats st = model == "car1_v0"
                              ? reach(CarWithTrailer(load_car1_model(model_path(model))),
                                      row.period, row.eps, row.bent)
                              : reach(Unicycle1(load_unicycle1_model(model_path(model))),
                                      row.period, row.eps, row.bent);
    char line[200];
    std::snprintf(line, sizeof line,
                  "%s%s period %.1f s eps %.2f: reached %.0f%%, mean %.1f s (planned path %.1f s), "
                  "%d invalid",
                  row.model, row.bent ? " (trailer bent)" : "", row.period, row.eps,
                  100.0 * st.rate, st.mean_time, st.mean_path, st.invalid);
    CHECK_MESSAGE(st.rate >= row.at_least, line);  // -s prints every line
    CHECK_MESSAGE(st.invalid == 0, line);
  }
}

TEST_CASE("first-order pose reaching: controls within bounds from random states") {
  // Random states (the car's trailer bent within its limit), goals far, near and on the start.
  Rng rng(17);
  auto check = [&](const auto& system, double period) {
    using S = std::decay_t<decltype(system)>;
    const FirstOrderPoseReaching<S> c(system, {.control_period = period});
    for (int i = 0; i < 300; ++i) {
      const Eigen::Vector3d q0(rng.uniform(0, 6), rng.uniform(0, 6), rng.angle());
      const auto x = system.sample_state(q0, rng);
      const double scale = i % 3 == 0 ? 6.0 : (i % 3 == 1 ? 0.2 : 0.0);
      const Eigen::Vector3d q(q0[0] + scale * rng.uniform(-1, 1),
                              q0[1] + scale * rng.uniform(-1, 1), i % 5 == 0 ? q0[2] : rng.angle());
      const auto u = c.control(x, q);
      REQUIRE_MESSAGE(system.control_in_bounds(u), system.name(), " control ", u.transpose(),
                      " from ", x.transpose(), " toward ", q.transpose());
    }
  };
  for (const double period : {1.0, 0.1}) {
    check(Unicycle1(Unicycle1Params::v0()), period);
    check(Unicycle1(Unicycle1Params::v1()), period);
    check(Unicycle1(Unicycle1Params::v2()), period);
    check(CarWithTrailer{}, period);
  }
  // v1 and v2 never stop; v0 reverses toward a goal right behind it; the car drives forward to
  // a goal 2 m behind (backing up would take 20 s, the loop forward 15 s: test_car1_reversing.cpp
  // has the goals it backs up to).
  const FirstOrderPoseReaching<Unicycle1> v0{Unicycle1(Unicycle1Params::v0())};
  CHECK(v0.control({0, 0, 0}, {-2, 0, 0})[0] < 0);
  const FirstOrderPoseReaching<Unicycle1> v2{Unicycle1(Unicycle1Params::v2())};
  CHECK(v2.control({0, 0, 0}, {-2, 0, 0})[0] >= 0.25);
  CHECK(v2.turn_radii().first == doctest::Approx(0.25 / (0.8 * 0.5)));
  CHECK(v2.turn_radii().second == doctest::Approx(0.25 / (0.8 * 0.25)));
  const FirstOrderPoseReaching<CarWithTrailer> car(CarWithTrailer{});
  CHECK(car.control({0, 0, 0, 0}, {-2, 0, 0})[0] > 0);
  // The car's planned radius: steady hitch angle 0.8 x pi/4, asin(d / R) = 0.2 pi.
  CHECK(car.turn_radii().first == doctest::Approx(0.5 / std::sin(0.2 * std::numbers::pi)));
  CHECK_THROWS_AS(FirstOrderPoseReaching<Unicycle1>(Unicycle1{}, {.control_period = 0.0}),
                  std::invalid_argument);
}

TEST_CASE("first-order pose reaching: Dubins paths with unequal turn radii") {
  // A straight goal ahead: the path is one straight piece at full speed.
  const detail::TurnModel m{.left_speed = 0.25,
                            .left_rate = 0.5,
                            .right_speed = 0.25,
                            .right_rate = 0.25,
                            .straight_speed = 0.5};
  const auto ahead = detail::dubins({0, 0, 0}, {2, 0, 0}, m);
  CHECK(ahead.duration == doctest::Approx(4.0));
  // A quarter turn left onto a circle of radius 0.5: a quarter of it at 0.5 rad/s, pi s.
  const auto left = detail::dubins({0, 0, 0}, {0.5, 0.5, std::numbers::pi / 2}, m);
  CHECK(left.duration == doctest::Approx(std::numbers::pi));
  CHECK(left.count == 1);
  // The same to the right: radius 1 m at 0.25 rad/s, 2 pi s.
  const auto right = detail::dubins({0, 0, 0}, {1.0, -1.0, -std::numbers::pi / 2}, m);
  CHECK(right.duration == doctest::Approx(2 * std::numbers::pi));
  CHECK(right.pieces[0].omega == doctest::Approx(-0.25));
  // Turning back to the start pose the long way is never chosen: a full left loop is 4 pi s.
  const auto loop = detail::dubins({0, 0, 0}, {0, 0, 0}, m);
  CHECK(loop.duration == doctest::Approx(0.0));
  // Every path's pieces, integrated exactly, end at the goal pose.
  Rng rng(9);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d a(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.angle());
    const Eigen::Vector3d b(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.angle());
    const auto p = detail::dubins(a, b, m);
    REQUIRE(std::isfinite(p.duration));
    Eigen::Vector3d x = a;
    for (int k = 0; k < p.count; ++k) {
      const auto& piece = p.pieces[static_cast<std::size_t>(k)];
      if (piece.omega == 0.0) {
        x[0] += piece.v * piece.duration * std::cos(x[2]);
        x[1] += piece.v * piece.duration * std::sin(x[2]);
      } else {
        const double r = piece.v / piece.omega, th = x[2] + piece.omega * piece.duration;
        x[0] += r * (std::sin(th) - std::sin(x[2]));
        x[1] -= r * (std::cos(th) - std::cos(x[2]));
        x[2] = th;
      }
    }
    CHECK_MESSAGE(std::hypot(x[0] - b[0], x[1] - b[1]) < 1e-9, a.transpose(), " -> ",
                  b.transpose());
    CHECK(std::abs(angle_difference(x[2], b[2])) < 1e-9);
  }
}
