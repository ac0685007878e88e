// Limits that turn impossible work into clear errors before anything large is allocated.
#pragma once

#include <cstdint>
#include <string>

#include <sightline/error.hpp>
#include <sightline/scene.hpp>

namespace sightline {

// Coordinates may be at most this many times the scene's bounding-box diagonal away from the
// origin. Beyond it a double no longer resolves the geometry to 2^-22 of its size (~4e-7: under a
// thousandth of a pixel for a scene filling a 4K image), and results would silently degrade.
inline constexpr double kMaxOffsetToExtent = 0x1p30;  // ~1.07e9

// The largest coordinate magnitude accepted anywhere (files, transforms, arrays): products of three
// coordinates (volumes, cross products, the camera framing's squares) stay finite with room.
inline constexpr double kMaxCoordinate = 1e100;

// Throws Error(kind, subject, "vertex <v> has the coordinate <c>, beyond the supported range ...")
// when a coordinate of p exceeds kMaxCoordinate in magnitude (or is not finite). `kind` is
// FileFormat for coordinates read from a file, InvalidArgument for arrays given to a call.
void check_coordinate_range(const glm::dvec3& p, std::size_t vertex, const std::string& subject, ErrorKind kind,
                            const char* where = "");

// Throws Error(kind, subject, ...) when the scene is too far from the origin for its size (see
// above), or has no extent at all; kind as for check_coordinate_range (a scene built in memory
// by default).
void check_scene_precision(const Scene& scene, const std::string& subject, ErrorKind kind = ErrorKind::InvalidArgument);

}  // namespace sightline
