// The image I/O module: every image Sightline reads or writes, except OpenEXR files
// (raster/exr_io.cpp), goes through OpenImageIO here.
// Built as libsightline_image_io.so and opened on first use (raster/image_io_module_p.hpp); the
// formats are those of raster/image_io.hpp.
#include "raster/image_io_module_p.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <system_error>

#include <sightline/error.hpp>

#include "core/composite.hpp"
#include "core/output_file.hpp"

namespace sightline::raster::oiio {
namespace {

namespace fs = std::filesystem;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

void write_image(const fs::path& path, const ImageSpec& spec, TypeDesc format, const void* data) {
  create_parent_directory(path);
  TemporaryOutput temp(path);
  auto out = OIIO::ImageOutput::create(temp.path().string());
  if (!out) {
    (void)OIIO::geterror();  // it names the temporary file, not the one asked for
    throw Error(ErrorKind::FileFormat, path.string(),
                fmt::format("no image writer for the extension '{}' (images are written as .png, .exr, .tif, .jpg, ...)",
                            path.extension().string()));
  }
  if (!out->open(temp.path().string(), spec))
    throw Error(ErrorKind::FileIo, path.string(), "cannot open for writing: " + out->geterror());
  const bool written = out->write_image(format, data);
  const bool closed = out->close();
  if (!written || !closed) throw Error(ErrorKind::FileIo, path.string(), "cannot write the image: " + out->geterror());
  temp.commit();
}

void write_rgba8_image(int width, int height, const std::vector<Rgba8>& pixels, const fs::path& path) {
  ImageSpec spec(width, height, 4, TypeDesc::UINT8);
  write_image(path, spec, TypeDesc::UINT8, pixels.data());
}

bool holds_linear_light(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".exr" || ext == ".hdr";
}

void write_color_image(const Frame& frame, const fs::path& path) {
  if (frame.color.size() != frame.pixel_count())
    throw Error(ErrorKind::InvalidArgument, path.string(), "the frame has no colour (rendered without it)");
  if (holds_linear_light(path)) {
    // Linear light as it is: float RGB.
    ImageSpec spec(frame.width, frame.height, 3, TypeDesc::FLOAT);
    write_image(path, spec, TypeDesc::FLOAT, frame.color.data());
    return;
  }
  std::vector<Rgba8> srgb(frame.pixel_count());
  for (std::size_t i = 0; i < srgb.size(); ++i) srgb[i] = encode_srgb8(frame.color[i]);
  write_rgba8_image(frame.width, frame.height, srgb, path);
}

// Throws FileIo when `path` is missing, a directory or cannot be opened, so that what OpenImageIO
// then refuses is the content (it reports both with one null result).
void check_readable(const fs::path& path) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  std::string why;
  if (status.type() == fs::file_type::not_found) why = "no such file";
  else if (error) why = error.message();
  else if (fs::is_directory(status)) why = "it is a directory";
  else if (!std::ifstream(path, std::ios::binary)) why = "it cannot be opened";
  if (!why.empty()) throw Error(ErrorKind::FileIo, path.string(), "cannot read the image: " + why);
}

std::vector<Rgba8> read_rgba8_image(const fs::path& path, int& width, int& height) {
  check_readable(path);
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw Error(ErrorKind::FileFormat, path.string(), "cannot read the image: " + OIIO::geterror());
  const ImageSpec& spec = in->spec();
  width = spec.width;
  height = spec.height;
  std::vector<unsigned char> raw(static_cast<std::size_t>(width) * height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, TypeDesc::UINT8, raw.data()))
    throw Error(ErrorKind::FileFormat, path.string(), "cannot read the pixels: " + in->geterror());
  std::vector<Rgba8> pixels(static_cast<std::size_t>(width) * height);
  const int n = spec.nchannels;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const unsigned char* p = raw.data() + i * n;
    pixels[i].r = p[0];
    pixels[i].g = n > 1 ? p[1] : p[0];
    pixels[i].b = n > 2 ? p[2] : p[0];
    pixels[i].a = n > 3 ? p[3] : 255;
  }
  return pixels;
}

}  // namespace
// One channel of depth, as stored: 16-bit images as their integer values (integer = true), float
// images as they are. Refuses 8-bit images and images with more than one channel.
std::vector<double> read_depth_image(const fs::path& path, int& width, int& height, bool& integer) {
  check_readable(path);
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw Error(ErrorKind::FileFormat, path.string(), "cannot read the image: " + OIIO::geterror());
  const ImageSpec& spec = in->spec();
  if (spec.nchannels != 1)
    throw Error(ErrorKind::FileFormat, path.string(),
                fmt::format("a depth map has one channel, this image has {}", spec.nchannels));
  const TypeDesc format = spec.format;
  width = spec.width;
  height = spec.height;
  const std::size_t count = static_cast<std::size_t>(width) * height;
  std::vector<double> depth(count);
  integer = format == TypeDesc::UINT16 || format == TypeDesc::UINT32;
  bool read = false;
  if (format == TypeDesc::UINT16) {
    std::vector<std::uint16_t> raw(count);  // read as stored: OpenImageIO would normalize a conversion
    read = in->read_image(0, 0, 0, 1, TypeDesc::UINT16, raw.data());
    std::copy(raw.begin(), raw.end(), depth.begin());
  } else if (format == TypeDesc::UINT32) {
    std::vector<std::uint32_t> raw(count);
    read = in->read_image(0, 0, 0, 1, TypeDesc::UINT32, raw.data());
    std::copy(raw.begin(), raw.end(), depth.begin());
  } else if (format == TypeDesc::FLOAT || format == TypeDesc::DOUBLE || format == TypeDesc::HALF) {
    read = in->read_image(0, 0, 0, 1, TypeDesc::DOUBLE, depth.data());
  } else {
    throw Error(ErrorKind::FileFormat, path.string(),
                fmt::format("a depth map is 16-bit, 32-bit unsigned or float; this image is {}", format.c_str()));
  }
  if (!read) throw Error(ErrorKind::FileFormat, path.string(), "cannot read the pixels: " + in->geterror());
  return depth;
}

}  // namespace sightline::raster::oiio

extern "C" __attribute__((visibility("default"))) const sightline::raster::detail::ImageIoModule* sightline_image_io_module() {
  namespace io = sightline::raster::oiio;
  using sightline::raster::detail::ImageIoModule;
  static const ImageIoModule module{sightline::raster::detail::kImageIoModuleVersion, &io::write_color_image,
                                    &io::write_rgba8_image, &io::read_rgba8_image,
                                    &io::read_depth_image};
  return &module;
}
