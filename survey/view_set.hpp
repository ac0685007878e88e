// The views of a plan, by index: every process derives the same camera for the same index, with
// nothing random left to the run (sample points come from a counter-based hash of the seed, the
// cell and the point's number, so a cell's first K points are the same whatever else is surveyed).
//
// Index order. Sphere and camera views: in their order. Cells: cell-major, then point, then face:
// index = (cell * (samples_per_cell + test_points) + point) * 6 + face, where points
// 0..samples_per_cell-1 are the cell's samples and the rest its test points; cell =
// ix + nx * (iy + ny * iz); faces +x, -x, +y, -y, +z, -z.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include <sightline/camera.hpp>

#include "survey/survey_plan.hpp"

namespace sightline::survey {

enum class ViewKind { Sphere, Camera, Sample, Test };

// "sphere", "camera", "sample", "test".
const char* view_kind_name(ViewKind kind);

// "+x", "-x", "+y", "-y", "+z", "-z".
const char* cube_face_name(int face);

struct ViewSpec {
  std::uint64_t index = 0;
  ViewKind kind = ViewKind::Sphere;
  std::string name;          // "sphere00012", "cameras.jsonl:7", "cell3/s1/+x", "cell3/t0/-z"
  Camera camera;             // valid unless `error` is set
  std::string error;         // a view that cannot run (a bad camera line): the message, naming the line
  std::uint32_t line = 0;    // camera views: the file's line number
  std::uint64_t cell = 0;    // sample and test views
  std::uint32_t point = 0;   // ... the point's number in the cell: samples first, then test points
  int face = 0;              // ... the cube face
  glm::dvec3 position{0.0};  // ... the eye
};

class ViewSet {
 public:
  // Precondition: validate_plan(plan) passed.
  explicit ViewSet(const SurveyPlan& plan);

  std::uint64_t size() const { return count_; }
  const SurveyPlan& plan() const { return plan_; }

  // The view of index i < size(). Never throws for a bad camera line: the view carries the error.
  ViewSpec view(std::uint64_t i) const;

  // Cells: a cell's grid coordinates and box, and the position of its sample (or test point)
  // number k, deterministic in (seed, cell, samples or tests, k). Test points come from a stream
  // of their own, so they are the same points whatever the number of samples.
  std::array<std::uint32_t, 3> cell_coordinates(std::uint64_t cell) const;
  Bounds cell_box(std::uint64_t cell) const;
  glm::dvec3 point_position(std::uint64_t cell, bool test, std::uint32_t k) const;

 private:
  SurveyPlan plan_;
  std::uint64_t count_ = 0;
};

// The six 90-degree square views of a cube around `eye`, with clip planes fitted to the bounds.
Camera cube_face_camera(const glm::dvec3& eye, int face, int size, const Bounds& scene_bounds);

}  // namespace sightline::survey
