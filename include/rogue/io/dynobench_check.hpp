#pragma once
/// \file
/// Dynobench's feasibility rules for a unicycle2 trajectory (what its Trajectory::check and
/// update_feasibility decide, re-implemented here), and which rule a trajectory breaks.
///
/// For states x_0 ... x_N, actions u_0 ... u_{N-1}, the model's distance d (io/dynobench_model.hpp)
/// and the model's step dt, a trajectory is feasible when every rule holds:
/// - `layout`: N >= 0 states present, one action fewer than states, 5 numbers a state and 2 an
///   action (Dynobench aborts on these);
/// - `start`: d(x_0, start) < 0.03;
/// - `goal`: d(x_N, goal) < 0.03;
/// - `dynamics`: max_k d(step(x_k, u_k, dt), x_{k+1}) < 0.01, step being explicit Euler without
///   any clamping (Dynobench's "max_jump"; its check_trajectory only records the jump when run
///   verbose, a defect we do not copy: every step counts here);
/// - `state_bounds`: every state's bound violation max(x - x_ub, x_lb - x, 0) over its entries is
///   < 0.01, the bounds being the velocity bounds and, for the position, the world rectangle
///   (Dynobench's x_lb / x_ub, set from the environment's min / max: the reference point only);
/// - `control_bounds`: likewise for the actions, |a| <= max_accel, |alpha| <= max_turn_accel;
/// - `collision`: the footprint (a box of the model's size at (x, y, heading)) overlaps no
///   obstacle at any state. Dynobench accepts a penetration below 0.01 (signed distance from
///   FCL); we have no penetration depth and accept none, which is stricter by at most that.
/// All comparisons are strict, as Dynobench's. The report keeps, per rule, the worst value, the
/// index where it occurs and the first index over the tolerance.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "rogue/environment/planar_world.hpp"
#include "rogue/io/dynobench_model.hpp"
#include "rogue/io/dynobench_problem.hpp"
#include "rogue/io/dynobench_trajectory.hpp"
#include "rogue/io/scenario.hpp"

namespace rogue {

/// Dynobench's thresholds (Feasibility_thresholds: goal_tol also bounds the start).
struct DynobenchTolerances {
  double start = 0.03;
  double goal = 0.03;
  double dynamics = 0.01;
  double state_bounds = 0.01;
  double control_bounds = 0.01;
};

enum class DynobenchRule { layout, start, goal, dynamics, state_bounds, control_bounds, collision };

inline const char* rule_name(DynobenchRule r) {
  switch (r) {
    case DynobenchRule::layout:
      return "layout";
    case DynobenchRule::start:
      return "start";
    case DynobenchRule::goal:
      return "goal";
    case DynobenchRule::dynamics:
      return "dynamics";
    case DynobenchRule::state_bounds:
      return "state_bounds";
    case DynobenchRule::control_bounds:
      return "control_bounds";
    case DynobenchRule::collision:
      return "collision";
  }
  return "?";
}

/// One rule's outcome. `value` is the worst over the trajectory (for collision: the number of
/// states in collision), `index` where it occurs (state index; action index for dynamics and
/// control_bounds), `first` the first index over the tolerance (when broken).
struct DynobenchRuleResult {
  DynobenchRule rule = DynobenchRule::layout;
  bool ok = true;
  double value = 0.0;
  double tolerance = 0.0;
  std::size_t index = 0;
  std::optional<std::size_t> first;
  std::string detail;  ///< what broke, in words (empty when ok)
};

/// All rules' outcomes, in the order of DynobenchRule.
struct DynobenchReport {
  std::array<DynobenchRuleResult, 7> rules;

