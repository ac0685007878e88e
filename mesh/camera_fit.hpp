// Completing cameras from the scene: automatic framing and clip planes fitted to the bounds.
#pragma once

#include <optional>
#include <string>

#include <sightline/bounds.hpp>
#include <sightline/camera.hpp>

namespace sightline {

// A camera that sees the whole box: looks at its centre from a fixed oblique direction
// (+X, +Y, +Z octant), at a distance where the bounding sphere fits the vertical and horizontal
// field of view, with clip planes fitted by fit_clip_planes. Throws an InvalidArgument Error for
// an empty box.
Camera frame_bounds(const Bounds& bounds, int width, int height, double fov_y_deg = 45.0);

// Sets near/far so that the whole box lies inside [near, far] when seen from camera.eye:
// far just beyond the farthest corner, near just before the nearest point (or a small fraction
// of the box diagonal when the eye is inside or very close to the box).
void fit_clip_planes(Camera& camera, const Bounds& bounds);

// Completes a spec: size from the override or the spec or the default 1024x768 (a calibrated K
// given for another size is scaled to the new one: the same view, other pixels; an orthographic
// pixel size too, keeping the image's height in scene units), clip planes from
// the spec or fitted to the bounds; then validates. Throws Error(FileFormat, subject, ...) for a
// fault of the spec (it was read from a file), InvalidArgument for a bad width/height override or
// empty bounds when the spec has no clip planes.
Camera resolve_camera(const CameraSpec& spec, const Bounds& bounds, const std::string& subject,
                      std::optional<int> width = std::nullopt, std::optional<int> height = std::nullopt);

}  // namespace sightline
