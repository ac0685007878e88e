// Runs long work on a thread of its own while the calling thread reports its progress: the user's
// Progress callback only ever runs on the thread that called the library (Python's GIL, GUI
// toolkits and progress bars need that), and returning false from it sets a flag the work polls.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <future>
#include <thread>
#include <utility>

#include <sightline/progress.hpp>

namespace sightline::engine {

// Runs work(cancel) and returns its result. Without a callback the work runs on this thread.
// With one, poll() -> (done, total) is reported every `period` and once at the end; when the
// callback returns false, `cancel` is set and the work is expected to stop soon (throwing
// Cancelled). Exceptions of the work are rethrown here.
template <class Work, class Poll>
auto run_with_progress(const Progress& progress, std::atomic<bool>& cancel, Work&& work, Poll&& poll,
                       std::chrono::milliseconds period = std::chrono::milliseconds(100)) {
  if (!progress) return work();
  auto task = std::async(std::launch::async, [&] { return work(); });
  while (task.wait_for(period) != std::future_status::ready) {
    const auto [done, total] = poll();
    if (!cancel.load(std::memory_order_relaxed) && !progress(done, total)) cancel.store(true, std::memory_order_relaxed);
  }
  if (!cancel.load(std::memory_order_relaxed)) {
    const auto [done, total] = poll();
    (void)progress(done, total);
  }
  return task.get();
}

}  // namespace sightline::engine
