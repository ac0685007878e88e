// A distorted view's pixel samples on the pinhole image plane (ViewTransform::pixel_sample), which
// are no grid of centres there, binned into square cells for the certified reference's edge sweep.
// They depend on the lens, the intrinsics and the image size, not on the pose, so a renderer keeps
// them for the views of one calibrated camera.
#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <vector>

#include <sightline/camera.hpp>

#include "core/pixel_ray_table.hpp"
#include "core/view_transform.hpp"

namespace sightline::check {

struct PlaneSamples {
  LensKey key;
  std::vector<glm::dvec2> position;                       // per pixel, in frame order
  double lo_x = 0.0, hi_x = 0.0, lo_y = 0.0, hi_y = 0.0;  // their bounds
  double cell = 1.0;                                      // a cell's side, in plane pixels (a power of two)
  int columns = 1, rows = 1;
  std::vector<std::uint32_t> start, pixels;  // cell c holds pixels[start[c] .. start[c + 1])

  // True when these are the samples of `view`.
  bool fit(const ViewTransform& view) const { return key.fit(view); }
  std::uint64_t bytes() const {
    return position.size() * sizeof(glm::dvec2) + (start.size() + pixels.size()) * sizeof(std::uint32_t);
  }
};

// Precondition: view.distortion set (its lens attached, or each point is solved here). Cells of
// the smallest power-of-two side with at most two per sample: a wide lens spreads its samples out.
PlaneSamples bin_plane_samples(const ViewTransform& view);

}  // namespace sightline::check
