// Engine errors as Python exceptions. Every sightline::Error becomes the sightline.<Kind>Error of
// its kind (sightline.Cancelled for Cancelled), all derived from sightline.Error and from the
// built-in a caller would have caught before (FileIoError is an OSError, InvalidArgumentError a
// ValueError, ...). The instance carries kind (a sightline.ErrorKind), subject and detail; its
// str() is the engine's message "<subject>: <detail>". The call does not choose the class, the
// kind does.
#pragma once

#include <pybind11/pybind11.h>
#include <string>

#include <sightline/error.hpp>

namespace sightline::python {

namespace py = pybind11;

// Throws Error(InvalidArgument, subject, detail) for input the bindings check themselves (shapes,
// dtypes, names, pickle states): raised as sightline.InvalidArgumentError, a ValueError.
[[noreturn]] void raise_invalid_argument(std::string subject, std::string detail);

}  // namespace sightline::python
