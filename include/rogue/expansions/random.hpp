#pragma once
/// \file
/// Random expansion: a blossom of `count` random (control, duration) pairs.
///
/// Durations are drawn uniformly in whole integration steps between min_duration and
/// max_duration seconds (one unit, seconds, for every expansion; the original driver mixed steps
/// and seconds). A segment that enters the goal region stops there.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "rogue/base/steps.hpp"
#include "rogue/expansions/expansion.hpp"

namespace rogue {

struct RandomExpansionParams {
  double min_duration = 0.1;  ///< s
  double max_duration = 1.0;  ///< s
};

class RandomExpansion {
 public:
  RandomExpansion() : RandomExpansion(RandomExpansionParams{}) {}
  explicit RandomExpansion(RandomExpansionParams p) : p_(p) {
    if (!(p_.min_duration > 0) || !(p_.max_duration >= p_.min_duration))
      throw std::invalid_argument("RandomExpansion: need 0 < min_duration <= max_duration");
  }
  const RandomExpansionParams& params() const { return p_; }

  template <class P, class Prop>
  void expand(const P& problem, const ExpansionRequest<typename P::State>& req, Rng& rng,
              Prop& propagator,
              std::vector<Candidate<typename P::State, typename P::Control>>& out) const {
    const double dt = problem.system.time_step();
    const int lo = at_least_one_step(p_.min_duration, dt, "RandomExpansionParams.min_duration");
    const int hi =
        std::max(lo, at_least_one_step(p_.max_duration, dt, "RandomExpansionParams.max_duration"));
    for (int i = 0; i < req.count && !req.stop_before(i, propagator); ++i) {
      const auto u = problem.system.sample_control(rng);
      const int steps = static_cast<int>(rng.uniform_int(lo, hi));
      const auto r = propagator.apply_until(req.state, u, steps,
                                            [&](const auto& x) { return problem.in_goal(x); });
      append_candidate(out, u, r);
    }
  }

 private:
  RandomExpansionParams p_;
};

}  // namespace rogue