  bool feasible() const {
    return std::all_of(rules.begin(), rules.end(), [](const auto& r) { return r.ok; });
  }
  const DynobenchRuleResult& operator[](DynobenchRule r) const {
    return rules[static_cast<std::size_t>(r)];
  }
  /// The rules broken, in order.
  std::vector<DynobenchRuleResult> broken() const {
    std::vector<DynobenchRuleResult> out;
    for (const auto& r : rules)
      if (!r.ok) out.push_back(r);
    return out;
  }
  /// "feasible" or one line per broken rule.
  std::string str() const {
    if (feasible()) return "feasible";
    std::string s;
    for (const auto& r : broken()) s += std::string(rule_name(r.rule)) + ": " + r.detail + "\n";
    return s;
  }
  /// Dynobench's flags and distances as YAML lines (for write_dynobench_trajectory's `extra`).
  std::string yaml_flags() const {
    auto flag = [&](DynobenchRule r) { return (*this)[r].ok ? "1" : "0"; };
    auto num = [](double v) { return detail::format_double(v); };
    std::string s = std::string("feasible: ") + (feasible() ? "1" : "0") + "\n";
    s += std::string("traj_feas: ") + flag(DynobenchRule::dynamics) + "\n";
    s += std::string("goal_feas: ") + flag(DynobenchRule::goal) + "\n";
    s += std::string("start_feas: ") + flag(DynobenchRule::start) + "\n";
    s += std::string("col_feas: ") + flag(DynobenchRule::collision) + "\n";
    s += std::string("x_bounds_feas: ") + flag(DynobenchRule::state_bounds) + "\n";
    s += std::string("u_bounds_feas: ") + flag(DynobenchRule::control_bounds) + "\n";
    s += "max_jump: " + num((*this)[DynobenchRule::dynamics].value) + "\n";
    s += "goal_distance: " + num((*this)[DynobenchRule::goal].value) + "\n";
    s += "start_distance: " + num((*this)[DynobenchRule::start].value) + "\n";
    s += "x_bound_distance: " + num((*this)[DynobenchRule::state_bounds].value) + "\n";
    s += "u_bound_distance: " + num((*this)[DynobenchRule::control_bounds].value) + "\n";
    return s;
  }
};

namespace detail {

/// Largest amount by which v leaves [lo, hi] per entry (0 inside), and at which entry.
inline std::pair<double, int> bound_violation(const Eigen::VectorXd& v, const Eigen::VectorXd& lo,
                                              const Eigen::VectorXd& hi) {
  double worst = 0.0;
  int at = -1;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const double d = std::max({v[i] - hi[i], lo[i] - v[i], 0.0});
    if (d > worst) {
      worst = d;
      at = static_cast<int>(i);
    }
  }
  return {worst, at};
}

/// Folds one sample (index k, value v) into r: keeps the worst and the first over tolerance.
/// Samples come in index order, starting at 0.
inline void observe(DynobenchRuleResult& r, std::size_t k, double v) {
  if (k == 0 || v > r.value) {
    r.value = v;
    r.index = k;
  }
  if (!(v < r.tolerance) && !r.first) r.first = k;
}

}  // namespace detail

