// Engine errors as Python exceptions. The rule (README, "Python"): sightline::Cancelled becomes
// sightline.Cancelled; any other sightline::Error becomes OSError when it comes from a call whose
// job is a file (Scene.load, BspTree.load / save / read_info: missing, unreadable, malformed or
// stale, the file is the problem) and ValueError everywhere else (arrays, cameras, options,
// bytes). The message is always the engine's "<subject>: <detail>".
#pragma once

#include <pybind11/pybind11.h>
#include <string>
#include <utility>

#include <sightline/error.hpp>

namespace sightline::python {

namespace py = pybind11;

// Raises OSError with the error's message ("<file>: <detail>").
[[noreturn]] void raise_file_error(const Error& error);

// Raises ValueError with `message` (for input the bindings check themselves: shapes, dtypes).
[[noreturn]] void raise_value_error(const std::string& message);

// Runs f() (with the GIL held); an Error it throws, other than Cancelled, becomes OSError.
template <class F>
auto with_file_errors(F&& f) -> decltype(f()) {
  try {
    return std::forward<F>(f)();
  } catch (const Cancelled&) {
    throw;
  } catch (const Error& e) {
    raise_file_error(e);
  }
}

}  // namespace sightline::python
