// COLMAP's binary model files cameras.bin and images.bin (little-endian), in the layout of
// COLMAP's ReadCamerasBinary and ReadImagesBinary (src/colmap/scene/reconstruction_io_binary.cc):
//   cameras.bin: uint64 count, then per camera uint32 id, int32 model id, uint64 width, uint64
//                height, double params[model's count];
//   images.bin:  uint64 count, then per image uint32 id, double qw qx qy qz tx ty tz, uint32 camera
//                id, the name up to a NUL byte, uint64 point count, then per point double x, y and
//                uint64 point3D id.
// Every count is checked against the bytes left before it is trusted, and nothing is sized by a
// count: vectors grow with the records actually read, so a corrupt header costs an error, never a
// huge allocation.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <set>

#include <sightline/error.hpp>

#include "mesh/camera_files/colmap_model_p.hpp"

namespace sightline::camera_files {
namespace {

// The smallest camera record (SIMPLE_PINHOLE: id, model, width, height and 3 doubles) and image
// record (an empty name and no points), for bounding the header counts.
constexpr std::size_t kMinCameraRecord = 4 + 4 + 8 + 8 + 3 * 8;
constexpr std::size_t kMinImageRecord = 4 + 7 * 8 + 4 + 1 + 8;
constexpr std::size_t kPoint2DBytes = 8 + 8 + 8;

// Little-endian fields read in order, with errors naming the record and the byte offset.
class BinaryReader {
 public:
  BinaryReader(std::string_view bytes, const std::string& subject, const char* record_kind)
      : bytes_(bytes), subject_(subject), record_kind_(record_kind) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(ErrorKind::FileFormat, subject_,
                record_ == 0 ? what : fmt::format("{} record {} of {}: {}", record_kind_, record_, count_, what));
  }
  // `field` is what was being read, e.g. "WIDTH (8 bytes at byte 12)".
  [[noreturn]] void truncated(const std::string& field) const {
    fail(fmt::format("truncated: {} runs past the end of the file ({} bytes)", field, bytes_.size()));
  }

  template <typename T>
  T read(const char* field) {
    if (remaining() < sizeof(T)) truncated(fmt::format("{} ({} bytes at byte {})", field, sizeof(T), offset_));
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, bytes_.data() + offset_, sizeof(T));
    if constexpr (std::endian::native == std::endian::big) std::reverse(raw, raw + sizeof(T));
    T value;
    std::memcpy(&value, raw, sizeof(T));
    offset_ += sizeof(T);
    return value;
  }
  double finite(const char* field) {
    const std::size_t at = offset_;
    const double v = read<double>(field);
    if (!std::isfinite(v)) fail(fmt::format("{} at byte {} is not a finite number ({})", field, at, v));
    return v;
  }
  // The header's record count, refused when `min_record` bytes each would not fit in the file.
  std::uint64_t count(std::size_t min_record) {
    count_ = read<std::uint64_t>("the record count");
    const std::uint64_t most = remaining() / min_record;
    if (count_ > most)
      fail(fmt::format("the header counts {} {} records, but the file's {} bytes hold at most {}", count_,
                       record_kind_, bytes_.size(), most));
    return count_;
  }
  // A NUL-terminated string.
  std::string text(const char* field) {
    const std::size_t end = bytes_.find('\0', offset_);
    if (end == std::string_view::npos) truncated(fmt::format("{} (no NUL byte from byte {} on)", field, offset_));
    std::string s(bytes_.substr(offset_, end - offset_));
    offset_ = end + 1;
    return s;
  }
  void skip(std::uint64_t count, std::size_t size, const char* field) {
    if (count > remaining() / size)
      truncated(fmt::format("{} ({} entries of {} bytes from byte {})", field, count, size, offset_));
    offset_ += static_cast<std::size_t>(count * size);
  }
  void start_record(std::uint64_t index) { record_ = index + 1; }
  void expect_end() {
    record_ = 0;
    if (remaining() != 0)
      fail(fmt::format("{} bytes after the last {} record (byte {} on): the count or a record is wrong", remaining(),
                       record_kind_, offset_));
  }
  std::size_t remaining() const { return bytes_.size() - offset_; }

 private:
  std::string_view bytes_;
  const std::string& subject_;
  const char* record_kind_;
  std::size_t offset_ = 0;
  std::uint64_t record_ = 0;  // 1-based while inside a record, 0 outside
  std::uint64_t count_ = 0;
};

}  // namespace

std::vector<ColmapCamera> parse_colmap_cameras_binary(std::string_view bytes, const std::string& subject) {
  BinaryReader in(bytes, subject, "camera");
  const std::uint64_t count = in.count(kMinCameraRecord);
  std::vector<ColmapCamera> cameras;
  std::set<std::uint32_t> ids;
  for (std::uint64_t i = 0; i < count; ++i) {
    in.start_record(i);
    ColmapCamera camera;
    camera.id = in.read<std::uint32_t>("CAMERA_ID");
    const std::int32_t model_id = in.read<std::int32_t>("MODEL_ID");
    camera.model = colmap_model_by_id(model_id);
    if (!camera.model) in.fail(fmt::format("camera {}: unknown camera model id {}", camera.id, model_id));
    camera.width = in.read<std::uint64_t>("WIDTH");
    camera.height = in.read<std::uint64_t>("HEIGHT");
    if (camera.width == 0 || camera.height == 0)
      in.fail(fmt::format("camera {}: the image size {}x{} is empty", camera.id, camera.width, camera.height));
    for (std::size_t p = 0; p < camera.model->param_count; ++p) camera.params.push_back(in.finite("a parameter"));
    if (!ids.insert(camera.id).second) in.fail(fmt::format("camera id {} appears twice", camera.id));
    cameras.push_back(std::move(camera));
  }
  in.expect_end();
  return cameras;
}

std::vector<ColmapImage> parse_colmap_images_binary(std::string_view bytes, const std::string& subject) {
  BinaryReader in(bytes, subject, "image");
  const std::uint64_t count = in.count(kMinImageRecord);
  std::vector<ColmapImage> images;
  std::set<std::uint32_t> ids;
  for (std::uint64_t i = 0; i < count; ++i) {
    in.start_record(i);
    ColmapImage image;
    image.id = in.read<std::uint32_t>("IMAGE_ID");
    static constexpr const char* kPoseFields[] = {"QW", "QX", "QY", "QZ", "TX", "TY", "TZ"};
    for (std::size_t k = 0; k < 4; ++k) image.q[k] = in.finite(kPoseFields[k]);
    for (std::size_t k = 0; k < 3; ++k) image.t[k] = in.finite(kPoseFields[4 + k]);
    image.camera_id = in.read<std::uint32_t>("CAMERA_ID");
    image.name = in.text("NAME");
    if (image.name.empty()) in.fail(fmt::format("image {} has an empty name", image.id));
    const std::uint64_t points = in.read<std::uint64_t>("the POINTS2D count");
    in.skip(points, kPoint2DBytes, "POINTS2D");  // only the poses matter here
    if (!ids.insert(image.id).second) in.fail(fmt::format("image id {} appears twice", image.id));
    images.push_back(std::move(image));
  }
  in.expect_end();
  return images;
}

}  // namespace sightline::camera_files
