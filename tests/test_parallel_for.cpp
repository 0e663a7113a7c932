// parallel_for: every index once, worker-local state, the first exception forwarded, cancel
// honoured, progress reported on the calling thread.
#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <thread>
#include <vector>

#include "rogue/base/parallel_for.hpp"

using namespace rogue;

TEST_CASE("parallel_for runs every index exactly once, on as many workers as asked") {
  for (unsigned threads : {1u, 2u, 3u, 8u}) {
    CAPTURE(threads);
    std::vector<std::atomic<int>> hits(1000);
    const std::size_t done =
        parallel_for(hits.size(), {.threads = threads}, [&](std::size_t i) { ++hits[i]; });
    CHECK(done == hits.size());
    for (const auto& h : hits) CHECK(h.load() == 1);
  }
  CHECK(parallel_for(0, {}, [](std::size_t) { FAIL("no item"); }) == 0);
}

TEST_CASE("parallel_for gives each worker its own local and returns them summed by the caller") {
  struct Local {
    std::thread::id owner = std::this_thread::get_id();
    long sum = 0;
  };
  bool same_thread = true;
  std::mutex m;
  auto result = parallel_for(
      500, {.threads = 3}, [] { return Local{}; },
      [&](Local& l, std::size_t i, const ParallelStop&) {
        if (l.owner != std::this_thread::get_id()) {
          const std::lock_guard lock(m);
          same_thread = false;
        }
        l.sum += static_cast<long>(i);
      });
  CHECK(same_thread);  // a local is made on, and used by, one worker thread
  CHECK(result.locals.size() == 3);
  CHECK_FALSE(result.cancelled);
  long total = 0;
  for (const auto& l : result.locals) total += l.sum;
  CHECK(total == 499L * 500L / 2);
}

TEST_CASE("parallel_for rethrows the first exception once every worker has stopped") {
  // Items after the failing one wait for the stop (or, were it never requested, for a minute
  // to pass) before they count: however the two workers are scheduled, a loop that stops the
  // others on the first exception ends with a few items run, one that does not runs them all.
  // (Without the wait, one worker could run all 99 999 others while the one holding item 10
  // was descheduled: CI saw exactly that.)
  std::atomic<int> ran{0};
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  CHECK_THROWS_WITH_AS(
      parallel_for(
          100000, {.threads = 2}, [] { return 0; },
          [&](int&, std::size_t i, const ParallelStop& stop) {
            if (i == 10) throw std::runtime_error("item 10 failed");
            while (i > 10 && !stop.requested() && std::chrono::steady_clock::now() < give_up)
              std::this_thread::yield();
            ++ran;
          }),
      "item 10 failed", std::runtime_error);
  CHECK(ran.load() < 100);  // the other worker stopped at its next item
  // A failing local factory is reported the same way.
  CHECK_THROWS_AS(parallel_for(
                      10, {}, []() -> int { throw std::logic_error("no local"); },
                      [](int&, std::size_t, const ParallelStop&) {}),
                  std::logic_error);
}

TEST_CASE("parallel_for stops when cancelled and says so; items may ask to stop early") {
  std::atomic<bool> cancel{false};
  std::atomic<int> ran{0}, stop_missed{0};
  auto result = parallel_for(
      100000, {.threads = 2, .cancel = &cancel}, [] { return 0; },
      [&](int&, std::size_t i, const ParallelStop& stop) {
        if (++ran == 50) cancel = true;
        // A long item would poll this; after the cancel it must say stop.
        if (cancel.load() && !stop.requested()) ++stop_missed;
        (void)i;
      });
  CHECK(result.cancelled);
  CHECK(result.done < 100000);
  CHECK(ran.load() >= 50);
  CHECK(stop_missed.load() == 0);
}

TEST_CASE("parallel_for reports progress on the calling thread, ending with everything done") {
  const auto caller = std::this_thread::get_id();
  std::vector<std::size_t> seen;
  bool on_caller = true;
  ParallelOptions options{.threads = 2, .progress_interval = 0.05};
  options.on_progress = [&](std::size_t done, std::size_t total, double elapsed) {
    on_caller = on_caller && std::this_thread::get_id() == caller;
    CHECK(total == 40);
    CHECK(elapsed >= 0);
    seen.push_back(done);
  };
  parallel_for(40, options,
               [](std::size_t) { std::this_thread::sleep_for(std::chrono::milliseconds(5)); });
  CHECK(on_caller);
  REQUIRE_FALSE(seen.empty());
  CHECK(seen.back() == 40);
  CHECK(std::is_sorted(seen.begin(), seen.end()));
}
