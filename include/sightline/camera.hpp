// The one camera every renderer takes.
//
// Conventions (stated once, used everywhere):
// - Right-handed world. The camera looks from `eye` towards `target`; view space is glm::lookAt's:
//   the camera looks down -Z, +X is right, +Y is up.
// - Projection: a pinhole. Either the look-at camera's vertical field of view `fov_y_deg` (square
//   pixels, principal point at the image centre), or a calibrated K (`pinhole`: any fx, fy, cx,
//   cy). Clip w equals the linear view depth (distance along the forward axis).
// - Pixel (x, y): x to the right, y down, row 0 is the top row. Its sample is its centre, which is
//   image position (x + 0.5, y + 0.5) measured from the image's top-left corner. Depth in a Frame is
//   linear view depth in scene units.
// - A calibrated K states pixel positions in one of two conventions (PixelCenters): `Integer`
//   (OpenCV: the top-left pixel's centre is (u, v) = (0, 0)) or `Half` (COLMAP, nerfstudio,
//   OpenGL, Open3D's ray casting: it is (0.5, 0.5)). The same camera has cx one half larger in
//   `Half` than in `Integer`.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <sightline/export.hpp>

namespace sightline {

// Where a pixel's centre lies in the (u, v) coordinates a K is written in.
enum class PixelCenters : unsigned char {
  Integer,  // the top-left pixel's centre is (0, 0): OpenCV
  Half,     // it is (0.5, 0.5): COLMAP, nerfstudio, OpenGL, Open3D's ray casting
};

// "integer" or "half".
SL_API const char* pixel_centers_name(PixelCenters centers);
// The inverse of pixel_centers_name; nullopt for any other text.
SL_API std::optional<PixelCenters> pixel_centers_from_name(const std::string& name);

// Calibrated pinhole intrinsics in pixels: K = [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] with (cx, cy)
// stated in `pixel_centers`' convention. A camera point (X, Y, Z) in OpenCV axes (x right, y down,
// z forward) lands at (u, v) = (fx X / Z + cx, fy Y / Z + cy).
struct Pinhole {
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
  PixelCenters pixel_centers = PixelCenters::Integer;
  bool operator==(const Pinhole&) const = default;
};

// Lens distortion of a calibrated camera, with OpenCV's models and coefficient names. In
// normalized camera coordinates (x, y) = (X / Z, Y / Z), r^2 = x^2 + y^2:
// - OpenCV (cv2.projectPoints; COLMAP's SIMPLE_RADIAL, RADIAL, OPENCV, FULL_OPENCV):
//     radial = (1 + k1 r^2 + k2 r^4 + k3 r^6) / (1 + k4 r^2 + k5 r^4 + k6 r^6),
//     x_d = x radial + 2 p1 x y + p2 (r^2 + 2 x^2),  y_d = y radial + p1 (r^2 + 2 y^2) + 2 p2 x y;
// - Fisheye (cv2.fisheye, Kannala-Brandt; COLMAP's OPENCV_FISHEYE): a = atan(r),
//     a_d = a (1 + k1 a^2 + k2 a^4 + k3 a^6 + k4 a^8),  (x_d, y_d) = (a_d / r) (x, y);
// then u = fx x_d + cx, v = fy y_d + cy. A pixel's sample is the exact undistorted ray of its
// centre. Only the ray caster renders distorted cameras; the other methods refuse them.
struct Distortion {
  enum class Model : unsigned char { OpenCv, Fisheye };
  Model model = Model::OpenCv;
  double k1 = 0.0, k2 = 0.0, k3 = 0.0, k4 = 0.0, k5 = 0.0, k6 = 0.0, p1 = 0.0, p2 = 0.0;  // fisheye: k1..k4
  bool operator==(const Distortion&) const = default;
};

// "opencv" or "fisheye".
SL_API const char* distortion_model_name(Distortion::Model model);

// An orthographic projection (CAD and map views): every pixel's ray is parallel to the view
// direction, starting on the plane through the eye perpendicular to it; the image is centred on
// the eye's line of sight and each pixel is `pixel_size` scene units wide and high. Pixel (x, y)'s
// ray starts at eye + right ((x + 0.5) - width / 2) pixel_size - up ((y + 0.5) - height / 2)
// pixel_size; depth is its distance along the view direction, clipped to [near, far] as for the
// pinhole. Every method, anti-aliasing, exact visibility (areas, not solid angles) and the check
// of any frame take it.
struct Orthographic {
  double pixel_size = 0.0;
  bool operator==(const Orthographic&) const = default;
};

struct Camera {
  glm::dvec3 eye{0.0, 0.0, 1.0};
  glm::dvec3 target{0.0, 0.0, 0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double fov_y_deg = 45.0;  // unused when `pinhole` is set
  int width = 1024;
  int height = 768;
  double near = 0.01;
  double far = 100.0;
  // A calibrated K, in place of fov_y_deg's centred square-pixel one. The pose stays eye, target
  // and up (camera_from_intrinsics and camera_from_pose make them from a rotation).
  std::optional<Pinhole> pinhole;
  // Lens distortion of the calibrated K (needs `pinhole`).
  std::optional<Distortion> distortion;
  // An orthographic projection, in place of fov_y_deg and without `pinhole` or `distortion`.
  std::optional<Orthographic> orthographic;
  bool operator==(const Camera&) const = default;
};

// A camera as written in a JSON file: eye and target always; `up` defaults to +Y and fov to 45.
// Image size and clip planes may be left out, to be completed from the scene (resolve_camera).
struct CameraSpec {
  Camera camera;
  bool has_size = false;  // width and height were given
  bool has_clip = false;  // near and far were given
};

// Largest accepted image side, in pixels.
inline constexpr int kMaxImageSide = 16384;

// Throws Error(InvalidArgument, subject, ...) when the camera cannot produce an image: non-finite values,
// eye == target, up parallel to the view direction, fov outside [1e-10, 180) (without a pinhole),
// fx or fy not above 1e-6 of the image's width or height (a field of view beyond 179.9999
// degrees) or above 1e12 of it (a pixel under 1e-12 radians), near <= 0, far <= near, or a width/height outside [1, kMaxImageSide]; and for a
// distortion: non-finite coefficients, a distortion without a pinhole, one that folds the image
// (its radial function not increasing out to the image's corners) or cannot be inverted at a
// border pixel, and a fisheye whose image reaches 90 degrees off axis; for an orthographic camera,
// a pixel size that is not a positive finite number, or one given with a K or a distortion.
SL_API void validate_camera(const Camera& camera, const std::string& subject);

// Pinhole intrinsics and extrinsics in the OpenCV convention:
// - K = [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] in pixels, in the convention `pixel_centers`;
// - world_to_camera = [R | t; 0 0 0 1] maps world points to camera coordinates with +X right,
//   +Y down and +Z forward (the camera looks down +Z).
// glm matrices are column-major: K[2][0] is cx, world_to_camera[3] is (t, 1).
struct CameraIntrinsics {
  glm::dmat3 k{1.0};
  glm::dmat4 world_to_camera{1.0};
  PixelCenters pixel_centers = PixelCenters::Integer;
};

// The camera of `intrinsics` with an image of width x height and clip planes near, far: any fx, fy
// > 0 and any principal point. Against Camera's contract: eye = -R^T t, view direction R^T (0, 0, 1),
// up = -R^T (0, 1, 0), and `pinhole` holds K as given. R must be a rotation (orthonormal to 1e-6,
// determinant +1) and K free of skew. Throws Error(InvalidArgument, "intrinsics", ...) naming what
// is wrong (a non-zero skew, a non-finite entry, a reflection, ...), and what validate_camera throws.
SL_API Camera camera_from_intrinsics(const CameraIntrinsics& intrinsics, int width, int height, double near, double far);

// The camera whose pose is `camera_to_world` in OpenGL axes (x right, y up, looking down -z, as
// nerfstudio, Blender and pyrender write it) with intrinsics `k`. Throws as camera_from_intrinsics,
// with subject "pose".
SL_API Camera camera_from_pose(const glm::dmat4& camera_to_world, const Pinhole& k, int width, int height, double near,
                               double far);

// The camera looking from `eye` towards `target` with parallel rays, each pixel `pixel_size` scene
// units wide and high. Throws what validate_camera throws (subject "camera").
SL_API Camera orthographic_camera(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up,
                                  double pixel_size, int width, int height, double near, double far);

// The intrinsics and extrinsics of a camera (the inverse of camera_from_intrinsics), K stated in
// `centers` (a look-at camera's K has fx = fy and its principal point at the image centre).
// Throws Error(InvalidArgument, "camera", ...) for an orthographic camera, which has no K.
// Precondition: validate_camera(camera) passed.
SL_API CameraIntrinsics intrinsics_of(const Camera& camera, PixelCenters centers);
// The same in the camera's own convention: its pinhole's, or Integer for a look-at camera.
SL_API CameraIntrinsics intrinsics_of(const Camera& camera);

// The camera's K in `centers` (a look-at camera's too).
SL_API Pinhole pinhole_of(const Camera& camera, PixelCenters centers);

// Projects world points to (u, v) pixel positions in the camera's own convention, as
// cv2.projectPoints (cv2.fisheye.projectPoints for a fisheye) does with intrinsics_of(camera) and
// the camera's distortion: points behind the camera are projected through
// the eye the same way, and a point in the eye's plane is not divided by its zero Z (OpenCV's rule).
// An orthographic camera's (u, v) are in the Integer convention: the top-left pixel's centre is
// (0, 0). Precondition: validate_camera(camera) passed.
SL_API std::vector<glm::dvec2> project_points(const Camera& camera, std::span<const glm::dvec3> points);

}  // namespace sightline
