#pragma once
/// \file
/// The goal task inside one planning scene, for the learned baselines the RoGuE paper compares
/// against: SAC+HER trained in the scene (obstacles, terrain, friction present) drives from a
/// query's start to its goal alone; H-SAC+HER learns, in the scene, which local goal to hand the
/// controller trained in the empty world.
///
/// - SceneObservation: the goal-reaching observation plus where the robot is in the scene (its
///   position scaled to [-1, 1] over the scene's bounds, and sin/cos of its heading for a planar
///   robot). A policy that only sees the goal relative to itself cannot learn a fixed scene's
///   walls; with its position it can.
/// - SceneGoalSampler: training episodes from the scene's queries' neighbourhoods (a start and a
///   goal perturbed around a query's, both valid) and from its free space (a valid start drawn
///   uniformly in the bounds, a valid goal some metres from it); judged on the queries themselves.
/// - scene_policy_template: a policy template extended by the scene's observation entries.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rogue/base/angles.hpp"
#include "rogue/base/random.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/concepts/validity.hpp"
#include "rogue/controllers/policy.hpp"
#include "rogue/learning/goal_task.hpp"

namespace rogue {

/// `base`'s observation, then the robot's position in the box [lower, upper] mapped to [-1, 1]
/// (x, y; Planar: then sin and cos of its heading, configuration entry 2; otherwise every
/// configuration entry, at most 3, is a position).
template <System S, GoalObservation<S> O, bool Planar = true>
class SceneObservation {
  static constexpr int dims = Planar ? 2 : std::min(3, int(S::Config::SizeAtCompileTime));

 public:
  static constexpr int extra = Planar ? 4 : dims;
  static constexpr int size = O::size + extra;

  SceneObservation(S system, O base, Eigen::Vector3d lower, Eigen::Vector3d upper)
      : system_(std::move(system)), base_(std::move(base)), lower_(lower), upper_(upper) {
    for (int i = 0; i < dims; ++i)
      if (!(upper_[i] > lower_[i]) || !std::isfinite(upper_[i] - lower_[i]))
        throw std::invalid_argument(
            "SceneObservation: the scene's bounds must be finite, upper > "
            "lower in every position axis");
    name_ = std::string(base_.name()) + (Planar ? "+scene_pose" : "+scene_position");
  }

  Eigen::Matrix<float, size, 1> observe(const typename S::State& x,
                                        const typename S::Config& q) const {
    Eigen::Matrix<float, size, 1> o;
    o.template head<O::size>() = base_.observe(x, q);
    const typename S::Config c = system_.to_config(x);
    for (int i = 0; i < dims; ++i)
      o[O::size + i] = static_cast<float>(2.0 * (c[i] - lower_[i]) / (upper_[i] - lower_[i]) - 1.0);
    if constexpr (Planar) {
      o[O::size + 2] = static_cast<float>(std::sin(c[2]));
      o[O::size + 3] = static_cast<float>(std::cos(c[2]));
    }
    return o;
  }
  std::string_view name() const { return name_; }

 private:
  S system_;
  O base_;
  Eigen::Vector3d lower_, upper_;
  std::string name_;
};

/// `base` with `extra` observation entries appended as they come (SceneObservation scales them).
inline Policy scene_policy_template(Policy base, int extra) {
  const Eigen::Index n = base.obs_offset.size();
  base.obs_offset.conservativeResize(n + extra);
  base.obs_scale.conservativeResize(n + extra);
  base.obs_offset.tail(extra).setZero();
  base.obs_scale.tail(extra).setOnes();
  return base;
}

struct SceneSamplerParams {
  double query_share = 0.5;    ///< episodes around a query; the rest from the free space
  double query_radius = 1.0;   ///< m: a query's start and goal are moved up to this far
  double heading_noise = 0.5;  ///< rad: ... and turned up to this much (planar robots)
  /// m: a free-space episode's goal lies this far from its start at least, and at most (0:
  /// anywhere in the bounds); the robot's own training distances make local tasks it can learn
  /// from, the queries the long ones.
  double free_min_distance = 0.0, free_max_distance = 0.0;
  int tries = 100;  ///< draws per valid configuration before falling back
};

/// Starts and goals inside one scene. `queries` are the scene's (start state, goal
/// configuration); `lower` and `upper` bound the configurations drawn (a planar robot's heading
/// entry is drawn in [-pi, pi) whatever its bounds say, when `heading_index` >= 0).
template <System S, ValidityChecker<typename S::State> V>
class SceneGoalSampler {
 public:
  using State = typename S::State;
  using Config = typename S::Config;

