// Private to raster/: the table of functions the image I/O module (libsightline_image_io.so,
// raster/image_io_oiio.cpp) exports, and how raster/image_io.cpp finds it.
//
// OpenImageIO pulls in about 250 shared libraries, and loading them is most of half a second at
// start-up; most commands (info, bsp build, check without diff images, survey, renders writing
// only EXR files) and most library users never read or write a PNG. So only this module links OpenImageIO, and it is opened
// with dlopen the first time an image is read or written.
#pragma once

#include <filesystem>
#include <vector>

#include "raster/image_io.hpp"

namespace sightline::raster::detail {

// Bumped whenever the table changes, so a stale module beside a newer library is refused.
inline constexpr int kImageIoModuleVersion = 2;
inline constexpr const char* kImageIoModuleFile = "libsightline_image_io.so";
inline constexpr const char* kImageIoModuleEntry = "sightline_image_io_module";

// Each function throws Error(kind, path, what), as the public ones in raster/image_io.hpp do. EXR files
// do not come here (raster/exr_io.hpp).
struct ImageIoModule {
  int version = kImageIoModuleVersion;
  void (*write_color_image)(const Frame& frame, const std::filesystem::path& path);
  void (*write_rgba8_image)(int width, int height, const std::vector<Rgba8>& pixels, const std::filesystem::path& path);
  std::vector<Rgba8> (*read_rgba8_image)(const std::filesystem::path& path, int& width, int& height);
  std::vector<double> (*read_depth_image)(const std::filesystem::path& path, int& width, int& height, bool& integer);
};

}  // namespace sightline::raster::detail
