// Camera JSON files: parsing (types only; values are checked by validate_camera) and writing.
#include "mesh/camera_json.hpp"

#include <fmt/format.h>
#include <glm/mat4x4.hpp>

#include <sightline/error.hpp>

#include "mesh/camera_fields_p.hpp"
#include "mesh/read_file_p.hpp"

namespace sightline {
namespace {

// A 4x4 matrix written as four rows of four numbers.
glm::dmat4 matrix_rows(const JsonField& field) {
  field.expect_array();
  if (field.size() != 4) field.fail("expected 4 rows of 4 numbers");
  glm::dmat4 m(1.0);
  for (int r = 0; r < 4; ++r) {
    const JsonField row = field.at(r);
    row.expect_array();
    if (row.size() != 4) row.fail("expected 4 numbers");
    for (int c = 0; c < 4; ++c) m[c][r] = row.at(c).number();
  }
  return m;
}

// eye, target and up of a pose matrix, which must be rigid (as camera_from_pose checks it).
void set_pose(const JsonField& field, bool opengl_camera_to_world, Camera& c) {
  const glm::dmat4 m = matrix_rows(field);
  const Pinhole any{1.0, 1.0, 0.5, 0.5, PixelCenters::Half};
  try {
    CameraIntrinsics in;
    in.world_to_camera = m;
    const Camera posed = opengl_camera_to_world ? camera_from_pose(m, any, 1, 1, 1.0, 2.0)
                                                : camera_from_intrinsics(in, 1, 1, 1.0, 2.0);
    c.eye = posed.eye;
    c.target = posed.target;
    c.up = posed.up;
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::InvalidArgument) throw;
    field.fail(e.detail());
  }
}

void parse_pinhole(const JsonField& field, const CameraSpec& spec, Camera& c) {
  if (!field.has("fx") && !field.has("fy")) {
    for (const char* key : {"cx", "cy", "pixel_centers"})
      if (field.has(key)) field[key].fail("given without fx and fy");
    return;
  }
  if (!spec.has_size) field.fail("fx and fy are in pixels of an image: give width and height with them");
  Pinhole k;
  k.fx = field.required("fx").number();
  k.fy = field.required("fy").number();
  if (field.has("pixel_centers")) {
    const JsonField centers = field["pixel_centers"];
    const auto parsed = pixel_centers_from_name(centers.string());
    if (!parsed) centers.fail("expected \"integer\" or \"half\", got \"" + centers.string() + "\"");
    k.pixel_centers = *parsed;
  }
  // The default principal point is the image centre, in the convention stated.
  const double half = k.pixel_centers == PixelCenters::Half ? 0.0 : 0.5;
  k.cx = field.has("cx") ? field["cx"].number() : 0.5 * c.width - half;
  k.cy = field.has("cy") ? field["cy"].number() : 0.5 * c.height - half;
  if (field.has("fov_y_deg")) field["fov_y_deg"].fail("given with fx and fy: give one or the other");
  c.pinhole = k;
}

Distortion parse_distortion(const JsonField& field) {
  field.expect_object({"model", "k1", "k2", "k3", "k4", "k5", "k6", "p1", "p2"});
  Distortion d;
  const JsonField model = field.required("model");
  const std::string name = model.string();
  if (name == "opencv") {
    d.model = Distortion::Model::OpenCv;
  } else if (name == "fisheye") {
    d.model = Distortion::Model::Fisheye;
    for (const char* key : {"k5", "k6", "p1", "p2"})
      if (field.has(key)) field[key].fail("not a coefficient of the fisheye model (k1..k4)");
  } else {
    model.fail("expected \"opencv\" or \"fisheye\", got \"" + name + "\"");
  }
  double* coefficients[] = {&d.k1, &d.k2, &d.k3, &d.k4, &d.k5, &d.k6, &d.p1, &d.p2};
  const char* names[] = {"k1", "k2", "k3", "k4", "k5", "k6", "p1", "p2"};
  for (int i = 0; i < 8; ++i)
    if (field.has(names[i])) *coefficients[i] = field[names[i]].number();
  return d;
}

}  // namespace

