// Pictures a person reads alone: title above the world, axes in metres, a scale bar, a legend
// beside the world with each entry once, and roadmaps thinned to a bounded size.
#include <doctest/doctest.h>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "rogue/draw/planar.hpp"
#include "rogue/draw/roadmap.hpp"
#include "rogue/roadmap/roadmap.hpp"

using namespace rogue;

namespace {
std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}
}  // namespace

TEST_CASE("nice_length: 1, 2 or 5 times a power of ten, at least the asked pixels") {
  CHECK(SvgCanvas::nice_length(36, 60) == doctest::Approx(2.0));    // 1.67 m -> 2 m
  CHECK(SvgCanvas::nice_length(10, 60) == doctest::Approx(10.0));   // 6 m -> 10 m
  CHECK(SvgCanvas::nice_length(400, 60) == doctest::Approx(0.2));   // 0.15 m -> 0.2 m
  CHECK(SvgCanvas::nice_length(1, 300) == doctest::Approx(500.0));  // 300 m -> 500 m
}

TEST_CASE("the frame: title above the world, axes labelled in metres, scale bar, legend once") {
  SvgCanvas c(0, 0, 20, 10, 36);
  c.title("narrow <demo> & more");
  c.box(5, 5, 1, 1, "fill:#8c8c8c");
  c.legend(LegendGlyph::area, "fill:#8c8c8c", "obstacle");
  c.legend(LegendGlyph::area, "fill:#8c8c8c", "obstacle");  // not repeated
  c.legend(LegendGlyph::line, "stroke:red", "plan");
  const std::string svg = c.str();
  CHECK(count(svg, ">obstacle<") == 1);
  CHECK(count(svg, ">plan<") == 1);
  CHECK(svg.find("narrow &lt;demo&gt; &amp; more") != std::string::npos);  // escaped
  // The title sits in the band above the world (y 22 px, the world starts at 34 px).
  CHECK(svg.find("<text x=\"56.0\" y=\"22\"") != std::string::npos);
  CHECK(svg.find("translate(56.0,34.0)") != std::string::npos);
  // Ticks every 2 m (36 px/m): 0, 2, ..., 20 along x, 0 ... 10 along y; both axes named.
  for (const char* tick : {">0<", ">2<", ">10<", ">20<"}) CHECK(count(svg, tick) >= 1);
  CHECK(count(svg, ">20<") == 1);  // x only: y stops at 10
  CHECK(svg.find(">x [m]<") != std::string::npos);
  CHECK(svg.find(">y [m]<") != std::string::npos);
  CHECK(svg.find(">2 m</text>") != std::string::npos);  // the scale bar
  // The world's drawing is clipped to the world: nothing reaches the legend or the axes.
  CHECK(svg.find("clip-path=\"url(#world)\"") != std::string::npos);
  // The legend is right of the world (56 + 720 + 16 px).
  CHECK(svg.find("<rect x=\"796.0\"") != std::string::npos);
}

TEST_CASE("a roadmap is drawn with each connected pair once and thinned to max_edges") {
  Roadmap<Eigen::Vector3d> r;
  for (int i = 0; i < 40; ++i) r.add_milestone(Eigen::Vector3d(i % 8, i / 8, 0));
  std::size_t pairs = 0;
  for (std::size_t u = 0; u < 40; ++u)
    for (std::size_t v = u + 1; v < 40; v += 3) {
      r.add_edge(u, v, 1.0);
      r.add_edge(v, u, 1.0);  // both ways: one segment
      ++pairs;
    }
  const RoadmapQuery<Eigen::Vector3d, WeightedMetric<3>>* no_query = nullptr;
  SvgCanvas all(0, 0, 8, 5, 36);
  draw_roadmap(all, r, no_query, true, 0);
  const std::string a = all.str();
  CHECK(count(a, "M") >= pairs);
  CHECK(a.find("roadmap edge (" + std::to_string(pairs) + ")") != std::string::npos);

  SvgCanvas thin(0, 0, 8, 5, 36);
  draw_roadmap(thin, r, no_query, true, 50);
  const std::string t = thin.str();
  CHECK(t.find("roadmap edge (50 of " + std::to_string(pairs) + " shown)") != std::string::npos);
  // The edges' path holds exactly 50 segments.
  const std::regex path("<path d=\"([^\"]*)\" style=\"fill:none;stroke:#999");
  std::smatch m;
  REQUIRE(std::regex_search(t, m, path));
  CHECK(count(m[1].str(), "M") == 50);
}

