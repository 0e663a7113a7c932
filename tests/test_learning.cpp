// The learned controller: MLP gradients, Adam, the weights file, the SAC + HER trainer.
//
// Oracles: central finite differences for every gradient; a quadratic with a known minimum for
// Adam; bit-for-bit equality for save/load and for resume-from-checkpoint against an
// uninterrupted run; a seeded training run on a 2-D point mass that must reach 90% of random goals.
#include <doctest/doctest.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "rogue/concepts/system.hpp"
#include "rogue/controllers/mlp.hpp"
#include "rogue/controllers/policy.hpp"
#include "rogue/learning/goal_task.hpp"
#include "rogue/learning/sac.hpp"
#include "rogue/learning/sac_her.hpp"
#include "rogue/learning/scene_task.hpp"
#include "rogue/propagation/propagator.hpp"
#include "rogue/spaces/weighted_metric.hpp"

using namespace rogue;

namespace {

/// Test-only 2-D point mass: state (x, y, vx, vy), control the acceleration with |a_i| <= 1,
/// speed per axis within +-1, step 0.1 s.
struct PointMass {
  using State = Eigen::Vector4d;
  using Control = Eigen::Vector2d;
  using Config = Eigen::Vector2d;
  State step(const State& x, const Control& u, double dt) const {
    State n = x;
    n[2] = std::clamp(x[2] + dt * u[0], -1.0, 1.0);
    n[3] = std::clamp(x[3] + dt * u[1], -1.0, 1.0);
    n[0] += dt * n[2];
    n[1] += dt * n[3];
    return n;
  }
  double time_step() const { return 0.1; }
  Config to_config(const State& x) const { return x.head<2>(); }
  State from_config(const Config& q) const { return State(q[0], q[1], 0, 0); }
  Control sample_control(Rng& rng) const { return Control(rng.uniform(-1, 1), rng.uniform(-1, 1)); }
  bool control_in_bounds(const Control& u) const { return u.cwiseAbs().maxCoeff() <= 1 + 1e-9; }
  Control clamp_control(const Control& u) const { return u.cwiseMax(-1.0).cwiseMin(1.0); }
  State sample_state(const Config& q, Rng& rng) const {
    return State(q[0], q[1], rng.uniform(-1, 1), rng.uniform(-1, 1));
  }
  WeightedMetric<4> state_metric() const { return WeightedMetric<4>(); }
  WeightedMetric<2> config_metric() const { return WeightedMetric<2>(); }
  double max_speed() const { return std::sqrt(2.0); }
  std::string_view name() const { return "point_mass"; }
};
static_assert(System<PointMass>);

/// The goal relative to the robot and its velocity.
struct PointObservation {
  static constexpr int size = 4;
  Eigen::Matrix<float, 4, 1> observe(const PointMass::State& x, const PointMass::Config& q) const {
    return Eigen::Vector4f(static_cast<float>(q[0] - x[0]), static_cast<float>(q[1] - x[1]),
                           static_cast<float>(x[2]), static_cast<float>(x[3]));
  }
  std::string_view name() const { return "point_v1"; }
};
static_assert(GoalObservation<PointObservation, PointMass>);

/// Start at rest at the origin, goal at U(min, max) in a uniform direction.
struct PointGoals {
  std::pair<PointMass::State, PointMass::Config> sample(const PointMass& s, const GoalTaskParams& p,
                                                        Rng& rng) const {
    const double r = rng.uniform(p.min_distance, p.max_distance), b = rng.angle();
    return {s.from_config(PointMass::Config::Zero()),
            PointMass::Config(r * std::cos(b), r * std::sin(b))};
  }
};

GoalTaskParams point_task() {
  return {.control_period = 0.5,
          .max_duration = 5.0,
          .goal_radius = 0.3,
          .min_distance = 0.5,
          .max_distance = 2.0};
}

Policy point_policy_template() {
  Policy p;
  p.obs_offset = Eigen::VectorXd::Zero(4);
  p.obs_scale = Eigen::Vector4d(0.5, 0.5, 1.0, 1.0);
  p.action_low = Eigen::Vector2d(-1, -1);
  p.action_high = Eigen::Vector2d(1, 1);
  p.fingerprint.set("system", "point_mass");
  return p;
}

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("rogue_test_learning_" + name);
}

}  // namespace

