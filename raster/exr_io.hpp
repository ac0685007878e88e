// Private to raster/: OpenEXR files read and written with OpenEXR itself, which loads in a few
// milliseconds (OpenImageIO, which reads and writes the other formats, takes half a second).
// The formats are those of raster/image_io.hpp.
#pragma once

#include <filesystem>

#include <sightline/frame.hpp>

#include "raster/image_io.hpp"

namespace sightline::raster::detail {

// Each throws Error naming the path: FileIo when the file cannot be opened, read or written,
// FileFormat when its content is not a usable AOV file (or the AOV path is not .exr).
void write_linear_exr(const Frame& frame, const std::filesystem::path& path);
void write_aov_exr_file(const Frame& frame, const std::filesystem::path& path, AovColorFormat color, AovChannels channels);
Frame read_aov_exr_file(const std::filesystem::path& path, AovChannels* present);

}  // namespace sightline::raster::detail
