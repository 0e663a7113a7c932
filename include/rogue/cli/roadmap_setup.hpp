#pragma once
/// \file
/// Roadmaps for the program: build one for a scenario, robot and controller, save it, load it back
/// checked against what it is asked for, and prepare the per-query guide. What a robot's
/// roadmap is made of (its configurations, metric and milestone grid) comes from its
/// description (cli/robot.hpp).
///
/// The program plans on mapped roadmaps (MappedRoadmap, format version 5): a file of that format
/// is mapped where it lies, checked, and planned on without building anything; a version 1-3
/// file is read, checked and made mappable in memory (a cache file is then rewritten in format
/// 5, so that the next run maps it); a roadmap built in this process is saved in format 5 and
/// planned on from its image in memory.

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "rogue/cli/learned.hpp"
#include "rogue/cli/roadmap_options.hpp"
#include "rogue/cli/robot.hpp"
#include "rogue/controllers/pose_reaching.hpp"
#include "rogue/io/obstacle_lines.hpp"
#include "rogue/io/scenario_reader.hpp"
#include "rogue/roadmap/builder.hpp"
#include "rogue/roadmap/mapped_roadmap.hpp"
#include "rogue/roadmap/passage_milestones.hpp"
#include "rogue/roadmap/query.hpp"
#include "rogue/roadmap/roadmap.hpp"
#include "rogue/roadmap/roadmap_io.hpp"
#include "rogue/roadmap/sparse.hpp"
#include "rogue/roadmap/wavefront.hpp"

