// read_frame_file (sightline/frame_check.hpp): frames made by other renderers, read as stored.
// PFM and .npy are read here (both are a short text header and raw samples); EXR with OpenEXR
// (raster/exr_io.hpp); PNG and TIFF through the image I/O module.
#include <sightline/frame_check.hpp>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <regex>

#include <sightline/camera.hpp>
#include <sightline/error.hpp>

#include "mesh/read_file_p.hpp"
#include "raster/frame_file_p.hpp"
#include "raster/image_io.hpp"

namespace sightline {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void bad(const fs::path& path, const std::string& what) {
  throw Error(ErrorKind::FileFormat, path.string(), what);
}

void check_size(const fs::path& path, long long width, long long height) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    bad(path, fmt::format("a {}x{} image: each side must be 1..{}", width, height, kMaxImageSide));
}

template <typename T>
T load(const char* p, bool big_endian) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (big_endian != (std::endian::native == std::endian::big)) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

}  // namespace

namespace raster::detail {

// PFM: "Pf" (one channel), width height, scale (negative: little-endian), then float32 rows from
// the bottom of the image up.
ExternalFrame parse_pfm(const std::string& bytes, const fs::path& path) {
  std::size_t at = 0;
  const auto token = [&]() {
    while (at < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[at]))) ++at;
    const std::size_t start = at;
    while (at < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[at]))) ++at;
    return bytes.substr(start, at - start);
  };
  const std::string magic = token();
  if (magic == "PF") bad(path, "a colour PFM (PF); a depth map is a one-channel PFM (Pf)");
  if (magic != "Pf") bad(path, "not a PFM file (it does not start with Pf)");
  long long width = 0, height = 0;
  double scale = 0.0;
  try {
    width = std::stoll(token());
    height = std::stoll(token());
    scale = std::stod(token());
  } catch (const std::exception&) {
    bad(path, "the PFM header (width, height, scale) is not three numbers");
  }
  check_size(path, width, height);
  if (scale == 0.0 || !std::isfinite(scale)) bad(path, "the PFM scale is 0 or not finite");
  ++at;  // the single whitespace byte ending the header
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (bytes.size() < at + count * 4)
    bad(path, fmt::format("truncated: {} bytes of samples where a {}x{} PFM needs {}", bytes.size() - std::min(at, bytes.size()),
                          width, height, count * 4));
  // More bytes than the header's size holds: the size (or the file) is not what it says.
  if (bytes.size() > at + count * 4)
    bad(path, fmt::format("{} bytes after the samples of a {}x{} PFM: its header's size does not match its data",
                          bytes.size() - at - count * 4, width, height));
  ExternalFrame frame;
  frame.width = static_cast<int>(width);
  frame.height = static_cast<int>(height);
  frame.depth.resize(count);
  for (long long y = 0; y < height; ++y)
    for (long long x = 0; x < width; ++x) {
      const std::size_t stored = static_cast<std::size_t>(height - 1 - y) * width + x;
      frame.depth[static_cast<std::size_t>(y) * width + x] = load<float>(bytes.data() + at + stored * 4, scale > 0.0);
    }
  return frame;
}

