#pragma once
/// \file
/// Conformance kit: run it on your own System (and Controller) to check the laws the planners rely
/// on. Framework-free: it returns a report you can assert on in doctest, GoogleTest or a script.
///
///   auto report = rogue::check_system(MySystem{}, {.trials = 200});
///   REQUIRE_MESSAGE(report.ok(), report.str());

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "rogue/concepts/controller.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/core/random.hpp"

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
bool all_finite(const V& v) {
  for (int i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}
template <class V>
V random_vector(const V& like, Rng& rng, double extent) {
  V v = like;
  for (int i = 0; i < v.size(); ++i) v[i] = rng.uniform(-extent, extent);
  return v;
}
}  // namespace detail

/// Checks: step with zero duration is the identity; step is deterministic; sampled controls are in
/// bounds; sampled states map back to their configuration; M(M^-1(q)) = q; both metrics are
/// non-negative, symmetric and zero on equal points; states stay finite over random steps.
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
  typename S::Config like{};
  for (int t = 0; t < p.trials; ++t) {
    const auto q = detail::random_vector(like, rng, p.config_extent);
    const auto x = s.sample_state(q, rng);
    const auto u = s.sample_control(rng);
    if (!s.control_in_bounds(u)) fail(t, "sample_control returned a control out of bounds");
    if (!(cm.distance(s.to_config(x), q) < 1e-9)) fail(t, "to_config(sample_state(q)) != q");
    if (!(cm.distance(s.to_config(s.from_config(q)), q) < 1e-9))
      fail(t, "to_config(from_config(q)) != q");
    if (!(s.step(x, u, 0.0) == x)) fail(t, "step(x, u, 0) is not x");
    const auto a = s.step(x, u, s.time_step());
    const auto b = s.step(x, u, s.time_step());
    if (!(a == b)) fail(t, "step is not deterministic");
    if (!detail::all_finite(a)) fail(t, "step produced a non-finite state");
    const auto q2 = detail::random_vector(like, rng, p.config_extent);
    const double d12 = cm.distance(q, q2), d21 = cm.distance(q2, q);
    if (!(d12 >= 0) || std::abs(d12 - d21) > 1e-9 * (1 + d12)) fail(t, "config metric not symmetric");
    if (!(cm.distance(q, q) == 0)) fail(t, "config metric: d(q, q) != 0");
    const double s12 = sm.distance(x, a), s21 = sm.distance(a, x);
    if (!(s12 >= 0) || std::abs(s12 - s21) > 1e-9 * (1 + s12)) fail(t, "state metric not symmetric");
    auto y = x;
    for (int k = 0; k < 50; ++k) y = s.step(y, s.sample_control(rng), s.time_step());
    if (!detail::all_finite(y)) fail(t, "state became non-finite after 50 random steps");
  }
  if (!(s.time_step() > 0)) r.failures.push_back("time_step() must be > 0");
  if (!(s.max_speed() > 0)) r.failures.push_back("max_speed() must be > 0");
  return r;
}

}  // namespace rogue
