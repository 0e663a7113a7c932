#pragma once
/// \file
/// Conformance kit: run it on your own System (and Controller) to check the laws the planners rely
/// on. Framework-free: it returns a report you can assert on in doctest, GoogleTest or a script.
/// Each failure names the law and the values that break it, e.g.
///
///   my_car trial 5: step(x, u, 0) is not x: x = [1, 2, 0.3, 0, 0], u = [0.1, -0.2],
///   got [1.3, 2, 0.3, 0, 0], distance 0.3
///
/// (vectors at full precision, so two values that differ in the last digit print differently;
/// distances in the system's own metric, to 6 significant digits).
///
///   auto report = rogue::check_system(MySystem{}, {.trials = 200});
///   REQUIRE_MESSAGE(report.ok(), report.str());
///   auto creport = rogue::check_controller(MySystem{}, MyController{}, {});
///   REQUIRE_MESSAGE(creport.ok(), creport.str());

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rogue/base/fingerprint.hpp"
#include "rogue/base/finite.hpp"
#include "rogue/base/random.hpp"
#include "rogue/concepts/controller.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/environment/empty_world.hpp"
#include "rogue/propagation/propagator.hpp"

namespace rogue {

struct ConformanceReport {
  std::vector<std::string> failures;
  bool ok() const { return failures.empty(); }
  std::string str() const {
    std::ostringstream o;
    for (const auto& f : failures) o << f << '\n';
    return o.str();
  }
};

struct ConformanceParams {
  int trials = 200;
  std::uint64_t seed = 1;
  double config_extent = 5.0;  ///< configurations are sampled in [-extent, extent] per axis
};

namespace detail {
template <class V>
V random_vector(const V& like, Rng& rng, double extent) {
  V v = like;
  for (int i = 0; i < v.size(); ++i) v[i] = rng.uniform(-extent, extent);
  return v;
}

/// "[a, b, c]", each value the shortest text that reads back as the same double.
template <class V>
std::string law_values(const V& v) {
  std::string s = "[";
  for (int i = 0; i < static_cast<int>(v.size()); ++i)
    s += (i ? ", " : "") + format_double(static_cast<double>(v[i]));
  return s + "]";
}

/// A distance or metric value as a failure reports it: 6 significant digits.
inline std::string law_number(double d) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", d);
  return b;
}
}  // namespace detail

