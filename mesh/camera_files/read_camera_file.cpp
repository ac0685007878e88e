// read_camera_file: which format a path holds, decided from the path (a COLMAP folder or one of its
// four file names) and then from the JSON content, and the reader for it.
#include <sightline/camera_files.hpp>

#include <sightline/error.hpp>
#include <system_error>

#include "mesh/camera_files/camera_files_p.hpp"
#include "mesh/camera_json.hpp"
#include "mesh/read_file_p.hpp"
#include "mesh/text_scan_p.hpp"

namespace sightline {
namespace {

namespace fs = std::filesystem;

std::vector<NamedCamera> read_json_camera_file(const fs::path& path) {
  const std::string subject = path.string();
  const std::string text = read_file_bytes(path);
  // A text file that is not JSON is most likely a COLMAP file under another name: say so rather
  // than report a JSON syntax error at line 1.
  const std::string_view body = without_utf8_bom(text);
  const std::size_t first = body.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos || body[first] != '{')
    throw Error(ErrorKind::FileFormat, subject,
                "not a camera file: expected a JSON object (transforms.json, Open3D or Sightline camera JSON), or "
                "a COLMAP model (its folder, or a file named cameras.txt, images.txt, cameras.bin or images.bin)");
  const Json json = parse_json_text(text, subject);
  const std::string stem = path.stem().string();
  if (camera_files::is_open3d_camera(json)) return camera_files::read_open3d_camera(json, subject, stem);
  if (camera_files::is_nerfstudio_transforms(json)) return camera_files::read_nerfstudio_transforms(json, subject);
  // Sightline's camera JSON states its pose as eye / target or as one matrix (camera_json.hpp).
  if (json.contains("eye") || json.contains("world_to_camera") || json.contains("camera_to_world"))
    return {NamedCamera{stem, parse_camera_json(text, subject)}};
  throw Error(ErrorKind::FileFormat, subject,
              "not a camera file this reader knows: expected \"frames\" (transforms.json), \"class_name\" "
              "PinholeCameraParameters or PinholeCameraTrajectory (Open3D), or \"eye\", \"world_to_camera\" or "
              "\"camera_to_world\" (Sightline camera JSON)");
}

}  // namespace

std::vector<NamedCamera> read_camera_file(const fs::path& path) {
  std::error_code ec;
  const bool colmap = fs::is_directory(path, ec) || camera_files::is_colmap_model_file(path);
  std::vector<NamedCamera> cameras = colmap ? camera_files::read_colmap_model(path) : read_json_camera_file(path);
  // A camera file exists to give cameras: an empty one is a mistake upstream.
  if (cameras.empty()) throw Error(ErrorKind::FileFormat, path.string(), "the file holds no cameras");
  return cameras;
}

}  // namespace sightline
