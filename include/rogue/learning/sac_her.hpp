#pragma once
/// \file
/// Training a goal-reaching policy with SAC and Hindsight Experience Replay, for any System.
///
/// The task (learning/goal_task.hpp): start at rest, a sampled goal, by default an empty world.
/// Each decision holds one control for `control_period`; the transition ends early when the robot
/// enters B(goal, eps), which ends the episode (a true terminal: the reward is 0 there and -1 for
/// every other decision); otherwise the episode is cut after T_max (not terminal). This is
/// exactly how StepPropagator's rollout runs a controller, so what is trained is what the roadmap
/// builder and the RoGuE expansion use.
///
/// In a scene (learning/goal_environment.hpp, learning/scene_task.hpp) an invalid state ends the
/// episode as a failure: a terminal with reward -1 / (1 - gamma), the return of never arriving,
/// whatever the goal. With LocalGoalControl the action is a local goal for another controller:
/// the hierarchical policy. Every dynamics step is counted (engine_steps(), the learning curve).
///
/// HER, "future" strategy (Andrychowicz et al. 2017): a sampled transition keeps its goal with
/// probability 1 / (k + 1); otherwise its goal becomes the configuration reached at the end of a
/// uniformly chosen transition at or after it in the same episode, and reward and terminal flag
/// are recomputed for that goal from the transition's end state. The replay buffer keeps every
/// transition of the run (some 150 bytes each for a planar robot).
///
/// Reproducible: one seed drives the goals, the exploration and the batches, evaluation draws
/// its goals from a separate fixed stream, and a run resumed from a checkpoint continues exactly
/// as the uninterrupted run would (checkpoints are taken between episodes and hold every network,
/// optimiser, the replay buffer and the generator state). Checkpoints are written atomically.

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rogue/base/binary_file.hpp"
#include "rogue/base/fingerprint.hpp"
#include "rogue/base/random.hpp"
#include "rogue/concepts/distance.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/controllers/policy.hpp"
#include "rogue/learning/goal_environment.hpp"
#include "rogue/learning/goal_task.hpp"
#include "rogue/learning/sac.hpp"
#include "rogue/learning/training_record.hpp"

namespace rogue {

struct HerTrainParams {
  std::uint64_t decisions = 200'000;       ///< environment decisions (transitions) in all
  std::uint64_t max_engine_steps = 0;      ///< and stop once training took this many (0: no cap)
  std::uint64_t random_decisions = 2'000;  ///< uniform random actions before the policy acts
  int updates_per_decision = 1;            ///< gradient updates per decision after warm-up
  int batch_size = 256;
  int relabel_k = 4;  ///< HER future: relabelled with probability k/(k+1)
  std::uint64_t seed = 1;
  std::uint64_t eval_every = 10'000;  ///< decisions between evaluations (0: never)
  int eval_episodes = 200;
  std::uint64_t eval_seed = 0x5EED;           ///< goals of every evaluation (the same each time)
  std::filesystem::path checkpoint{};         ///< resume from / save to here; empty: none
  std::uint64_t checkpoint_every = 25'000;    ///< decisions between checkpoints
  bool progress = false;                      ///< a line on stderr every few seconds
  const std::atomic<bool>* cancel = nullptr;  ///< stops between episodes, after a checkpoint
};

template <System S, GoalObservation<S> O, class Metric, class Sampler = PlanarGoalSampler,
          class Act = DirectControl, class V = EmptyWorld>
requires Distance<Metric, typename S::Config>
class HerTrainer {
 public:
  using State = typename S::State;
  using Config = typename S::Config;
  using Environment = GoalEnvironment<S, Metric, Act, V>;
  using Episode = typename Environment::Episode;

