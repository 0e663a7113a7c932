#pragma once
/// \file
/// Soft Actor-Critic (Haarnoja et al. 2018, with automatic entropy tuning) on Eigen MLPs.
///
/// - Actor: observation -> (mean, log-std) of a Gaussian; the action is tanh of a sample, so it
///   lies in (-1, 1)^m; log-std is clamped to [log_std_min, log_std_max] (no gradient outside).
/// - Twin critics Q1, Q2 over (observation, action) with Polyak-averaged target copies; the
///   target takes the smaller of the two (clipped double-Q).
/// - Temperature alpha tuned so the policy's entropy tracks target_entropy (default -m).
/// - Adam for all three.
/// The targets can be clipped to [target_min, target_max]: with a reward of -1 per step until the
/// goal, 0 at it, every return lies in [-1 / (1 - gamma), 0] (as in HER's reference code).
///
/// Gradients are derived by hand (the MLP's backward gives d/dparameters and d/dinput); the test
/// checks them against finite differences of the losses.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "rogue/base/random.hpp"
#include "rogue/controllers/mlp.hpp"

namespace rogue {

struct SacParams {
  std::vector<int> hidden{64, 64};  ///< hidden layer widths, actor and critics alike
  Activation activation = Activation::relu;
  double gamma = 0.95;
  double tau = 0.005;  ///< Polyak factor of the target critics
  double actor_learning_rate = 3e-4;
  double critic_learning_rate = 3e-4;
  double alpha_learning_rate = 3e-4;
  double initial_alpha = 0.2;
  double target_entropy = std::numeric_limits<double>::quiet_NaN();  ///< NaN: -(action size)
  double log_std_min = -5.0;
  double log_std_max = 2.0;
  double target_min = -std::numeric_limits<double>::infinity();
  double target_max = std::numeric_limits<double>::infinity();
};

/// A batch of transitions, one column per sample: observations (already normalised), actions in
/// [-1, 1], rewards, terminal flags (1 when the next state ends the episode for real) and next
/// observations.
struct SacBatch {
  using Matrix = Eigen::MatrixXf;
  Matrix obs, action, next_obs;
  Eigen::RowVectorXf reward, done;
};

/// What one update measured.
struct SacLosses {
  double critic = 0.0;   ///< mean over both critics of 0.5 (Q - y)^2
  double actor = 0.0;    ///< mean of alpha log pi - min Q
  double alpha = 0.0;    ///< the temperature after the update
  double entropy = 0.0;  ///< mean of -log pi over the batch
};

class SacAgent {
 public:
  using Net = Mlp<float>;
  using Matrix = Eigen::MatrixXf;
  using Vector = Eigen::VectorXf;

  SacAgent() = default;
  SacAgent(int observation_size, int action_size, SacParams p, Rng& rng)
      : p_(std::move(p)), obs_size_(observation_size), act_size_(action_size) {
    if (std::isnan(p_.target_entropy)) p_.target_entropy = -static_cast<double>(action_size);
    std::vector<int> actor_sizes{observation_size}, critic_sizes{observation_size + action_size};
    for (int h : p_.hidden) {
      actor_sizes.push_back(h);
      critic_sizes.push_back(h);
    }
    actor_sizes.push_back(2 * action_size);
    critic_sizes.push_back(1);
    actor_ = Net(actor_sizes, p_.activation);
    actor_.initialise(rng);
    for (Net* q : {&q1_, &q2_}) {
      *q = Net(critic_sizes, p_.activation);
      q->initialise(rng);
    }
    q1_target_ = q1_;
    q2_target_ = q2_;
    log_alpha_ = std::log(p_.initial_alpha);
    actor_opt_ = Adam<float>(actor_.num_parameters(), {.learning_rate = p_.actor_learning_rate});
    q1_opt_ = Adam<float>(q1_.num_parameters(), {.learning_rate = p_.critic_learning_rate});
    q2_opt_ = Adam<float>(q2_.num_parameters(), {.learning_rate = p_.critic_learning_rate});
    alpha_opt_ = Adam<float>(1, {.learning_rate = p_.alpha_learning_rate});
  }

