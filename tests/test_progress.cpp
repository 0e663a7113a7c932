// Progress lines: durations and rates rounded to what they mean, the ETA at the rate so far.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

#include "rogue/base/progress.hpp"
#include "rogue/learning/training_record.hpp"

using namespace rogue;

TEST_CASE("format_duration rounds to what a person reads, from fractions of a second to hours") {
  CHECK(format_duration(0.3) == "0.30 s");
  CHECK(format_duration(4.25) == "4.2 s");
  CHECK(format_duration(42.4) == "42 s");
  CHECK(format_duration(59.7) == "1 min 00 s");
  CHECK(format_duration(185.02) == "3 min 05 s");
  CHECK(format_duration(7620) == "2 h 07 min");
  CHECK(format_duration(3599.6) == "1 h 00 min");  // not "60 min 00 s"
  CHECK(format_duration(std::numeric_limits<double>::quiet_NaN()) == "?");
  CHECK(format_duration(std::numeric_limits<double>::infinity()) == "?");
  CHECK(format_duration(-1) == "?");
}

TEST_CASE("format_rate keeps three significant digits, and slow work reads per unit") {
  CHECK(format_rate(123456.7, "step") == "123000 step/s");
  CHECK(format_rate(3.5714, "run") == "3.57 run/s");
  CHECK(format_rate(0.125, "run") == "8.0 s/run");
  CHECK(format_rate(0, "run") == "? run/s");
}

TEST_CASE("progress_text: done/total, rate and ETA at the rate so far; resumed work is no rate") {
  CHECK(progress_text(10, 40, 20.0, "runs") ==
        "10/40 runs, 2.0 s/run, 20 s elapsed, ETA 1 min 00 s");
  CHECK(progress_text(40, 40, 80.0, "runs") == "40/40 runs, 2.0 s/run, 1 min 20 s elapsed, done");
  // 30 runs were in the file before; 5 ran here in 10 s: 5 to go at 2 s each.
  CHECK(progress_text(35, 40, 10.0, "runs", 30) == "35/40 runs, 2.0 s/run, 10 s elapsed, ETA 10 s");
  // Nothing done yet: no rate, no ETA to give.
  CHECK(progress_text(0, 40, 1.0, "runs") == "0/40 runs, 1.0 s elapsed, ETA ?");
}

TEST_CASE("training progress: the warm-up says so instead of a rate; then rate and ETA") {
  LearningCurvePoint c;
  c.decisions = 1000;
  c.train_success = 0.25;
  const std::string warm =
      describe_training_progress(c, 20000, std::numeric_limits<double>::quiet_NaN(), 0.5, false);
  CHECK(warm ==
        "train: 1000/20000 decisions, random warm-up, 0.50 s elapsed, ETA ?, train "
        "success 25.0%");
  c.decisions = 10000;
  const std::string line = describe_training_progress(c, 20000, 1000.0, 12.0, false);
  CHECK(line ==
        "train: 10000/20000 decisions, 1000 decision/s, 12 s elapsed, ETA 10 s, train "
        "success 25.0%");
}

TEST_CASE("training progress: with an engine-call cap the ETA is to the budget that ends first") {
  LearningCurvePoint c;
  c.decisions = 10000;
  c.engine_steps = 200000;  // 20 calls per decision
  c.train_success = 0.25;
  // 1000 decision/s is 20000 calls/s: 800000 calls left take 40 s, 990000 decisions 990 s.
  CHECK(describe_training_progress(c, 1000000, 1000.0, 12.0, false, 1000000) ==
        "train: 10000/1000000 decisions, 200000/1000000 engine calls, 1000 decision/s, 12 s "
        "elapsed, ETA 40 s, train success 25.0%");
  // The decision budget ends first: 10000 decisions left, 10 s.
  CHECK(describe_training_progress(c, 20000, 1000.0, 12.0, false, 1000000000) ==
        "train: 10000/20000 decisions, 200000/1000000000 engine calls, 1000 decision/s, 12 s "
        "elapsed, ETA 10 s, train success 25.0%");
}