TEST_CASE("mlp: backward agrees with central finite differences (parameters and inputs)") {
  for (const Activation act : {Activation::tanh, Activation::relu}) {
    Mlp<double> net({3, 7, 5, 2}, act);
    Rng rng(3);
    net.initialise(rng);
    Eigen::MatrixXd x = Eigen::MatrixXd::Random(3, 4), w = Eigen::MatrixXd::Random(2, 4);
    // L = sum(w .* f(X)): dL/dY = w.
    auto loss = [&](const Mlp<double>& n, const Eigen::MatrixXd& in) {
      Mlp<double>::Cache c;
      return (n.forward(in, c).array() * w.array()).sum();
    };
    Mlp<double>::Cache c;
    net.forward(x, c);
    Eigen::VectorXd grad = Eigen::VectorXd::Zero(net.num_parameters());
    Eigen::MatrixXd dx;
    net.backward(c, w, &grad, &dx);
    const double h = 1e-6;
    double worst = 0;
    for (Eigen::Index i = 0; i < net.num_parameters(); ++i) {
      Mlp<double> plus = net, minus = net;
      plus.parameters()[i] += h;
      minus.parameters()[i] -= h;
      const double fd = (loss(plus, x) - loss(minus, x)) / (2 * h);
      worst = std::max(worst, std::abs(fd - grad[i]));
    }
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      Eigen::MatrixXd xp = x, xm = x;
      xp.data()[i] += h;
      xm.data()[i] -= h;
      const double fd = (loss(net, xp) - loss(net, xm)) / (2 * h);
      worst = std::max(worst, std::abs(fd - dx.data()[i]));
    }
    CHECK(worst < 1e-6);
  }
}

TEST_CASE("mlp: evaluate equals the batch forward, column by column") {
  Mlp<float> net({6, 64, 64, 4}, Activation::relu);
  Rng rng(5);
  net.initialise(rng);
  Eigen::MatrixXf x = Eigen::MatrixXf::Random(6, 8);
  Mlp<float>::Cache c;
  const Eigen::MatrixXf y = net.forward(x, c);
  for (int j = 0; j < 8; ++j) {
    Eigen::Vector4f out;
    net.evaluate(x.col(j), out);
    CHECK((out - y.col(j)).cwiseAbs().maxCoeff() < 1e-5f);
  }
}

TEST_CASE("adam: minimises a quadratic") {
  Eigen::VectorXf x = Eigen::VectorXf::Constant(3, 5.0f);
  const Eigen::Vector3f target(1.0f, -2.0f, 0.5f);
  Adam<float> opt(3, {.learning_rate = 0.05});
  for (int i = 0; i < 2000; ++i) opt.step(x, 2.0f * (x - Eigen::VectorXf(target)));
  CHECK((x - Eigen::VectorXf(target)).cwiseAbs().maxCoeff() < 1e-3f);
}

TEST_CASE("sac: one update lowers the critics' loss on a fixed batch") {
  Rng rng(11);
  SacAgent agent(4, 2, SacParams{.hidden = {32, 32}, .critic_learning_rate = 1e-3}, rng);
  SacBatch b;
  b.obs = Eigen::MatrixXf::Random(4, 64);
  b.next_obs = Eigen::MatrixXf::Random(4, 64);
  b.action = Eigen::MatrixXf::Random(2, 64);
  b.reward = Eigen::RowVectorXf::Constant(64, -1.0f);
  b.done = Eigen::RowVectorXf::Zero(64);
  const double first = agent.update(b, rng).critic;
  double last = first;
  for (int i = 0; i < 200; ++i) last = agent.update(b, rng).critic;
  CHECK(last < 0.5 * first);
  CHECK(std::isfinite(agent.alpha()));
}