/// Checks: step with zero duration is the identity; step is deterministic; sampled controls are in
/// bounds; sampled states map back to their configuration; M(M^-1(q)) = q; both metrics are
/// non-negative, symmetric and zero on equal points; states stay finite over random steps; for a
/// system with max_travel_from_rest, random motions from rest stay within it and every step within
/// max_speed() dt.
template <System S>
ConformanceReport check_system(const S& s, ConformanceParams p = {}) {
  ConformanceReport r;
  Rng rng(p.seed);
  auto fail = [&](int trial, const std::string& what) {
    if (r.failures.size() < 20)
      r.failures.push_back(std::string(s.name()) + " trial " + std::to_string(trial) + ": " + what);
  };
  const auto cm = s.config_metric();
  const auto sm = s.state_metric();
  using detail::law_number, detail::law_values;
  // Only its shape is read (random_vector fills a copy), but an Eigen vector made with {} holds
  // indeterminate values that GCC warns about: set them.
  typename S::Config like{};
  for (auto& v : like) v = 0.0;
  for (int t = 0; t < p.trials; ++t) {
    const auto q = detail::random_vector(like, rng, p.config_extent);
    const auto x = s.sample_state(q, rng);
    const auto u = s.sample_control(rng);
    if (!s.control_in_bounds(u))
      fail(t, "sample_control returned a control out of bounds: u = " + law_values(u));
    if (const auto got = s.to_config(x); !(cm.distance(got, q) < 1e-9))
      fail(t, "to_config(sample_state(q)) != q: q = " + law_values(q) + ", x = " + law_values(x) +
                  ", got " + law_values(got) + ", distance " + law_number(cm.distance(got, q)));
    if (const auto rest = s.from_config(q); !(cm.distance(s.to_config(rest), q) < 1e-9))
      fail(t, "to_config(from_config(q)) != q: q = " + law_values(q) + ", from_config(q) = " +
                  law_values(rest) + ", got " + law_values(s.to_config(rest)) + ", distance " +
                  law_number(cm.distance(s.to_config(rest), q)));
    if (const auto got = s.step(x, u, 0.0); !(got == x))
      fail(t, "step(x, u, 0) is not x: x = " + law_values(x) + ", u = " + law_values(u) + ", got " +
                  law_values(got) + ", distance " + law_number(sm.distance(x, got)));
    const auto a = s.step(x, u, s.time_step());
    const auto b = s.step(x, u, s.time_step());
    if (!(a == b))
      fail(t, "step is not deterministic: x = " + law_values(x) + ", u = " + law_values(u) +
                  ", dt = " + detail::format_double(s.time_step()) + ", first " + law_values(a) +
                  ", then " + law_values(b) + ", distance " + law_number(sm.distance(a, b)));
    if (!all_finite(a))
      fail(t, "step produced a non-finite state: x = " + law_values(x) + ", u = " + law_values(u) +
                  ", dt = " + detail::format_double(s.time_step()) + ", got " + law_values(a));
    const auto q2 = detail::random_vector(like, rng, p.config_extent);
    const double d12 = cm.distance(q, q2), d21 = cm.distance(q2, q);
    if (!(d12 >= 0) || std::abs(d12 - d21) > 1e-9 * (1 + d12))
      fail(t, "config metric not symmetric (or negative): q1 = " + law_values(q) +
                  ", q2 = " + law_values(q2) + ", d(q1, q2) = " + law_number(d12) +
                  ", d(q2, q1) = " + law_number(d21));
    if (const double d = cm.distance(q, q); !(d == 0))
      fail(t, "config metric: d(q, q) != 0: q = " + law_values(q) + ", d(q, q) = " + law_number(d));
    const double s12 = sm.distance(x, a), s21 = sm.distance(a, x);
    if (!(s12 >= 0) || std::abs(s12 - s21) > 1e-9 * (1 + s12))
      fail(t, "state metric not symmetric (or negative): x1 = " + law_values(x) +
                  ", x2 = " + law_values(a) + ", d(x1, x2) = " + law_number(s12) +
                  ", d(x2, x1) = " + law_number(s21));
    auto y = x;
    int finite_steps = 0;
    for (int k = 0; k < 50; ++k) {
      y = s.step(y, s.sample_control(rng), s.time_step());
      if (all_finite(y)) ++finite_steps;
    }
    if (!all_finite(y))
      fail(t, "state became non-finite after 50 random steps: from x = " + law_values(x) +
                  ", got " + law_values(y) + " (" + std::to_string(finite_steps) +
                  " steps stayed finite)");
  }
  if constexpr (HasTravelBound<S>) {
    // The hard motion bounds the roadmap builder prunes with: from rest under random held
    // controls, the position never gets farther than max_travel_from_rest(k dt) after k steps,
    // and no step moves it more than max_speed() dt.
    const double dt = s.time_step();
    for (int t = 0; t < p.trials; ++t) {
      const auto q = detail::random_vector(like, rng, p.config_extent);
      auto x = s.from_config(q);
      auto u = s.sample_control(rng);
      for (int k = 1; k <= 100; ++k) {
        if (rng.uniform01() < 0.2) u = s.sample_control(rng);
        const auto before = s.to_config(x);
        x = s.step(x, u, dt);
        if (!state_admissible(s, x)) break;  // the propagator would stop here
        const auto c = s.to_config(x);
        const double step = std::hypot(c[0] - before[0], c[1] - before[1]);
        const double travel = std::hypot(c[0] - q[0], c[1] - q[1]);
        const double bound = s.max_travel_from_rest(k * dt);
        if (step > s.max_speed() * dt * (1 + 1e-9) + 1e-12) {
          fail(t, "a step moved the position " + law_number(step) +
                      ", more than max_speed() dt = " + law_number(s.max_speed() * dt) + ": from " +
                      law_values(before) + ", u = " + law_values(u));
          break;
        }
        if (!(travel <= bound * (1 + 1e-9) + 1e-12)) {  // a NaN bound fails too
          fail(t, "from rest at " + law_values(q) + ", " + std::to_string(k) +
                      " steps moved the position " + law_number(travel) +
                      ", more than max_travel_from_rest(" + detail::format_double(k * dt) +
                      ") = " + law_number(bound));
          break;
        }
      }
    }
  }
  if (!(s.time_step() > 0))
    r.failures.push_back("time_step() must be > 0, got " + detail::format_double(s.time_step()));
  if (!(s.max_speed() > 0))
    r.failures.push_back("max_speed() must be > 0, got " + detail::format_double(s.max_speed()));
  return r;
}

