// Lens distortion (sightline/camera.hpp states the models): the forward map OpenCV applies, its
// inverse by Newton's method, and the checks that make the inverse well defined over an image.
#pragma once

#include <glm/vec2.hpp>
#include <optional>
#include <string>

#include <sightline/camera.hpp>

namespace sightline {

// Normalized camera coordinates (X / Z, Y / Z) to distorted ones, as cv2.projectPoints (or
// cv2.fisheye.projectPoints) computes them.
glm::dvec2 distort_normalized(const Distortion& d, glm::dvec2 p);

// The undistorted (X / Z, Y / Z) whose distortion is `distorted`, to a residual below 1e-14 of
// its size; nullopt when Newton's method does not get there (the caller has checked the camera
// with validate_distortion, which tries every border pixel).
std::optional<glm::dvec2> undistort_normalized(const Distortion& d, glm::dvec2 distorted);

// Throws Error(InvalidArgument, subject, ...) when the camera's distortion is not a one-to-one map
// over its image: non-finite coefficients, a radial function that stops increasing before the
// image's corners (the image folds), a fisheye reaching 90 degrees off axis, or a border pixel
// whose centre Newton's method cannot undistort. Precondition: camera.pinhole and the rest of
// validate_camera's checks hold.
void validate_distortion(const Camera& camera, const std::string& subject);

}  // namespace sightline
