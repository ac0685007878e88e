// sightline.Error, the class of each ErrorKind, sightline.ErrorKind, and the translation of the
// engine's exceptions into them (python/errors.hpp).
#include "errors.hpp"

#include <array>
#include <cstddef>

#include "bindings.hpp"

namespace sightline::python {
namespace {

constexpr std::size_t kKinds = static_cast<std::size_t>(ErrorKind::Internal) + 1;

// The class raised for each kind, by the kind's value. References kept on purpose until the
// interpreter ends: the translator may run as long as the module is loaded.
std::array<PyObject*, kKinds> g_class_of_kind{};

// A new exception class sightline.<name> deriving from `bases` (a class or a tuple), added to m.
PyObject* new_class(py::module_& m, const char* name, py::handle bases, const char* doc) {
  const std::string qualified = std::string("sightline.") + name;
  PyObject* cls = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (cls == nullptr) throw py::error_already_set();
  m.add_object(name, py::handle(cls));  // the module takes a reference of its own
  return cls;
}

// The class of `kind` (for the classes themselves, also its default `kind` attribute).
PyObject* kind_class(py::module_& m, ErrorKind kind, const char* name, py::handle bases, const char* doc) {
  PyObject* cls = new_class(m, name, bases, doc);
  py::handle(cls).attr("kind") = kind;
  g_class_of_kind[static_cast<std::size_t>(kind)] = cls;
  return cls;
}

// The engine's text as str. A path may hold bytes that are not UTF-8: kept as os.fsdecode keeps
// them, so that `subject` still names the file.
py::str text(const std::string& s) {
  PyObject* o = PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), "surrogateescape");
  if (o == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::str>(o);
}

// Sets the Python error for `e`: an instance of its kind's class made from the message alone (so
// that str() is the message, OSError's too), with kind, subject and detail set on it.
void set_python_error(const Error& e) {
  const auto index = static_cast<std::size_t>(e.kind());
  PyObject* cls = g_class_of_kind[index < kKinds ? index : static_cast<std::size_t>(ErrorKind::Internal)];
  py::object error = py::handle(cls)(text(e.what()));
  error.attr("kind") = e.kind();
  error.attr("subject") = text(e.subject());
  error.attr("detail") = text(e.detail());
  PyErr_SetObject(cls, error.ptr());
}

const char* const kErrorKindDoc = R"(What went wrong, for programs to branch on (the message is for people and may change).

Every sightline.Error has one as its `kind`; each kind has its own class (ErrorKind.FileStale:
FileStaleError, ...).)";

const char* const kErrorDoc = R"(The base of every error Sightline raises.

kind (ErrorKind), subject (the file path or option field at fault, '' when none) and detail (what
is wrong with it); str() is the engine's message '<subject>: <detail>'. Each kind has a subclass
that also derives from the built-in exception such a problem raised before, so that `except
OSError` or `except ValueError` keep working.)";

}  // namespace

void raise_invalid_argument(std::string subject, std::string detail) {
  throw Error(ErrorKind::InvalidArgument, std::move(subject), std::move(detail));
}

void bind_errors(py::module_& m) {
  py::enum_<ErrorKind>(m, "ErrorKind", kErrorKindDoc)
      .value("InvalidArgument", ErrorKind::InvalidArgument,
             "An option, camera, array or value given to a call is out of range or malformed (InvalidArgumentError).")
      .value("FileIo", ErrorKind::FileIo, "A file cannot be found, opened, read or written (FileIoError).")
      .value("FileFormat", ErrorKind::FileFormat,
             "A file's or a byte buffer's content is malformed, truncated or unsupported (FileFormatError).")
      .value("FileStale", ErrorKind::FileStale,
             "A cache file (a BSP tree) is valid but was made for another scene: rebuild it (FileStaleError).")
      .value("BudgetExceeded", ErrorKind::BudgetExceeded,
             "The work would need more memory than the budget allows (BudgetExceededError).")
      .value("Cancelled", ErrorKind::Cancelled, "A progress callback returned False (Cancelled).")
      .value("Internal", ErrorKind::Internal, "A broken invariant: a bug in Sightline, not the input (InternalError).")
      .def_property_readonly(
          "value", [](ErrorKind kind) { return static_cast<int>(kind); }, "The kind's number (the C++ enum's value).");

  const py::handle base(new_class(m, "Error", PyExc_Exception, kErrorDoc));
  base.attr("subject") = "";
  base.attr("detail") = "";
  const auto bases = [&](auto... builtins) { return py::make_tuple(base, py::handle(builtins)...); };
  kind_class(m, ErrorKind::InvalidArgument, "InvalidArgumentError", bases(PyExc_ValueError),
             "An option, camera, array or value given to a call is out of range or malformed. Also a ValueError.");
  kind_class(m, ErrorKind::FileIo, "FileIoError", bases(PyExc_OSError),
             "A file or directory cannot be found, opened, read, written or renamed (subject: its path). Also an "
             "OSError, made from the message alone: errno and filename are None.");
  const py::handle format(kind_class(
      m, ErrorKind::FileFormat, "FileFormatError", bases(PyExc_OSError, PyExc_ValueError),
      "A file's (or a byte buffer's, a pickle's) content is malformed, truncated, corrupted or of an unsupported "
      "version (subject: the path, or the name given to the bytes). Both an OSError and a ValueError, as "
      "io.UnsupportedOperation is: file calls raised OSError for it, byte calls ValueError."));
  kind_class(m, ErrorKind::FileStale, "FileStaleError", py::make_tuple(format),
             "A valid cache file (a BSP tree) made for another scene: rebuild it. A FileFormatError (so also an "
             "OSError and a ValueError): the file cannot be used for this scene.");
  kind_class(m, ErrorKind::BudgetExceeded, "BudgetExceededError", bases(PyExc_MemoryError),
             "Refused before allocating: the work would need more memory than the budget (the memory_budget_bytes "
             "option, 0 = 80% of RAM) or a limit allows. Also a MemoryError.");
  kind_class(m, ErrorKind::Cancelled, "Cancelled", bases(),
             "Long work (a BSP build, a multi-view check, visible_faces) stopped because its progress callback "
             "returned False. (Ctrl-C raises KeyboardInterrupt instead.)");
  kind_class(m, ErrorKind::Internal, "InternalError", bases(PyExc_RuntimeError),
             "A broken internal invariant: a bug in Sightline, never the input (please report it). Also a "
             "RuntimeError.");

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      try {
        set_python_error(e);
      } catch (py::error_already_set& failed) {
        failed.restore();  // making the exception failed (no memory): raise that instead
      }
    }
  });
}

}  // namespace sightline::python