namespace rogue::cli {

/// The roadmap of robot R: milestones in its configurations, its roadmap metric.
template <class R>
using RoadmapOf = Roadmap<typename R::Config, typename R::Metric>;

/// Robot R's roadmap as the program plans on it: a version-5 image, mapped from its file or held
/// in memory (see the file comment).
template <class R>
using MappedRoadmapOf = MappedRoadmap<typename R::Config, typename R::Metric>;

/// One query over robot R's roadmap (prepare_query, RogueTree).
template <class R>
using QueryOf = RoadmapQuery<typename R::Config, typename R::Metric, MappedRoadmapOf<R>>;

/// The roadmap file formats the program writes: 5 (mapped, the default) or 3 (read whole: for
/// older builds and other readers).
inline void check_roadmap_format(int format) {
  if (format != static_cast<int>(RoadmapFormat::mapped_version) &&
      format != static_cast<int>(RoadmapFormat::version))
    throw std::invalid_argument("--format: expected 5 (mapped) or 3, got " +
                                std::to_string(format));
}

/// Saves `rows` (a built Roadmap, an update's result) to `path` in `format` (check_roadmap_format),
/// its nearest-milestone index under `metric`.
template <class Rows, class Metric>
void save_roadmap_as(const std::filesystem::path& path, const Rows& rows, const Metric& metric,
                     int format) {
  check_roadmap_format(format);
  if (format == static_cast<int>(RoadmapFormat::version))
    save_roadmap(path, rows);
  else
    save_mapped_roadmap(path, rows, metric);
}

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

/// The options a robot and scenario call for: the robot's defaults (its description's
/// `defaults`), then the scenario file's `roadmap:` map (read_scenario_roadmap), then whatever
/// the user set, which wins.
inline RoadmapOptions for_scenario(RoadmapOptions o, const Scenario& sc, const RobotDefaults& r) {
  RoadmapOptions d = roadmap_options(r);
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

/// for_scenario for the robot of list L called `system`.
template <class L>
RoadmapOptions for_scenario(const RoadmapOptions& o, const Scenario& sc,
                            const std::string& system) {
  return L::with_robot(system,
                       [&](auto robot) { return for_scenario(o, sc, decltype(robot)::defaults); });
}

inline const char* controller_names() {
  return "pose, learned (the shipped policy for the system), learned:FILE";
}

/// Calls f with the controller called `name` for robot R's system s: "pose" (the analytic law),
/// "learned" (<controllers>/<system>.weights) or "learned:FILE" (a weights file of `rogue train`).
template <class R, class F>
decltype(auto) with_controller(const std::string& name, const typename R::System& s, F&& f) {
  if (name == "pose" || name == "pose_reaching") return f(R::pose_controller(s));
  if constexpr (HasPolicy<R>) {
    if (name == "learned")
      return f(load_learned_controller<R>(
          shipped_policy_path(controller_dir(), std::string(s.name())), s));
    if (name.rfind("learned:", 0) == 0) return f(load_learned_controller<R>(name.substr(8), s));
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
/// The scenario's world: its 3-D world when it has one (whose top view would not tell two
/// heights of a box apart), else its planar world.
inline std::string world_hash(const Scenario& sc) {
  if (!sc.world_3d) return world_hash(sc.world);
  Fnv1a h;
  h.add_vector(sc.world_3d->min()).add_vector(sc.world_3d->max());
  for (const auto& b : sc.world_3d->boxes()) h.add_vector(b.center).add_vector(b.size);
  return h.hex();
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
template <class R>
std::vector<typename R::Config> extra_milestones_for(const Scenario& sc,
                                                     const typename R::System& s,
                                                     const RoadmapOptions& o) {
  if (!o.passages) return {};
  if constexpr (!R::ground || R::Config::SizeAtCompileTime != 3) {
    throw std::invalid_argument("--passages: for robots that drive on (x, y, heading); " +
                                std::string(s.name()) + "'s configurations are not");
  } else {
    PassageParams p;
    p.bridge_length = o.spacing;
    p.separation = 0.5 * o.spacing;
    return passage_milestones(s, R::validity(sc, s), R::milestone_grid(sc, s, o), p);
  }
}

/// Everything a roadmap file must match to be reused: the builder's own keys (its extra
/// milestones `extras`, extra_milestones_for's) plus the scenario, its world, the system's
/// parameters and the controller's.
template <class R, class C>
Fingerprint expected_fingerprint(const Scenario& sc, const typename R::System& s,
                                 const C& controller, const RoadmapOptions& o,
                                 const std::vector<typename R::Config>& extras) {
  Fingerprint fp = roadmap_fingerprint(s, R::roadmap_metric(s, o), R::milestone_grid(sc, s, o),
                                       build_params(o), extras);
  if (o.sparse > 0) fp.set("sparse_stretch", o.sparse);
  fp.set("scenario", sc.name);
  fp.set("world", world_hash(sc));
  fp.set("system_params", s.describe());
  fp.set("controller", controller.describe());
  return fp;
}

template <class R, class C>
Fingerprint expected_fingerprint(const Scenario& sc, const typename R::System& s,
                                 const C& controller, const RoadmapOptions& o) {
  return expected_fingerprint<R>(sc, s, controller, o, extra_milestones_for<R>(sc, s, o));
}

/// The roadmap thinned with stretch o.sparse, the edges kept said on stderr.
template <class Map>
Map sparsify(const Map& dense, const RoadmapOptions& o) {
  Map sparse = sparsify_roadmap(dense, o.sparse);
  if (o.progress)
    std::cerr << "roadmap: sparse (stretch " << o.sparse << "): " << sparse.num_edges() << " of "
              << dense.num_edges() << " edges kept\n";
  return sparse;
}

/// Builds robot R's roadmap for scenario sc with `controller` and options o (thinned when
/// o.sparse > 0), its fingerprint what load_or_build_roadmap checks.
template <class R, class C>
RoadmapOf<R> build_robot_roadmap(const Scenario& sc, const typename R::System& s,
                                 const C& controller, const RoadmapOptions& o) {
  const auto validity = R::validity(sc, s);
  const auto extras = extra_milestones_for<R>(sc, s, o);
  if (o.progress && o.passages)
    std::cerr << "roadmap: " << extras.size() << " passage milestones\n";
  auto roadmap = build_roadmap(s, validity, controller, R::roadmap_metric(s, o),
                               R::milestone_grid(sc, s, o), build_params(o), extras);
  if (o.sparse > 0) roadmap = sparsify(roadmap, o);
  const Fingerprint expected = expected_fingerprint<R>(sc, s, controller, o, extras);
  for (const auto& [k, v] : expected.entries()) roadmap.fingerprint().set(k, v);
  return roadmap;
}

/// The file of cache folder `dir` that holds the roadmap of fingerprint `fp`: named by scenario
/// and system for people to read, keyed by the fingerprint's hash, so that every command asking
/// for the same roadmap (demo, bench, naive) finds the same file, and any change of world, robot,
/// controller or roadmap option names another. A name's characters other than letters, digits,
/// '-' and '_' become '_' (a scenario name is no path).
inline std::string cached_roadmap_path(const std::string& dir, std::string scenario,
                                       std::string system, const Fingerprint& fp) {
  scenario = file_name_part(std::move(scenario));
  system = file_name_part(std::move(system));
  Fnv1a h;
  for (const auto& [k, v] : fp.entries())
    h.add_string(k).add_string("=").add_string(v).add_string(";");
  return (std::filesystem::path(dir) /
          (scenario + "_" + system + "_" + h.hex().substr(2, 12) + ".roadmap"))
      .string();
}

/// cached_roadmap_path for robot R's roadmap of scenario sc with `controller` and options `o`.
template <class R, class C>
std::string cached_roadmap_path(const std::string& dir, const Scenario& sc,
                                const std::string& system, const typename R::System& s,
                                const C& controller, const RoadmapOptions& o) {
  return cached_roadmap_path(dir, sc.name, system, expected_fingerprint<R>(sc, s, controller, o));
}

/// Loads `path` when it exists (refusing a file built for something else): a version-5 file is
/// mapped, an older one read and made mappable in memory, and rewritten in format 5 when
/// `upgrade` (a cache file). Otherwise builds the roadmap and saves it there in format 5
/// (atomically). An empty path only builds.
template <class R, class C>
std::shared_ptr<const MappedRoadmapOf<R>> load_or_build_roadmap(
    const std::string& path, const Scenario& sc, const typename R::System& s, const C& controller,
    const RoadmapOptions& o, bool upgrade = false) {
  using Config = typename R::Config;
  const auto metric = R::roadmap_metric(s, o);
  if (!path.empty() && std::filesystem::exists(path)) {
    const Fingerprint expected = expected_fingerprint<R>(sc, s, controller, o);
    if (roadmap_file_version(path) == RoadmapFormat::mapped_version)
      return std::make_shared<const MappedRoadmapOf<R>>(
          map_roadmap<Config>(path, expected, metric));
    std::string image = detail::encode_mapped_rows<R::Config::RowsAtCompileTime>(
        load_roadmap_rows<Config>(path, expected, metric), metric);
    if (upgrade) detail::write_roadmap_image(path, image);
    return std::make_shared<const MappedRoadmapOf<R>>(
        MappedRoadmapOf<R>::from_image(std::move(image), path, expected, metric));
  }
  const auto roadmap = build_robot_roadmap<R>(sc, s, controller, o);
  std::string image = detail::encode_mapped_rows<R::Config::RowsAtCompileTime>(roadmap, metric);
  if (!path.empty()) {
    if (const auto dir = std::filesystem::path(path).parent_path(); !dir.empty())
      std::filesystem::create_directories(dir);
    detail::write_roadmap_image(path, image);
  }
  auto mapped = MappedRoadmapOf<R>::from_image(std::move(image), path.empty() ? "(built)" : path,
                                               roadmap.fingerprint(), metric);
  mapped.stats().seconds = roadmap.stats().seconds;  // what the build took, for its reports
  return std::make_shared<const MappedRoadmapOf<R>>(std::move(mapped));
}

/// prepare_query with the connection a roadmap of options `o` was built with.
template <class Map, class P, class C>
auto prepare_robot_query(const std::shared_ptr<const Map>& roadmap, const P& problem,
                         const C& controller, const RoadmapOptions& o) {
  return prepare_query(roadmap, problem.system, problem.validity, controller, problem.start,
                       problem.goal, build_params(o));
}

}  // namespace rogue::cli
