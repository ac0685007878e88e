#include "raster/exr_io.hpp"

#include <OpenEXR/IexBaseExc.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfThreading.h>
#include <Imath/half.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdint>
#include <exception>
#include <fmt/format.h>
#include <mutex>
#include <thread>
#include <vector>

#include <sightline/error.hpp>

#include "core/memory_budget.hpp"
#include "core/output_file.hpp"

namespace sightline::raster::detail {
namespace {

namespace fs = std::filesystem;

// ZIP compresses 16 scanlines per block, independently: OpenEXR's threads compress blocks in
// parallel and the bytes do not depend on how many there are.
void use_all_cores_once() {
  static std::once_flag once;
  std::call_once(once, [] { Imf::setGlobalThreadCount(static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))); });
}

// Rows per strip of a colour AOV: its halves are converted a strip at a time into one buffer
// reused by every strip (a whole 1080p frame's would be 12 MB of fresh pages, most of a one-shot
// write's first-touch cost). A multiple of ZIP's 16-line blocks, so the threads still compress
// whole blocks in parallel and the file's bytes do not depend on the strips.
constexpr int kStripRows = 128;

// A slice over one float (or uint) of every pixel of an interleaved row-major buffer whose first
// element is pixel (0, first_row): the base is moved back by the rows before it, as OpenEXR
// addresses slices by absolute pixel coordinates (computed on integers: no out-of-range pointer).
Imf::Slice slice(Imf::PixelType type, const void* first, std::size_t pixel_stride, int width, int first_row = 0) {
  const std::size_t row_stride = pixel_stride * static_cast<std::size_t>(width);
  const std::uintptr_t base = reinterpret_cast<std::uintptr_t>(first) - static_cast<std::uintptr_t>(first_row) * row_stride;
  return Imf::Slice(type, reinterpret_cast<char*>(base), pixel_stride, row_stride);
}

// Writes the header's rows to a temporary beside `path`, renamed into place when complete:
// strip(y0, y1, buffer) fills the frame buffer for rows [y0, y1), written in strips of
// `strip_rows` (all rows at once when 0).
template <class Strip>
void write_exr(const fs::path& path, const Imf::Header& header, int height, int strip_rows, Strip&& strip) {
  create_parent_directory(path);
  use_all_cores_once();
  TemporaryOutput temp(path);
  try {
    Imf::OutputFile file(temp.path().c_str(), header);
    const int step = strip_rows > 0 ? strip_rows : height;
    for (int y0 = 0; y0 < height; y0 += step) {
      const int y1 = std::min(height, y0 + step);
      Imf::FrameBuffer buffer;
      strip(y0, y1, buffer);
      file.setFrameBuffer(buffer);
      file.writePixels(y1 - y0);
    }
  } catch (const std::exception& e) {
    throw Error(ErrorKind::FileIo, path.string(), fmt::format("cannot write the EXR file: {}", e.what()));
  }
  temp.commit();
}

Imf::Header header_for(const Frame& frame) {
  if (frame.width <= 0 || frame.height <= 0) throw Error(ErrorKind::InvalidArgument, "image", "cannot write an empty frame");
  Imf::Header header(frame.width, frame.height);
  header.compression() = Imf::ZIP_COMPRESSION;
  // zlib's fastest level: a one-shot 1080p render --aov of a 100k-triangle scan takes 211 ms
  // instead of 232 ms at OpenEXR's default (4), for a file 12% larger (1.50 MB against 1.34).
  header.zipCompressionLevel() = 1;
  return header;
}

}  // namespace

void write_linear_exr(const Frame& frame, const fs::path& path) {
  Imf::Header header = header_for(frame);
  const char* names[3] = {"R", "G", "B"};
  for (int c = 0; c < 3; ++c) header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
  write_exr(path, header, frame.height, 0, [&](int, int, Imf::FrameBuffer& buffer) {
    for (int c = 0; c < 3; ++c) buffer.insert(names[c], slice(Imf::FLOAT, &frame.color[0][c], sizeof(glm::vec3), frame.width));
  });
}

void write_aov_exr_file(const Frame& frame, const fs::path& path, AovColorFormat color, AovChannels channels) {
  if (path.extension() != ".exr")
    throw Error(ErrorKind::FileFormat, path.string(), "the AOV output must be an .exr file");
  if (!channels.color && !channels.depth && !channels.id)
    throw Error(ErrorKind::InvalidArgument, path.string(), "an AOV file needs at least one of R,G,B, Z and id");
  Imf::Header header = header_for(frame);
  // Colour as linear light (OpenEXR writes a channel from a buffer of its own type). A frame
  // rendered without colour gets the background everywhere.
  const bool has_color = frame.color.size() == frame.pixel_count();
  const auto rgb = [&](std::size_t i) { return has_color ? frame.color[i] : kBackground; };
  const bool half = channels.color && color == AovColorFormat::Half;
  const Imf::PixelType color_type = half ? Imf::HALF : Imf::FLOAT;
  const char* names[3] = {"R", "G", "B"};
  for (int c = 0; c < 3 && channels.color; ++c) header.channels().insert(names[c], Imf::Channel(color_type));
  if (channels.depth) header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
  if (channels.id) header.channels().insert("id", Imf::Channel(Imf::UINT));
  const std::size_t width = static_cast<std::size_t>(frame.width);
  std::vector<Imath::half> halves;   // one strip's
  std::vector<glm::vec3> background;  // one strip's, for float colour of a frame without colour
  if (half) halves.resize(3 * width * static_cast<std::size_t>(std::min(frame.height, kStripRows)));
  if (channels.color && !half && !has_color) background.assign(width * static_cast<std::size_t>(std::min(frame.height, kStripRows)), kBackground);
  const int strip_rows = half || !background.empty() ? kStripRows : 0;
  write_exr(path, header, frame.height, strip_rows, [&](int y0, int y1, Imf::FrameBuffer& buffer) {
    if (channels.color) {
      const void* first = frame.color.data();
      int first_row = 0;
      std::size_t stride = sizeof(glm::vec3), channel_bytes = sizeof(float);
      if (half) {
        const std::size_t begin = static_cast<std::size_t>(y0) * width, end = static_cast<std::size_t>(y1) * width;
        // On every core: converting on one was a third of a one-shot 1080p write.
        tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, 1 << 14), [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t i = range.begin(); i != range.end(); ++i)
            for (int c = 0; c < 3; ++c) halves[3 * (i - begin) + static_cast<std::size_t>(c)] = Imath::half(rgb(i)[c]);
        });
        first = halves.data(), first_row = y0, stride = 3 * sizeof(Imath::half), channel_bytes = sizeof(Imath::half);
      } else if (!background.empty()) {
        first = background.data(), first_row = y0;
      }
      for (int c = 0; c < 3; ++c)
        buffer.insert(names[c], slice(color_type, static_cast<const char*>(first) + static_cast<std::size_t>(c) * channel_bytes, stride,
                                      frame.width, first_row));
    }
    if (channels.depth) buffer.insert("Z", slice(Imf::FLOAT, frame.depth.data(), sizeof(float), frame.width));
    if (channels.id) buffer.insert("id", slice(Imf::UINT, frame.id.data(), sizeof(std::uint32_t), frame.width));
  });
}

