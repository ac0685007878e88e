// nerfstudio / instant-ngp transforms.json: one calibrated camera per frame, with its lens distortion.
//
// What the projects' sources say:
// - transform_matrix is camera to world in OpenGL axes (nerfstudio process_data/colmap_utils.py,
//   colmap_to_json: "Convert from COLMAP's camera coordinate system (OpenCV) to ours (OpenGL)",
//   c2w[0:3, 1:3] *= -1).
// - applied_transform: the same colmap_to_json, unless keep_original_world_coordinate, also
//   permutes and negates the world's rows (c2w = c2w[[0, 2, 1, 3], :]; c2w[2, :] *= -1) and
//   writes that 3x4 matrix A as "applied_transform". nerfstudio_dataparser.py: "applied_transform
//   contains the transformation to saved coordinates from original data coordinates". So saved =
//   A original, and the original world's pose is inverse(A) * transform_matrix, which is what is
//   returned: the cameras sit in the world of the model the file was made from (COLMAP's).
//   "applied_scale" other than 1 is refused: nerfstudio multiplies its own scale by it without
//   stating which coordinates it was applied to.
// - Intrinsics: fl_x, fl_y, cx, cy, w, h at the top level unless a frame has its own
//   (nerfstudio_dataparser.py, "fx_fixed = 'fl_x' in meta"); instant-ngp's camera_angle_x /
//   camera_angle_y (radians) give f = 0.5 w / tan(angle / 2), one axis standing in for the other
//   when only one is given, and a missing cx, cy is the image centre (src/nerf_loader.cu,
//   read_focal_length and principal_point = 0.5).
// - Pixel centres: nerfstudio's Cameras.get_image_coords(pixel_offset=0.5) puts the top-left
//   pixel's centre at (0.5, 0.5), and colmap_to_json copies COLMAP's cx, cy unchanged:
//   PixelCenters::Half.
// - Lens distortion: nerfstudio_dataparser.py reads "distortion_params" or the keys k1, k2, k3, k4,
//   p1, p2 (a missing one 0) into [k1, k2, k3, k4, p1, p2], and cameras.py undistorts every
//   non-equirectangular camera with camera_utils.radial_and_tangential_undistort, whose model
//   (_compute_residual_and_jacobian) is x_d = x d + 2 p1 x y + p2 (r^2 + 2 x^2), y_d = y d + 2 p2 x y
//   + p1 (r^2 + 2 y^2) with d = 1 + k1 r^2 + k2 r^4 + k3 r^6 + k4 r^8. So k1, k2, k3, p1 and p2 are
//   OpenCV's, but k4 is a polynomial r^8 term, not OpenCV's k4 (the rational factor's denominator,
//   1 + k4 r^2 + ...): a non-zero k4 is refused for the perspective models. (colmap_to_json,
//   process_data/colmap_utils.py, writes SIMPLE_RADIAL, RADIAL and OPENCV as camera_model OPENCV
//   with k1, k2, p1, p2, and refuses FULL_OPENCV.)
// - camera_model OPENCV_FISHEYE is CameraType.FISHEYE: the same undistortion, then theta = |(x, y)|
//   (cameras.py, "theta = torch.sqrt(torch.sum(coord_stack**2, dim=-1))"). With p1 = p2 = 0 that is
//   theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8), OpenCV's fisheye with
//   the same k1..k4 (colmap_to_json copies COLMAP's OPENCV_FISHEYE k1..k4 unchanged); a non-zero p1
//   or p2 has no fisheye counterpart and is refused. It is a fisheye even with k1..k4 = 0.
// - Where both a frame and the top level state a distortion, the frame's set is taken whole, as for
//   the intrinsics (nerfstudio takes the top level's; ns-process-data writes only one of the two).
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <glm/matrix.hpp>
#include <numbers>
#include <optional>
#include <set>

#include <sightline/error.hpp>

#include "mesh/camera_files/camera_files_p.hpp"

