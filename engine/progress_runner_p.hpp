// Runs long work on a thread of its own while the calling thread reports its progress: the user's
// Progress callback only ever runs on the thread that called the library (Python's GIL, GUI
// toolkits and progress bars need that), and returning false from it sets a flag the work polls.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <future>
#include <string>
#include <thread>
#include <utility>

#include <sightline/error.hpp>
#include <sightline/progress.hpp>

namespace sightline::engine {

// Runs work() and returns its result. Without a callback the work runs on this thread. With one,
// poll() -> (done, total) is reported every `period` and once at the end; when the callback
// returns false, `cancel` is set (the work is expected to poll it and stop soon) and the call
// throws Cancelled(what), even if the work had already finished: the caller said stop. Exceptions
// of the work are rethrown here.
template <class Work, class Poll>
auto run_with_progress(const Progress& progress, std::atomic<bool>& cancel, const std::string& what, Work&& work,
                       Poll&& poll, std::chrono::milliseconds period = std::chrono::milliseconds(100)) {
  if (!progress) return work();
  auto task = std::async(std::launch::async, [&] { return work(); });
  // An exception from the callback (a Python KeyboardInterrupt, say) also cancels; it is rethrown
  // once the work has stopped, since the work's thread must not outlive this call.
  std::exception_ptr callback_error;
  const auto report = [&] {
    const auto [done, total] = poll();
    try {
      if (!progress(done, total)) cancel.store(true, std::memory_order_relaxed);
    } catch (...) {
      callback_error = std::current_exception();
      cancel.store(true, std::memory_order_relaxed);
    }
  };
  while (task.wait_for(period) != std::future_status::ready)
    if (!cancel.load(std::memory_order_relaxed)) report();
  if (!cancel.load(std::memory_order_relaxed)) report();
  if (cancel.load(std::memory_order_relaxed)) {
    try {
      (void)task.get();
    } catch (const Cancelled&) {
      // expected: the work saw the flag
    } catch (...) {
      if (!callback_error) throw;  // the work failed on its own: that error says more
    }
    if (callback_error) std::rethrow_exception(callback_error);
    throw Cancelled(what);
  }
  return task.get();
}

}  // namespace sightline::engine
