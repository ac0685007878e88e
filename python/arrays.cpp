// numpy arguments checked and converted at the entry of each binding (python/arrays.hpp).
#include "arrays.hpp"

#include <cmath>
#include <limits>
#include <type_traits>

#include "errors.hpp"

namespace sightline::python {
namespace {

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string dtype_text(const py::array& a) { return py::str(a.dtype()).cast<std::string>(); }

void require_shape(const py::array& a, const char* name, std::initializer_list<py::ssize_t> shape, const char* wanted) {
  bool ok = a.ndim() == static_cast<py::ssize_t>(shape.size());
  for (py::ssize_t i = 0; ok && i < a.ndim(); ++i) {
    const py::ssize_t extent = shape.begin()[i];
    ok = extent < 0 || a.shape(i) == extent;  // -1: any extent
  }
  if (!ok) raise_invalid_argument(name, std::string("expected an array of shape ") + wanted + ", got shape " + shape_text(a));
}

void require_real(const py::array& a, const char* name) {
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    raise_invalid_argument(name, "expected real numbers (a float or integer dtype), got " + dtype_text(a));
}

}  // namespace

py::array as_array(py::handle obj, const char* name) {
  try {
    return py::module_::import("numpy").attr("asarray")(obj).cast<py::array>();
  } catch (py::error_already_set& e) {
    // numpy's "inhomogeneous shape" for lists of rows of different lengths (polygons of mixed
    // degree), said as this call's error about its argument.
    if (!e.matches(PyExc_ValueError)) throw;
    raise_invalid_argument(name, std::string("is not a rectangular array (rows of different lengths?): ") + e.what());
  }
}

std::vector<glm::dvec3> points_from(py::handle obj, const char* name) {
  const py::array a = as_array(obj, name);
  require_shape(a, name, {-1, 3}, "[N, 3]");
  require_real(a, name);
  const auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  const auto v = values.unchecked<2>();
  std::vector<glm::dvec3> points(static_cast<std::size_t>(v.shape(0)));
  for (py::ssize_t i = 0; i < v.shape(0); ++i) points[i] = {v(i, 0), v(i, 1), v(i, 2)};
  return points;
}

std::vector<Triangle> triangles_from(py::handle obj, const char* name) {
  const py::array a = as_array(obj, name);
  require_shape(a, name, {-1, 3}, "[M, 3]");
  const char kind = a.dtype().kind();
  if (kind != 'i' && kind != 'u')
    raise_invalid_argument(name, "expected integer vertex indices, got " + dtype_text(a));
  // Every integer dtype fits int64 except uint64, which is read as such.
  std::vector<Triangle> triangles(static_cast<std::size_t>(a.shape(0)));
  const auto store = [&](auto values) {
    const auto v = values.template unchecked<2>();
    for (py::ssize_t i = 0; i < v.shape(0); ++i)
      for (py::ssize_t j = 0; j < 3; ++j) {
        const auto index = v(i, j);
        bool bad = static_cast<std::uint64_t>(index) > std::numeric_limits<std::uint32_t>::max();
        if constexpr (std::is_signed_v<decltype(index)>) bad = bad || index < 0;
        if (bad)
          raise_invalid_argument(name, "index " + std::to_string(index) + " at [" + std::to_string(i) + ", " +
                                           std::to_string(j) + "] is not a vertex index (negative or beyond 2^32 - 1)");
        triangles[i][j] = static_cast<std::uint32_t>(index);
      }
  };
  if (kind == 'u' && a.itemsize() == 8)
    store(py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast>::ensure(a));
  else
    store(py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a));
  return triangles;
}

std::vector<double> floats_from(py::handle obj, const char* name, std::size_t n) {
  const py::array a = as_array(obj, name);
  if (a.ndim() != 1 || a.shape(0) != static_cast<py::ssize_t>(n))
    raise_invalid_argument(name, "expected " + std::to_string(n) + " values (shape [" + std::to_string(n) + "]), got shape " +
                                     shape_text(a));
  require_real(a, name);
  const auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  return {values.data(), values.data() + n};
}

glm::dvec3 vec3_from(py::handle obj, const char* name) {
  const std::vector<double> v = floats_from(obj, name, 3);
  return {v[0], v[1], v[2]};
}

namespace {

template <int N>
glm::mat<N, N, double> matrix_from(py::handle obj, const char* name) {
  const py::array a = as_array(obj, name);
  const std::string wanted = "[" + std::to_string(N) + ", " + std::to_string(N) + "]";
  require_shape(a, name, {N, N}, wanted.c_str());
  require_real(a, name);
  const auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  const auto v = values.unchecked<2>();
  glm::mat<N, N, double> m(1.0);
  for (int row = 0; row < N; ++row)
    for (int col = 0; col < N; ++col) m[col][row] = v(row, col);  // glm: m[column][row]
  return m;
}

template <int N>
py::array_t<double> matrix_to_numpy(const glm::mat<N, N, double>& m) {
  py::array_t<double> out({N, N});
  auto o = out.mutable_unchecked<2>();
  for (int row = 0; row < N; ++row)
    for (int col = 0; col < N; ++col) o(row, col) = m[col][row];
  return out;
}

}  // namespace

glm::dmat3 mat3_from(py::handle obj, const char* name) { return matrix_from<3>(obj, name); }
glm::dmat4 mat4_from(py::handle obj, const char* name) { return matrix_from<4>(obj, name); }

py::array_t<double> to_numpy(const glm::dvec3& v) {
  py::array_t<double> out(3);
  auto o = out.mutable_unchecked<1>();
  for (int i = 0; i < 3; ++i) o(i) = v[i];
  return out;
}

py::array_t<double> to_numpy(const glm::dmat3& m) { return matrix_to_numpy<3>(m); }
py::array_t<double> to_numpy(const glm::dmat4& m) { return matrix_to_numpy<4>(m); }

py::bytes bytes_of(const std::vector<std::uint8_t>& bytes) {
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

std::span<const std::uint8_t> span_of(const py::bytes& bytes) {
  char* data = nullptr;
  Py_ssize_t size = 0;
  if (PyBytes_AsStringAndSize(bytes.ptr(), &data, &size) != 0) throw py::error_already_set();
  return {reinterpret_cast<const std::uint8_t*>(data), static_cast<std::size_t>(size)};
}

}  // namespace sightline::python
