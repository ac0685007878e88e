// Long engine work without the GIL, reporting to a Python callable and stopping on Ctrl-C.
//
// The engine calls Progress on the thread that started the work (sightline/progress.hpp), with
// the GIL released here; the bridge takes the GIL back for each report, checks for signals
// (PyErr_CheckSignals: Ctrl-C's handler raises KeyboardInterrupt) and calls progress(done, total)
// (tqdm-friendly: any callable of two ints). Returning False cancels: the engine throws
// Cancelled, which the caller sees as sightline.Cancelled. When the callback raises, or a signal
// handler does (Ctrl-C), the work is cancelled the same way and that exception (KeyboardInterrupt)
// is raised instead. Without a callback the bridge only looks for signals, at most every 0.1 s.
#pragma once

#include <chrono>
#include <optional>
#include <utility>

#include <pybind11/pybind11.h>

#include <sightline/error.hpp>
#include <sightline/progress.hpp>

namespace sightline::python {

namespace py = pybind11;

class ProgressBridge {
 public:
  // `callback` is None or a callable (done, total) -> object; only `False` cancels.
  explicit ProgressBridge(py::object callback)
      : callback_(std::move(callback)), has_callback_(!callback_.is_none()), last_signal_check_(Clock::now()) {}

  // Always a function, so that Ctrl-C stops work even without a callback. Work that has no
  // progress of its own (a batch of renders) calls it between steps and stops when it returns
  // false, by throwing Cancelled.
  Progress progress() {
    return [this](std::uint64_t done, std::uint64_t total) { return report(done, total); };
  }

  // Runs work(progress) without the GIL; re-raises what the callback or a signal handler raised,
  // whatever the work threw on its way out (Cancelled, or another worker's error). GIL held on
  // entry.
  template <class Work>
  auto run(Work&& work) {
    try {
      auto result = [&] {
        py::gil_scoped_release release;
        return std::forward<Work>(work)(progress());
      }();
      rethrow_raised();  // the final report may have raised after the work was done
      return result;
    } catch (...) {
      rethrow_raised();  // the user stopped the work: their exception says why
      throw;
    }
  }

 private:
  using Clock = std::chrono::steady_clock;
  // Without a callback, how often signals are looked for: the GIL is not taken after every view
  // (it may be waited for behind other Python threads), and Ctrl-C still acts within a view or two.
  static constexpr Clock::duration kSignalPeriod = std::chrono::milliseconds(100);

  bool report(std::uint64_t done, std::uint64_t total) {
    if (raised_) return false;  // only this thread touches raised_ (the calling thread)
    const Clock::time_point now = Clock::now();
    if (!has_callback_ && now - last_signal_check_ < kSignalPeriod) return true;
    last_signal_check_ = now;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      raised_.emplace();  // fetches the pending KeyboardInterrupt
      return false;
    }
    if (!has_callback_) return true;
    try {
      const py::object answer = callback_(done, total);
      return !answer.is(py::bool_(false));
    } catch (py::error_already_set& e) {
      raised_.emplace(std::move(e));
      return false;
    }
  }

  void rethrow_raised() {
    if (!raised_) return;
    py::error_already_set e = std::move(*raised_);
    raised_.reset();
    throw e;
  }

  py::object callback_;
  bool has_callback_;
  Clock::time_point last_signal_check_;
  std::optional<py::error_already_set> raised_;
};

}  // namespace sightline::python