namespace {
struct Node {
  Eigen::Vector3d state;
  int parent;
  bool deleted = false;
};
struct PlanarSystem {};

/// The absolute segments of a path of "M x y l dx dy dx dy ..." chains.
std::vector<std::array<double, 4>> segments_of(const std::string& d) {
  std::vector<std::array<double, 4>> out;
  std::istringstream in(d);
  char op = 0;
  double x = 0, y = 0;
  while (in >> op) {
    if (op == 'M') {
      in >> x >> y;
    } else if (op == 'l') {
      double dx, dy;
      while (in >> dx >> dy) {
        out.push_back({x, y, x + dx, y + dy});
        x += dx, y += dy;
      }
      in.clear();
    }
  }
  return out;
}
}  // namespace

TEST_CASE("a tree is drawn as one path whose segments are exactly its live parent-child edges") {
  // 0 -> 1 -> 2, 1 -> 3, 0 -> 4, 4 -> 5 (deleted), 5 -> 6 (live child of a deleted node)
  std::vector<Node> nodes{{{1, 1, 0}, -1},  {{2, 1, 0}, 0},       {{3, 2, 0}, 1},  {{3, 0.5, 0}, 1},
                          {{1, 2.5, 0}, 0}, {{2, 3, 0}, 4, true}, {{3, 3.5, 0}, 5}};
  SvgCanvas c(0, 0, 5, 5, 10);  // 10 px/m, y flipped: py(y) = (5 - y) * 10
  draw_tree(c, PlanarSystem{}, nodes, "stroke:blue");
  const std::string svg = c.str();
  CHECK(svg.find(">tree: 5 edges, straight<") != std::string::npos);
  const std::regex path("<path d=\"([^\"]*)\" style=\"fill:none;stroke:blue\"");
  std::smatch m;
  REQUIRE(std::regex_search(svg, m, path));
  auto got = segments_of(m[1].str());
  std::vector<std::array<double, 4>> want;
  for (const auto& n : nodes)
    if (n.parent >= 0 && !n.deleted) {
      const auto& p = nodes[static_cast<std::size_t>(n.parent)].state;
      want.push_back({p[0] * 10, (5 - p[1]) * 10, n.state[0] * 10, (5 - n.state[1]) * 10});
    }
  auto near = [](const std::array<double, 4>& a, const std::array<double, 4>& b) {
    for (int i = 0; i < 4; ++i)
      if (std::abs(a[static_cast<std::size_t>(i)] - b[static_cast<std::size_t>(i)]) > 1e-6)
        return false;
    return true;
  };
  REQUIRE(got.size() == want.size());
  for (const auto& w : want) {
    bool found = false;
    for (const auto& g : got) found |= near(g, w);
    CHECK_MESSAGE(found, "edge " << w[0] << "," << w[1] << " -> " << w[2] << "," << w[3]);
  }
  // Capped: the first two edges grown (nodes 1 and 2), a subtree, and the legend says so.
  SvgCanvas capped(0, 0, 5, 5, 10);
  draw_tree(capped, PlanarSystem{}, nodes, "stroke:blue", "tree", 2);
  const std::string t = capped.str();
  CHECK(t.find(">tree: 2 of 5 edges (the first grown), straight<") != std::string::npos);
  REQUIRE(std::regex_search(t, m, path));
  got = segments_of(m[1].str());
  REQUIRE(got.size() == 2);
  CHECK(near(got[0], want[0]));
  CHECK(near(got[1], want[1]));
}
