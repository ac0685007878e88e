#include "raster/image_io.hpp"

#include <OpenImageIO/imageio.h>
#include <OpenImageIO/half.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <system_error>

#include <sightline/error.hpp>

#include "core/composite.hpp"
#include "core/output_file.hpp"

namespace sightline::raster {
namespace {

namespace fs = std::filesystem;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

void ensure_parent_exists(const fs::path& path) {
  const fs::path parent = path.parent_path();
  if (parent.empty()) return;
  std::error_code error;
  fs::create_directories(parent, error);
  if (error) throw Error(path.string(), "cannot create the output directory: " + error.message());
}

void write_image(const fs::path& path, const ImageSpec& spec, TypeDesc format, const void* data) {
  ensure_parent_exists(path);
  TemporaryOutput temp(path);
  auto out = OIIO::ImageOutput::create(temp.path().string());
  if (!out) throw Error(path.string(), "no image writer for this extension: " + OIIO::geterror());
  if (!out->open(temp.path().string(), spec)) throw Error(path.string(), "cannot open for writing: " + out->geterror());
  const bool written = out->write_image(format, data);
  const bool closed = out->close();
  if (!written || !closed) throw Error(path.string(), "cannot write the image: " + out->geterror());
  temp.commit();
}

}  // namespace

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
  if (frame.color.size() != frame.pixel_count()) throw Error(path.string(), "the frame has no colour (rendered without it)");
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

void write_aov_exr(const Frame& frame, const fs::path& path, AovColorFormat color) {
  // Interleave the channels in their native formats: R G B (half or float), Z (float), id (uint32).
  const TypeDesc color_type = color == AovColorFormat::Half ? TypeDesc::HALF : TypeDesc::FLOAT;
  const std::size_t color_bytes = color == AovColorFormat::Half ? 2 : 4;
  const std::size_t pixel_bytes = 3 * color_bytes + 4 + 4;
  std::vector<unsigned char> data(frame.pixel_count() * pixel_bytes);
  const bool has_color = frame.color.size() == frame.pixel_count();
  for (std::size_t i = 0; i < frame.pixel_count(); ++i) {
    unsigned char* p = data.data() + i * pixel_bytes;
    const glm::vec3 rgb = has_color ? frame.color[i] : kBackground;  // linear light, as OpenEXR expects
    for (int c = 0; c < 3; ++c) {
      const float value = rgb[c];
      if (color == AovColorFormat::Half) {
        const half h(value);
        std::memcpy(p + c * 2, &h, 2);
      } else {
        std::memcpy(p + c * 4, &value, 4);
      }
    }
    std::memcpy(p + 3 * color_bytes, &frame.depth[i], 4);
    std::memcpy(p + 3 * color_bytes + 4, &frame.id[i], 4);
  }
  ImageSpec spec(frame.width, frame.height, 5, TypeDesc::FLOAT);
  spec.channelnames = {"R", "G", "B", "Z", "id"};
  spec.channelformats = {color_type, color_type, color_type, TypeDesc::FLOAT, TypeDesc::UINT32};
  spec.alpha_channel = -1;
  spec.z_channel = 3;
  spec.attribute("compression", "zip");
  if (path.extension() != ".exr") throw Error(path.string(), "the AOV output must be an .exr file");
  write_image(path, spec, TypeDesc::UNKNOWN, data.data());
}

std::vector<Rgba8> read_rgba8_image(const fs::path& path, int& width, int& height) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw Error(path.string(), "cannot read the image: " + OIIO::geterror());
  const ImageSpec& spec = in->spec();
  width = spec.width;
  height = spec.height;
  std::vector<unsigned char> raw(static_cast<std::size_t>(width) * height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, TypeDesc::UINT8, raw.data()))
    throw Error(path.string(), "cannot read the pixels: " + in->geterror());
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

Frame read_aov_exr(const fs::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw Error(path.string(), "cannot read the AOV file: " + OIIO::geterror());
  const ImageSpec& spec = in->spec();
  const auto channel = [&](const char* name) {
    const int c = spec.channelindex(name);
    if (c < 0) throw Error(path.string(), fmt::format("AOV file has no '{}' channel", name));
    return c;
  };
  const int r = channel("R"), z = channel("Z"), id = channel("id");
  if (spec.channelformat(id) != TypeDesc::UINT32) throw Error(path.string(), "AOV 'id' channel is not uint32");
  Frame frame = make_frame(spec.width, spec.height);
  std::vector<float> rgb(frame.pixel_count() * 3);
  if (!in->read_image(0, 0, r, r + 3, TypeDesc::FLOAT, rgb.data()) ||
      !in->read_image(0, 0, z, z + 1, TypeDesc::FLOAT, frame.depth.data()) ||
      !in->read_image(0, 0, id, id + 1, TypeDesc::UINT32, frame.id.data()))
    throw Error(path.string(), "cannot read the AOV channels: " + in->geterror());
  for (std::size_t i = 0; i < frame.pixel_count(); ++i) frame.color[i] = {rgb[i * 3], rgb[i * 3 + 1], rgb[i * 3 + 2]};
  return frame;
}

}  // namespace sightline::raster
