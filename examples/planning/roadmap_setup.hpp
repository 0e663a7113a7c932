#pragma once
/// \file
/// Roadmaps for the example programs: build one for a scenario, system and controller, save it,
/// load it back checked against what it is asked for, and prepare the per-query guide.

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "controllers/learned.hpp"
#include "planning/roadmap_options.hpp"
#include "planning/setup.hpp"
#include "rogue/controllers/pose_reaching.hpp"
#include "rogue/io/obstacle_lines.hpp"
#include "rogue/io/scenario_reader.hpp"
#include "rogue/roadmap/builder.hpp"
#include "rogue/roadmap/passage_milestones.hpp"
#include "rogue/roadmap/query.hpp"
#include "rogue/roadmap/roadmap.hpp"
#include "rogue/roadmap/roadmap_io.hpp"
#include "rogue/roadmap/sparse.hpp"
#include "rogue/roadmap/wavefront.hpp"

namespace rogue::examples {

using PlanarRoadmap = Roadmap<Eigen::Vector3d, WeightedMetric<3>>;

/// The scenario file's `roadmap:` map over `d`, e.g. `roadmap: {spacing: 2}` for a large scene.
/// Each value goes through the rule of its command-line flag (NumberRule, base/finite.hpp); a
/// wrong one, or a key that names nothing, is a ScenarioError naming the file and the key path:
/// "narrow.yaml: roadmap.eps: expected a number > 0, got nan (line 3)".
inline RoadmapOptions read_scenario_roadmap(const std::string& file, RoadmapOptions d) {
  // Only the `roadmap:` map is read here: a long obstacle list is blanked first, as the scenario
  // reader does (obstacle_lines.hpp), rather than parsed again by yaml-cpp.
  std::string contents = detail::read_text_file(file, "scenario");
  if (std::optional<detail::ObstacleLines> lines = detail::take_obstacle_lines(contents))
    contents = std::move(lines->text);
  const YAML::Node root = detail::parse_yaml(contents, file);
  const YAML::Node r = detail::ScenarioReader::child(root, "roadmap");
  if (!r.IsDefined()) return d;
  const detail::ScenarioReader reader(file);
  reader.expect_map(r, "roadmap", "a map of roadmap options, e.g. {spacing: 2}");
  const struct {
    const char* key;
    double* field;
    NumberRule rule;
  } numbers[] = {{"spacing", &d.spacing, kPositive},
                 {"tmax", &d.t_max, kPositive},
                 {"eps", &d.eps, kPositive},
                 {"control_period", &d.control_period, kPositive},
                 {"reach_radius", &d.reach_radius, kPositiveOrUnlimited},
                 {"z_spacing", &d.z_spacing, kPositive}};
  std::string known = "headings";
  for (const auto& n : numbers) known += std::string(", ") + n.key;
  for (const auto& kv : r) {
    const std::string key = kv.first.Scalar(), path = "roadmap." + key;
    if (key == "headings") {
      // A whole number, checked as text: 2.5 or 1e9 is refused rather than cut.
      const std::string text = kv.second.IsScalar() ? kv.second.Scalar() : "";
      const bool digits = !text.empty() && text.size() <= 10 &&
                          text.find_first_not_of("0123456789") == std::string::npos;
      const long long v = digits ? std::stoll(text) : 0;
      if (v < 1 || v > std::numeric_limits<int>::max())
        reader.fail(
            kv.second, path,
            "a whole number in [1, " + std::to_string(std::numeric_limits<int>::max()) + "]",
            detail::ScenarioReader::describe(kv.second));
      d.headings = static_cast<int>(v);
      continue;
    }
    bool found = false;
    for (const auto& n : numbers)
      if (key == n.key) {
        *n.field = reader.number(kv.second, path, n.rule);
        found = true;
      }
    if (!found) reader.fail(kv.first, path, "one of the roadmap keys " + known, "'" + key + "'");
  }
  return d;
}

/// The options a system and scenario call for: the robot's defaults (its description's
/// `defaults` in systems/robots.hpp), then the scenario file's `roadmap:` map
/// (read_scenario_roadmap), then whatever the user set, which wins.
inline RoadmapOptions for_scenario(RoadmapOptions o, const Scenario& sc,
                                   const std::string& system) {
  RoadmapOptions d =
      with_robot(system, [](auto robot) { return roadmap_options(decltype(robot)::defaults); });
  if (!sc.file.empty() && std::filesystem::is_regular_file(sc.file))
    d = read_scenario_roadmap(sc.file, d);
  if (!(o.given & RoadmapOptions::kSpacing)) o.spacing = d.spacing;
  if (!(o.given & RoadmapOptions::kHeadings)) o.headings = d.headings;
  if (!(o.given & RoadmapOptions::kTmax)) o.t_max = d.t_max;
  if (!(o.given & RoadmapOptions::kEps)) o.eps = d.eps;
  if (!(o.given & RoadmapOptions::kControlPeriod)) o.control_period = d.control_period;
  if (!(o.given & RoadmapOptions::kReach)) o.reach_radius = d.reach_radius;
  if (!(o.given & RoadmapOptions::kZSpacing)) o.z_spacing = d.z_spacing;
  return o;
}

inline const char* controller_names() {
  return "pose, learned (the shipped policy for the system), learned:FILE";
}

/// Calls f with the controller called `name` for system s: "pose" (the analytic law), "learned"
/// (examples/controllers/<system>.weights) or "learned:FILE" (a weights file of `rogue train`).
template <class S, class F>
decltype(auto) with_controller(const std::string& name, const S& s, F&& f) {
  if (name == "pose" || name == "pose_reaching") return f(RobotOf<S>::pose_controller(s));
  if constexpr (requires { policy_template(s); }) {
    if (name == "learned")
      return f(
          load_learned_controller(shipped_policy_path(controller_dir(), std::string(s.name())), s));
    if (name.rfind("learned:", 0) == 0) return f(load_learned_controller(name.substr(8), s));
  } else if (name == "learned" || name.rfind("learned:", 0) == 0) {
    throw std::invalid_argument("no learned controller for system '" + std::string(s.name()) +
                                "' yet: use --controller pose");
  }
  throw std::invalid_argument("unknown controller '" + name +
                              "' (expected one of: " + controller_names() + ")");
}

inline std::string world_hash(const PlanarWorld& w) {
  Fnv1a h;
  h.add_vector(w.min()).add_vector(w.max());
  for (const auto& b : w.boxes()) h.add_vector(b.center).add_vector(b.size);
  return h.hex();
}

/// The roadmap metric: se2_metric(1, heading_weight) for (x, y, heading) configurations; plain
/// Euclidean for a flying robot's (x, y, z).
template <class S>
WeightedMetric<3> roadmap_metric(const S& s, const RoadmapOptions& o) {
#if ROGUE_HAS_MUJOCO
  if constexpr (requires { s.params().config; })
    if (s.params().config == mujoco::ConfigMap::spatial) return s.config_metric();
#endif
  (void)s;
  return se2_metric(1.0, o.heading_weight);
}

/// True for systems whose configuration is (x, y, z): their milestones are a 3-D grid.
template <class S>
bool is_spatial(const S& s) {
#if ROGUE_HAS_MUJOCO
  if constexpr (requires { s.params().config; })
    return s.params().config == mujoco::ConfigMap::spatial;
#endif
  (void)s;
  return false;
}

/// The milestone grid of system s in scenario sc: (x, y, heading) over the world for ground
/// robots (se2_grid); for a flying robot (x, y, z) over the world and the scenario's z_range,
/// z_spacing apart in height.
template <class S>
MilestoneGrid<Eigen::Vector3d> grid_for(const Scenario& sc, const S& s, const RoadmapOptions& o) {
  const Eigen::Vector2d lo = sc.world.min(), hi = sc.world.max();
  if (!is_spatial(s)) return se2_grid(lo, hi, o.spacing, o.headings);
  if (!sc.z_range)
    throw ScenarioError(sc.file, "z_range", "a flying robot's scenario needs z_range: [lo, hi]");
  MilestoneGrid<Eigen::Vector3d> g;
  g.axes = {GridAxis::open(lo.x(), hi.x(), o.spacing), GridAxis::open(lo.y(), hi.y(), o.spacing),
            GridAxis::open((*sc.z_range)[0], (*sc.z_range)[1], o.z_spacing)};
  return g;
}

inline RoadmapBuildParams build_params(const RoadmapOptions& o) {
  RoadmapBuildParams p;
  p.rollout = {.control_period = o.control_period, .max_duration = o.t_max, .goal_radius = o.eps};
  p.threads = o.threads;
  p.reach_radius = o.reach_radius;
  p.progress = o.progress ? &std::cerr : nullptr;
  return p;
}

/// The milestones besides the grid's: with o.passages, those in the passages narrower than the
/// grid (rogue::passage_milestones, bridges up to the spacing long, points merged within half of
/// it); none otherwise.
template <class S>
std::vector<Eigen::Vector3d> extra_milestones_for(const Scenario& sc, const S& s,
                                                  const RoadmapOptions& o) {
  if (!o.passages) return {};
  if (is_spatial(s))
    throw std::invalid_argument("--passages: for robots that drive on (x, y, heading); " +
                                std::string(s.name()) + " flies");
  PassageParams p;
  p.bridge_length = o.spacing;
  p.separation = 0.5 * o.spacing;
  return passage_milestones(s, validity_for(sc, s), grid_for(sc, s, o), p);
}

/// Everything a roadmap file must match to be reused: the builder's own keys (its extra
/// milestones `extras`, extra_milestones_for's) plus the scenario, its world, the system's
/// parameters and the controller's.
template <class S, class C>
Fingerprint expected_fingerprint(const Scenario& sc, const S& s, const C& controller,
                                 const RoadmapOptions& o,
                                 const std::vector<Eigen::Vector3d>& extras) {
  Fingerprint fp =
      roadmap_fingerprint(s, roadmap_metric(s, o), grid_for(sc, s, o), build_params(o), extras);
  if (o.sparse > 0) fp.set("sparse_stretch", o.sparse);
  fp.set("scenario", sc.name);
  fp.set("world", world_hash(sc.world));
  fp.set("system_params", s.describe());
  fp.set("controller", controller.describe());
  return fp;
}

template <class S, class C>
Fingerprint expected_fingerprint(const Scenario& sc, const S& s, const C& controller,
                                 const RoadmapOptions& o) {
  return expected_fingerprint(sc, s, controller, o, extra_milestones_for(sc, s, o));
}

/// The roadmap thinned with stretch o.sparse, the edges kept said on stderr.
inline PlanarRoadmap sparsify(const PlanarRoadmap& dense, const RoadmapOptions& o) {
  PlanarRoadmap sparse = sparsify_roadmap(dense, o.sparse);
  if (o.progress)
    std::cerr << "roadmap: sparse (stretch " << o.sparse << "): " << sparse.num_edges() << " of "
              << dense.num_edges() << " edges kept\n";
  return sparse;
}

template <class S, class C>
PlanarRoadmap build_planar_roadmap(const Scenario& sc, const S& s, const C& controller,
                                   const RoadmapOptions& o) {
  const auto validity = validity_for(sc, s);
  const auto extras = extra_milestones_for(sc, s, o);
  if (o.progress && o.passages)
    std::cerr << "roadmap: " << extras.size() << " passage milestones\n";
  auto roadmap = build_roadmap(s, validity, controller, roadmap_metric(s, o), grid_for(sc, s, o),
                               build_params(o), extras);
  if (o.sparse > 0) roadmap = sparsify(roadmap, o);
  const Fingerprint expected = expected_fingerprint(sc, s, controller, o, extras);
  for (const auto& [k, v] : expected.entries()) roadmap.fingerprint().set(k, v);
  return roadmap;
}

/// Loads `path` when it exists (refusing a file built for something else), otherwise builds the
/// roadmap and saves it there (atomically). An empty path only builds.
template <class S, class C>
std::shared_ptr<const PlanarRoadmap> load_or_build_roadmap(const std::string& path,
                                                           const Scenario& sc, const S& s,
                                                           const C& controller,
                                                           const RoadmapOptions& o) {
  if (!path.empty() && std::filesystem::exists(path)) {
    return std::make_shared<const PlanarRoadmap>(load_roadmap<Eigen::Vector3d>(
        path, expected_fingerprint(sc, s, controller, o), roadmap_metric(s, o)));
  }
  auto roadmap = build_planar_roadmap(sc, s, controller, o);
  if (!path.empty()) {
    if (const auto dir = std::filesystem::path(path).parent_path(); !dir.empty())
      std::filesystem::create_directories(dir);
    save_roadmap(path, roadmap);
  }
  return std::make_shared<const PlanarRoadmap>(std::move(roadmap));
}

/// One query of the example programs over a shared roadmap (prepare_query, RogueTree).
using PlanarQuery = RoadmapQuery<Eigen::Vector3d, WeightedMetric<3>>;

/// prepare_query with the connection a roadmap of options `o` was built with.
template <class P, class C>
std::shared_ptr<const PlanarQuery> prepare_planar_query(
    const std::shared_ptr<const PlanarRoadmap>& roadmap, const P& problem, const C& controller,
    const RoadmapOptions& o) {
  return prepare_query(roadmap, problem.system, problem.validity, controller, problem.start,
                       problem.goal, build_params(o));
}

}  // namespace rogue::examples