/// What check_controller tries.
struct ControllerConformanceParams {
  int trials = 200;    ///< random (state, goal) pairs for the bounds and determinism checks
  int rollouts = 100;  ///< rollouts from rest toward nearby goals
  std::uint64_t seed = 1;
  double config_extent = 5.0;  ///< start configurations in centre +- extent per axis
  /// Centre of the start configurations per axis; empty: the origin (a flying robot wants its
  /// starts above the floor).
  std::vector<double> config_centre{};
  double goal_offset = 1.5;  ///< goals differ from the start by up to this much per axis
  /// How the controller is run; T_max is generous because only progress is asked for.
  RolloutParams rollout{.control_period = 1.0, .max_duration = 20.0, .goal_radius = 0.5};
  /// Mean final distance (config metric) must be at most this fraction of the mean initial one.
  double max_remaining_fraction = 0.5;
};

/// Checks a Controller on a System in an empty world: controls are finite and within bounds from
/// random states (with random velocities) toward random goals; control(x, q) is deterministic and
/// a copy answers as the original (copies are what threads use); rollouts from rest toward nearby
/// goals (run through StepPropagator, which also refuses out-of-bounds controls) close the
/// distance in the config metric on average.
template <class Propagation = state_check, System S, class C>
requires Controller<C, S> ConformanceReport check_controller(const S& s, const C& controller,
                                                             ControllerConformanceParams p = {}) {
  ConformanceReport r;
  Rng rng(p.seed);
  auto fail = [&](int trial, const std::string& what) {
    if (r.failures.size() < 20)
      r.failures.push_back(std::string(s.name()) + " controller trial " + std::to_string(trial) +
                           ": " + what);
  };
  C c = controller;
  C copy = controller;
  typename S::Config like{};
  for (int i = 0; i < like.size(); ++i) like[i] = 0.0;  // Eigen leaves `{}` uninitialised
  for (int t = 0; t < p.trials; ++t) {
    const auto q0 = detail::random_vector(like, rng, p.config_extent);
    const auto x = s.sample_state(q0, rng);
    const auto q = detail::random_vector(like, rng, p.config_extent);
    const typename S::Control u = c.control(x, q);
    const std::string at = ": x = " + detail::law_values(x) + ", q = " + detail::law_values(q);
    if (!all_finite(u)) fail(t, "control is not finite" + at + ", u = " + detail::law_values(u));
    if (!s.control_in_bounds(u))
      fail(t, "control out of bounds" + at + ", u = " + detail::law_values(u));
    const typename S::Control again = c.control(x, q);
    if (!(again == u))
      fail(t, "control(x, q) is not deterministic" + at + ", first " + detail::law_values(u) +
                  ", then " + detail::law_values(again));
    const typename S::Control from_copy = copy.control(x, q);
    if (!(from_copy == u))
      fail(t, "a copy of the controller answers differently" + at + ", original " +
                  detail::law_values(u) + ", copy " + detail::law_values(from_copy));
  }
  typename Propagation::template type<S, EmptyWorld> prop(s, EmptyWorld{});
  const auto metric = s.config_metric();
  double before = 0.0, after = 0.0;
  if (!p.config_centre.empty() && p.config_centre.size() != static_cast<std::size_t>(like.size()))
    throw std::invalid_argument("check_controller: config_centre must have one value per axis");
  for (int t = 0; t < p.rollouts; ++t) {
    auto q0 = detail::random_vector(like, rng, p.config_extent);
    for (std::size_t i = 0; i < p.config_centre.size(); ++i)
      q0[static_cast<int>(i)] += p.config_centre[i];
    auto q = q0;
    for (int i = 0; i < q.size(); ++i) q[i] += rng.uniform(-p.goal_offset, p.goal_offset);
    const auto x0 = s.from_config(q0);
    try {
      const auto res = prop.rollout(x0, c, q, metric, p.rollout);
      if (!all_finite(res.end))
        fail(t, "rollout ended in a non-finite state: from x = " + detail::law_values(x0) +
                    " toward q = " + detail::law_values(q) + ", got " +
                    detail::law_values(res.end));
      before += metric.distance(s.to_config(x0), q);
      after += metric.distance(s.to_config(res.end), q);
    } catch (const std::logic_error& e) {
      fail(t, std::string("rollout refused the controller: ") + e.what() + " (from x = " +
                  detail::law_values(x0) + " toward q = " + detail::law_values(q) + ")");
    }
  }
  if (p.rollouts > 0 && !(after <= p.max_remaining_fraction * before)) {
    std::ostringstream o;
    o << s.name() << " controller: rollouts toward nearby goals end " << after / p.rollouts
      << " away on average, from " << before / p.rollouts << " (more than "
      << p.max_remaining_fraction << " of it remains)";
    r.failures.push_back(o.str());
  }
  return r;
}

}  // namespace rogue
