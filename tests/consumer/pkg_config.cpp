// A one-file user program built with `pkg-config --cflags --libs rogue` alone (no CMake): the
// version header, Eigen through a metric, and yaml-cpp through the scenario reader.
#include <cstdio>
#include <cstring>
#include <rogue/io/scenario_reader.hpp>
#include <rogue/spaces/weighted_metric.hpp>
#include <rogue/version.hpp>

int main(int argc, char** argv) {
  const rogue::Scenario sc = rogue::parse_scenario(
      "environment: {min: [0, 0], max: [4, 3], obstacles: []}\n"
      "robots: [{type: unicycle2_v0, start: [0.5, 0.5, 0, 0, 0], goal: [3.5, 2.5, 0, 0, 0]}]\n",
      "inline");
  const rogue::EuclideanMetric<2> d;
  std::printf("rogue %s (%d.%d.%d): scenario %s, %zu query, start-goal %.1f m\n", ROGUE_VERSION,
              ROGUE_VERSION_MAJOR, ROGUE_VERSION_MINOR, ROGUE_VERSION_PATCH, sc.name.c_str(),
              sc.queries.size(), d.distance(Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(3.5, 2.5)));
  // The version the build expected, when given: the header and the package must agree.
  if (argc > 1 && std::strcmp(argv[1], ROGUE_VERSION) != 0) {
    std::fprintf(stderr, "version header says %s, the package %s\n", ROGUE_VERSION, argv[1]);
    return 1;
  }
  return sc.queries.size() == 1 ? 0 : 1;
}
