// Camera JSON: {"eye":[x,y,z],"target":[x,y,z],"up":[x,y,z],"fov_y_deg":45,"width":W,"height":H,
//               "near":n,"far":f}. eye and target are required; up defaults to [0,1,0], fov_y_deg
// to 45; width/height and near/far are optional pairs (see CameraSpec).
#pragma once

#include <filesystem>
#include <string>

#include <sightline/camera.hpp>

namespace sightline {

// Reads a camera file. Throws Error(FileIo, path, what) when it cannot be read, and
// Error(FileFormat, path, what) for syntax errors, missing or mistyped fields.
// Values are range-checked later by resolve_camera / validate_camera.
CameraSpec load_camera_file(const std::filesystem::path& path);

// Parses camera JSON text; `subject` names it in errors.
CameraSpec parse_camera_json(const std::string& text, const std::string& subject);

// Writes a camera as JSON text (all fields), e.g. for --views cameras in reports.
std::string camera_to_json(const Camera& camera);

// Writes a spec as JSON text that parse_camera_json reads back to the same spec: the size and
// clip planes only when the spec has them.
std::string camera_spec_to_json(const CameraSpec& spec);

}  // namespace sightline
