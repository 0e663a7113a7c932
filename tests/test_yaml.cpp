// The YAML entry point (io/yaml.hpp): limits checked while reading the text once as events, so
// that hostile files are refused after work proportional to their size.
#include <doctest/doctest.h>

#include <string>

#include "rogue/io/dynobench_trajectory.hpp"
#include "rogue/io/scenario_reader.hpp"
#include "rogue/io/yaml.hpp"

using namespace rogue;

namespace {

/// The classic alias bomb: each level is a list of ten aliases of the level below, so `levels`
/// levels expand to 10^levels scalars from about 60 bytes per level.
std::string alias_bomb(int levels) {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= levels; ++i) {
    const std::string prev = "*a" + std::to_string(i - 1);
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", " : "") + prev;
    text += "]\n";
  }
  return text;
}

std::string refusal(const std::string& text, const std::string& label = "f.yaml") {
  try {
    detail::parse_yaml(text, label);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("YAML alias bombs are refused after reading the text once, not after expanding it") {
  // 9 levels expand to 10^10 scalars (yaml-cpp's tree shares them, but a reader walking the
  // document would visit each): the old duplicate-key walk took 90 s on 524 bytes.
  const std::string bomb = alias_bomb(9);
  CHECK(bomb.size() < 700);
  const std::string why = refusal(bomb, "bomb.yaml");
  CHECK(why.find("bomb.yaml") == 0);
  CHECK(why.find("aliases expand to more than 100000 nodes") != std::string::npos);
  // The work done before the refusal is bounded by the events in the text (one per node written),
  // not by the expansion.
  try {
    detail::scan_yaml(bomb, "bomb.yaml");
    FAIL("not refused");
  } catch (const ScenarioError&) {
  }
  YamlLimits generous;
  generous.max_alias_nodes = std::uint64_t{1} << 61;
  const auto scan = detail::scan_yaml(bomb, "bomb.yaml", generous);
  CHECK(scan.events < 150);  // 10 scalars + 10 lists + 90 aliases + keys
  CHECK(scan.alias_nodes > 1'000'000'000ull);
  // The same bomb under an ignored key of a scenario, and given as a Dynobench trajectory.
  const std::string scenario = "name: s\nignored:\n" + alias_bomb(8) +
                               "environment: {min: [0, 0], max: [10, 10], obstacles: []}\n";
  std::string indented;
  for (std::size_t i = 0, start = 0; i <= scenario.size(); ++i)
    if (i == scenario.size() || scenario[i] == '\n') {
      std::string line = scenario.substr(start, i - start);
      const bool nested = line.rfind("a", 0) == 0;
      indented += (nested ? "  " : "") + line + "\n";
      start = i + 1;
    }
  CHECK_THROWS_WITH_AS(parse_scenario(indented, "s.yaml"),
                       doctest::Contains("aliases expand to more than"), ScenarioError);
  CHECK_THROWS_WITH_AS(detail::parse_yaml("states:\n" + alias_bomb(7), "plan.yaml"),
                       doctest::Contains("plan.yaml"), ScenarioError);
}

TEST_CASE("YAML aliases that reuse a block a few times are read") {
  const std::string text = "base: &b {x: 1, y: 2}\nfirst: *b\nsecond: *b\n";
  const auto root = detail::parse_yaml(text, "ok.yaml");
  CHECK(root["second"]["y"].as<int>() == 2);
  const auto scan = detail::scan_yaml(text, "ok.yaml");
  CHECK(scan.alias_nodes == 10);  // each alias adds the map and its two keys and two values
}

TEST_CASE("YAML limits: block nesting, node count, size, and a key twice, each named") {
  std::string deep;
  for (int i = 0; i < 70; ++i) deep += std::string(2 * i, ' ') + "k:\n";
  // Block nesting (indentation) is refused like flow nesting, with the limit named (yaml-cpp
  // itself said "bad file").
  CHECK(refusal(deep, "deep.yaml").find("deep.yaml") == 0);
  CHECK(refusal(deep, "deep.yaml").find("nested deeper than 64 levels at line 65") !=
        std::string::npos);
  YamlLimits small;
  small.max_nodes = 50;
  std::string many = "xs: [";
  for (int i = 0; i < 100; ++i) many += (i ? ", " : "") + std::to_string(i);
  many += "]\n";
  // The map, its key and the list are 3 nodes: the 48th entry (xs[47]) is the 51st node.
  CHECK_THROWS_WITH_AS(detail::parse_yaml(many, "many.yaml", small),
                       doctest::Contains("many.yaml: xs[47]: more than 50 YAML nodes (at line 1)"),
                       ScenarioError);
  small = {};
  small.max_bytes = 10;
  CHECK_THROWS_WITH_AS(detail::parse_yaml(many, "big.yaml", small),
                       doctest::Contains("bytes, more than the limit of 10"), ScenarioError);
  CHECK(refusal("robots:\n  - type: a\n    type: b\n", "dup.yaml") ==
        "dup.yaml: robots[0].type: expected each key once in a map, got it at lines 2 and 3");
  // A map of many keys is checked in linear time (a hash of its keys, not a list).
  std::string wide;
  for (int i = 0; i < 200'000; ++i) wide += "k" + std::to_string(i) + ": 0\n";
  wide += "k17: 1\n";
  CHECK(refusal(wide, "wide.yaml")
            .find("k17: expected each key once in a map, got it at lines 18 "
                  "and 200001") != std::string::npos);
}
