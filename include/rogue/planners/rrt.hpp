#pragma once
/// \file
/// RRT for kinodynamic systems.
/// S. M. LaValle and J. J. Kuffner, "Randomized Kinodynamic Planning", IJRR 20(5), 2001.
///
/// Each iteration samples a state (the goal configuration, at rest, with probability goal_bias),
/// takes the nearest tree node and expands it once: with `blossom` > 1 candidates, the valid one
/// whose end is closest to the sample is kept. RRT keeps growing after its first solution and
/// records every cheaper one it happens to find, but it is not asymptotically optimal.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cstdint>
#include <limits>
#include <stdexcept>

#include "rogue/planners/tree.hpp"

namespace rogue {

struct RrtParams {
  int blossom = 1;          ///< candidates per expansion
  double goal_bias = 0.05;  ///< probability of sampling the goal

  /// Throws std::invalid_argument naming the field out of range.
  void check() const {
    if (blossom < 1) throw std::invalid_argument("RrtParams.blossom must be >= 1");
    if (!(goal_bias >= 0 && goal_bias <= 1))
      throw std::invalid_argument("RrtParams.goal_bias must be in [0, 1]");
  }
};

/// Constructed as Rrt(problem, params = {}, expansion = {}, seed = 1, improver = {}) (the tree
/// base's constructor).
template <class ProblemT, class... Options>
class Rrt : public detail::TreePlannerBase<ProblemT, RrtParams, Options...> {
  using Base = detail::TreePlannerBase<ProblemT, RrtParams, Options...>;

 public:
  using Base::Base;

  typename Base::SolutionType solve(const Budget& budget) {
    return this->run(budget, [this](const detail::Stopwatch& clock) { iterate(clock); });
  }

 private:
  void iterate(const detail::Stopwatch& clock) {
    ++this->stats_.iterations;
    auto& rng = this->rng_;
    const auto& problem = this->problem_;
    const typename Base::State sample = rng.uniform01() < this->params_.goal_bias
                                            ? problem.system.from_config(problem.goal)
                                            : problem.sample_state(rng);
    const auto parent = static_cast<std::int32_t>(this->nn_.nearest(sample)->id);
    auto& node = this->nodes_[parent];
    this->scratch_.clear();
    this->expansion_.expand(
        problem,
        ExpansionRequest<typename Base::State>{node.state, node.expansions, this->params_.blossom,
                                               &this->blossom_stop_},
        rng, this->propagator_, this->scratch_);
    ++node.expansions;
    const typename Base::CandidateType* best = nullptr;
    double best_distance = std::numeric_limits<double>::infinity();
    for (const auto& c : this->scratch_) {
      if (!c.valid) {
        ++this->stats_.candidates_invalid;
        continue;
      }
      const double d = this->metric_.distance(c.end, sample);
      if (d < best_distance) {
        best_distance = d;
        best = &c;
      }
    }
    if (!best) return;
    const std::int32_t id = this->add_node(best->end, parent, best->segments, best->duration);
    this->consider_goal(id, clock);
  }
};

}  // namespace rogue