namespace sightline::camera_files {
namespace {

// camera_model values (nerfstudio cameras.py, CAMERA_MODEL_TO_TYPE) of CameraType.PERSPECTIVE: a
// pinhole with OpenCV's distortion, all of them.
bool is_perspective_model(const std::string& model) {
  return model == "PINHOLE" || model == "SIMPLE_PINHOLE" || model == "OPENCV" || model == "SIMPLE_RADIAL" ||
         model == "RADIAL";
}

// A matrix written as rows: 4 rows of 4 numbers, or 3 rows (the last one [0, 0, 0, 1] implied)
// when `allow_3x4`. The bottom row must be [0, 0, 0, 1].
glm::dmat4 matrix_of_rows(const JsonField& field, bool allow_3x4) {
  field.expect_array();
  if (field.size() != 4 && !(allow_3x4 && field.size() == 3))
    field.fail(fmt::format("expected {}4 rows of 4 numbers, got {} rows", allow_3x4 ? "3 or " : "", field.size()));
  glm::dmat4 m(1.0);  // column-major: m[column][row]
  for (int r = 0; r < static_cast<int>(field.size()); ++r) {
    const JsonField row = field.at(static_cast<std::size_t>(r));
    row.expect_array();
    if (row.size() != 4) row.fail(fmt::format("expected 4 numbers, got {}", row.size()));
    for (int c = 0; c < 4; ++c) m[c][r] = row.at(static_cast<std::size_t>(c)).number();
  }
  if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
    field.fail(fmt::format("the last row must be [0, 0, 0, 1], got [{}, {}, {}, {}]", m[0][3], m[1][3], m[2][3],
                           m[3][3]));
  return m;
}

// inverse(applied_transform), or the identity when there is none.
glm::dmat4 original_from_saved(const JsonField& root) {
  if (root.has("applied_scale") && root["applied_scale"].number() != 1.0)
    root["applied_scale"].fail("an applied_scale other than 1 is not supported yet");
  if (!root.has("applied_transform")) return glm::dmat4(1.0);
  const JsonField field = root["applied_transform"];
  const glm::dmat4 applied = matrix_of_rows(field, true);
  const double det = glm::determinant(glm::dmat3(applied));
  if (!(std::abs(det) > 1e-12)) field.fail(fmt::format("the matrix is singular (determinant {})", det));
  // nerfstudio writes a rotation and translation here (its scale goes to applied_scale): a scaled
  // or sheared matrix would make every frame's pose look non-rigid, blamed on the frame.
  const glm::dmat3 r(applied);
  const glm::dmat3 gram = glm::transpose(r) * r;
  double worst = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) worst = std::max(worst, std::abs(gram[i][j] - (i == j ? 1.0 : 0.0)));
  if (worst > 1e-6)
    field.fail(fmt::format("the matrix is not rigid (its 3x3 part scales lengths by up to {:.6g}): only a rotation and a "
                           "translation are supported",
                           std::sqrt(std::max({gram[0][0], gram[1][1], gram[2][2]}))));
  return glm::inverse(applied);
}

// One frame's fields: its own value of a key, else the top level's.
class FrameFields {
 public:
  FrameFields(const JsonField& frame, const JsonField& root) : frame_(frame), root_(root) {}

  std::optional<JsonField> find(std::string_view key) const {
    if (frame_.has(key)) return frame_[key];
    if (root_.has(key)) return root_[key];
    return std::nullopt;
  }
  const JsonField& frame() const { return frame_; }
  const JsonField& root() const { return root_; }

