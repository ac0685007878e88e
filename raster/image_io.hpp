// Image output through OpenImageIO, and reading back for tests and tools.
//
// Formats:
// - Colour image (--out): in the format named by the extension. 8-bit formats (PNG, TIFF, ...) get
//   RGBA8 sRGB, converted from the frame's linear colour; .exr and .hdr get the linear colour as
//   float RGB.
// - AOV (--aov frame.exr): OpenEXR with channels R, G, B (half, or float: linear light), Z (float32
//   linear view depth, +inf for no hit) and id (uint32 primitive id, 0xFFFFFFFF for no hit),
//   scanline order, row 0 at the top; any of the three groups may be left out (AovChannels).
// Every write goes to a temporary file beside the target and is renamed into place only when
// complete, so a failure never leaves a partial output file behind.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include <sightline/frame.hpp>

namespace sightline::raster {

enum class AovColorFormat { Half, Float };

// Which channels an AOV file holds: R, G, B together, Z, id; at least one.
struct AovChannels {
  bool color = true, depth = true, id = true;
};

// Throws Error(FileFormat, path, what) when the format is unknown, Error(FileIo, path, what) when
// the file cannot be written, Error(InvalidArgument, ...) for a frame without colour or an empty one.
void write_color_image(const Frame& frame, const std::filesystem::path& path);
void write_rgba8_image(int width, int height, const std::vector<Rgba8>& pixels, const std::filesystem::path& path);
// write_aov_exr writes the channels asked for (a frame without colour gets the background in R, G,
// B when they are asked for) and throws Error(InvalidArgument, path, ...) when none is.
void write_aov_exr(const Frame& frame, const std::filesystem::path& path, AovColorFormat color = AovColorFormat::Half,
                   AovChannels channels = {});

// The image I/O module (libsightline_image_io.so) to open, instead of looking for it beside the
// library or on the loader's path (empty: look). Only before the first non-EXR image: once one is
// open it stays. The command sets it from SIGHTLINE_IMAGE_IO_MODULE.
void set_image_io_module(const std::filesystem::path& module);

// Reads an image as 8-bit RGBA (converting as needed). Throws FileIo / FileFormat errors naming the
// path when it cannot be read / decoded.
std::vector<Rgba8> read_rgba8_image(const std::filesystem::path& path, int& width, int& height);

// Reads a one-channel depth map (16-bit PNG or TIFF, float TIFF, ...) as its stored values: the
// integers of an integer image (`integer` set), the floats of a float one. Throws FileIo / FileFormat
// errors naming the path (8-bit images and images with colour channels are FileFormat errors).
std::vector<double> read_depth_image(const std::filesystem::path& path, int& width, int& height, bool& integer);

// Reads an AOV file written by write_aov_exr (colour as the linear values stored). Channels left
// out read as nothing there: no colour (Frame::color empty), +inf depth, kNoHit ids; `present`,
// when given, says which were in the file. Throws Error(FileIo, path, ...) when it cannot be read,
// Error(FileFormat, path, ...) when it is not an EXR file, holds none of the channels, only some of
// R, G, B, or an id channel that is not uint32.
Frame read_aov_exr(const std::filesystem::path& path, AovChannels* present = nullptr);

}  // namespace sightline::raster
