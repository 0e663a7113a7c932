#pragma once
/// \file
/// Plans as files a user executes or tracks: time-stamped piecewise-constant controls and the
/// states they produce, self-describing (system, goal test, component names and units) and at full
/// double precision (shortest round-trip form, so a control on its bound prints as its bound).
///
/// Formats, chosen by the file's extension:
/// - `.json`: {"format": "rogue-plan", "version": 1, "system", "scenario" and "query" (when the
///   plan's origin is given), "time_step" (s), "goal_test",
///   "solved", "approximate", "valid", "validation", "duration" (s), "state_components" and
///   "control_components" ([{"name", "unit"}]), "controls" ([{"t", "duration", "u"}], one per held
///   control), "states" ([{"t", "x"}], the start and then one per integration step)}; the schema is
///   docs/plan.schema.json;
/// - `.csv`: two comment lines (what the plan is; the unit of every column), a header
///   `t,<state names>,<control names>`, then one row per integration step with the state at t and
///   the control applied from t; the last row holds the final state and empty controls.
/// Component names come from the system's optional `state_components()` / `control_components()`
/// (x0, x1, ... and u0, u1, ... with unit "?" otherwise).
///
/// Files are written to a temporary name and renamed, so an interrupted run never leaves half a
/// plan.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <charconv>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "rogue/base/binary_file.hpp"
#include "rogue/concepts/system.hpp"
#include "rogue/problem/solution.hpp"

