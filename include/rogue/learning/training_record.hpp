#pragma once
/// \file
/// What a SAC + HER training run records besides the policy: its learning curve (CSV for people,
/// binary in checkpoints), and the binary form of a SAC agent's state (networks, optimisers,
/// temperature) that checkpoints hold, so a resumed run continues exactly.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "rogue/base/binary_file.hpp"
#include "rogue/base/progress.hpp"
#include "rogue/learning/sac.hpp"

namespace rogue {

/// One row of the learning curve: figures since the previous row.
struct LearningCurvePoint {
  std::uint64_t decisions = 0, episodes = 0, updates = 0;
  double train_success = 0.0;  ///< of the last 100 training episodes
  double eval_success = std::numeric_limits<double>::quiet_NaN();  ///< deterministic policy
  double eval_median_time = std::numeric_limits<double>::quiet_NaN();
  double critic_loss = 0.0, actor_loss = 0.0, alpha = 0.0, entropy = 0.0;
  double seconds = 0.0;  ///< wall-clock since the start of training (this process and before)
  double decisions_per_second = 0.0;
  std::uint64_t engine_steps = 0;  ///< dynamics steps (engine calls) of training so far
};

/// Writes the curve as CSV (atomic).
inline void write_learning_curve_csv(const std::filesystem::path& path,
                                     const std::vector<LearningCurvePoint>& curve) {
  std::string s =
      "decisions,episodes,updates,train_success,eval_success,eval_median_time,critic_loss,"
      "actor_loss,alpha,entropy,seconds,decisions_per_second,engine_steps\n";
  char buf[512];
  for (const auto& c : curve) {
    std::snprintf(
        buf, sizeof buf, "%llu,%llu,%llu,%.4f,%.4f,%.3f,%.6g,%.6g,%.6g,%.6g,%.2f,%.1f,%llu\n",
        static_cast<unsigned long long>(c.decisions), static_cast<unsigned long long>(c.episodes),
        static_cast<unsigned long long>(c.updates), c.train_success, c.eval_success,
        c.eval_median_time, c.critic_loss, c.actor_loss, c.alpha, c.entropy, c.seconds,
        c.decisions_per_second, static_cast<unsigned long long>(c.engine_steps));
    s += buf;
  }
  detail::write_file_atomically(path, s);
}

/// "train: 12000/200000 decisions, 1650 decision/s, 7.3 s elapsed, ETA 1 min 54 s, ...":
/// `rate` in training decisions per second (NaN during the random warm-up, which says so),
/// `elapsed` since training began; `with_eval` adds the evaluation's figures. With an engine-call
/// cap (`max_engine_steps` > 0) the line also says "E/cap engine calls" and the ETA is to
/// whichever budget runs out first, engine calls taken at the run's mean calls per decision.
inline std::string describe_training_progress(const LearningCurvePoint& c,
                                              std::uint64_t total_decisions, double rate,
                                              double elapsed, bool with_eval,
                                              std::uint64_t max_engine_steps = 0) {
  auto left = [](std::uint64_t done, std::uint64_t total) {
    return static_cast<double>(total - std::min(done, total));
  };
  double eta = left(c.decisions, total_decisions) / rate;
  std::string engine;
  if (max_engine_steps > 0) {
    engine = ", " + std::to_string(c.engine_steps) + "/" + std::to_string(max_engine_steps) +
             " engine calls";
    if (c.decisions > 0 && c.engine_steps > 0) {
      const double calls_per_decision =
          static_cast<double>(c.engine_steps) / static_cast<double>(c.decisions);
      eta = std::min(eta, left(c.engine_steps, max_engine_steps) / (rate * calls_per_decision));
    }
  }
  std::string line =
      "train: " + std::to_string(c.decisions) + "/" + std::to_string(total_decisions) +
      " decisions" + engine + ", " +
      (std::isnan(rate) ? std::string("random warm-up") : format_rate(rate, "decision")) + ", " +
      format_duration(elapsed) + " elapsed, ETA " + format_duration(eta);
  char tail[200];
  if (with_eval)
    std::snprintf(tail, sizeof tail,
                  ", %llu episodes, eval success %.1f%% (median %.1f s), train success %.1f%%, "
                  "Q loss %.4f, alpha %.4f",
                  static_cast<unsigned long long>(c.episodes), 100 * c.eval_success,
                  c.eval_median_time, 100 * c.train_success, c.critic_loss, c.alpha);
  else
    std::snprintf(tail, sizeof tail, ", train success %.1f%%", 100 * c.train_success);
  return line + tail;
}

/// One decision in a SAC + HER replay buffer.
template <class State, class Config>
struct HerTransition {
  State from, to;
  Config goal;
  Eigen::VectorXf action;         ///< in [-1, 1]
  std::uint64_t episode_end = 0;  ///< one past the episode's last transition
  bool failed = false;            ///< ended in an invalid state
};

/// A checkpoint that cannot be used. what() reads "<path>: <problem>".
class CheckpointError : public FileError {
 public:
  using FileError::FileError;
};

namespace detail {

inline void write_floats(ByteWriter& w, const Eigen::VectorXf& v) {
  w.u64(static_cast<std::uint64_t>(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) w.u32(std::bit_cast<std::uint32_t>(v[i]));
}
/// Reads into v, which must already have the stored size.
inline void read_floats(ByteReader& r, Eigen::VectorXf& v) {
  const std::uint64_t n = r.u64();
  if (n != static_cast<std::uint64_t>(v.size()))
    throw std::runtime_error("a parameter vector has " + std::to_string(n) + " entries, expected " +
                             std::to_string(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = std::bit_cast<float>(r.u32());
}

/// The agent's five networks, four optimisers and temperature (not its update count).
inline void write_agent(ByteWriter& w, SacAgent& a) {
  for (Mlp<float>* net :
       {&a.actor_net(), &a.critic(0), &a.critic(1), &a.target_critic(0), &a.target_critic(1)})
    write_floats(w, net->parameters());
  for (int i = 0; i < 4; ++i) {
    Adam<float>& o = a.optimiser(i);
    w.u64(o.steps());
    write_floats(w, o.first_moment());
    write_floats(w, o.second_moment());
  }
  w.f64(a.log_alpha());
}
/// Restores what write_agent wrote into an agent of the same shape; throws std::runtime_error
/// when the shapes differ.
inline void read_agent(ByteReader& r, SacAgent& a) {
  for (Mlp<float>* net :
       {&a.actor_net(), &a.critic(0), &a.critic(1), &a.target_critic(0), &a.target_critic(1)})
    read_floats(r, net->parameters());
  for (int i = 0; i < 4; ++i) {
    Adam<float>& o = a.optimiser(i);
    const std::uint64_t t = r.u64();
    Eigen::VectorXf m1 = o.first_moment(), m2 = o.second_moment();
    read_floats(r, m1);
    read_floats(r, m2);
    o.restore(t, std::move(m1), std::move(m2));
  }
  a.log_alpha() = r.f64();
}

/// Bytes of one curve point in a checkpoint.
inline constexpr std::size_t kCurvePointBytes = 4 * 8 + 9 * 8;

inline void write_curve(ByteWriter& w, const std::vector<LearningCurvePoint>& curve) {
  w.u64(curve.size());
  for (const auto& c : curve) {
    w.u64(c.decisions);
    w.u64(c.episodes);
    w.u64(c.updates);
    w.u64(c.engine_steps);
    for (double v : {c.train_success, c.eval_success, c.eval_median_time, c.critic_loss,
                     c.actor_loss, c.alpha, c.entropy, c.seconds, c.decisions_per_second})
      w.f64(v);
  }
}
inline std::vector<LearningCurvePoint> read_curve(ByteReader& r) {
  std::vector<LearningCurvePoint> curve;
  const std::uint64_t n = r.u64();
  r.need_items(n, kCurvePointBytes, "curve point");
  for (std::uint64_t i = 0; i < n; ++i) {
    LearningCurvePoint c;
    c.decisions = r.u64();
    c.episodes = r.u64();
    c.updates = r.u64();
    c.engine_steps = r.u64();
    for (double* v : {&c.train_success, &c.eval_success, &c.eval_median_time, &c.critic_loss,
                      &c.actor_loss, &c.alpha, &c.entropy, &c.seconds, &c.decisions_per_second})
      *v = r.f64();
    curve.push_back(c);
  }
  return curve;
}

template <class State, class Config>
void write_transitions(ByteWriter& w, const std::vector<HerTransition<State, Config>>& buffer) {
  w.u64(buffer.size());
  for (const auto& t : buffer) {
    for (Eigen::Index i = 0; i < t.from.size(); ++i) w.f64(t.from[i]);
    for (Eigen::Index i = 0; i < t.to.size(); ++i) w.f64(t.to[i]);
    for (Eigen::Index i = 0; i < t.goal.size(); ++i) w.f64(t.goal[i]);
    for (Eigen::Index i = 0; i < t.action.size(); ++i)
      w.u32(std::bit_cast<std::uint32_t>(t.action[i]));
    w.u64(t.episode_end);
    w.u32(t.failed ? 1 : 0);
  }
}
/// Reads what write_transitions wrote, with `actions` entries per action; throws
/// std::runtime_error on a size that the bytes cannot hold or a bad episode end.
template <class State, class Config>
std::vector<HerTransition<State, Config>> read_transitions(ByteReader& r, int actions) {
  std::vector<HerTransition<State, Config>> buffer;
  const std::uint64_t n = r.u64();
  const std::size_t item = 8 * static_cast<std::size_t>(2 * State().size() + Config().size()) +
                           4 * static_cast<std::size_t>(actions) + 8 + 4;
  r.need_items(n, item, "transition");
  buffer.reserve(static_cast<std::size_t>(n));
  for (std::uint64_t k = 0; k < n; ++k) {
    HerTransition<State, Config> t;
    for (Eigen::Index i = 0; i < t.from.size(); ++i) t.from[i] = r.f64();
    for (Eigen::Index i = 0; i < t.to.size(); ++i) t.to[i] = r.f64();
    for (Eigen::Index i = 0; i < t.goal.size(); ++i) t.goal[i] = r.f64();
    t.action.resize(actions);
    for (int i = 0; i < actions; ++i) t.action[i] = std::bit_cast<float>(r.u32());
    t.episode_end = r.u64();
    t.failed = r.u32() != 0;
    if (t.episode_end <= k || t.episode_end > n)
      throw std::runtime_error("corrupt: transition " + std::to_string(k) +
                               " has a bad episode end");
    buffer.push_back(std::move(t));
  }
  return buffer;
}

}  // namespace detail
}  // namespace rogue
