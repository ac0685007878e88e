// The camera JSON object, shared by camera files and a scene's "cameras".
#pragma once

#include <sightline/camera.hpp>
#include "mesh/json_read_p.hpp"

namespace sightline {

// Parses {"eye", "target", "up", "fov_y_deg", "width", "height", "near", "far"} (see
// camera_json.hpp). Throws Error(FileFormat, ...) naming the field's JSON path for unknown keys,
// missing eye or target, wrong types, non-integer sizes, and width without height or near without
// far.
CameraSpec parse_camera_fields(const JsonField& field);

}  // namespace sightline
