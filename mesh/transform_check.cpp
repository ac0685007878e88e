#include "mesh/transform_check.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

namespace sightline {
namespace {

// |v| without overflow or underflow for any finite v: scaled by its largest component first.
double safe_length(const glm::dvec3& v) {
  const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  return m > 0.0 ? m * glm::length(v / m) : 0.0;
}

}  // namespace

std::optional<std::string> transform_problem(const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return "the transform has a non-finite entry";
  if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
    return "the last row must be [0, 0, 0, 1] (only affine transforms are supported)";
  // The determinant of the columns scaled to unit length: free of the columns' magnitudes.
  const glm::dmat3 linear(m);
  const double lengths[3] = {safe_length(linear[0]), safe_length(linear[1]), safe_length(linear[2])};
  if (!(lengths[0] > 0.0 && lengths[1] > 0.0 && lengths[2] > 0.0)) return "the matrix is singular (determinant 0)";
  const glm::dmat3 unit(linear[0] / lengths[0], linear[1] / lengths[1], linear[2] / lengths[2]);
  const double det = glm::determinant(unit);
  if (!(std::abs(det) > 1e-12)) return fmt::format("the matrix is singular (determinant {:g} of its unit columns)", det);
  return std::nullopt;
}

}  // namespace sightline
