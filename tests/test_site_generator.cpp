#include <doctest/doctest.h>

#include "planar_test_helpers.hpp"

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "disc_grid.hpp"
#include "rogue/environment/site_generator.hpp"
#include "rogue/io/scenario.hpp"
#include "rogue/io/scenario_writer.hpp"  // site_scenario

using namespace rogue;
using rogue::test::DiscGrid;

namespace {

using SiteTestSystem = rogue::test::PlanarTestSystem;

using rogue::test::same_world;

// The smallest gap between two boxes that do not touch (infinity when all touch or overlap), and
// the smallest gap between a box and a wall it does not touch: what decides whether a disc of
// radius 0.6 can pass everywhere it is meant to.
double smallest_gap(const PlanarWorld& w) {
  double gap = INFINITY;
  const auto& bs = w.boxes();
  for (std::size_t i = 0; i < bs.size(); ++i) {
    const Eigen::Vector2d lo = bs[i].lo() - w.min(), hi = w.max() - bs[i].hi();
    for (double g : {lo.x(), lo.y(), hi.x(), hi.y()})
      if (g > 1e-9) gap = std::min(gap, g);
    for (std::size_t j = i + 1; j < bs.size(); ++j) {
      const Eigen::Vector2d d = (bs[i].lo() - bs[j].hi())
                                    .cwiseMax(bs[j].lo() - bs[i].hi())
                                    .cwiseMax(Eigen::Vector2d::Zero());
      if (d.norm() > 1e-9) gap = std::min(gap, d.norm());
    }
  }
  return gap;
}

}  // namespace

TEST_CASE(
    "generate_site: warehouses and campuses of 20, 100 and 200 m are one region with "
    "far-apart, free, connected queries") {
  const SiteTestSystem sys;
  for (const SiteKind kind : {SiteKind::warehouse, SiteKind::campus})
    for (const double size : {20.0, 100.0, 200.0})
      for (const std::uint64_t seed : {1u, 2u, 3u}) {
        INFO(std::string(site_kind_name(kind)) << " " << size << " m, seed " << seed);
        const Site site = generate_site({kind, size, size, seed, 4});
        REQUIRE(site.queries.size() == 4);
        CHECK(site.world.boxes().size() > (size < 50 ? 3u : 20u));
        const DiscGrid disc(site.world, 0.6);
        CHECK(disc.components() == 1);
        const Scenario sc = site_scenario(site);
        const auto world = std::make_shared<const PlanarWorld>(site.world);
        for (const Footprint& f : {Footprint::rectangle(0.9, 0.6), Footprint::rectangle(0.9, 0.5),
                                   Footprint::disc(0.99)}) {
          const PlanarValidity<SiteTestSystem> validity(world, f, sys);
          CHECK_NOTHROW(check_queries(sc, validity, sys));
        }
        for (const SiteQuery& q : site.queries) {
          CHECK((q.goal.head<2>() - q.start.head<2>()).norm() >= 0.5 * std::hypot(size, size));
          CHECK(disc.connects(q));
        }
      }
}

TEST_CASE("generate_site: gaps between obstacles are 0 or at least 1.8 m (200 m sites)") {
  for (const SiteKind kind : {SiteKind::warehouse, SiteKind::campus})
    for (const std::uint64_t seed : {1u, 2u}) {
      INFO(std::string(site_kind_name(kind)) << " seed " << seed);
      CHECK(smallest_gap(generate_site({kind, 200, 200, seed, 1}).world) >= 1.8 - 1e-9);
    }
}

TEST_CASE("generate_site: the same spec gives the same site, another seed another one") {
  for (const SiteKind kind : {SiteKind::warehouse, SiteKind::campus}) {
    const Site a = generate_site({kind, 120, 80, 7, 3}), b = generate_site({kind, 120, 80, 7, 3});
    const Site c = generate_site({kind, 120, 80, 8, 3});
    CHECK(same_world(a.world, b.world));
    CHECK(a.queries[2].goal == b.queries[2].goal);
    CHECK_FALSE(same_world(a.world, c.world));
    CHECK(a.world.max() == Eigen::Vector2d(120, 80));
  }
  CHECK(generate_site({SiteKind::campus, 20, 20, 1, 1}).name == "campus-20x20-seed1");
}

TEST_CASE("generate_site refuses sizes outside [20, 500] m and query counts outside [1, 10000]") {
  CHECK_THROWS_AS(generate_site({SiteKind::warehouse, 19.9, 100, 1, 1}), std::invalid_argument);
  CHECK_THROWS_AS(generate_site({SiteKind::campus, 100, 501, 1, 1}), std::invalid_argument);
  CHECK_THROWS_AS(generate_site({SiteKind::campus, NAN, 100, 1, 1}), std::invalid_argument);
  CHECK_THROWS_AS(generate_site({SiteKind::campus, 100, 100, 1, 0}), std::invalid_argument);
}
