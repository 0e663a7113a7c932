#pragma once
/// \file
/// parallel_for: the one thread pool of rogue (roadmap builds, benchmark suites, demos).
///
/// - Dynamic scheduling: workers take the next index from a shared counter, so uneven items (a
///   milestone with many neighbours, a slow planning run) balance out.
/// - Worker-local state: the four-argument form calls `make_local()` once on each worker thread
///   (a propagator and a controller copy, say) and hands it to every item that worker runs; the
///   locals are returned after the join, so their counters can be summed. No user code needs a
///   lock.
/// - Cancellable: a set `*options.cancel` stops the workers before their next item; the result
///   says `cancelled`. `stop.requested()` lets a long item stop early too.
/// - The first exception thrown by an item (or by the progress callback) stops the other workers
///   and is rethrown on the calling thread once every worker has joined.
/// - Progress: `on_progress(done, total, elapsed)` is called on the calling thread at most every
///   `progress_interval` seconds while items run, and once at the end.
/// Items run in no particular order; a caller who needs a deterministic result stores per-index
/// results and combines them in index order after the call (as build_roadmap does).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace rogue {

struct ParallelOptions {
  /// Worker threads; 0: std::thread::hardware_concurrency(). Never more than there are items.
  unsigned threads = 0;
  /// When set and it becomes true, no further item starts.
  const std::atomic<bool>* cancel = nullptr;
  /// Called with (items done, items in all, seconds elapsed) from the calling thread.
  std::function<void(std::size_t, std::size_t, double)> on_progress{};
  double progress_interval = 0.5;  ///< seconds between progress calls (at least 0.05)
};

/// What an item may ask while it runs: whether the loop is being stopped (cancel, or an error in
/// another item).
class ParallelStop {
 public:
  /// Made by parallel_for: its own stop flag and the caller's cancel flag (may be null).
  ParallelStop(const std::atomic<bool>* stop, const std::atomic<bool>* cancel)
      : stop_(stop), cancel_(cancel) {}
  bool requested() const {
    return stop_->load(std::memory_order_relaxed) ||
           (cancel_ && cancel_->load(std::memory_order_relaxed));
  }

 private:
  const std::atomic<bool>* stop_;
  const std::atomic<bool>* cancel_;
};

template <class Local>
struct ParallelResult {
  std::vector<Local> locals;  ///< one per worker that ran
  std::size_t done = 0;       ///< items whose body returned
  bool cancelled = false;     ///< *options.cancel was set before every item had run
};

/// Runs body(local, i, stop) for every i in [0, n) on worker threads, each with its own
/// local = make_local(). See the file comment.
template <class MakeLocal, class Body>
auto parallel_for(std::size_t n, const ParallelOptions& options, MakeLocal&& make_local,
                  Body&& body) {
  using Local = std::decay_t<std::invoke_result_t<MakeLocal&>>;
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  ParallelResult<Local> result;
  unsigned threads = options.threads ? options.threads : std::thread::hardware_concurrency();
  threads = static_cast<unsigned>(std::clamp<std::size_t>(threads, 1, std::max<std::size_t>(n, 1)));

  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  const ParallelStop stop_view(&stop, options.cancel);
  std::mutex mutex;
  std::condition_variable finished;
  std::size_t running = 0;
  std::exception_ptr error;
  auto fail = [&](std::exception_ptr e) {
    const std::lock_guard lock(mutex);
    if (!error) error = std::move(e);
    stop = true;
  };

  std::vector<std::optional<Local>> locals(threads);
  auto work = [&](unsigned w) {
    try {
      // The local lives on the worker's own stack while it runs: locals side by side in one
      // vector would share cache lines, and a propagator's step counter is written every step
      // (measured: 10-20% slower roadmap builds on 2 threads).
      Local local = make_local();
      for (std::size_t i = next++; i < n && !stop_view.requested(); i = next++) {
        body(local, i, stop_view);
        ++done;
      }
      locals[w].emplace(std::move(local));
    } catch (...) {
      fail(std::current_exception());
    }
    const std::lock_guard lock(mutex);
    --running;
    finished.notify_all();
  };
  auto report = [&] {
    if (!options.on_progress) return;
    try {
      options.on_progress(done.load(), n, std::chrono::duration<double>(Clock::now() - t0).count());
    } catch (...) {
      fail(std::current_exception());
    }
  };

  std::vector<std::thread> pool;
  running = threads;
  try {
    for (unsigned w = 0; w < threads; ++w) pool.emplace_back(work, w);
  } catch (...) {  // could not start a thread: stop the ones that run, then report
    stop = true;
    {
      const std::lock_guard lock(mutex);
      running -= threads - pool.size();
    }
    for (std::thread& t : pool) t.join();
    throw;
  }
  {
    const auto interval = std::chrono::duration<double>(std::max(0.05, options.progress_interval));
    std::unique_lock lock(mutex);
    while (!finished.wait_for(lock, interval, [&] { return running == 0; })) {
      lock.unlock();
      report();
      lock.lock();
    }
  }
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  result.done = done.load();
  result.cancelled = result.done < n;  // workers stop early only when cancelled
  if (!result.cancelled) report();
  for (auto& l : locals)
    if (l) result.locals.push_back(std::move(*l));
  return result;
}

/// Runs body(i) for every i in [0, n) on worker threads; returns how many ran (fewer than n
/// only when cancelled). See the file comment.
template <class Body>
std::size_t parallel_for(std::size_t n, const ParallelOptions& options, Body&& body) {
  struct None {};
  return parallel_for(
             n, options, [] { return None{}; },
             [&](None&, std::size_t i, const ParallelStop&) { body(i); })
      .done;
}

}  // namespace rogue