TEST_CASE("policy file: save then load gives the same actions bit for bit") {
  Policy p = point_policy_template();
  p.net = Mlp<float>({4, 16, 16, 4}, Activation::relu);
  Rng rng(2);
  p.net.initialise(rng);
  const auto path = temp_file("roundtrip.weights");
  save_policy(path, p);
  const Policy q =
      load_policy(path, {.fingerprint = p.fingerprint, .observation_size = 4, .action_size = 2});
  CHECK(q.net.sizes() == p.net.sizes());
  CHECK(q.fingerprint == p.fingerprint);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector4d obs = Eigen::Vector4d::Random() * 3;
    const Eigen::VectorXd a = p.act(obs), b = q.act(obs);
    for (int k = 0; k < 2; ++k)
      CHECK(std::bit_cast<std::uint64_t>(a[k]) == std::bit_cast<std::uint64_t>(b[k]));
  }
  std::filesystem::remove(path);
}

TEST_CASE(
    "policy file: corrupt, truncated, mismatched and missing files are refused with a reason") {
  Policy p = point_policy_template();
  p.net = Mlp<float>({4, 8, 4}, Activation::tanh);
  Rng rng(2);
  p.net.initialise(rng);
  const auto path = temp_file("refuse.weights");
  save_policy(path, p);
  const std::string image = detail::read_whole_file(path, "weights");
  auto message = [&](const std::string& data, const PolicyExpectation& e) -> std::string {
    try {
      decode_policy(data, path, e);
    } catch (const PolicyFileError& err) {
      return err.what();
    }
    return "";
  };
  std::string flipped = image;
  flipped[image.size() / 2] ^= 0x10;
  CHECK(message(flipped, {}).find("checksum") != std::string::npos);
  CHECK(message(image.substr(0, image.size() - 5), {}).find("truncated") != std::string::npos);
  CHECK(message("ROGUERMP" + image.substr(8), {}).find("not a rogue weights file") !=
        std::string::npos);
  Fingerprint other;
  other.set("system", "treaded");
  const std::string m = message(image, {.fingerprint = other});
  CHECK(m.find("trained for system=point_mass, asked for system=treaded") != std::string::npos);
  CHECK(message(image, {.observation_size = 6}).find("network takes 4 observations") !=
        std::string::npos);
  CHECK(message(image, {.action_size = 3}).find("gives 2 controls") != std::string::npos);
  CHECK(message(image, {}).empty());
  CHECK_THROWS_AS(load_policy(temp_file("does_not_exist.weights")), PolicyFileError);
  std::filesystem::remove(path);
}

