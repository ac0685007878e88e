// sightline.Cancelled and the translation of the engine's exceptions (python/errors.hpp).
#include "errors.hpp"

#include "bindings.hpp"

namespace sightline::python {

void raise_file_error(const Error& error) {
  // OSError(message) only: with `filename` set, str() would become "[Errno None] None: 'file'".
  PyErr_SetString(PyExc_OSError, error.what());
  throw py::error_already_set();
}

void raise_value_error(const std::string& message) { throw py::value_error(message); }

void bind_errors(py::module_& m) {
  // Leaked on purpose: the translator below may run until the interpreter ends.
  static py::handle cancelled = py::exception<Cancelled>(m, "Cancelled", PyExc_Exception).release();
  cancelled.attr("__doc__") =
      "Long work (a BSP build, a multi-view check, visible_faces) stopped because its progress callback "
      "returned False.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Cancelled& e) {
      PyErr_SetString(cancelled.ptr(), e.what());
    } catch (const Error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const InternalError& e) {
      PyErr_SetString(PyExc_RuntimeError, (std::string("internal error (a bug in Sightline): ") + e.what()).c_str());
    }
  });
}

}  // namespace sightline::python
