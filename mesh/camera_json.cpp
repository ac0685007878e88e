// Camera JSON files: parsing (types only; values are checked by validate_camera) and writing.
#include "mesh/camera_json.hpp"

#include <fmt/format.h>

#include "mesh/camera_fields_p.hpp"
#include "mesh/read_file_p.hpp"

namespace sightline {

CameraSpec parse_camera_fields(const JsonField& field) {
  field.expect_object({"eye", "target", "up", "fov_y_deg", "width", "height", "near", "far"});
  CameraSpec spec;
  Camera& c = spec.camera;
  c.eye = field.required("eye").vec3();
  c.target = field.required("target").vec3();
  if (field.has("up")) c.up = field["up"].vec3();
  if (field.has("fov_y_deg")) c.fov_y_deg = field["fov_y_deg"].number();

  // Pairs: half a size or half a clip range has no sensible completion.
  if (field.has("width") != field.has("height"))
    field.fail(field.has("width") ? "width given without height" : "height given without width");
  if (field.has("width")) {
    c.width = field["width"].integer();
    c.height = field["height"].integer();
    spec.has_size = true;
  }
  if (field.has("near") != field.has("far"))
    field.fail(field.has("near") ? "near given without far" : "far given without near");
  if (field.has("near")) {
    c.near = field["near"].number();
    c.far = field["far"].number();
    spec.has_clip = true;
  }
  return spec;
}

CameraSpec parse_camera_json(const std::string& text, const std::string& subject) {
  const Json json = parse_json_text(text, subject);
  return parse_camera_fields(JsonField(json, "", subject));
}

CameraSpec load_camera_file(const std::filesystem::path& path) {
  return parse_camera_json(read_file_bytes(path), path.string());
}

std::string camera_to_json(const Camera& camera) {
  // One field per line; numbers as nlohmann prints them, which reads back to the same double.
  auto number = [](double v) { return Json(v).dump(); };
  auto vec3 = [&](const glm::dvec3& v) { return fmt::format("[{}, {}, {}]", number(v.x), number(v.y), number(v.z)); };
  return fmt::format(
      "{{\n  \"eye\": {},\n  \"target\": {},\n  \"up\": {},\n  \"fov_y_deg\": {},\n  \"width\": {},\n"
      "  \"height\": {},\n  \"near\": {},\n  \"far\": {}\n}}\n",
      vec3(camera.eye), vec3(camera.target), vec3(camera.up), number(camera.fov_y_deg), camera.width, camera.height,
      number(camera.near), number(camera.far));
}

}  // namespace sightline