  /// `policy` supplies the observation normalisation, the action box and the fingerprint; its
  /// network is replaced by the trained actor. `act` and `validity`: see goal_environment.hpp.
  HerTrainer(S system, O observation, Metric metric, Policy policy, SacParams sac,
             GoalTaskParams task, HerTrainParams train, Sampler sampler = {}, Act act = {},
             V validity = {})
      : env_(std::move(system), std::move(metric), task, std::move(act), std::move(validity)),
        observation_(std::move(observation)),
        template_(std::move(policy)),
        task_(task),
        p_(std::move(train)),
        sampler_(std::move(sampler)),
        rng_(p_.seed) {
    if (p_.batch_size < 1 || p_.relabel_k < 0 || p_.updates_per_decision < 0)
      throw std::invalid_argument("HerTrainer: batch_size >= 1, relabel_k >= 0, updates >= 0");
    const int m = static_cast<int>(template_.action_low.size());
    if (template_.obs_offset.size() != O::size || template_.obs_scale.size() != O::size ||
        template_.action_high.size() != m || m < 1)
      throw std::invalid_argument("HerTrainer: the policy's scaling does not match " +
                                  std::to_string(O::size) + " observations and its action box");
    template_.fingerprint.set("observation", std::string(observation_.name()));
    task_.describe(template_.fingerprint);
    if (std::isinf(sac.target_min) && std::isinf(sac.target_max)) {
      // Returns of -1 per step until a terminal 0 lie in [-1 / (1 - gamma), 0].
      sac.target_min = -1.0 / (1.0 - sac.gamma);
      sac.target_max = 0.0;
    }
    agent_ = SacAgent(O::size, m, std::move(sac), rng_);
    if (!p_.checkpoint.empty() && std::filesystem::exists(p_.checkpoint)) load_checkpoint();
  }