  SceneGoalSampler(V validity, Config lower, Config upper,
                   std::vector<std::pair<State, Config>> queries, int heading_index = 2,
                   SceneSamplerParams p = {})
      : validity_(std::move(validity)),
        lower_(std::move(lower)),
        upper_(std::move(upper)),
        queries_(std::move(queries)),
        heading_(heading_index),
        p_(p) {
    if (!(p_.query_share >= 0 && p_.query_share <= 1) || !(p_.query_radius >= 0) || p_.tries < 1 ||
        !(p_.free_min_distance >= 0) ||
        !(p_.free_max_distance == 0 || p_.free_max_distance >= p_.free_min_distance))
      throw std::invalid_argument(
          "SceneGoalSampler: query_share in [0, 1], query_radius >= 0, tries >= 1, "
          "0 <= free_min_distance <= free_max_distance (or free_max_distance 0)");
    if (queries_.empty() && p_.query_share > 0)
      throw std::invalid_argument("SceneGoalSampler: a scene without queries");
  }

  std::pair<State, Config> sample(const S& system, const GoalTaskParams&, Rng& rng) const {
    if (!queries_.empty() && rng.uniform01() < p_.query_share) {
      const auto& [start, goal] = queries_[static_cast<std::size_t>(
          rng.uniform_int(0, static_cast<std::int64_t>(queries_.size()) - 1))];
      return {system.from_config(near(system, system.to_config(start), rng)),
              near(system, goal, rng)};
    }
    const Config start = free_config(system, rng);
    return {system.from_config(start), free_goal(system, start, rng)};
  }

  std::vector<std::pair<State, Config>> evaluation_episodes() const { return queries_; }

 private:
  bool valid_config(const S& system, const Config& q) const {
    const State x = system.from_config(q);
    return state_admissible(system, x) && validity_.is_valid(x);
  }
  /// A valid configuration within query_radius (and heading_noise) of q; q itself after `tries`.
  Config near(const S& system, const Config& q, Rng& rng) const {
    for (int t = 0; t < p_.tries; ++t) {
      Config c = q;
      for (Eigen::Index i = 0; i < c.size(); ++i)
        c[i] += i == heading_ ? rng.uniform(-p_.heading_noise, p_.heading_noise)
                              : rng.uniform(-p_.query_radius, p_.query_radius);
      if (heading_ >= 0) c[heading_] = wrap_angle(c[heading_]);
      if (valid_config(system, c)) return c;
    }
    return q;
  }
  /// A valid goal at free_min_distance..free_max_distance (in position) from `start`, inside the
  /// bounds; anywhere when no such goal is found in many draws.
  Config free_goal(const S& system, const Config& start, Rng& rng) const {
    if (p_.free_max_distance == 0) return free_config(system, rng);
    for (int t = 0; t < 100 * p_.tries; ++t) {
      Config c = start;
      const double r = rng.uniform(p_.free_min_distance, p_.free_max_distance);
      const double azimuth = rng.angle();
      if (heading_ >= 0 || c.size() < 3) {
        c[0] += r * std::cos(azimuth);
        c[1] += r * std::sin(azimuth);
        if (heading_ >= 0) c[heading_] = rng.angle();
      } else {  // a point in space: a uniform direction on the sphere
        const double z = rng.uniform(-1.0, 1.0), rho = std::sqrt(1 - z * z);
        c[0] += r * rho * std::cos(azimuth);
        c[1] += r * rho * std::sin(azimuth);
        c[2] += r * z;
      }
      bool inside = true;
      for (Eigen::Index i = 0; i < c.size(); ++i)
        inside = inside && (i == heading_ || (c[i] >= lower_[i] && c[i] <= upper_[i]));
      if (inside && valid_config(system, c)) return c;
    }
    return free_config(system, rng);
  }
  Config free_config(const S& system, Rng& rng) const {
    for (int t = 0; t < 100 * p_.tries; ++t) {
      Config c = lower_;
      for (Eigen::Index i = 0; i < c.size(); ++i)
        c[i] = i == heading_ ? rng.angle() : rng.uniform(lower_[i], upper_[i]);
      if (valid_config(system, c)) return c;
    }
    throw std::runtime_error("SceneGoalSampler: no valid configuration in " +
                             std::to_string(100 * p_.tries) +
                             " draws (is the scene all obstacle?)");
  }

  V validity_;
  Config lower_, upper_;
  std::vector<std::pair<State, Config>> queries_;
  int heading_;
  SceneSamplerParams p_;
};

}  // namespace rogue