namespace rogue {

/// Where a plan comes from: written into the plan when `scenario` is not empty.
struct PlanOrigin {
  std::string scenario;  ///< the scenario's name (or file)
  std::uint64_t query = 0;
};

namespace detail {

/// Shortest text that reads back as the same double.
inline void append_double(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

/// A component's name and unit as owned text.
struct Label {
  std::string name, unit;
};

/// The labels of a system's states (controls = false) or controls, n of them: the system's own
/// when it names exactly n, x0, x1, ... (u0, ...) with unit "?" otherwise.
template <class S>
std::vector<Label> labels(const S& system, bool controls, int n) {
  std::vector<Label> out;
  if constexpr (requires {
                  system.state_components();
                  system.control_components();
                }) {
    auto add = [&](const auto& range) {
      for (const Component& c : range) out.push_back({std::string(c.name), std::string(c.unit)});
    };
    if (controls)
      add(system.control_components());
    else
      add(system.state_components());
  }
  if (static_cast<int>(out.size()) == n) return out;
  out.clear();
  for (int i = 0; i < n; ++i) out.push_back({(controls ? "u" : "x") + std::to_string(i), "?"});
  return out;
}

inline nlohmann::json labels_json(const std::vector<Label>& labels) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& l : labels) j.push_back({{"name", l.name}, {"unit", l.unit}});
  return j;
}

/// Entries of a state or control: fixed by the type, else read off the first one present.
template <class V>
int entries(const V* first) {
  if constexpr (V::SizeAtCompileTime > 0) return V::SizeAtCompileTime;
  return first ? static_cast<int>(first->size()) : 0;
}

template <class V>
std::vector<double> to_std_vector(const V& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

template <class State, class Control>
int state_entries(const Solution<State, Control>& s) {
  return entries(s.trajectory.empty() ? nullptr : &s.trajectory.front());
}
template <class State, class Control>
int control_entries(const Solution<State, Control>& s) {
  return entries(s.plan.empty() ? nullptr : &s.plan.front().control);
}

}  // namespace detail

/// The plan of `solution` for `system` as the JSON object described in the file comment.
template <System S, class State, class Control>
nlohmann::json plan_to_json(const S& system, const Solution<State, Control>& solution,
                            std::string_view goal_test, const PlanOrigin& origin = {}) {
  const double dt = solution.time_step;
  nlohmann::json j;
  j["format"] = "rogue-plan";
  j["version"] = 1;
  j["system"] = std::string(std::string_view(system.name()));
  if (!origin.scenario.empty()) {
    j["scenario"] = origin.scenario;
    j["query"] = origin.query;
  }
  j["time_step"] = dt;
  j["goal_test"] = goal_test;
  j["solved"] = solution.solved;
  j["approximate"] = solution.approximate;
  j["valid"] = solution.valid;
  j["validation"] = solution.validation_message;
  j["duration"] = solution.cost;
  j["state_components"] =
      detail::labels_json(detail::labels(system, false, detail::state_entries(solution)));
  j["control_components"] =
      detail::labels_json(detail::labels(system, true, detail::control_entries(solution)));
  j["controls"] = nlohmann::json::array();
  std::size_t k = 0;
  for (const auto& seg : solution.plan) {
    j["controls"].push_back({{"t", step_time(k, dt)},
                             {"duration", step_time(static_cast<std::size_t>(seg.steps), dt)},
                             {"u", detail::to_std_vector(seg.control)}});
    k += static_cast<std::size_t>(seg.steps);
  }
  j["states"] = nlohmann::json::array();
  for (std::size_t i = 0; i < solution.trajectory.size(); ++i)
    j["states"].push_back(
        {{"t", step_time(i, dt)}, {"x", detail::to_std_vector(solution.trajectory[i])}});
  return j;
}

/// The plan of `solution` for `system` as the CSV text described in the file comment.
template <System S, class State, class Control>
std::string plan_to_csv(const S& system, const Solution<State, Control>& solution,
                        std::string_view goal_test, const PlanOrigin& origin = {}) {
  const auto xs = detail::labels(system, false, detail::state_entries(solution));
  const auto us = detail::labels(system, true, detail::control_entries(solution));
  std::string out = "# rogue-plan v1 system=" + std::string(std::string_view(system.name()));
  if (!origin.scenario.empty())
    out += " scenario=" + origin.scenario + " query=" + std::to_string(origin.query);
  out += std::string(" solved=") + (solution.solved ? "1" : "0") +
         " approximate=" + (solution.approximate ? "1" : "0") +
         " valid=" + (solution.valid ? "1" : "0") + " goal_test=" + std::string(goal_test) +
         "\n# units: s";
  for (const auto& c : xs) out += "," + c.unit;
  for (const auto& c : us) out += "," + c.unit;
  out += "\nt";
  for (const auto& c : xs) out += "," + c.name;
  for (const auto& c : us) out += "," + c.name;
  out += '\n';
  const double dt = solution.time_step;
  auto row = [&](std::size_t k, const Control* u) {
    detail::append_double(out, step_time(k, dt));
    const auto& x = solution.trajectory[k];
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      out += ',';
      detail::append_double(out, x[i]);
    }
    for (std::size_t i = 0; i < us.size(); ++i) {
      out += ',';
      if (u) detail::append_double(out, (*u)[static_cast<Eigen::Index>(i)]);
    }
    out += '\n';
  };
  if (solution.trajectory.empty()) return out;
  std::size_t k = 0;
  for (const auto& seg : solution.plan)
    for (int s = 0; s < seg.steps && k + 1 < solution.trajectory.size(); ++s)
      row(k++, &seg.control);
  row(k, nullptr);
  return out;
}

/// Writes the plan to `path` as CSV (extension .csv) or JSON (anything else), atomically. Throws
/// std::runtime_error naming the path when it cannot be written.
template <System S, class State, class Control>
void write_plan(const std::filesystem::path& path, const S& system,
                const Solution<State, Control>& solution, std::string_view goal_test,
                const PlanOrigin& origin = {}) {
  const std::string text = path.extension() == ".csv"
                               ? plan_to_csv(system, solution, goal_test, origin)
                               : plan_to_json(system, solution, goal_test, origin).dump(1) + "\n";
  detail::write_file_atomically(path, text);
}

}  // namespace rogue