TEST_CASE("policy file: declared sizes are checked against the bytes present before allocating") {
  // A small, well-sealed file that declares 2000 layers of 1024 units: the loader asked for 8.4 GB
  // (Mlp's parameters) before it compared the declared count with the file's size.
  detail::ByteWriter w;
  w.header(PolicyFormat::magic, PolicyFormat::version, 0);
  w.fingerprint(point_policy_template().fingerprint);
  w.u32(0);
  w.u64(2000);
  for (int i = 0; i < 2000; ++i) w.u64(1024);
  const std::string image = w.seal();
  REQUIRE(image.size() < 40'000);
  CHECK_THROWS_WITH_AS(decode_policy(image, "huge.weights", {}),
                       "huge.weights: corrupt: parameter count 2098150400 does not fit in the file",
                       PolicyFileError);
}

TEST_CASE("policy controller: controls within bounds, and a size mismatch is refused") {
  Policy p = point_policy_template();
  p.net = Mlp<float>({4, 8, 4}, Activation::relu);
  Rng rng(4);
  p.net.initialise(rng);
  PolicyController<PointMass, PointObservation> c(PointMass{}, PointObservation{}, p);
  for (int i = 0; i < 100; ++i) {
    const PointMass::State x = PointMass::State::Random() * 3;
    CHECK(PointMass{}.control_in_bounds(c.control(x, PointMass::Config::Random())));
  }
  Policy wrong = p;
  wrong.net = Mlp<float>({5, 8, 4}, Activation::relu);
  wrong.obs_offset = Eigen::VectorXd::Zero(5);
  wrong.obs_scale = Eigen::VectorXd::Ones(5);
  CHECK_THROWS_AS(
      (PolicyController<PointMass, PointObservation>(PointMass{}, PointObservation{}, wrong)),
      std::invalid_argument);
}

namespace {
HerTrainParams point_training(std::uint64_t decisions) {
  return {.decisions = decisions,
          .random_decisions = 500,
          .batch_size = 128,
          .seed = 7,
          .eval_every = 0};
}
using PointTrainer = HerTrainer<PointMass, PointObservation, WeightedMetric<2>, PointGoals>;
SacParams point_sac() {
  return {.hidden = {32, 32},
          .gamma = 0.9,
          .actor_learning_rate = 1e-3,
          .critic_learning_rate = 1e-3,
          .alpha_learning_rate = 1e-3};
}
}  // namespace

TEST_CASE(
    "sac+her: learns to reach 90% of random point-mass goals within 6000 decisions (seeded)") {
  PointTrainer trainer(PointMass{}, PointObservation{}, WeightedMetric<2>(),
                       point_policy_template(), point_sac(), point_task(), point_training(6000),
                       PointGoals{});
  const ControllerEvaluation before = trainer.evaluate(200, 99);
  CHECK(trainer.train());
  const ControllerEvaluation after = trainer.evaluate(200, 99);
  MESSAGE("point mass: success " << before.success_rate() << " before, " << after.success_rate()
                                 << " after training; median time " << after.median_time_to_reach
                                 << " s");
  CHECK(after.success_rate() >= 0.9);
  CHECK(trainer.policy().fingerprint.find("trained_decisions") != nullptr);
}

TEST_CASE("sac+her: training stops at the engine-call cap, at the end of an episode") {
  HerTrainParams capped = point_training(20'000);
  capped.max_engine_steps = 5000;
  PointTrainer a(PointMass{}, PointObservation{}, WeightedMetric<2>(), point_policy_template(),
                 point_sac(), point_task(), capped, PointGoals{});
  CHECK(a.train());
  CHECK(a.engine_steps() >= 5000);
  REQUIRE(a.decisions() < 20'000);
  // The same run with a decision budget that ends where the capped one stopped takes exactly
  // the same steps: the cap ended it between episodes and changed nothing before.
  PointTrainer b(PointMass{}, PointObservation{}, WeightedMetric<2>(), point_policy_template(),
                 point_sac(), point_task(), point_training(a.decisions()), PointGoals{});
  CHECK(b.train());
  CHECK(b.decisions() == a.decisions());
  CHECK(b.engine_steps() == a.engine_steps());
}

TEST_CASE("sac+her: a run resumed from its checkpoint ends exactly as the uninterrupted run") {
  const auto ckpt = temp_file("resume.ckpt");
  std::filesystem::remove(ckpt);
  PointTrainer straight(PointMass{}, PointObservation{}, WeightedMetric<2>(),
                        point_policy_template(), point_sac(), point_task(), point_training(1500),
                        PointGoals{});
  straight.train();
  HerTrainParams first = point_training(800);
  first.checkpoint = ckpt;
  {
    PointTrainer t(PointMass{}, PointObservation{}, WeightedMetric<2>(), point_policy_template(),
                   point_sac(), point_task(), first, PointGoals{});
    t.train();
  }
  HerTrainParams second = point_training(1500);
  second.checkpoint = ckpt;
  PointTrainer resumed(PointMass{}, PointObservation{}, WeightedMetric<2>(),
                       point_policy_template(), point_sac(), point_task(), second, PointGoals{});
  CHECK(resumed.decisions() >= 800);
  resumed.train();
  CHECK(resumed.decisions() == straight.decisions());
  CHECK(resumed.episodes() == straight.episodes());
  CHECK(resumed.agent().actor().parameters() == straight.agent().actor().parameters());

  // A damaged checkpoint is refused, not half-loaded.
  {
    std::string image = detail::read_whole_file(ckpt, "checkpoint");
    const auto broken = temp_file("broken.ckpt");
    image[image.size() / 2] ^= 0x01;
    std::ofstream(broken, std::ios::binary) << image;
    HerTrainParams b = point_training(1500);
    b.checkpoint = broken;
    CHECK_THROWS_WITH_AS(
        (PointTrainer(PointMass{}, PointObservation{}, WeightedMetric<2>(), point_policy_template(),
                      point_sac(), point_task(), b, PointGoals{})),
        doctest::Contains("checksum mismatch"), CheckpointError);
    std::filesystem::remove(broken);
  }

  // A checkpoint of another run is refused, naming what differs.
  HerTrainParams other = point_training(1500);
  other.checkpoint = ckpt;
  other.seed = 8;
  CHECK_THROWS_WITH_AS(
      (PointTrainer(PointMass{}, PointObservation{}, WeightedMetric<2>(), point_policy_template(),
                    point_sac(), point_task(), other, PointGoals{})),
      doctest::Contains("train.seed=7, asked for train.seed=8"), CheckpointError);
  std::filesystem::remove(ckpt);
}

// ---- training in a scene: the learned baselines (SAC+HER and H-SAC+HER in the planning scene) --

namespace {

// Under the sanitizers the room trainings run the same code for a tenth of the decisions and
// check what does not need learning (bounds, valid replays, the step count); the learning itself
// (reaching the goal round the wall) is checked in the optimised builds.
#ifdef ROGUE_SANITIZED
constexpr bool kLearns = false;
#else
constexpr bool kLearns = true;
#endif
constexpr std::uint64_t room_decisions(std::uint64_t full) {
  return kLearns ? full : full / 10;
}

/// A 6 m x 6 m room with one wall, x in [-0.25, 0.25], from the floor up to y = 1 (a 2 m gap
/// above it): the query from (-2, -1) to (2, -1) must go around the wall's end.
struct WallRoom {
  bool is_valid(const PointMass::State& x) const {
    if (std::abs(x[0]) > 3 || std::abs(x[1]) > 3) return false;
    return !(std::abs(x[0]) < 0.25 + 0.1 && x[1] < 1.0 + 0.1);
  }
};

/// Drives straight at the goal: the point mass's "controller trained in the empty world".
struct StraightAtGoal {
  PointMass::Control control(const PointMass::State& x, const PointMass::Config& q) const {
    const Eigen::Vector2d v_wanted = (q - x.head<2>()).cwiseMax(-1.0).cwiseMin(1.0);
    return (4.0 * (v_wanted - x.tail<2>())).cwiseMax(-1.0).cwiseMin(1.0);
  }
};

/// Records every local goal it is handed, relative to the state it was handed at.
struct RecordingController {
  std::vector<Eigen::Vector2d>* offsets;
  PointMass::Control control(const PointMass::State& x, const PointMass::Config& q) const {
    offsets->push_back(q - x.head<2>());
    return StraightAtGoal{}.control(x, q);
  }
};

const std::pair<PointMass::State, PointMass::Config> kAroundTheWall{PointMass::State(-2, -1, 0, 0),
                                                                    PointMass::Config(2, -1)};

using RoomObservation = SceneObservation<PointMass, PointObservation, false>;
using RoomSampler = SceneGoalSampler<PointMass, WallRoom>;

RoomObservation room_observation() {
  return RoomObservation(PointMass{}, PointObservation{}, Eigen::Vector3d(-3, -3, -1),
                         Eigen::Vector3d(3, 3, 1));
}
RoomSampler room_sampler() {
  return RoomSampler(WallRoom{}, PointMass::Config(-3, -3), PointMass::Config(3, 3),
                     {kAroundTheWall}, -1, {.query_share = 0.5, .query_radius = 0.5});
}
/// Wider networks and a longer horizon than the point mass's goal task: the way round is ~8 s.
SacParams room_sac() {
  SacParams s = point_sac();
  s.hidden = {64, 64};
  s.gamma = 0.95;
  return s;
}
GoalTaskParams room_task() {
  GoalTaskParams t = point_task();
  t.max_duration = 15.0;
  return t;
}
Policy room_policy(Eigen::Vector2d low, Eigen::Vector2d high) {
  Policy p = point_policy_template();
  p.obs_offset = Eigen::VectorXd::Zero(4);
  p = scene_policy_template(p, RoomObservation::extra);
  p.action_low = low;
  p.action_high = high;
  return p;
}

/// Re-propagates a plan from x0 with the planners' propagator in the room: true when every step
/// is valid and (when radius > 0) it ends in the goal ball.
template <class Plan>
bool replays_into_goal(const Plan& plan, const PointMass::State& x0, const PointMass::Config& g,
                       double radius) {
  StepPropagator<PointMass, WallRoom> prop(PointMass{}, WallRoom{});
  PointMass::State x = x0;
  for (const auto& seg : plan) {
    const auto r = prop.apply(x, seg.control, seg.steps);
    if (!r.valid) return false;
    x = r.end;
  }
  return radius <= 0 || (x.head<2>() - g).norm() < radius;
}

}  // namespace

TEST_CASE(
    "scene training: SAC+HER in a room learns to go around the wall the empty-world "
    "controller hits; its plan replays valid into the goal") {
  using Trainer = HerTrainer<PointMass, RoomObservation, WeightedMetric<2>, RoomSampler,
                             DirectControl, WallRoom>;
  const HerTrainParams tp = point_training(room_decisions(25000));
  const SacParams sp = room_sac();
  Trainer trainer(PointMass{}, room_observation(), WeightedMetric<2>(),
                  room_policy(Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1)), sp, room_task(), tp,
                  room_sampler(), DirectControl{}, WallRoom{});
  // The controller of the empty world, on the same query in the same room: it drives into the
  // wall (the oracle that the query needs the scene).
  GoalEnvironment<PointMass, WeightedMetric<2>, DirectControl, WallRoom> env(
      PointMass{}, WeightedMetric<2>(), room_task(), DirectControl{}, WallRoom{});
  const auto straight = env.drive(kAroundTheWall.first, kAroundTheWall.second,
                                  [](const PointMass::State& x, const PointMass::Config& q) {
                                    return Eigen::VectorXd(StraightAtGoal{}.control(x, q));
                                  });
  CHECK(straight.failed);
  CHECK_FALSE(straight.reached);
  CHECK(trainer.evaluate(0, 0).success_rate() == 0.0);

  CHECK(trainer.train());
  CHECK(trainer.engine_steps() >= tp.decisions);  // every decision is at least one step
  const auto e = trainer.drive(trainer.policy(), kAroundTheWall.first, kAroundTheWall.second);
  MESSAGE("room, SAC+HER: reached " << e.reached << " in " << e.duration << " s, "
                                    << trainer.engine_steps() << " training steps");
  CHECK(replays_into_goal(e.plan, kAroundTheWall.first, kAroundTheWall.second, 0));
  if (kLearns) {
    CHECK(e.reached);
    CHECK(trainer.evaluate(0, 0).success_rate() == 1.0);
    CHECK(replays_into_goal(e.plan, kAroundTheWall.first, kAroundTheWall.second, 0.3));
  }
}

TEST_CASE(
    "scene training: H-SAC+HER hands the controller local goals inside the action box and "
    "learns the way around the wall; its plan replays valid into the goal") {
  std::vector<Eigen::Vector2d> offsets;
  using Act = LocalGoalControl<RecordingController>;
  using Trainer =
      HerTrainer<PointMass, RoomObservation, WeightedMetric<2>, RoomSampler, Act, WallRoom>;
  const Eigen::Vector2d range(1.5, 1.5);
  const HerTrainParams tp = point_training(room_decisions(20000));
  const SacParams sp = room_sac();
  Trainer trainer(PointMass{}, room_observation(), WeightedMetric<2>(), room_policy(-range, range),
                  sp, room_task(), tp, room_sampler(), Act{RecordingController{&offsets}, -1},
                  WallRoom{});
  CHECK(trainer.train());
  REQUIRE(offsets.size() >= tp.decisions);
  double widest = 0;
  for (const auto& o : offsets) widest = std::max(widest, o.cwiseAbs().maxCoeff());
  CHECK(widest <= 1.5 + 1e-9);
  CHECK(widest > 1.0);  // the box is used, not collapsed to the origin
  const auto e = trainer.drive(trainer.policy(), kAroundTheWall.first, kAroundTheWall.second);
  MESSAGE("room, H-SAC+HER: reached " << e.reached << " in " << e.duration << " s");
  CHECK(replays_into_goal(e.plan, kAroundTheWall.first, kAroundTheWall.second, 0));
  if (kLearns) {
    CHECK(e.reached);
    CHECK(replays_into_goal(e.plan, kAroundTheWall.first, kAroundTheWall.second, 0.3));
  }
}
