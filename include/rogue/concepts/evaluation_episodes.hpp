#pragma once
/// \file
/// The EvaluationEpisodes capability of a goal sampler (the sampler SacHer draws training goals
/// from): it names the episodes the trained controller is judged on, e.g. a scene's queries.
///
/// `s.evaluation_episodes()` -> std::vector<std::pair<State, Config>>: start states and goal
/// configurations. A sampler without it is judged on goals drawn from a seed. Model: the scene
/// sampler of learning/scene_task.hpp. User: SacHer::evaluate (learning/sac_her.hpp).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <concepts>
#include <utility>
#include <vector>

namespace rogue {

template <class Sampler, class State, class Config>
concept EvaluationEpisodes = requires(const Sampler& s) {
  { s.evaluation_episodes() } -> std::convertible_to<std::vector<std::pair<State, Config>>>;
};

}  // namespace rogue
