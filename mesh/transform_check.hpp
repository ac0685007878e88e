// The one test of a mesh transform that both the scene JSON loader and scenes from arrays apply.
#pragma once

#include <glm/mat4x4.hpp>
#include <optional>
#include <string>

namespace sightline {

// What is wrong with an object-to-world transform, or nullopt when it is usable: a non-finite
// entry, a projective last row (only affine transforms keep triangles triangles), or a singular
// linear part (determinant zero relative to its columns' sizes, computed without overflow).
std::optional<std::string> transform_problem(const glm::dmat4& m);

}  // namespace sightline