/// Applies Dynobench's rules (file comment) to `t` for the problem (start, goal) in `world` with
/// `model`. Never throws for a bad trajectory: a malformed one breaks `layout` and the other rules
/// are then not evaluated (reported ok with value 0).
inline DynobenchReport check_dynobench_trajectory(const DynobenchModel& model,
                                                  const PlanarWorld& world,
                                                  const Unicycle::State& start,
                                                  const Unicycle::State& goal,
                                                  const DynobenchTrajectory& t,
                                                  const DynobenchTolerances& tol = {}) {
  DynobenchReport rep;
  const std::array<double, 7> tols{
      0.0, tol.start, tol.goal, tol.dynamics, tol.state_bounds, tol.control_bounds, 0.0};
  for (std::size_t i = 0; i < rep.rules.size(); ++i) {
    rep.rules[i].rule = static_cast<DynobenchRule>(i);
    rep.rules[i].tolerance = tols[i];
  }
  auto& layout = rep.rules[0];
  std::ostringstream why;
  if (t.states.empty())
    why << "no states";
  else if (t.actions.size() + 1 != t.states.size())
    why << t.states.size() << " states for " << t.actions.size()
        << " actions (expected one state more than actions)";
  for (std::size_t k = 0; why.str().empty() && k < t.states.size(); ++k)
    if (t.states[k].size() != 5 || !t.states[k].allFinite())
      why << "states[" << k << "] has " << t.states[k].size()
          << " entries or a non-finite one (expected 5 finite numbers)";
  for (std::size_t k = 0; why.str().empty() && k < t.actions.size(); ++k)
    if (t.actions[k].size() != 2 || !t.actions[k].allFinite())
      why << "actions[" << k << "] has " << t.actions[k].size()
          << " entries or a non-finite one (expected 2 finite numbers)";
  if (!why.str().empty()) {
    layout.ok = false;
    layout.value = 1.0;
    layout.detail = why.str();
    return rep;
  }

  const Unicycle sys(model.params);
  UnicycleParams free = model.params;
  free.velocity_bounds = UnicycleParams::VelocityBounds::constrain;  // Euler, never clamped
  const Unicycle euler(free);
  const DynobenchDistance d = model.distance();
  const double dt = model.params.time_step;
  auto state = [](const Eigen::VectorXd& v) { return Unicycle::State(v); };
  auto fmt = [](const auto& v) { return detail::format_values(v); };

  auto& s = rep.rules[1];
  s.value = d.distance(state(t.states.front()), start);
  s.ok = s.value < s.tolerance;
  if (!s.ok) {
    s.first = 0;
    s.detail = "states[0] = " + fmt(t.states.front()) + " is " + detail::format_double(s.value) +
               " from the start " + fmt(start) + " (expected < " +
               detail::format_double(s.tolerance) + ")";
  }
  auto& g = rep.rules[2];
  g.index = t.states.size() - 1;
  g.value = d.distance(state(t.states.back()), goal);
  g.ok = g.value < g.tolerance;
  if (!g.ok) {
    g.first = g.index;
    g.detail = "states[" + std::to_string(g.index) + "] = " + fmt(t.states.back()) + " is " +
               detail::format_double(g.value) + " from the goal " + fmt(goal) + " (expected < " +
               detail::format_double(g.tolerance) + ")";
  }

  auto& jump = rep.rules[3];
  for (std::size_t k = 0; k < t.actions.size(); ++k) {
    const Unicycle::State next =
        euler.step(state(t.states[k]), Unicycle::Control(t.actions[k]), dt);
    detail::observe(jump, k, d.distance(next, state(t.states[k + 1])));
  }
  jump.ok = !jump.first;
  if (!jump.ok) {
    const std::size_t k = *jump.first;
    jump.detail =
        "step(states[" + std::to_string(k) + "], actions[" + std::to_string(k) +
        "]) = " + fmt(euler.step(state(t.states[k]), Unicycle::Control(t.actions[k]), dt)) +
        " but states[" + std::to_string(k + 1) + "] = " + fmt(t.states[k + 1]) + " (worst jump " +
        detail::format_double(jump.value) + " at action " + std::to_string(jump.index) +
        ", expected < " + detail::format_double(jump.tolerance) + ")";
  }

  const auto& p = model.params;
  Eigen::VectorXd xlo(5), xhi(5), ulo(2), uhi(2);
  xlo << world.min().x(), world.min().y(), -1e300, -p.max_speed, -p.max_turn_rate;
  xhi << world.max().x(), world.max().y(), 1e300, p.max_speed, p.max_turn_rate;
  ulo << -p.max_accel, -p.max_turn_accel;
  uhi << p.max_accel, p.max_turn_accel;
  auto bounds = [&](DynobenchRuleResult& r, const std::vector<Eigen::VectorXd>& rows,
                    const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, const char* what) {
    for (std::size_t k = 0; k < rows.size(); ++k)
      detail::observe(r, k, detail::bound_violation(rows[k], lo, hi).first);
    r.ok = !r.first;
    if (!r.ok) {
      const std::size_t k = *r.first;
      const int e = detail::bound_violation(rows[k], lo, hi).second;
      r.detail = std::string(what) + "[" + std::to_string(k) + "] = " + fmt(rows[k]) + ": entry " +
                 std::to_string(e) + " outside [" + detail::format_double(lo[e]) + ", " +
                 detail::format_double(hi[e]) + "] by " +
                 detail::format_double(detail::bound_violation(rows[k], lo, hi).first) +
                 " (worst " + detail::format_double(r.value) + " at " + std::to_string(r.index) +
                 ", expected < " + detail::format_double(r.tolerance) + ")";
    }
  };
  bounds(rep.rules[4], t.states, xlo, xhi, "states");
  bounds(rep.rules[5], t.actions, ulo, uhi, "actions");

  auto& col = rep.rules[6];
  const Footprint box = footprint_of(sys);
  std::size_t hits = 0;
  for (std::size_t k = 0; k < t.states.size(); ++k) {
    const auto& x = t.states[k];
    if (const auto obstacle = world.first_collision(box, Pose2{x[0], x[1], x[2]})) {
      if (!col.first) {
        col.first = k;
        const Box& b = world.boxes()[*obstacle];
        col.detail = "states[" + std::to_string(k) + "] = " + fmt(x) + " overlaps obstacle " +
                     std::to_string(*obstacle) + " (centre " + fmt(b.center) + ", size " +
                     fmt(b.size) + ")";
      }
      ++hits;
    }
  }
  col.value = static_cast<double>(hits);
  col.index = col.first.value_or(0);
  col.ok = hits == 0;
  if (!col.ok) col.detail += "; " + std::to_string(hits) + " state(s) in collision";
  return rep;
}

/// check_dynobench_trajectory for query `i` of a scenario: its world, the query's start and
/// goal (full states, as Dynobench files give them; 3 numbers are taken at rest).
inline DynobenchReport check_dynobench_trajectory(const DynobenchModel& model,
                                                  const Scenario& scenario, std::size_t i,
                                                  const DynobenchTrajectory& t,
                                                  const DynobenchTolerances& tol = {}) {
  const Unicycle sys(model.params);
  return check_dynobench_trajectory(model, scenario.world, start_state(scenario, i, sys),
                                    goal_state(scenario, i, sys), t, tol);
}

}  // namespace rogue