// NumPy .npy (versions 1 to 3): a dict header with descr, fortran_order and shape (H, W).
ExternalFrame parse_npy(const std::string& bytes, const fs::path& path, bool* integer) {
  if (bytes.size() < 10 || bytes.compare(0, 6, "\x93NUMPY") != 0) bad(path, "not a .npy file (no NUMPY magic)");
  const int major = static_cast<unsigned char>(bytes[6]);
  const std::size_t length_bytes = major == 1 ? 2 : 4;
  if (major < 1 || major > 3 || bytes.size() < 8 + length_bytes) bad(path, fmt::format("unsupported .npy version {}", major));
  std::size_t header_length = 0;
  for (std::size_t k = 0; k < length_bytes; ++k)
    header_length |= static_cast<std::size_t>(static_cast<unsigned char>(bytes[8 + k])) << (8 * k);
  const std::size_t data_at = 8 + length_bytes + header_length;
  // Real headers are a line of a hundred bytes; a huge one is not a depth map (and would make the
  // regular expressions below slow).
  if (header_length > 65536) bad(path, fmt::format("a .npy header of {} bytes; a depth map's is under 64 KiB", header_length));
  if (bytes.size() < data_at) bad(path, "truncated .npy header");
  const std::string header = bytes.substr(8 + length_bytes, header_length);
  std::smatch m;
  if (!std::regex_search(header, m, std::regex(R"('descr'\s*:\s*'([<>|=])([a-z])(\d{1,3})')"))) {
    // A dtype of another form: a record (a list of fields), objects ('|O'), strings.
    if (std::regex_search(header, m, std::regex(R"('descr'\s*:\s*(\[|'[^']{0,32}'))")))
      bad(path, fmt::format("dtype {}: a depth map .npy is float32, float64, uint16 or uint32",
                            m[1] == "[" ? std::string("a record of fields") : m[1].str()));
    bad(path, "the .npy header has no dtype ('descr')");
  }
  const bool big = m[1] == ">";
  const std::string kind = m[2];
  const int size = std::stoi(m[3]);
  if (std::regex_search(header, std::regex(R"('fortran_order'\s*:\s*True)")))
    bad(path, "a Fortran-ordered array; save it C-ordered (np.ascontiguousarray)");
  if (!std::regex_search(header, m, std::regex(R"('shape'\s*:\s*\(\s*(\d{1,15})\s*,\s*(\d{1,15})\s*,?\s*\))")))
    bad(path, "a depth map .npy has shape (height, width)");
  const long long height = std::stoll(m[1]), width = std::stoll(m[2]);
  check_size(path, width, height);
  const bool is_float = kind == "f" && (size == 4 || size == 8);
  const bool is_unsigned = kind == "u" && (size == 2 || size == 4);
  if (!is_float && !is_unsigned)
    bad(path, fmt::format("dtype {}{}: a depth map .npy is float32, float64, uint16 or uint32", kind, size));
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (bytes.size() < data_at + count * static_cast<std::size_t>(size))
    bad(path, fmt::format("truncated: {} bytes of samples where a {}x{} array needs {}", bytes.size() - data_at, height, width,
                          count * static_cast<std::size_t>(size)));
  if (bytes.size() > data_at + count * static_cast<std::size_t>(size))
    bad(path, fmt::format("{} bytes after the samples of a ({}, {}) array: not one array as numpy.save writes it",
                          bytes.size() - data_at - count * static_cast<std::size_t>(size), height, width));
  ExternalFrame frame;
  frame.width = static_cast<int>(width);
  frame.height = static_cast<int>(height);
  frame.depth.resize(count);
  const char* p = bytes.data() + data_at;
  for (std::size_t i = 0; i < count; ++i, p += size) {
    if (kind == "f") frame.depth[i] = size == 4 ? load<float>(p, big) : load<double>(p, big);
    else frame.depth[i] = size == 2 ? load<std::uint16_t>(p, big) : load<std::uint32_t>(p, big);
  }
  if (integer) *integer = is_unsigned;
  return frame;
}

}  // namespace raster::detail

namespace {

ExternalFrame read_exr(const fs::path& path) {
  raster::AovChannels present;
  Frame aov = raster::read_aov_exr(path, &present);
  if (!present.depth && !present.id) bad(path, "the EXR file has neither a Z nor an id channel");
  ExternalFrame frame;
  frame.width = aov.width;
  frame.height = aov.height;
  if (present.depth) frame.depth.assign(aov.depth.begin(), aov.depth.end());
  if (present.id) frame.id = std::move(aov.id);
  return frame;
}

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

ExternalFrame read_frame_file(const std::filesystem::path& path, bool* integer_depth) {
  if (integer_depth) *integer_depth = false;
  (void)input_file_size(path);  // a clear error for a missing file, a folder or a device, before any reader opens it
  const std::string ext = lower_extension(path);
  if (ext == ".exr") return read_exr(path);
  if (ext == ".pfm") return raster::detail::parse_pfm(read_file_bytes(path), path);
  if (ext == ".npy") return raster::detail::parse_npy(read_file_bytes(path), path, integer_depth);
  if (ext == ".png" || ext == ".tif" || ext == ".tiff") {
    ExternalFrame frame;
    bool integer = false;
    frame.depth = raster::read_depth_image(path, frame.width, frame.height, integer);
    if (integer_depth) *integer_depth = integer;
    return frame;
  }
  bad(path, fmt::format("unknown frame format '{}': frames are .exr (Z, id), .pfm, .npy, .png or .tif/.tiff", ext));
}

}  // namespace sightline
