// The MuJoCo adapter on a small model written here: a box robot pushed by two motors on a floor,
// next to a wall, a raised floor patch and a tilted ramp. Compiled where MuJoCo is installed.
#if ROGUE_HAS_MUJOCO

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include "rogue/environment/empty_world.hpp"
#include "rogue/mujoco/system.hpp"
#include "rogue/mujoco/validity.hpp"
#include "rogue/propagation/propagator.hpp"
#include "rogue/testing/conformance.hpp"

using namespace rogue;
using namespace rogue::mujoco;

namespace {

// The robot rests on the floor at z = 0.1 (box half height); the floor patch's top is at z = 0.3.
constexpr const char* kSlider = R"(
<mujoco>
  <option timestep="0.01"/>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.1" friction="0.2"/>
    <geom name="floor_patch" type="box" pos="-3 0 0.15" size="1 1 0.15" friction="0.2"/>
    <geom name="wall" type="box" pos="2 0 0.5" size="0.1 2 0.5"/>
    <body name="robot" pos="0 0 0.1">
      <freejoint name="root"/>
      <geom name="hull" type="box" size="0.2 0.1 0.1" mass="1" friction="0.2"/>
      <site name="centre"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="push" site="centre" gear="1 0 0 0 0 0" ctrllimited="true" ctrlrange="-10 10"/>
    <motor name="turn" site="centre" gear="0 0 0 0 0 1" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
</mujoco>)";

using Slider = MujocoSystem<13, 2>;
using SliderValidity = MujocoValidity<13>;

Model slider_model() {
  return Model::from_xml(kSlider, "slider.xml");
}
Slider slider(int frame_skip = 1) {
  return Slider(slider_model(), {.name = "slider", .frame_skip = frame_skip, .max_speed = 3.0});
}

}  // namespace

static_assert(rogue::System<Slider>);
static_assert(rogue::ValidityChecker<SliderValidity, Slider::State>);

TEST_CASE("mujoco: a model that does not fit is refused with a message naming what is wrong") {
  using Wrong12 = MujocoSystem<12, 2>;
  using Wrong3 = MujocoSystem<13, 3>;
  CHECK_THROWS_WITH_AS(Wrong12(slider_model(), {}),
                       doctest::Contains("nq + nv + na = 7 + 6 + 0 = 13 numbers, expected 12"),
                       ModelError);
  CHECK_THROWS_WITH_AS(Wrong3(slider_model(), {}), doctest::Contains("2 actuators, expected 3"),
                       ModelError);
  CHECK_THROWS_WITH_AS(Slider(slider_model(), {.robot = {.root_body = "car"}}),
                       doctest::Contains("no body named 'car'"), ModelError);
  CHECK_THROWS_WITH_AS(
      Model::from_xml("<mujoco><worldbody><geom type=\"box\"/></worldbody>", "broken.xml"),
      doctest::Contains("broken.xml: MuJoCo could not load"), ModelError);
  CHECK_THROWS_WITH_AS(Model::load("/nonexistent/scene.xml"),
                       doctest::Contains("/nonexistent/scene.xml: no such file"), ModelError);
  std::string unlimited = kSlider;
  unlimited.replace(unlimited.find("ctrllimited=\"true\" ctrlrange=\"-1 1\""), 35, "");
  CHECK_THROWS_WITH_AS(Slider(Model::from_xml(unlimited), {}),
                       doctest::Contains("actuator 'turn' needs a ctrlrange"), ModelError);
}

TEST_CASE("mujoco: geoms are classed as robot, ground and obstacle") {
  const Model m = slider_model();
  const RobotLayout layout(m, {});
  CHECK(layout.geom_class(m.id(mjOBJ_GEOM, "hull")) == RobotLayout::GeomClass::robot);
  CHECK(layout.geom_class(m.id(mjOBJ_GEOM, "floor")) == RobotLayout::GeomClass::ground);
  CHECK(layout.geom_class(m.id(mjOBJ_GEOM, "floor_patch")) == RobotLayout::GeomClass::ground);
  CHECK(layout.geom_class(m.id(mjOBJ_GEOM, "wall")) == RobotLayout::GeomClass::obstacle);
}

