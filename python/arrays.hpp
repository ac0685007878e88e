// numpy in and out: shape and dtype checks with messages that name the argument, conversions to
// the engine's types (glm is column-major; numpy matrices are row-major, as written), and views of
// engine-owned memory.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <sightline/scene.hpp>

namespace sightline::python {

namespace py = pybind11;

// numpy.asarray(obj), so lists and tuples are accepted too.
py::array as_array(py::handle obj, const char* name = "array");

// A real array (float32, float64 or any float or integer dtype, read as float64) of shape [N, 3]
// (N may be 0). Error(InvalidArgument, name, ...) otherwise.
std::vector<glm::dvec3> points_from(py::handle obj, const char* name);

// An integer array of shape [M, 3] with entries in [0, 2^32 - 1] (whether they index an existing
// vertex is the engine's check). Error(InvalidArgument, name, ...) otherwise.
std::vector<Triangle> triangles_from(py::handle obj, const char* name);

// A real array of exactly `n` values, of shape [n].
std::vector<double> floats_from(py::handle obj, const char* name, std::size_t n);
glm::dvec3 vec3_from(py::handle obj, const char* name);

// A real matrix of shape [n, n], as written (row-major) -> glm (column-major).
glm::dmat3 mat3_from(py::handle obj, const char* name);
glm::dmat4 mat4_from(py::handle obj, const char* name);

// New numpy arrays (copies) of small values; matrices row-major.
py::array_t<double> to_numpy(const glm::dvec3& v);
py::array_t<double> to_numpy(const glm::dmat3& m);
py::array_t<double> to_numpy(const glm::dmat4& m);

// Bytes out (a copy) and in (a view valid while `bytes` lives): to_bytes, from_bytes, pickling.
py::bytes bytes_of(const std::vector<std::uint8_t>& bytes);
std::span<const std::uint8_t> span_of(const py::bytes& bytes);

// A C-contiguous view of `data` with `shape`, kept alive by `owner` (the view's base).
template <class T>
py::array view_of(const T* data, std::vector<py::ssize_t> shape, py::handle owner, bool writeable) {
  py::array view(py::dtype::of<T>(), std::move(shape), {}, data, owner);
  if (!writeable) view.attr("setflags")(py::arg("write") = false);
  return view;
}

}  // namespace sightline::python