  /// Trains to `decisions` or `max_engine_steps` (a resumed run's count too); false: cancelled.
  bool train() {
    const auto t0 = std::chrono::steady_clock::now();
    const double seconds_before = curve_.empty() ? 0.0 : curve_.back().seconds;
    auto elapsed = [&] {
      return seconds_before +
             std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    double last_print = -1e9;
    std::uint64_t next_eval = next_multiple(decisions_, p_.eval_every);
    std::uint64_t next_ckpt = next_multiple(decisions_, p_.checkpoint_every);
    // Rates count training decisions only: the random warm-up (no gradient updates) runs orders
    // of magnitude faster and evaluations are no decisions, so both are left out of the window.
    std::uint64_t window_decisions = decisions_;
    double window_start = elapsed();
    bool warmed_up = decisions_ >= p_.random_decisions;
    rate_from_ = {decisions_, elapsed()};
    while (decisions_ < p_.decisions &&
           (p_.max_engine_steps == 0 || engine_steps_ < p_.max_engine_steps)) {
      if (p_.cancel && p_.cancel->load()) {
        save_checkpoint_if_asked();
        return false;
      }
      run_episode();
      if (!warmed_up && decisions_ >= p_.random_decisions) {
        warmed_up = true;
        window_decisions = decisions_;
        window_start = elapsed();
        rate_from_ = {decisions_, window_start};
      }
      if (p_.eval_every && decisions_ >= next_eval) {
        LearningCurvePoint c = point(elapsed(), window_decisions, window_start);
        const ControllerEvaluation e = evaluate(p_.eval_episodes, p_.eval_seed);
        c.eval_success = e.success_rate();
        c.eval_median_time = e.median_time_to_reach;
        curve_.push_back(c);
        window_decisions = decisions_;
        window_start = elapsed();
        next_eval = next_multiple(decisions_, p_.eval_every);
        if (p_.progress) print(c, true, elapsed());
      }
      if (p_.checkpoint_every && decisions_ >= next_ckpt) {
        save_checkpoint_if_asked();
        next_ckpt = next_multiple(decisions_, p_.checkpoint_every);
      }
      if (p_.progress && elapsed() - last_print > 5.0) {
        last_print = elapsed();
        print(point(elapsed(), window_decisions, window_start), false, elapsed());
      }
    }
    save_checkpoint_if_asked();
    return true;
  }

  /// The trained policy: the actor with the template's scaling and fingerprint.
  Policy policy() const {
    Policy p = template_;
    p.net = agent_.actor();
    p.fingerprint.set("trained_decisions", decisions_);
    return p;
  }
  PolicyController<S, O> controller() const requires std::same_as<Act, DirectControl> {
    return PolicyController<S, O>(env_.system(), observation_, policy());
  }

  /// The deterministic policy on the sampler's evaluation episodes when it names them, else on
  /// `episodes` goals drawn from `seed`. In the empty world with direct control this is
  /// evaluate_controller (the controller evaluation of `rogue controller eval`).
  ControllerEvaluation evaluate(int episodes, std::uint64_t seed) const {
    constexpr bool named = EvaluationEpisodes<Sampler, State, Config>;
    if constexpr (!named && std::is_same_v<Act, DirectControl> && std::is_same_v<V, EmptyWorld>) {
      return evaluate_controller(env_.system(), controller(), env_.metric(), task_, episodes, seed,
                                 sampler_);
    } else {
      std::vector<std::pair<State, Config>> tasks;
      if constexpr (named) {
        tasks = sampler_.evaluation_episodes();
      } else {
        Rng rng(seed);
        for (int i = 0; i < episodes; ++i)
          tasks.push_back(sampler_.sample(env_.system(), task_, rng));
      }
      const Policy pol = policy();
      std::vector<double> times;
      for (const auto& [x0, g] : tasks)
        if (const Episode r = drive(pol, x0, g); r.reached) times.push_back(r.duration);
      return evaluation_of(static_cast<int>(tasks.size()), std::move(times));
    }
  }

  /// The deterministic policy `pol` (policy() or a loaded one) from x0 toward g, as trained.
  Episode drive(const Policy& pol, const State& x0, const Config& g) const {
    Environment env = env_;  // its action map may hold a stateful controller
    return env.drive(x0, g, [&](const State& x, const Config& q) {
      return Eigen::VectorXd(pol.act(observation_.observe(x, q)));
    });
  }

  const std::vector<LearningCurvePoint>& curve() const { return curve_; }
  std::uint64_t decisions() const { return decisions_; }
  std::uint64_t episodes() const { return episodes_; }
  /// Dynamics steps (engine calls) of training so far, evaluations not included.
  std::uint64_t engine_steps() const { return engine_steps_; }
  const SacAgent& agent() const { return agent_; }

 private:
  using Transition = HerTransition<State, Config>;

  static std::uint64_t next_multiple(std::uint64_t v, std::uint64_t every) {
    return every ? (v / every + 1) * every : std::numeric_limits<std::uint64_t>::max();
  }

  bool in_goal(const State& x, const Config& g) const { return env_.in_goal(x, g); }
  Eigen::VectorXf normalised_observation(const State& x, const Config& g) const {
    return Eigen::VectorXf(template_.normalise(observation_.observe(x, g)));
  }

  void run_episode() {
    auto [x, goal] = sampler_.sample(env_.system(), task_, rng_);
    const int m = agent_.action_size();
    std::vector<Transition> episode;
    bool reached = in_goal(x, goal), failed = false;
    for (int t = 0; t < task_.horizon() && !reached && !failed; ++t) {
      Eigen::VectorXf a(m);
      if (decisions_ < p_.random_decisions) {
        for (int i = 0; i < m; ++i) a[i] = static_cast<float>(rng_.uniform(-1.0, 1.0));
      } else {
        a = agent_.sample_action(normalised_observation(x, goal), rng_);
      }
      const auto d = env_.decide(x, goal, Eigen::VectorXd(template_.scale_action(a)));
      engine_steps_ += static_cast<std::uint64_t>(d.steps);
      reached = d.reached;
      failed = d.failed;
      episode.push_back({x, d.end, goal, a, 0, failed});
      x = d.end;
      ++decisions_;
      if (decisions_ > p_.random_decisions &&
          buffer_.size() + episode.size() >= static_cast<std::size_t>(p_.batch_size))
        for (int k = 0; k < p_.updates_per_decision; ++k) update();
    }
    const std::uint64_t end = buffer_.size() + episode.size();
    for (Transition& tr : episode) {
      tr.episode_end = end;
      buffer_.push_back(std::move(tr));
    }
    ++episodes_;
    recent_.push_back(reached ? 1 : 0);
    if (recent_.size() > 100) recent_.pop_front();
  }

  /// One SAC update on a batch from the buffer (a transition enters it at its episode's end: HER).
  void update() {
    if (buffer_.empty()) return;
    const int n = p_.batch_size, m = agent_.action_size();
    SacBatch b;
    b.obs.resize(O::size, n);
    b.next_obs.resize(O::size, n);
    b.action.resize(m, n);
    b.reward.resize(n);
    b.done.resize(n);
    const double keep = 1.0 / (p_.relabel_k + 1.0);
    const auto failure_reward = static_cast<float>(-1.0 / (1.0 - agent_.params().gamma));
    for (int j = 0; j < n; ++j) {
      const auto i = static_cast<std::size_t>(
          rng_.uniform_int(0, static_cast<std::int64_t>(buffer_.size()) - 1));
      const Transition& tr = buffer_[i];
      Config g = tr.goal;
      if (rng_.uniform01() >= keep) {
        const auto f = static_cast<std::size_t>(rng_.uniform_int(
            static_cast<std::int64_t>(i), static_cast<std::int64_t>(tr.episode_end) - 1));
        g = env_.system().to_config(buffer_[f].to);
      }
      const bool done = tr.failed || in_goal(tr.to, g);
      b.obs.col(j) = template_.normalise(observation_.observe(tr.from, g));
      b.next_obs.col(j) = template_.normalise(observation_.observe(tr.to, g));
      b.action.col(j) = tr.action;
      b.reward[j] = tr.failed ? failure_reward : done ? 0.0f : -1.0f;
      b.done[j] = done ? 1.0f : 0.0f;
    }
    const SacLosses l = agent_.update(b, rng_);
    loss_sum_.critic += l.critic;
    loss_sum_.actor += l.actor;
    loss_sum_.alpha += l.alpha;
    loss_sum_.entropy += l.entropy;
    ++loss_count_;
  }

  LearningCurvePoint point(double seconds, std::uint64_t window_decisions, double window_start) {
    LearningCurvePoint c;
    c.decisions = decisions_;
    c.episodes = episodes_;
    c.updates = agent_.updates();
    c.engine_steps = engine_steps_;
    double s = 0;
    for (int r : recent_) s += r;
    c.train_success = recent_.empty() ? 0.0 : s / static_cast<double>(recent_.size());
    if (loss_count_) {
      c.critic_loss = loss_sum_.critic / static_cast<double>(loss_count_);
      c.actor_loss = loss_sum_.actor / static_cast<double>(loss_count_);
      c.alpha = loss_sum_.alpha / static_cast<double>(loss_count_);
      c.entropy = loss_sum_.entropy / static_cast<double>(loss_count_);
    } else {
      c.alpha = agent_.alpha();
    }
    loss_sum_ = {};
    loss_count_ = 0;
    c.seconds = seconds;
    const double dt = seconds - window_start;
    c.decisions_per_second = dt > 0 ? static_cast<double>(decisions_ - window_decisions) / dt : 0.0;
    return c;
  }

  /// The progress line, with the rate and ETA (evaluations included) since the warm-up ended.
  void print(const LearningCurvePoint& c, bool eval, double now) const {
    const auto [d0, t0] = rate_from_;
    const double rate = decisions_ >= p_.random_decisions && decisions_ > d0 && now > t0
                            ? static_cast<double>(decisions_ - d0) / (now - t0)
                            : std::numeric_limits<double>::quiet_NaN();
    const auto line =
        describe_training_progress(c, p_.decisions, rate, now, eval, p_.max_engine_steps);
    std::fprintf(stderr, "%s\n", line.c_str());
  }

  // ---- checkpoints ------------------------------------------------------------------------
  static constexpr std::string_view kMagic{"ROGUESAC", 8};
  static constexpr std::uint32_t kVersion = 2;  ///< 2: engine steps, failed transitions

  /// What a checkpoint must match to be resumed: the policy fingerprint plus the training setup.
  Fingerprint checkpoint_fingerprint() const {
    Fingerprint fp = template_.fingerprint;
    const SacParams& s = agent_.params();
    fp.set("sac.hidden",
           detail::format_values(Eigen::Map<const Eigen::VectorXi>(
                                     s.hidden.data(), static_cast<Eigen::Index>(s.hidden.size()))
                                     .cast<double>()));
    fp.set("sac.activation", std::string(to_string(s.activation)));
    fp.set("sac.gamma", s.gamma);
    fp.set("sac.tau", s.tau);
    fp.set("sac.learning_rates",
           detail::format_values(Eigen::Vector3d(s.actor_learning_rate, s.critic_learning_rate,
                                                 s.alpha_learning_rate)));
    fp.set("train.seed", p_.seed);
    fp.set("train.batch_size", p_.batch_size);
    fp.set("train.relabel_k", p_.relabel_k);
    fp.set("train.random_decisions", p_.random_decisions);
    fp.set("train.updates_per_decision", p_.updates_per_decision);
    return fp;
  }

  void save_checkpoint_if_asked() {
    if (p_.checkpoint.empty()) return;
    detail::ByteWriter w;
    w.header(kMagic, kVersion, 0);
    w.fingerprint(checkpoint_fingerprint());
    w.u64(decisions_);
    w.u64(episodes_);
    w.u64(agent_.updates());
    w.u64(engine_steps_);
    w.text(rng_.save_state());
    detail::write_agent(w, agent_);
    w.u64(recent_.size());
    for (int r : recent_) w.u32(static_cast<std::uint32_t>(r));
    detail::write_curve(w, curve_);
    detail::write_transitions(w, buffer_);
    const std::string image = w.seal();
    try {
      detail::write_file_atomically(p_.checkpoint, image);
    } catch (const std::runtime_error& e) {
      throw CheckpointError(p_.checkpoint, e.what());
    }
  }

  void load_checkpoint() {
    const std::filesystem::path& path = p_.checkpoint;
    std::string data;
    try {
      data = detail::read_whole_file(path, "checkpoint");
    } catch (const std::runtime_error& e) {
      throw CheckpointError(path, e.what());
    }
    auto fail = [&](const std::string& what) { return CheckpointError(path, what); };
    if (data.size() < 32 || std::string_view(data).substr(0, 8) != kMagic)
      throw fail("not a rogue training checkpoint (no \"ROGUESAC\" magic)");
    const std::string_view all(data);
    detail::ByteReader h(all, 8);
    if (h.u32() != kVersion) throw fail("unsupported checkpoint version");
    std::string_view body;
    try {
      body = detail::verified_body(all, 24);
    } catch (const std::runtime_error& e) {
      throw fail(e.what());
    }
    try {
      detail::ByteReader r(body, 24);
      const Fingerprint fp = r.fingerprint();
      const auto diff = fingerprint_mismatches(fp, checkpoint_fingerprint());
      if (!diff.empty()) {
        std::string s = "made for another training run: ";
        for (std::size_t i = 0; i < diff.size(); ++i) s += (i ? "; " : "") + diff[i];
        throw std::runtime_error(s);
      }
      decisions_ = r.u64();
      episodes_ = r.u64();
      const std::uint64_t updates = r.u64();
      engine_steps_ = r.u64();
      rng_.restore_state(r.text("the generator state"));
      detail::read_agent(r, agent_);
      agent_.update_count() = updates;
      recent_.clear();
      const std::uint64_t nr = r.u64();
      r.need_items(nr, 4, "recent episode");
      for (std::uint64_t i = 0; i < nr; ++i) recent_.push_back(static_cast<int>(r.u32()));
      curve_ = detail::read_curve(r);
      buffer_ = detail::read_transitions<State, Config>(r, agent_.action_size());
      if (r.position() != body.size()) throw std::runtime_error("corrupt: unread bytes");
    } catch (const std::exception& e) {
      throw fail(e.what());
    }
  }

  Environment env_;
  O observation_;
  Policy template_;
  GoalTaskParams task_;
  HerTrainParams p_;
  Sampler sampler_;
  Rng rng_;
  SacAgent agent_;
  std::vector<Transition> buffer_;
  std::deque<int> recent_;
  std::vector<LearningCurvePoint> curve_;
  std::uint64_t decisions_ = 0, episodes_ = 0, engine_steps_ = 0;
  std::pair<std::uint64_t, double> rate_from_{};  ///< (decisions, s) the training rate counts from
  SacLosses loss_sum_;
  std::uint64_t loss_count_ = 0;
};

}  // namespace rogue
