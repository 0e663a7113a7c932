// sparsify_roadmap against its oracle, the dense roadmap's wavefront: for every milestone and
// several goals, dense cost-to-go <= sparse cost-to-go <= stretch x dense, with far fewer edges.
#include <doctest/doctest.h>

#include "narrow_fixture.hpp"

#include <cmath>
#include <cstddef>
#include <string>

#include "rogue/roadmap/sparse.hpp"
#include "rogue/roadmap/wavefront.hpp"

using namespace rogue;

TEST_CASE("sparsify_roadmap keeps every cost-to-go within the stretch, with fewer edges") {
  const auto& dense = *fixture::narrow_roadmap();
  for (const double stretch : {1.05, 1.25, 1.5}) {
    CAPTURE(stretch);
    const auto sparse = sparsify_roadmap(dense, stretch);
    REQUIRE(sparse.num_milestones() == dense.num_milestones());
    CHECK(sparse.num_edges() < dense.num_edges());
    CHECK(sparse.stats().edges == sparse.num_edges());
    CHECK(*sparse.fingerprint().find("sparse_stretch") == detail::format_double(stretch));
    for (std::size_t goal :
         {std::size_t{0}, dense.num_milestones() / 2, dense.num_milestones() - 1}) {
      CAPTURE(goal);
      const Wavefront wd = compute_wavefront(dense, goal);
      const Wavefront ws = compute_wavefront(sparse, goal);
      for (std::size_t v = 0; v < dense.num_milestones(); ++v) {
        REQUIRE(wd.reachable(v) == ws.reachable(v));
        if (!wd.reachable(v)) continue;
        CHECK(ws.cost_to_go[v] >= wd.cost_to_go[v] - 1e-9);
        CHECK(ws.cost_to_go[v] <= stretch * wd.cost_to_go[v] + 1e-9);
      }
    }
  }
  // Larger stretch, fewer edges; every kept edge is a dense edge with its duration.
  const auto a = sparsify_roadmap(dense, 1.05), b = sparsify_roadmap(dense, 1.5);
  CHECK(b.num_edges() < a.num_edges());
  const auto& gd = dense.graph();
  const auto& gb = b.graph();
  for (std::size_t u = 0; u < b.num_milestones(); ++u)
    for (auto [e, end] = boost::out_edges(u, gb); e != end; ++e) {
      bool found = false;
      for (auto [f, fend] = boost::out_edges(u, gd); f != fend; ++f)
        found |=
            boost::target(*f, gd) == boost::target(*e, gb) && gd[*f].duration == gb[*e].duration;
      REQUIRE(found);
    }
  CHECK_THROWS_WITH_AS(sparsify_roadmap(dense, 0.9),
                       "sparsify_roadmap: stretch: expected a number >= 1, got 0.9",
                       std::invalid_argument);
}