TEST_CASE("mujoco: state round trip through the configuration map, at rest on the ground") {
  const Slider s = slider();
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(0.5, -1.0, 0.3), Eigen::Vector3d(-1, 1, -3.0),
                                   Eigen::Vector3d(-3.0, 0.2, 2.0)}) {
    const Slider::State x = s.from_config(q);
    CHECK(s.config_metric().distance(s.to_config(x), q) < 1e-12);
    CHECK(x.tail<6>().isZero());  // at rest
    // Rests on the floor (z = 0.1) or on the raised patch (top at 0.3) under it.
    const double ground = q[0] < -2.0 ? 0.3 : 0.0;
    CHECK(x[2] == doctest::Approx(ground + 0.1).epsilon(1e-9));
    // Level: the quaternion is a pure yaw.
    CHECK(std::abs(x[4]) < 1e-12);
    CHECK(std::abs(x[5]) < 1e-12);
  }
  const ConformanceReport report = check_system(s, {.trials = 50});
  CHECK_MESSAGE(report.ok(), report.str());
}

TEST_CASE("mujoco: validity comes from contacts with obstacles, bounds and tilt") {
  const Slider s = slider();
  const SliderValidity v(slider_model(), {},
                         {.lower = {-5, -5, -1}, .upper = {5, 5, 5}, .max_tilt = 1.0});
  CHECK(v.is_valid(s.from_config({0, 0, 0})));                   // on the floor: allowed
  CHECK(v.is_valid(s.from_config({-3, 0, 0})));                  // on the floor patch: allowed
  CHECK(v.is_valid(s.from_config({1.65, 0, 0})));                // 5 cm from the wall
  const auto inside = v.violation(s.from_config({1.85, 0, 0}));  // hull overlaps the wall
  REQUIRE(inside.has_value());
  CHECK(inside->find("robot geom 'hull' touches obstacle 'wall'") != std::string::npos);
  CHECK(v.violation(s.from_config({6, 0, 0}))->find("outside [-5.000000, 5.000000]") !=
        std::string::npos);
  Slider::State flipped = s.from_config({0, 0, 0});
  flipped.segment<4>(3) << 0, 1, 0, 0;  // upside down
  flipped[2] = 0.1;
  CHECK(v.violation(flipped)->find("tilted") != std::string::npos);
  Slider::State nan = s.from_config({0, 0, 0});
  nan[8] = std::numeric_limits<double>::quiet_NaN();
  CHECK(!v.is_valid(nan));

  // The verdict agrees with the contacts mj_forward computes, on random poses around the wall.
  const Model m = slider_model();
  mjData* d = mj_makeData(m.get());
  Rng rng(3);
  int collisions = 0;
  for (int t = 0; t < 200; ++t) {
    const Eigen::Vector3d q(rng.uniform(1.3, 2.7), rng.uniform(-2.5, 2.5), rng.uniform(-3, 3));
    const Slider::State x = s.from_config(q);
    for (int i = 0; i < 7; ++i) d->qpos[i] = x[i];
    mj_forward(m.get(), d);
    bool oracle = false;
    for (int i = 0; i < d->ncon; ++i)
      oracle |= d->contact[i].dist < 0 &&
                v.layout().is_collision(d->contact[i].geom1, d->contact[i].geom2);
    CHECK(v.is_valid(x) == !oracle);
    collisions += oracle;
  }
  mj_deleteData(d);
  CHECK(collisions > 20);  // the sample does test both outcomes
  CHECK(collisions < 180);
}

TEST_CASE("mujoco: step is a function of (state, control), whatever ran before and in any copy") {
  const Slider s = slider();
  Rng rng(7);
  Slider::State x = s.from_config({0, 0, 0.4});
  for (int k = 0; k < 30; ++k) x = s.step(x, s.sample_control(rng), s.time_step());
  const Slider::Control u(6.0, -0.5);
  const Slider::State a = s.step(x, u, s.time_step());
  // Other steps in between change the engine's warm start and contact buffers, not the result.
  Slider::State y = s.from_config({1, 1, 1});
  for (int k = 0; k < 10; ++k) y = s.step(y, Slider::Control(-10, 1), s.time_step());
  const Slider::State b = s.step(x, u, s.time_step());
  const Slider copy = s;
  const Slider::State c = copy.step(x, u, s.time_step());
  CHECK(a == b);
  CHECK(a == c);
  CHECK(!(a == x));  // it moved
  // Two steps of dt equal one call of 2 dt.
  CHECK(s.step(s.step(x, u, s.time_step()), u, s.time_step()) == s.step(x, u, 2 * s.time_step()));
  CHECK_THROWS_AS(s.step(x, u, 0.015), std::logic_error);
}

