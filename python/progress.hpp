// Long engine work without the GIL, reporting to a Python callable.
//
// The engine calls Progress on the thread that started the work (sightline/progress.hpp), with
// the GIL released here; the bridge takes the GIL back for each report, calls progress(done,
// total) (tqdm-friendly: any callable of two ints) and checks for Ctrl-C. Returning False cancels:
// the engine throws Cancelled, which the caller sees as sightline.Cancelled. When the callback
// raises (or Ctrl-C arrives), the work is cancelled the same way and that exception is re-raised
// instead.
#pragma once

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
  explicit ProgressBridge(py::object callback) : callback_(std::move(callback)) {}

  // Always a function, so that Ctrl-C stops work even without a callback.
  Progress progress() {
    return [this](std::uint64_t done, std::uint64_t total) { return report(done, total); };
  }

  // Runs work(progress) without the GIL; re-raises what the callback raised. GIL held on entry.
  template <class Work>
  auto run(Work&& work) {
    try {
      auto result = [&] {
        py::gil_scoped_release release;
        return std::forward<Work>(work)(progress());
      }();
      rethrow_raised();  // the final report may have raised after the work was done
      return result;
    } catch (const Cancelled&) {
      rethrow_raised();
      throw;
    }
  }

 private:
  bool report(std::uint64_t done, std::uint64_t total) {
    py::gil_scoped_acquire gil;
    if (raised_) return false;
    if (PyErr_CheckSignals() != 0) {
      raised_.emplace();  // fetches the pending KeyboardInterrupt
      return false;
    }
    if (callback_.is_none()) return true;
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
  std::optional<py::error_already_set> raised_;
};

}  // namespace sightline::python
