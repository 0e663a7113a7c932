// Controller query latency: the Eigen MLP alone (2 x 64 and 2 x 256 hidden units, 6 inputs,
// 4 outputs as the shipped policies have), a full PolicyController::control (observation,
// normalisation, network, tanh, scaling, clamp) and, as the baseline in the same process, the
// analytic PoseReaching law; plus one SAC update (batch 256) for the training cost.
//
//   build/bin/bench_policy
#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include "rogue/controllers/mlp.hpp"
#include "rogue/controllers/pose_reaching.hpp"
#include "rogue/learning/sac.hpp"
#include "systems/robots.hpp"

namespace ex = rogue::examples;

namespace {

rogue::Mlp<float> random_net(int hidden) {
  rogue::Mlp<float> net({6, hidden, hidden, 4}, rogue::Activation::relu);
  rogue::Rng rng(1);
  net.initialise(rng);
  return net;
}

void BM_MlpEvaluate(benchmark::State& state) {
  const auto net = random_net(static_cast<int>(state.range(0)));
  Eigen::Matrix<float, 6, 1> x = Eigen::Matrix<float, 6, 1>::Random();
  Eigen::Matrix<float, 4, 1> y;
  for (auto _ : state) {
    net.evaluate(x, y);
    benchmark::DoNotOptimize(y);
    x[0] += 1e-6f;
  }
}
BENCHMARK(BM_MlpEvaluate)->Arg(64)->Arg(256);

void BM_PolicyControl(benchmark::State& state) {
  const rogue::Unicycle s(rogue::UnicycleParams::treaded());
  rogue::Policy p = ex::policy_template(s);
  p.net = random_net(static_cast<int>(state.range(0)));
  const ex::LearnedController<rogue::Unicycle> c(s, rogue::PlanarObservation<rogue::Unicycle>{}, p);
  rogue::Unicycle::State x = rogue::Unicycle::State::Zero();
  const Eigen::Vector3d q(3, 1, 0.5);
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.control(x, q));
    x[0] += 1e-6;
  }
}
BENCHMARK(BM_PolicyControl)->Arg(64)->Arg(256);

void BM_PoseReachingControl(benchmark::State& state) {
  const rogue::Unicycle s(rogue::UnicycleParams::treaded());
  const rogue::PoseReaching<rogue::Unicycle> c(s);
  rogue::Unicycle::State x = rogue::Unicycle::State::Zero();
  const Eigen::Vector3d q(3, 1, 0.5);
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.control(x, q));
    x[0] += 1e-6;
  }
}
BENCHMARK(BM_PoseReachingControl);

void BM_SacUpdate(benchmark::State& state) {
  rogue::Rng rng(1);
  const int h = static_cast<int>(state.range(0));
  rogue::SacAgent agent(6, 2, rogue::SacParams{.hidden = {h, h}}, rng);
  rogue::SacBatch b;
  b.obs = Eigen::MatrixXf::Random(6, 256);
  b.next_obs = Eigen::MatrixXf::Random(6, 256);
  b.action = Eigen::MatrixXf::Random(2, 256);
  b.reward = Eigen::RowVectorXf::Constant(256, -1.0f);
  b.done = Eigen::RowVectorXf::Zero(256);
  for (auto _ : state) benchmark::DoNotOptimize(agent.update(b, rng));
}
BENCHMARK(BM_SacUpdate)->Arg(64)->Arg(256)->Unit(benchmark::kMillisecond);

}  // namespace
