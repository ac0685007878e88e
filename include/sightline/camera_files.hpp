// Camera files that reconstruction and capture pipelines write, read as Sightline cameras.
//
// Formats (detected from the path and the content, never from a flag):
// - COLMAP sparse model: a folder holding cameras.bin + images.bin or cameras.txt + images.txt (the
//   binary pair first, as COLMAP reads them), or the path of one of those four files (its sibling is
//   read). Models SIMPLE_PINHOLE, PINHOLE, FOV with omega = 0, and with their lens distortion
//   (Camera::distortion, OpenCV's models): SIMPLE_RADIAL (f, cx, cy, k: k1 = k), RADIAL (k1, k2),
//   OPENCV (k1, k2, p1, p2) and FULL_OPENCV (k1, k2, p1, p2, k3, k4, k5, k6) as Model::OpenCv, no
//   distortion when all coefficients are zero; OPENCV_FISHEYE (k1..k4) as Model::Fisheye, even
//   with zero coefficients. One camera per image, named by the image's name; K in COLMAP's
//   convention, PixelCenters::Half.
// - nerfstudio / instant-ngp transforms.json: fl_x, fl_y, cx, cy, w, h at the top level or per frame
//   (a frame's value wins), camera_angle_x / camera_angle_y (radians, instant-ngp) where fl_x / fl_y
//   are absent, camera_model, transform_matrix (camera to world, OpenGL axes), and
//   applied_transform undone (see mesh/camera_files/nerfstudio_transforms.cpp). The perspective
//   models (no camera_model, PINHOLE, SIMPLE_PINHOLE, SIMPLE_RADIAL, RADIAL, OPENCV) take k1, k2, k3,
//   p1, p2 as Model::OpenCv's (none when all are zero; nerfstudio's k4, an r^8 term OpenCV lacks,
//   must be 0); OPENCV_FISHEYE takes k1..k4 as Model::Fisheye's (p1, p2 must be 0);
//   "distortion_params" [k1, k2, k3, k4, p1, p2] stands for the six keys. One camera per frame,
//   named by its file_path; PixelCenters::Half.
// - Open3D PinholeCameraParameters JSON (one camera, named by the file's stem) and
//   PinholeCameraTrajectory JSON (cameras named "0", "1", ... in order); PixelCenters::Integer.
// - Sightline's own camera JSON (it has "eye", "world_to_camera" or "camera_to_world"): one camera
//   named by the file's stem, as load_scene reads a scene's cameras (size and clip planes only
//   when the file gives them).
// COLMAP's other models (FOV with omega != 0, SIMPLE_RADIAL_FISHEYE, RADIAL_FISHEYE,
// THIN_PRISM_FISHEYE, RAD_TAN_THIN_PRISM_FISHEYE) and nerfstudio's other camera_model values are
// refused. Only the ray caster renders a camera with a distortion.
#pragma once

#include <filesystem>
#include <vector>

#include <sightline/export.hpp>
#include <sightline/scene.hpp>

namespace sightline {

// Every camera `path` holds, in file order. Each calibrated camera (COLMAP, transforms.json,
// Open3D) has has_size = true, has_clip = false (clip planes come from the scene: scene_camera)
// and a `pinhole` K; its near/far are placeholders (0.01, 100). Throws Error(FileIo, path, ...)
// when a file cannot be found or read, and Error(FileFormat, "<file>" or "<file>: image '<name>'"
// (or frame / camera), ...) for anything malformed: unknown or unsupported camera models or
// coefficients, truncated or oversized binary records (naming the record and byte offset), missing
// keys, images that name a missing camera, duplicate names, non-positive or non-finite focal
// lengths, poses whose rotation is not a rotation, and what validate_camera refuses (such as an
// image side outside [1, kMaxImageSide], or a distortion that folds the image: "images.txt: image
// 'a.jpg': camera model OPENCV (camera 1), k1 = -2, k2 = 0, p1 = 0, p2 = 0: lens distortion
// refused: the distortion folds the image: ...").
SL_API std::vector<NamedCamera> read_camera_file(const std::filesystem::path& path);

// A camera of a camera file, complete: ready to render.
struct FileCamera {
  std::string name;
  Camera camera;
};

// Every camera of `path`, completed for `scene`: clip planes fitted to the scene's bounds where the
// file has none (as the command does), size as the file states it (1024x768 where it does not).
// Throws what read_camera_file throws, and Error(FileFormat, "<file>: camera '<name>'", ...) for a
// camera validate_camera refuses.
SL_API std::vector<FileCamera> read_cameras(const std::filesystem::path& path, const Scene& scene);
// The same with the clip planes near and far for every camera (those the file states are kept).
SL_API std::vector<FileCamera> read_cameras(const std::filesystem::path& path, double near, double far);

}  // namespace sightline