Frame read_aov_exr_file(const fs::path& path, AovChannels* present) {
  try {
    Imf::InputFile file(path.c_str());
    const Imf::Header& header = file.header();
    const Imath::Box2i window = header.dataWindow();
    const long width = static_cast<long>(window.max.x) - window.min.x + 1, height = static_cast<long>(window.max.y) - window.min.y + 1;
    if (width <= 0 || height <= 0 || width > 1 << 20 || height > 1 << 20 || width * height > (1L << 31))
      throw Error(ErrorKind::FileFormat, path.string(),
                  fmt::format("AOV file has an unusable data window ({} x {})", width, height));
    const auto has = [&](const char* name) { return header.channels().findChannel(name) != nullptr; };
    const int color_channels = int(has("R")) + int(has("G")) + int(has("B"));
    if (color_channels != 0 && color_channels != 3)
      throw Error(ErrorKind::FileFormat, path.string(), "AOV file has only some of the R, G, B channels");
    const AovChannels found{color_channels == 3, has("Z"), has("id")};
    if (!found.color && !found.depth && !found.id) {
      std::string names;
      for (auto c = header.channels().begin(); c != header.channels().end(); ++c)
        names += (names.empty() ? "" : ", ") + std::string(c.name());
      throw Error(ErrorKind::FileFormat, path.string(),
                  fmt::format("AOV file has none of the channels R, G, B, Z and id (it has {})", names.empty() ? "none" : names));
    }
    const auto type_name = [](Imf::PixelType t) { return t == Imf::HALF ? "half" : t == Imf::UINT ? "uint32" : "float32"; };
    if (found.id && header.channels().findChannel("id")->type != Imf::UINT)
      throw Error(ErrorKind::FileFormat, path.string(),
                  fmt::format("AOV 'id' channel is {}, not uint32", type_name(header.channels().findChannel("id")->type)));
    // A half Z has 11 significant bits (and uint32 no scale): read as float32 its precision would be misjudged.
    if (found.depth && header.channels().findChannel("Z")->type != Imf::FLOAT)
      throw Error(ErrorKind::FileFormat, path.string(),
                  fmt::format("AOV 'Z' channel is {}, not float32: store depth as FLOAT", type_name(header.channels().findChannel("Z")->type)));
    if (present) *present = found;
    MemoryLedger ledger;
    Frame frame = make_frame(static_cast<int>(width), static_cast<int>(height), ledger, found.color);
    // Slices are addressed by absolute pixel coordinates: shift the base by the window's origin.
    const auto at = [&](const void* first, std::size_t stride) {
      const std::ptrdiff_t origin = static_cast<std::ptrdiff_t>(window.min.x) + static_cast<std::ptrdiff_t>(window.min.y) * width;
      return const_cast<char*>(static_cast<const char*>(first)) - origin * static_cast<std::ptrdiff_t>(stride);
    };
    Imf::FrameBuffer buffer;
    const std::size_t color_stride = sizeof(glm::vec3);
    const char* names[3] = {"R", "G", "B"};
    for (int c = 0; c < 3 && found.color; ++c)
      buffer.insert(names[c], Imf::Slice(Imf::FLOAT, at(&frame.color[0][c], color_stride), color_stride,
                                         color_stride * static_cast<std::size_t>(width)));
    if (found.depth) buffer.insert("Z", Imf::Slice(Imf::FLOAT, at(frame.depth.data(), 4), 4, 4 * static_cast<std::size_t>(width)));
    if (found.id) buffer.insert("id", Imf::Slice(Imf::UINT, at(frame.id.data(), 4), 4, 4 * static_cast<std::size_t>(width)));
    file.setFrameBuffer(buffer);
    file.readPixels(window.min.y, window.max.y);
    return frame;
  } catch (const Error&) {
    throw;
  } catch (const Iex::ErrnoExc& e) {  // missing, a directory, unreadable: what errno said
    throw Error(ErrorKind::FileIo, path.string(), fmt::format("cannot read the AOV file: {}", e.what()));
  } catch (const std::exception& e) {  // not an EXR file, truncated, corrupted
    throw Error(ErrorKind::FileFormat, path.string(), fmt::format("cannot read the AOV file: {}", e.what()));
  }
}

}  // namespace sightline::raster::detail
