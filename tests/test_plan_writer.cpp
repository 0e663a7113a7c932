// Plan writer: self-describing JSON and CSV at full precision, read back exactly.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "rogue/base/binary_file.hpp"
#include "rogue/io/plan_writer.hpp"
#include "rogue/systems/unicycle.hpp"

using namespace rogue;

namespace {

/// A two-segment plan for the treaded vehicle, re-propagated like a planner's: a control on its
/// bound (0.2 m/s^2 each wheel: a = 0.2) and one with many digits.
Solution<Unicycle::State, Unicycle::Control> two_segments(const Unicycle& sys) {
  Solution<Unicycle::State, Unicycle::Control> s;
  s.solved = s.valid = true;
  s.validation_message = "ok";
  s.time_step = sys.time_step();
  s.plan = {{Unicycle::Control(0.2, 0.0), 3}, {Unicycle::Control(0.1 / 3.0, -0.1), 2}};
  Unicycle::State x = Unicycle::State::Zero();
  s.trajectory.push_back(x);
  for (const auto& seg : s.plan)
    for (int k = 0; k < seg.steps; ++k) s.trajectory.push_back(x = sys.step(x, seg.control, 0.1));
  s.cost = 0.5;
  return s;
}

}  // namespace

TEST_CASE("plan JSON names the system, the components and units, and keeps every digit") {
  const Unicycle sys(UnicycleParams::treaded());
  const auto s = two_segments(sys);
  const auto j = nlohmann::json::parse(plan_to_json(sys, s, "goal test").dump());
  CHECK(j["format"] == "rogue-plan");
  CHECK(j["version"] == 1);
  CHECK(j["system"] == "treaded");
  CHECK(j["goal_test"] == "goal test");
  REQUIRE(j["state_components"].size() == 5);
  CHECK(j["state_components"][3]["name"] == "v");
  CHECK(j["state_components"][3]["unit"] == "m/s");
  CHECK(j["control_components"][1]["unit"] == "rad/s^2");
  REQUIRE(j["controls"].size() == 2);
  CHECK(j["controls"][0]["u"][0].get<double>() == 0.2);  // exactly the bound
  CHECK(j["controls"][1]["u"][0].get<double>() == 0.1 / 3.0);
  CHECK(j["controls"][1]["t"].get<double>() == doctest::Approx(0.3));
  REQUIRE(j["states"].size() == s.trajectory.size());
  for (std::size_t k = 0; k < s.trajectory.size(); ++k)
    for (int i = 0; i < 5; ++i) CHECK(j["states"][k]["x"][i].get<double>() == s.trajectory[k][i]);
}

TEST_CASE("plan CSV: header with names and units, one row per step, values read back exactly") {
  const Unicycle sys(UnicycleParams::treaded());
  const auto s = two_segments(sys);
  const auto dir = std::filesystem::temp_directory_path() / "rogue_plan_writer_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "plan.csv";
  write_plan(path, sys, s, "g");
  std::istringstream in(detail::read_whole_file(path, "plan"));
  std::string line;
  std::getline(in, line);
  CHECK(line.rfind("# rogue-plan v1 system=treaded solved=1 approximate=0 valid=1 goal_test=g",
                   0) == 0);
  std::getline(in, line);
  CHECK(line == "# units: s,m,m,rad,m/s,rad/s,m/s^2,rad/s^2");
  std::getline(in, line);
  CHECK(line == "t,x,y,heading,v,omega,a,alpha");
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    std::string cell;
    std::vector<std::string> v;
    while (std::getline(cells, cell, ',')) v.push_back(cell);
    REQUIRE(v.size() >= 6);
    for (int i = 0; i < 5; ++i) CHECK(std::stod(v[1 + i]) == s.trajectory[rows][i]);
    if (rows < 3) CHECK(std::stod(v[6]) == 0.2);
    if (rows == 3) CHECK(std::stod(v[6]) == 0.1 / 3.0);
    ++rows;
  }
  CHECK(rows == s.trajectory.size());  // the last row: the final state, no control
  // Written through a temporary file renamed into place: nothing else is left beside it.
  CHECK(std::distance(std::filesystem::directory_iterator(dir), {}) == 1);
  std::filesystem::remove_all(dir);
}

TEST_CASE("plan JSON and CSV name the scenario and query when the origin is given, else neither") {
  const Unicycle sys(UnicycleParams::treaded());
  const auto s = two_segments(sys);
  const auto j = plan_to_json(sys, s, "g", PlanOrigin{"narrow", 2});
  CHECK(j["scenario"] == "narrow");
  CHECK(j["query"] == 2);
  const auto bare = plan_to_json(sys, s, "g");
  CHECK_FALSE(bare.contains("scenario"));
  CHECK_FALSE(bare.contains("query"));
  const std::string csv = plan_to_csv(sys, s, "g", PlanOrigin{"narrow", 2});
  CHECK(csv.rfind("# rogue-plan v1 system=treaded scenario=narrow query=2 solved=1", 0) == 0);
}

TEST_CASE("plan writer labels the components of a system that names none x0.. and u0..") {
  struct Bare {
    std::string_view name() const { return "bare"; }
  };
  CHECK(detail::labels(Bare{}, false, 2)[1].name == "x1");
  CHECK(detail::labels(Bare{}, true, 1)[0].name == "u0");
  CHECK(detail::labels(Bare{}, true, 1)[0].unit == "?");
}

TEST_CASE("plan times come from the step index: a 0.1 s step reads 0.3, not 0.30000000000000004") {
  const Unicycle sys(UnicycleParams::treaded());
  auto s = two_segments(sys);
  // A plan long enough that k * dt and a running sum both show float noise (k = 3, 6, 7, ...).
  s.plan = {{Unicycle::Control(0.1, 0.0), 30}};
  s.trajectory.assign(31, Unicycle::State::Zero());
  const std::string csv = plan_to_csv(sys, s, "goal test");
  std::istringstream in(csv);
  std::string line;
  for (int i = 0; i < 3; ++i) std::getline(in, line);  // comment, units, names
  std::size_t k = 0;
  while (std::getline(in, line)) {
    const std::string t = line.substr(0, line.find(','));
    std::ostringstream want;
    want << static_cast<double>(k) / 10.0;  // the decimal, as the shortest text prints it
    CHECK_MESSAGE(t == want.str(), "row " << k << ": t = " << t);
    ++k;
  }
  CHECK(k == 31);
  const auto j = nlohmann::json::parse(plan_to_json(sys, s, "goal test").dump());
  CHECK(j["states"][3]["t"].dump() == "0.3");
  CHECK(j["states"][7]["t"].dump() == "0.7");
  CHECK(j["controls"][0]["duration"].dump() == "3.0");
  // A step that is no whole fraction of a second keeps k * dt.
  CHECK(step_time(3, 0.3) == 3 * 0.3);
  CHECK(step_time(3, 0.05) == 0.15);
}
