// One line of views.jsonl: what one view saw, as JSON with a fixed key order.
//
//   {"view": 12, "kind": "sample", "name": "cell0/s2/+x", "cell": 0, "point": 2, "face": "+x",
//    "camera": {"eye": [..], "target": [..], "up": [..], "fov_y_deg": 90, "width": 64, "height": 64,
//               "near": .., "far": ..},
//    "methods": [{"method": "zbuffer", "covered_pixels": 3101, "visible_triangles": 420,
//                 "ids": "<base64 runs-varint, survey/id_codec.hpp>",
//                 "check": {"agree": .., "edge": .., "depth_tie": .., "error": .., "depth_rel_max": ..}},
//                {"method": "bsp", "covered_pixels": .., "visible_triangles": .., "only_here": 0,
//                 "only_first": 1}],
//    "timing": {"ms": 3.1, "reference_ms": 1.2, "zbuffer_ms": 0.9, "bsp_ms": 1.0}}
//
// (on one line). "cell"/"point"/"face" only for cell views, "line" only for camera-file views;
// "ids" only for the first method (the one faces and pvs are made of);
// with --exact (SurveyPlan::exact) an "exact" object before "methods" holds the view's exact set
// instead, and faces and pvs are made of it:
//
//    "exact": {"visible_triangles": 21304, "visible_px2": 201734.5, "error_bound_px2": 4.4e-06,
//              "ids": "<base64 runs-varint>", "areas": "<base64 float32 LE, one per id>"},
//
// (then every method has "only_here"/"only_first" against the exact set, and "exact_ms" is in
// "timing"); "only_here"/"only_first"
// count the ids another method shows that the first does not, and the reverse; "check" only with
// --check. A view that could not run has "error" (the message, naming the camera line) instead of
// "camera" and "methods". Everything but "timing" is a function of the plan and the index alone:
// the same whichever process or thread computed it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <sightline/camera.hpp>
#include <sightline/method.hpp>

#include "survey/view_set.hpp"

namespace sightline::survey {

struct CheckCounts {
  std::uint64_t agree = 0, edge = 0, depth_tie = 0, error = 0;  // pixels (edge/depth_tie/error: id and hit/miss)
  double depth_rel_max = 0.0;
};

struct MethodResult {
  Method method = Method::ZBuffer;
  std::uint64_t covered_pixels = 0;
  std::uint64_t visible_triangles = 0;
  std::vector<std::uint32_t> ids;  // the first method: its visible ids, sorted
  std::uint64_t only_here = 0, only_first = 0;  // the other methods
  std::optional<CheckCounts> check;
  double ms = 0.0;  // timing: render and visible set
};

// The view's exact visible set (bsp/visible_area.hpp): every triangle with visible area, and the
// area in pixels^2 of the image plane, rounded to float32 (the sums are of the doubles).
struct ExactResult {
  std::vector<std::uint32_t> ids;  // sorted
  std::vector<float> areas_px2;    // per id, > 0
  std::uint64_t visible_triangles = 0;
  double visible_px2 = 0.0;      // the areas summed: the image area the scene covers
  double error_bound_px2 = 0.0;  // the view's bound B on each area's error
  double ms = 0.0;               // timing
};

struct ViewRecord {
  std::uint64_t index = 0;
  ViewKind kind = ViewKind::Sphere;
  std::string name;
  std::uint32_t line = 0;
  std::uint64_t cell = 0;
  std::uint32_t point = 0;
  int face = 0;
  std::string error;  // non-empty: the view failed, and camera and methods are absent
  Camera camera;
  std::optional<ExactResult> exact;  // with SurveyPlan::exact
  std::vector<MethodResult> methods;
  double ms = 0.0, reference_ms = 0.0;  // timing

  bool failed() const { return !error.empty(); }
};

// The ids faces and pvs count: the exact set when the record has one, else the first method's.
const std::vector<std::uint32_t>& counted_ids(const ViewRecord& record);

// The record as one line of JSON (no newline).
std::string record_to_line(const ViewRecord& record);

// A line back into a record. decode_ids false leaves the ids and areas empty (cheaper when only
// the counts are needed). Throws Error(FileFormat, subject, ...) for a line that is not a
// complete record.
ViewRecord record_from_line(std::string_view line, const std::string& subject, bool decode_ids = true);

// The index of a line written by record_to_line, read from its first field without parsing the
// rest; nullopt when the line does not start like a record.
std::optional<std::uint64_t> record_index(std::string_view line);

}  // namespace sightline::survey