CameraSpec parse_camera_fields(const JsonField& field) {
  field.expect_object({"eye", "target", "up", "world_to_camera", "camera_to_world", "fov_y_deg", "fx", "fy", "cx", "cy",
                       "pixel_centers", "distortion", "orthographic", "width", "height", "near", "far"});
  CameraSpec spec;
  Camera& c = spec.camera;
  // The pose: eye and target (and up), or one matrix.
  const int poses = int(field.has("eye") || field.has("target")) + int(field.has("world_to_camera")) +
                    int(field.has("camera_to_world"));
  if (poses > 1) field.fail("give one pose: eye and target, world_to_camera, or camera_to_world");
  if (field.has("world_to_camera")) {
    set_pose(field["world_to_camera"], false, c);
  } else if (field.has("camera_to_world")) {
    set_pose(field["camera_to_world"], true, c);
  } else {
    c.eye = field.required("eye").vec3();
    c.target = field.required("target").vec3();
  }
  if (field.has("up")) {
    if (poses && !field.has("eye")) field["up"].fail("given with a pose matrix, which has its own");
    c.up = field["up"].vec3();
  }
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
  parse_pinhole(field, spec, c);
  if (field.has("distortion")) {
    if (!c.pinhole) field["distortion"].fail("a lens distortion needs fx and fy");
    c.distortion = parse_distortion(field["distortion"]);
  }
  if (field.has("orthographic")) {
    const JsonField ortho = field["orthographic"];
    for (const char* key : {"fov_y_deg", "fx", "fy", "distortion"})
      if (field.has(key)) field[key].fail("given with \"orthographic\": an orthographic camera has no pinhole");
    ortho.expect_object({"pixel_size"});
    c.orthographic = Orthographic{ortho.required("pixel_size").number()};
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
  std::string projection = fmt::format("  \"fov_y_deg\": {},\n", number(camera.fov_y_deg));
  if (const auto& k = camera.pinhole)
    projection = fmt::format("  \"fx\": {},\n  \"fy\": {},\n  \"cx\": {},\n  \"cy\": {},\n  \"pixel_centers\": \"{}\",\n",
                             number(k->fx), number(k->fy), number(k->cx), number(k->cy), pixel_centers_name(k->pixel_centers));
  if (const auto& o = camera.orthographic) projection = fmt::format("  \"orthographic\": {{\"pixel_size\": {}}},\n", number(o->pixel_size));
  if (const auto& d = camera.distortion) {
    std::string coefficients = fmt::format("\"model\": \"{}\"", distortion_model_name(d->model));
    const double values[] = {d->k1, d->k2, d->k3, d->k4, d->k5, d->k6, d->p1, d->p2};
    const char* names[] = {"k1", "k2", "k3", "k4", "k5", "k6", "p1", "p2"};
    const int count = d->model == Distortion::Model::Fisheye ? 4 : 8;
    for (int i = 0; i < count; ++i) coefficients += fmt::format(", \"{}\": {}", names[i], number(values[i]));
    projection += "  \"distortion\": {" + coefficients + "},\n";
  }
  return fmt::format(
      "{{\n  \"eye\": {},\n  \"target\": {},\n  \"up\": {},\n{}  \"width\": {},\n"
      "  \"height\": {},\n  \"near\": {},\n  \"far\": {}\n}}\n",
      vec3(camera.eye), vec3(camera.target), vec3(camera.up), projection, camera.width, camera.height,
      number(camera.near), number(camera.far));
}

std::string camera_spec_to_json(const CameraSpec& spec) {
  Json j = parse_json_text(camera_to_json(spec.camera), "camera");
  if (!spec.has_size && !spec.camera.pinhole) j.erase("width"), j.erase("height");
  if (!spec.has_clip) j.erase("near"), j.erase("far");
  return j.dump();
}

}  // namespace sightline
