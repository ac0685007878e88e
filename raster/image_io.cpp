// The public image functions: OpenEXR files through OpenEXR (raster/exr_io.hpp); every other
// format through OpenImageIO, in the image I/O module opened on first use
// (raster/image_io_module_p.hpp).
#include "raster/image_io.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <cctype>
#include <fmt/format.h>
#include <mutex>

#include <sightline/error.hpp>

#include "raster/exr_io.hpp"
#include "raster/image_io_module_p.hpp"

namespace sightline::raster {
namespace {

namespace fs = std::filesystem;
using detail::ImageIoModule;

// The directory of the shared object this code is in (libsightline.so, or the program when it is
// linked statically): the module is installed and built beside it.
fs::path own_directory() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&own_directory), &info) == 0 || info.dli_fname == nullptr) return {};
  std::error_code error;
  const fs::path self = fs::canonical(info.dli_fname, error);
  return error ? fs::path() : self.parent_path();
}

const ImageIoModule* open_module(std::string& failure) {
  // SIGHTLINE_IMAGE_IO_MODULE names the module to open instead (packagers, and the test of a
  // missing module); else beside the library (or the statically linked program) first, then
  // wherever the dynamic loader's search path has one (the program's RUNPATH: ../lib, the build tree).
  const char* chosen = std::getenv("SIGHTLINE_IMAGE_IO_MODULE");
  const fs::path beside = chosen != nullptr && *chosen != '\0' ? fs::path(chosen) : own_directory() / detail::kImageIoModuleFile;
  void* handle = dlopen(beside.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    failure = dlerror();
    if (chosen == nullptr || *chosen == '\0') handle = dlopen(detail::kImageIoModuleFile, RTLD_NOW | RTLD_LOCAL);
  }
  if (handle == nullptr) return nullptr;
  using Entry = const ImageIoModule* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, detail::kImageIoModuleEntry));
  if (entry == nullptr) {
    failure = fmt::format("{} has no entry point {}", beside.string(), detail::kImageIoModuleEntry);
    return nullptr;
  }
  const ImageIoModule* module = entry();
  if (module == nullptr || module->version != detail::kImageIoModuleVersion) {
    failure = fmt::format("{} is of another version ({}, this library needs {})", beside.string(),
                          module ? module->version : 0, detail::kImageIoModuleVersion);
    return nullptr;
  }
  return module;  // never closed: the process keeps OpenImageIO once it has needed it
}

// The module, opened once; Error naming `path` when it cannot be (the next call tries again).
const ImageIoModule& image_io(const fs::path& path) {
  static std::mutex mutex;
  static const ImageIoModule* module = nullptr;
  const std::lock_guard lock(mutex);
  if (module == nullptr) {
    std::string failure;
    module = open_module(failure);
    if (module == nullptr)
      throw Error(ErrorKind::FileIo, path.string(), "image I/O is unavailable (OpenImageIO module): " + failure);
  }
  return *module;
}

bool is_exr(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".exr";
}

}  // namespace

void write_color_image(const Frame& frame, const fs::path& path) {
  if (frame.color.size() != frame.pixel_count())
    throw Error(ErrorKind::InvalidArgument, path.string(), "the frame has no colour (rendered without it)");
  if (is_exr(path))
    detail::write_linear_exr(frame, path);
  else
    image_io(path).write_color_image(frame, path);
}

void write_rgba8_image(int width, int height, const std::vector<Rgba8>& pixels, const fs::path& path) {
  image_io(path).write_rgba8_image(width, height, pixels, path);
}

void write_aov_exr(const Frame& frame, const fs::path& path, AovColorFormat color) {
  detail::write_aov_exr_file(frame, path, color);
}

std::vector<Rgba8> read_rgba8_image(const fs::path& path, int& width, int& height) {
  return image_io(path).read_rgba8_image(path, width, height);
}

Frame read_aov_exr(const fs::path& path) { return detail::read_aov_exr_file(path); }

}  // namespace sightline::raster