  /// A sampled action in (-1, 1)^m for one observation (exploration).
  Vector sample_action(const Vector& obs, Rng& rng) const {
    Vector out(actor_.output_size());
    actor_.evaluate(obs, out);
    Vector a(act_size_);
    for (int i = 0; i < act_size_; ++i) {
      const double log_std = std::clamp<double>(out[act_size_ + i], p_.log_std_min, p_.log_std_max);
      a[i] = static_cast<float>(std::tanh(out[i] + std::exp(log_std) * normal(rng)));
    }
    return a;
  }

  /// One gradient step of the critics, the actor and the temperature, then the target update.
  SacLosses update(const SacBatch& b, Rng& rng) {
    const Eigen::Index n = b.obs.cols();
    const float inv_n = 1.0f / static_cast<float>(n);
    SacLosses losses;
    const float alpha = static_cast<float>(std::exp(log_alpha_));

    // Critic targets: y = r + gamma (1 - done) (min Q'(s', a') - alpha log pi(a' | s')).
    Matrix a2;
    Eigen::RowVectorXf logp2;
    sample_batch(b.next_obs, rng, a2, logp2, nullptr);
    Matrix x2(obs_size_ + act_size_, n);
    x2 << b.next_obs, a2;
    Net::Cache c;
    const Eigen::RowVectorXf t1 = q1_target_.forward(x2, c);
    const Eigen::RowVectorXf t2 = q2_target_.forward(x2, c);
    Eigen::RowVectorXf y = b.reward.array() + static_cast<float>(p_.gamma) *
                                                  (1.0f - b.done.array()) *
                                                  (t1.cwiseMin(t2).array() - alpha * logp2.array());
    y = y.cwiseMax(static_cast<float>(std::max<double>(p_.target_min, -1e30)))
            .cwiseMin(static_cast<float>(std::min<double>(p_.target_max, 1e30)));

    Matrix x(obs_size_ + act_size_, n);
    x << b.obs, b.action;
    for (auto [q, opt] : {std::pair{&q1_, &q1_opt_}, std::pair{&q2_, &q2_opt_}}) {
      const Eigen::RowVectorXf qv = q->forward(x, c);
      const Eigen::RowVectorXf err = qv - y;
      losses.critic += 0.25 * static_cast<double>(err.squaredNorm()) * inv_n;
      Vector grad = Vector::Zero(q->num_parameters());
      q->backward(c, Matrix(err * inv_n), &grad, nullptr);
      opt->step(q->parameters(), grad);
    }

    // Actor: minimise mean(alpha log pi(a|s) - min Q(s, a)), a = tanh(mean + std eps).
    ActorSample s;
    Matrix a;
    Eigen::RowVectorXf logp;
    sample_batch(b.obs, rng, a, logp, &s);
    Matrix xa(obs_size_ + act_size_, n);
    xa << b.obs, a;
    Net::Cache c1, c2;
    const Eigen::RowVectorXf v1 = q1_.forward(xa, c1);
    const Eigen::RowVectorXf v2 = q2_.forward(xa, c2);
    Matrix d1 = Matrix::Zero(1, n), d2 = Matrix::Zero(1, n);
    double qmin_sum = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (v1[j] <= v2[j])
        d1(0, j) = -inv_n;
      else
        d2(0, j) = -inv_n;
      qmin_sum += std::min(v1[j], v2[j]);
    }
    Matrix dx1, dx2;
    q1_.backward(c1, d1, nullptr, &dx1);
    q2_.backward(c2, d2, nullptr, &dx2);
    const Matrix dq_da = (dx1 + dx2).bottomRows(act_size_);  // dL/da through min Q
    Matrix dout(2 * act_size_, n);
    for (Eigen::Index j = 0; j < n; ++j)
      for (int i = 0; i < act_size_; ++i) {
        const float ai = a(i, j), one_minus = 1.0f - ai * ai;
        const float dlogp_du = 2.0f * ai * one_minus / (one_minus + kSquashEps);  // of -log(1-a^2)
        const float du = alpha * inv_n * dlogp_du + dq_da(i, j) * one_minus;
        dout(i, j) = du;
        dout(act_size_ + i, j) =
            s.clamped(i, j) ? 0.0f : -alpha * inv_n + du * s.noise(i, j) * s.std(i, j);
      }
    Vector grad = Vector::Zero(actor_.num_parameters());
    actor_.backward(s.cache, dout, &grad, nullptr);
    actor_opt_.step(actor_.parameters(), grad);
    losses.actor = (alpha * static_cast<double>(logp.sum()) - qmin_sum) * inv_n;
    losses.entropy = -static_cast<double>(logp.mean());

