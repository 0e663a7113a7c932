#pragma once
/// \file
/// The System role: deterministic dynamics with a configuration map.
///
/// A System is built from small concepts so that a type which fails tells you which piece it
/// misses. Notation: `s` a const System, `x` a State, `u` a Control, `q` a Config, `dt` a duration
/// in seconds, `rng` a rogue::Rng.
///
/// Associated types: `State`, `Control`, `Config` (fixed-size Eigen vectors in our systems).
///
/// Valid expressions and semantics:
/// - `s.step(x, u, dt)` -> State: integrate the dynamics for dt (one integration step; the
///   propagator calls it with `s.time_step()`); deterministic, `step(x, u, 0) == x`.
/// - `s.time_step()` -> double: the fixed integration step in seconds.
/// - `s.to_config(x)` -> Config (M) and `s.from_config(q)` -> State (M^-1, at rest).
/// - `s.sample_control(rng)` -> Control within bounds; `s.control_in_bounds(u)` -> bool.
/// - `s.sample_state(q, rng)` -> State at configuration q with velocities drawn within bounds.
/// - `s.state_metric()` -> an AxisDecomposableDistance over State (tree nearest neighbours).
/// - `s.config_metric()` -> a Distance over Config (the default goal test).
/// - `s.max_speed()` -> double > 0: an upper bound on the speed in the config metric's position
///   units per second, used for admissible time heuristics.
/// - `s.name()` -> something convertible to std::string_view, used in reports and fingerprints.
///
/// Optional capabilities, detected where used:
/// - `s.state_components()`, `s.control_components()` -> a range of Component (name and unit of
///   each entry): plan writers label their columns with them (x0, x1, ... and u0, ... otherwise).
/// - `s.state_in_bounds(x)` -> bool: false for a state outside the system's own state bounds
///   (velocity bounds as constraints, e.g. Dynobench's unicycle2). StepPropagator refuses such a
///   state like a collision, and Problem::check refuses such a start; state_admissible(s, x) is
///   true for systems without it.
/// - `s.max_travel_from_rest(t)` -> double: a hard bound on the position distance (config metric
///   units) covered within t seconds from rest, which also declares max_speed() a hard bound on
///   every step's motion (the planar vehicles; not a physics engine, whose speed has no hard
///   limit). The roadmap builder then tries fewer pairs and stops rollouts that can no longer
///   arrive in time (roadmap/builder.hpp); max_travel_from_rest(s, t) is max_speed() x t for
///   systems without it.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <cmath>
#include <concepts>
#include <stdexcept>
#include <string>
#include <string_view>

#include "rogue/base/finite.hpp"
#include "rogue/base/random.hpp"
#include "rogue/concepts/distance.hpp"

namespace rogue {

/// The name and unit of one entry of a state or control vector, for self-describing outputs.
struct Component {
  std::string_view name;
  std::string_view unit;
};

template <class S>
concept HasSystemTypes = requires {
  typename S::State;
  typename S::Control;
  typename S::Config;
};

template <class S>
concept SteppableSystem = HasSystemTypes<S> &&
    requires(const S& s, const typename S::State& x, const typename S::Control& u, double dt) {
  { s.step(x, u, dt) } -> std::same_as<typename S::State>;
  { s.time_step() } -> std::convertible_to<double>;
};

template <class S>
concept ConfigMappedSystem = HasSystemTypes<S> &&
    requires(const S& s, const typename S::State& x, const typename S::Config& q) {
  { s.to_config(x) } -> std::same_as<typename S::Config>;
  { s.from_config(q) } -> std::same_as<typename S::State>;
};

template <class S>
concept SamplingSystem = HasSystemTypes<S> &&
    requires(const S& s, const typename S::Control& u, const typename S::Config& q, Rng& rng) {
  { s.sample_control(rng) } -> std::same_as<typename S::Control>;
  { s.control_in_bounds(u) } -> std::same_as<bool>;
  { s.sample_state(q, rng) } -> std::same_as<typename S::State>;
};

template <class S>
concept MeasuredSystem = HasSystemTypes<S> && requires(const S& s) {
  { s.state_metric() } -> AxisDecomposableDistance<typename S::State>;
  { s.config_metric() } -> Distance<typename S::Config>;
  { s.max_speed() } -> std::convertible_to<double>;
  { s.name() } -> std::convertible_to<std::string_view>;
};

template <class S>
concept System = std::copy_constructible<S> && SteppableSystem<S> && ConfigMappedSystem<S> &&
    SamplingSystem<S> && MeasuredSystem<S>;

/// The system's own state bounds hold for x (always, for a system without `state_in_bounds`).
template <class S>
bool state_admissible(const S& s, const typename S::State& x) {
  if constexpr (requires {
                  { s.state_in_bounds(x) } -> std::convertible_to<bool>;
                })
    return s.state_in_bounds(x);
  else
    return true;
}

template <class S>
concept HasTravelBound = requires(const S& s, double t) {
  { s.max_travel_from_rest(t) } -> std::convertible_to<double>;
};

/// s.max_travel_from_rest(t) when the system has it, else s.max_speed() x t. A declared bound
/// that is NaN or negative throws std::invalid_argument naming the system and t: the builder
/// prunes with it, and either would silently drop every edge (+inf, no bound, is allowed).
template <class S>
double max_travel_from_rest(const S& s, double t) {
  if constexpr (HasTravelBound<S>) {
    const double d = static_cast<double>(s.max_travel_from_rest(t));
    if (!kNonNegativeOrUnlimited.admits(d))
      throw std::invalid_argument(std::string(std::string_view(s.name())) +
                                  ".max_travel_from_rest(" + detail::format_double(t) +
                                  "): " + number_problem(d, kNonNegativeOrUnlimited));
    return d;
  } else {
    return static_cast<double>(s.max_speed()) * t;
  }
}

/// The longest distance covered within t seconds by a discrete-time system that starts at rest,
/// whose speed changes by at most max_accel x dt a step and never exceeds max_speed, and whose
/// position moves each step by dt times the speed it had before the step (explicit Euler): the
/// speed before step k is at most min(max_speed, k max_accel dt). Steps are counted up, so a t
/// between two steps gets the longer bound.
inline double euler_travel_from_rest(double max_speed, double max_accel, double dt, double t) {
  if (!(t > 0)) return 0.0;
  const double steps = std::ceil(t / dt - 1e-9);
  // Steps 0..m ramp up (speed k a dt before step k), the remaining ones run at max_speed.
  const double m = std::min(steps - 1.0, std::floor(max_speed / (max_accel * dt)));
  const double ramp = max_accel * dt * dt * m * (m + 1.0) / 2.0;
  return ramp + (steps - 1.0 - m) * max_speed * dt;
}

template <System S>
using StateOf = typename S::State;
template <System S>
using ControlOf = typename S::Control;
template <System S>
using ConfigOf = typename S::Config;

}  // namespace rogue