 private:
  JsonField frame_, root_;
};

// A focal length from fl_<axis>, or from camera_angle_<axis> (radians) across `side` pixels.
std::optional<double> focal_length(const FrameFields& fields, const char* axis, int side) {
  if (const auto fl = fields.find(fmt::format("fl_{}", axis))) return fl->number();
  if (const auto angle = fields.find(fmt::format("camera_angle_{}", axis))) {
    const double a = angle->number();
    if (!(a > 0.0 && a < std::numbers::pi)) angle->fail(fmt::format("{} is outside (0, pi) radians", a));
    return 0.5 * side / std::tan(0.5 * a);
  }
  return std::nullopt;
}

// The frame's camera_model (nerfstudio's default, PERSPECTIVE, when absent); refuses the models
// that are neither a pinhole nor OpenCV's fisheye.
std::optional<std::string> frame_model(const FrameFields& fields) {
  const auto m = fields.find("camera_model");
  if (!m) return std::nullopt;
  const std::string model = m->string();
  if (!is_perspective_model(model) && model != "OPENCV_FISHEYE")
    m->fail(fmt::format("camera model {} is not supported: the models read are PINHOLE, SIMPLE_PINHOLE, SIMPLE_RADIAL, "
                        "RADIAL, OPENCV and OPENCV_FISHEYE",
                        model));
  return model;
}

// The K of one frame.
Pinhole frame_pinhole(const FrameFields& fields, int width, int height) {
  const std::optional<double> fx = focal_length(fields, "x", width), fy = focal_length(fields, "y", height);
  if (!fx && !fy) fields.frame().fail("no focal length: expected fl_x and fl_y, or camera_angle_x");
  Pinhole k;
  k.fx = fx.value_or(fy.value_or(0.0));
  k.fy = fy.value_or(k.fx);
  const auto cx = fields.find("cx"), cy = fields.find("cy");
  k.cx = cx ? cx->number() : 0.5 * width;
  k.cy = cy ? cy->number() : 0.5 * height;
  k.pixel_centers = PixelCenters::Half;
  return k;
}

// The lens distortion of one frame, nullopt for a perspective camera without one. nerfstudio's
// [k1, k2, k3, k4, p1, p2] become OpenCV's k1, k2, k3, p1, p2 (perspective; k4 must be 0) or the
// fisheye's k1..k4 (OPENCV_FISHEYE; p1, p2 must be 0): see the file's head.
std::optional<FileLens> frame_lens(const FrameFields& fields, const std::optional<std::string>& model) {
  static constexpr const char* kKeys[] = {"k1", "k2", "k3", "k4", "p1", "p2"};  // distortion_params' order
  // Find the object stating the distortion: the frame if it states any, else the top level.
  const auto states = [](const JsonField& object) {
    if (object.has("distortion_params")) return true;
    for (const char* key : kKeys)
      if (object.has(key)) return true;
    return false;
  };
  const JsonField& from = states(fields.frame()) ? fields.frame() : fields.root();
  // Read the six coefficients, each with its field for errors.
  double c[6] = {};
  std::optional<JsonField> where[6];
  if (from.has("distortion_params")) {
    const JsonField list = from["distortion_params"];
    list.expect_array();
    if (list.size() != 6) list.fail(fmt::format("expected 6 numbers [k1, k2, k3, k4, p1, p2], got {}", list.size()));
    for (std::size_t i = 0; i < 6; ++i) c[i] = (where[i] = list.at(i))->number();
  } else {
    for (std::size_t i = 0; i < 6; ++i)
      if (from.has(kKeys[i])) c[i] = (where[i] = from[kKeys[i]])->number();
  }

  // Refuse what OpenCV's models have no counterpart for, naming the key.
  const bool fisheye = model == "OPENCV_FISHEYE";
  const std::string label = model ? "camera model " + *model : std::string("no camera_model (a perspective camera)");
  if (!fisheye && c[3] != 0.0)
    where[3]->fail(fmt::format("{} with k4 = {}: nerfstudio's k4 is the r^8 term of its radial polynomial, which "
                               "OpenCV's model (k4 divides: 1 + k4 r^2 + ...) has no counterpart for: not supported",
                               label, c[3]));
  for (const std::size_t i : {std::size_t{4}, std::size_t{5}})
    if (fisheye && c[i] != 0.0)
      where[i]->fail(fmt::format("{} with {} = {}: OpenCV's fisheye model has no tangential terms: not supported", label,
                                 kKeys[i], c[i]));
  if (!fisheye && c[0] == 0.0 && c[1] == 0.0 && c[2] == 0.0 && c[4] == 0.0 && c[5] == 0.0) return std::nullopt;

  FileLens lens;
  Distortion& d = lens.distortion;
  d.model = fisheye ? Distortion::Model::Fisheye : Distortion::Model::OpenCv;
  d.k1 = c[0];
  d.k2 = c[1];
  d.k3 = c[2];
  if (fisheye) {
    d.k4 = c[3];
    lens.source = fmt::format("{}, k1 = {}, k2 = {}, k3 = {}, k4 = {}", label, c[0], c[1], c[2], c[3]);
  } else {
    d.p1 = c[4];
    d.p2 = c[5];
    lens.source = fmt::format("{}, k1 = {}, k2 = {}, k3 = {}, p1 = {}, p2 = {}", label, c[0], c[1], c[2], c[4], c[5]);
  }
  return lens;
}

}  // namespace

bool is_nerfstudio_transforms(const Json& json) { return json.is_object() && json.contains("frames"); }

std::vector<NamedCamera> read_nerfstudio_transforms(const Json& json, const std::string& subject) {
  const JsonField root(json, "", subject);
  const glm::dmat4 original = original_from_saved(root);
  const JsonField frames = root.required("frames");
  frames.expect_array();

  std::vector<NamedCamera> cameras;
  std::set<std::string> names;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const JsonField unnamed = frames.at(i);
    if (!unnamed.json().is_object()) unnamed.fail("expected an object");
    const std::string name = unnamed.required("file_path").string();
    // Errors from here on name the frame as well as its JSON path.
    const std::string frame_subject = item_subject(subject, "frame", name);
    const FrameFields fields(JsonField(unnamed.json(), unnamed.path(), frame_subject),
                             JsonField(json, "", frame_subject));
    if (!names.insert(name).second) fields.frame().fail("a second frame with this file_path");

    const auto w = fields.find("w"), h = fields.find("h");
    if (!w || !h) fields.frame().fail("no image size: expected w and h (the images themselves are not read)");
    const int width = w->integer(), height = h->integer();
    const std::optional<std::string> model = frame_model(fields);
    const Pinhole k = frame_pinhole(fields, width, height);
    const std::optional<FileLens> lens = frame_lens(fields, model);
    const glm::dmat4 saved = matrix_of_rows(fields.frame().required("transform_matrix"), true);
    cameras.push_back(posed_camera(frame_subject, name, original * saved, k, width, height, lens));
  }
  return cameras;
}

}  // namespace sightline::camera_files
