// What a survey computes, fixed before its first view: where the views come from (a sphere around
// the scene, a camera file, or sample points in a grid of cells), the image size, the methods and
// the options. A plan is the identity of a survey: resuming compares it field by field
// (survey.json), and an MPI run broadcasts it to every process, which derives the same views from it.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include <sightline/bounds.hpp>
#include <sightline/method.hpp>
#include <sightline/options.hpp>
#include <sightline/scene.hpp>

namespace sightline::survey {

enum class ViewSource { Sphere, Cameras, Cells };

// One non-blank line of a camera file, with its 1-based line number; or one camera of a camera
// model (COLMAP, transforms.json, Open3D: read_camera_file), numbered in file order and named.
struct CameraLine {
  std::uint32_t line = 0;
  std::string text;
  std::string name;  // the camera's name in a camera model; empty for a line of a .jsonl file
};

struct SurveyPlan {
  ViewSource source = ViewSource::Sphere;

  // Sphere: `sphere_views` views on a Fibonacci sphere around the scene (as `sightline check --views`).
  std::uint64_t sphere_views = 0;

  // Cameras: one camera JSON per line of `cameras_file` (blank lines are skipped; each other line
  // is a view, in file order); `cameras_hash` is the file's content digest.
  std::string cameras_file;
  std::vector<CameraLine> camera_lines;
  std::uint64_t cameras_hash = 0;

  // Cells: a grid of cells[0] x cells[1] x cells[2] boxes over `region`; in each, `samples_per_cell`
  // sample points and `test_points` test points (uniform in the cell, from `seed`), each seen as a
  // cube of six 90-degree square views.
  std::array<std::uint32_t, 3> cells{0, 0, 0};
  Bounds region;
  std::uint32_t samples_per_cell = 0;
  std::uint32_t test_points = 0;
  std::uint64_t seed = 1;

  // Image size of every view; for camera files, `size_given` false means a line's own width and
  // height win (640x480 when it has none).
  int width = 640, height = 480;
  bool size_given = false;

  std::vector<Method> methods{Method::ZBuffer};  // the first one's visible sets make faces and pvs
  bool check = false;                            // classify each method against the ray caster
  // Exact per-view sets (every triangle with visible area, from the BSP tree, with its area) make
  // faces and pvs instead of the first method's pixel centres; the methods are still rendered and
  // compared with them. survey.json has "exact" only when true (older surveys stay readable).
  bool exact = false;
  RenderOptions render;  // subpixel_bits, cull, raster and depth_format are used; color is always off

  // The scene the survey is of: its geometry digest (scene_content_hash), triangle count and bounds
  // (sphere cameras and clip planes are fitted to them); the BSP tree's digest when bsp is a method
  // or the sets are exact.
  std::uint64_t scene_hash = 0;
  std::uint64_t triangles = 0;
  Bounds scene_bounds;
  std::uint64_t bsp_hash = 0;
};

inline constexpr int kCubeFaces = 6;

// The most views one survey runs: its journal keeps a bit and its queue an index per view, and at
// a few hundred views a second a larger one is better split (by --region, or camera files).
inline constexpr std::uint64_t kMaxSurveyViews = 100'000'000;

// Views in the plan: sphere_views; camera lines; cells * (samples + test points) * 6.
std::uint64_t view_count(const SurveyPlan& plan);
std::uint64_t cell_count(const SurveyPlan& plan);

// The non-blank lines of a camera file (JSON Lines, `.jsonl`), or the cameras of any other camera
// file read_camera_file reads (a COLMAP model folder or file, transforms.json, Open3D JSON), as
// camera JSON lines named by image or frame. Throws Error(FileIo, path, ...) when it cannot be
// read, Error(FileFormat, path, ...) when it has no camera line, and what read_camera_file throws.
std::vector<CameraLine> read_camera_lines(const std::filesystem::path& path, std::uint64_t* content_hash = nullptr);

// Binds a plan to its scene: the geometry digest, triangle count and bounds, the region of the
// cells (the scene's bounds unless one was given: an empty plan.region), and the BSP tree's
// identity when bsp is a method or the plan is exact (bsp_digest(tree), else 0).
void bind_plan_to_scene(SurveyPlan& plan, const Scene& scene, std::uint64_t bsp_digest);

// Throws Error(InvalidArgument, "survey", ...) naming the field when the plan cannot run: no
// views, a zero cell count, an empty or inverted region, cube faces that are not square, no methods.
void validate_plan(const SurveyPlan& plan);

// The plan as JSON and back. with_lines false leaves the camera lines out (survey.json keeps the
// file's name and digest); plan_from_json throws Error(FileFormat, subject, ...) for a missing or
// mistyped field.
nlohmann::ordered_json plan_to_json(const SurveyPlan& plan, bool with_lines);
SurveyPlan plan_from_json(const nlohmann::ordered_json& json, const std::string& subject);

// "" when two plans describe the same survey (the camera lines are compared by digest), else the
// first difference, e.g. "methods: zbuffer before, zbuffer,bsp now".
std::string plan_difference(const SurveyPlan& before, const SurveyPlan& now);

}  // namespace sightline::survey
