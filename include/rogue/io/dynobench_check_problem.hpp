#pragma once
/// \file
/// Dynobench's checker on files, for every model rogue has: a problem file, a trajectory and
/// the model file, as Dynobench's check_trajectory program takes them (quimortiz/dynobench
/// src/check_trajectory.cpp: the problem's robots[0].type names models/<type>.yaml, whose
/// `dynamics` key chooses the model, robot_factory in src/robot_models.cpp).
///
/// - read_dynobench_robot_type, find_dynobench_model_file (io/dynobench_model_file.hpp): the
///   problem's robot and its model file;
/// - with_dynobench_model: calls f with the model a model file describes, chosen by its
///   `dynamics` (unicycle1, unicycle2, car_with_trailers, quad2d, quad2dpole, acrobot, quad3d):
///   Unicycle1, DynobenchUnicycle2, CarWithTrailer, Quad2d, Quad2dPole, Acrobot, Quad3d, each a
///   DynobenchCheckModel (io/dynobench_check.hpp). One generic call per model: no variant;
/// - check_dynobench_problem: all of it; the problem read by load_scenario (planar models) or
///   load_dynobench_world_3d (quadrotors), its start and goal of the model's state length
///   (dynobench_problem_state), the trajectory checked by check_dynobench_trajectory.
/// Every problem with a file is a ScenarioError naming the file, the key, what was expected and
/// what was found.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "rogue/io/dynobench_check.hpp"
#include "rogue/io/dynobench_check_models.hpp"
#include "rogue/io/dynobench_firstorder_models.hpp"
#include "rogue/io/dynobench_model.hpp"
#include "rogue/io/dynobench_model_file.hpp"
#include "rogue/io/dynobench_planar_models.hpp"
#include "rogue/io/dynobench_quad3d_models.hpp"
#include "rogue/io/dynobench_trajectory.hpp"
#include "rogue/io/dynobench_world_3d.hpp"
#include "rogue/io/scenario.hpp"
#include "rogue/io/scenario_reader.hpp"
#include "rogue/io/yaml.hpp"

namespace rogue {

/// The `dynamics` values of the model files the checker reads (Dynobench's robot_factory keys).
inline constexpr std::array<std::string_view, 7> kDynobenchDynamics{
    "unicycle1", "unicycle2", "car_with_trailers", "quad2d", "quad2dpole", "acrobot", "quad3d"};

/// Calls f(model) with the checker's model for a Dynobench model file, chosen by its `dynamics`
/// key as Dynobench's robot_factory does (see the file comment), and returns what f returns
/// (the same type for every model). Unicycle1 and car1 models take their name from the file name,
/// as the readers do. Throws ScenarioError for an unreadable or malformed file or an unknown
/// `dynamics`.
template <class F>
auto with_dynobench_model(const std::string& model_file, F&& f) {
  using R = detail::ScenarioReader;
  const std::string text = detail::read_text_file(model_file, "model file");
  const R r(model_file);
  const YAML::Node root = detail::parse_yaml(text, model_file);
  if (!root.IsMap()) r.fail(root, "", "a YAML map of model parameters", R::describe(root));
  const YAML::Node node = R::child(root, "dynamics");
  const std::string dynamics = r.string(node, "dynamics");
  const std::string name = detail::model_name_of(model_file);
  if (dynamics == "unicycle1") return f(Unicycle1(parse_unicycle1_model(text, model_file, name)));
  if (dynamics == "unicycle2")
    return f(DynobenchUnicycle2(parse_dynobench_model(text, model_file)));
  if (dynamics == "car_with_trailers")
    return f(CarWithTrailer(parse_car1_model(text, model_file, name)));
  if (dynamics == "quad2d") return f(parse_dynobench_quad2d_model(text, model_file).system());
  if (dynamics == "quad2dpole")
    return f(parse_dynobench_quad2dpole_model(text, model_file).system());
  if (dynamics == "acrobot") return f(parse_dynobench_acrobot_model(text, model_file).system());
  if (dynamics == "quad3d") return f(parse_quad3d_model(text, model_file).system());
  r.fail(node, "dynamics",
         "one of " + detail::joined(kDynobenchDynamics) + " (the models rogue checks)",
         "'" + dynamics + "'");
}

/// What check_dynobench_problem is told; every field has a default.
struct DynobenchCheckOptions {
  std::string model_file;               ///< the model file; empty: find_dynobench_model_file
  std::string robot_type;               ///< the robot whose model is looked for; empty: the file's
  std::vector<std::string> model_dirs;  ///< searched after the problem's own tree
  std::size_t query = 0;                ///< planar scenarios with a `queries` list: which one
  DynobenchTolerances tolerances;
};

/// What check_dynobench_problem found and decided.
struct DynobenchProblemCheck {
  std::string robot_type;  ///< the type the model was looked for by (empty with a model file given)
  std::string model_file;  ///< the model file read
  std::string model;       ///< the model's name, e.g. "quad2d_v0"
  std::string problem;     ///< the problem's name (its `name`, or the file name without extension)
  DynobenchReport report;
};

/// Dynobench's rules on trajectory `t` for the problem in `problem_file` (planar or 3-D), with
/// the model of o.model_file, else of o.robot_type (default robots[0].type) found by
/// find_dynobench_model_file. Throws ScenarioError for a bad problem or model file, an unknown
/// robot type, a missing model file, a start or goal whose length is not the model's state's,
/// or a bad query index; a bad trajectory is the report's business (the `layout` rule).
inline DynobenchProblemCheck check_dynobench_problem(const std::string& problem_file,
                                                     const DynobenchTrajectory& t,
                                                     const DynobenchCheckOptions& o = {}) {
  DynobenchProblemCheck out;
  if (o.model_file.empty()) {
    out.robot_type = o.robot_type.empty() ? read_dynobench_robot_type(problem_file) : o.robot_type;
    out.model_file = find_dynobench_model_file(problem_file, out.robot_type, o.model_dirs);
  } else {
    out.model_file = o.model_file;
  }
  with_dynobench_model(out.model_file, [&](const auto& model) {
    out.model = std::string(model.name());
    if constexpr (DynobenchPlanarModel<std::remove_cvref_t<decltype(model)>>) {
      const Scenario scenario = load_scenario(problem_file);
      out.problem = scenario.name;
      out.report = check_dynobench_trajectory(model, scenario, o.query, t, o.tolerances);
    } else {
      const DynobenchWorld3d problem = load_dynobench_world_3d(problem_file);
      out.problem = problem.name;
      if (o.query != 0)
        throw ScenarioError(
            problem_file, "robots[0]",
            "expected query 0 (a 3-D Dynobench problem holds one), got " + std::to_string(o.query));
      out.report = check_dynobench_trajectory(model, problem, t, o.tolerances);
    }
    return 0;
  });
  return out;
}

}  // namespace rogue