    // Temperature: minimise -log_alpha (log pi + target_entropy), averaged.
    Vector la(1), ga(1);
    la[0] = static_cast<float>(log_alpha_);
    ga[0] = static_cast<float>(-(static_cast<double>(logp.mean()) + p_.target_entropy));
    alpha_opt_.step(la, ga);
    log_alpha_ = la[0];
    losses.alpha = std::exp(log_alpha_);

    const float tau = static_cast<float>(p_.tau);
    q1_target_.parameters() = (1.0f - tau) * q1_target_.parameters() + tau * q1_.parameters();
    q2_target_.parameters() = (1.0f - tau) * q2_target_.parameters() + tau * q2_.parameters();
    ++updates_;
    return losses;
  }

  const Net& actor() const { return actor_; }
  const SacParams& params() const { return p_; }
  double alpha() const { return std::exp(log_alpha_); }
  std::uint64_t updates() const { return updates_; }
  int observation_size() const { return obs_size_; }
  int action_size() const { return act_size_; }

  /// Mutable access for checkpoints (learning/sac_her.hpp saves and restores every piece).
  Net& actor_net() { return actor_; }
  Net& critic(int i) { return i == 0 ? q1_ : q2_; }
  Net& target_critic(int i) { return i == 0 ? q1_target_ : q2_target_; }
  Adam<float>& optimiser(int i) {
    return i == 0 ? actor_opt_ : i == 1 ? q1_opt_ : i == 2 ? q2_opt_ : alpha_opt_;
  }
  double& log_alpha() { return log_alpha_; }
  std::uint64_t& update_count() { return updates_; }

 private:
  static constexpr float kSquashEps = 1e-6f;

  struct ActorSample {
    Net::Cache cache;
    Matrix noise, std;
    Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> clamped;
  };

  static double normal(Rng& rng) {
    // Box-Muller: fully specified, unlike std::normal_distribution.
    const double u1 = 1.0 - rng.uniform01(), u2 = rng.uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

  /// Actions a = tanh(mean + std eps) for a batch, with log pi(a | s); keeps what the actor's
  /// gradient needs in `keep`.
  void sample_batch(const Matrix& obs, Rng& rng, Matrix& a, Eigen::RowVectorXf& logp,
                    ActorSample* keep) const {
    const Eigen::Index n = obs.cols();
    Net::Cache local;
    Net::Cache& cache = keep ? keep->cache : local;
    const Matrix& out = actor_.forward(obs, cache);
    a.resize(act_size_, n);
    logp = Eigen::RowVectorXf::Zero(n);
    Matrix noise(act_size_, n), std(act_size_, n);
    Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> clamped(act_size_, n);
    constexpr double half_log_2pi = 0.91893853320467274178;
    for (Eigen::Index j = 0; j < n; ++j)
      for (int i = 0; i < act_size_; ++i) {
        const double raw = out(act_size_ + i, j);
        const double log_std = std::clamp(raw, p_.log_std_min, p_.log_std_max);
        const double e = normal(rng), sd = std::exp(log_std);
        const double ai = std::tanh(out(i, j) + sd * e);
        a(i, j) = static_cast<float>(ai);
        noise(i, j) = static_cast<float>(e);
        std(i, j) = static_cast<float>(sd);
        clamped(i, j) = raw != log_std;
        logp[j] += static_cast<float>(-0.5 * e * e - log_std - half_log_2pi -
                                      std::log(1.0 - ai * ai + kSquashEps));
      }
    if (keep) {
      keep->noise = std::move(noise);
      keep->std = std::move(std);
      keep->clamped = std::move(clamped);
    }
  }

  SacParams p_;
  int obs_size_ = 0, act_size_ = 0;
  Net actor_, q1_, q2_, q1_target_, q2_target_;
  Adam<float> actor_opt_, q1_opt_, q2_opt_, alpha_opt_;
  double log_alpha_ = 0.0;
  std::uint64_t updates_ = 0;
};

}  // namespace rogue
