#pragma once
/// \file
/// `rogue world generate`: a warehouse or campus site from a seed, written as a scenario file
/// (the library's generate_site and write_scenario behind a thin command).
///
///   rogue world generate --kind warehouse --size 200 --seed 1 --queries 4 --out site.yaml

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <CLI/CLI.hpp>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "rogue/cli/commands/common.hpp"
#include "rogue/cli/options.hpp"
#include "rogue/environment/site_generator.hpp"
#include "rogue/io/scenario_writer.hpp"

namespace rogue::cli {

struct WorldGenerateOptions {
  std::string kind = "warehouse";
  double size = 100.0;  ///< width, m
  double height = 0.0;  ///< m; 0: the same as size
  std::uint64_t seed = 1;
  int queries = 4;
  std::string robot = "treaded";
  std::string out;
};

inline int world_generate_command(const WorldGenerateOptions& o) {
  SiteSpec spec;
  spec.kind = o.kind == "campus" ? SiteKind::campus : SiteKind::warehouse;
  spec.width = o.size;
  spec.height = o.height > 0.0 ? o.height : o.size;
  spec.seed = o.seed;
  spec.queries = o.queries;
  write_scenario(o.out, site_scenario(generate_site(spec), o.robot));
  std::printf("wrote %s\n", o.out.c_str());
  return 0;
}

/// Adds `world generate` to `app` (its --robot one of list L's planar-world robots); returns the
/// `world` subcommand.
template <class L>
CLI::App* add_world(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<WorldGenerateOptions>();
  auto* world = app.add_subcommand("world", "generate worlds");
  world->require_subcommand(1);
  auto* gen = world->add_subcommand(
      "generate", "a warehouse or campus of 20 to 500 m with far-apart queries, as a scenario");
  gen->add_option("--kind", o->kind, "warehouse or campus")
      ->check(CLI::IsMember({"warehouse", "campus"}));
  const NumberRule site_side{20.0, 500.0};
  gen->add_option("--size", o->size, "width (x) of the site, m, 20 to 500")
      ->check(number_option(site_side));
  gen->add_option("--height", o->height, "depth (y) of the site, m, 20 to 500 (default: --size)")
      ->check(number_option(site_side));
  gen->add_option("--seed", o->seed, "seed of the layout and the queries")->check(whole_option(0));
  gen->add_option("--queries", o->queries, "number of queries")->check(whole_option(1, 10000));
  gen->add_option("--robot", o->robot, "the file's robot (robots[0].type): a planar-world robot")
      ->check(CLI::Validator(
          [](std::string& name) -> std::string {
            if (L::is_known(name) && !L::needs_scene(name)) return "";
            return "expected a planar-world robot (" + L::names() + "), got '" + name + "'";
          },
          "ROBOT"));
  gen->add_option("--out", o->out, "scenario file to write (YAML)")->required();
  commands.add(gen, [o] { return world_generate_command(*o); });
  return world;
}

}  // namespace rogue::cli