TEST_CASE("mujoco: pushing moves the robot as physics says") {
  const Slider s = slider();
  Slider::State x = s.from_config({0, 0, 0});
  // 10 N on 1 kg against sliding friction 0.2 * 9.81 N (floor and hull both 0.2): a = 10 - 1.96
  // = 8.04 m/s^2 for 0.5 s.
  for (int k = 0; k < 50; ++k) x = s.step(x, Slider::Control(10, 0), s.time_step());
  CHECK(x[7] == doctest::Approx(8.04 * 0.5).epsilon(0.05));  // vx
  CHECK(std::abs(x[8]) < 1e-6);                              // vy
}

TEST_CASE("mujoco: every mj_step is counted, and frame_skip steps several per step") {
  const SliderValidity v(slider_model(), {});
  StepPropagator prop(slider(), v);
  const auto r = prop.apply(prop.system().from_config({0, 0, 0}), Slider::Control(1, 0), 25);
  CHECK(r.valid);
  CHECK(prop.dynamics_steps() == 25);
  CHECK(prop.system().engine_steps() == 25);

  StepPropagator prop3(slider(3), v);
  CHECK(prop3.system().time_step() == doctest::Approx(0.03));
  prop3.apply(prop3.system().from_config({0, 0, 0}), Slider::Control(1, 0), 10);
  CHECK(prop3.dynamics_steps() == 10);
  CHECK(prop3.system().engine_steps() == 30);
}

TEST_CASE("mujoco: driving into the wall ends the propagation, also between skipped frames") {
  for (int skip : {1, 10}) {
    CAPTURE(skip);
    const SliderValidity v(slider_model(), {});
    StepPropagator prop(slider(skip), v);
    const auto start = prop.system().from_config({1.0, 0, 0});
    const auto r = prop.apply(start, Slider::Control(10, 0), 200 / skip);
    CHECK(!r.valid);
    CHECK(r.end[0] < 1.7);  // the last valid state is short of the wall (its face at x = 1.9)
    CHECK(v.is_valid(r.end));
  }
}

TEST_CASE("mujoco: a state the engine rejects gives a NaN state, not MuJoCo's reset state") {
  const Slider s = slider();
  Slider::State x = s.from_config({0, 0, 0});
  x[7] = std::numeric_limits<double>::infinity();
  const auto saved = mju_user_warning;
  mju_user_warning = [](const char*) {};  // MuJoCo would print its warning to stdout
  const Slider::State y = s.step(x, Slider::Control(0, 0), s.time_step());
  mju_user_warning = saved;
  CHECK(!all_finite(y));
}

TEST_CASE("mujoco: parallel rollouts on copies give the serial results bit for bit") {
  const Slider s = slider();
  const SliderValidity v(slider_model(), {});
  auto rollouts = [&](const Slider& sys, const SliderValidity& val, std::uint64_t seed) {
    StepPropagator prop(sys, val);
    Rng rng(seed);
    std::vector<Slider::State> ends;
    for (int k = 0; k < 20; ++k) {
      auto x = prop.system().from_config({rng.uniform(-1, 1), rng.uniform(-1, 1), 0});
      for (int j = 0; j < 5; ++j) x = prop.apply(x, sys.sample_control(rng), 20).end;
      ends.push_back(x);
    }
    return ends;
  };
  std::vector<std::vector<Slider::State>> serial, parallel(4);
  for (std::uint64_t t = 0; t < 4; ++t) serial.push_back(rollouts(s, v, t));
  std::vector<std::thread> pool;
  for (std::uint64_t t = 0; t < 4; ++t)
    pool.emplace_back([&, t] { parallel[t] = rollouts(s, v, t); });  // each copies s and v
  for (auto& th : pool) th.join();
  CHECK(parallel == serial);
}

TEST_CASE("mujoco: the configuration map is safe from many threads on one shared system") {
  // The roadmap builder's workers call from_config on the one system they share; resting the
  // robot on the ground once used the system's own mjData and tripped the two-thread guard.
  const Slider s = slider();
  std::vector<std::thread> pool;
  std::vector<int> bad(4, 0);
  for (int t = 0; t < 4; ++t)
    pool.emplace_back([&, t] {
      for (int k = 0; k < 2000; ++k) {
        const Eigen::Vector3d q(-3.0 + 0.001 * k, 0.1 * t, 0.01 * k);
        bad[t] += !(s.config_metric().distance(s.to_config(s.from_config(q)), q) < 1e-9);
      }
    });
  for (auto& th : pool) th.join();
  CHECK(bad == std::vector<int>(4, 0));
}

#endif  // ROGUE_HAS_MUJOCO
