// The public image functions: OpenEXR files through OpenEXR (raster/exr_io.hpp); every other
// format through OpenImageIO, in the image I/O module opened on first use
// (raster/image_io_module_p.hpp).
#include "raster/image_io.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <fmt/format.h>
#include <mutex>
#include <vector>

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

// The module set_image_io_module chose (empty: look for it). Guarded by module_mutex().
fs::path& chosen_module() {
  static fs::path chosen;
  return chosen;
}

std::mutex& module_mutex() {
  static std::mutex mutex;
  return mutex;
}

// The directories the dynamic loader searches for the program (LD_LIBRARY_PATH, its RUNPATH with
// $ORIGIN expanded: ../lib once installed, the build tree, then the system's), asked of the loader
// itself. A plain dlopen of a bare name would search the same list, but it takes the list of its
// caller, and sanitizers' dlopen interceptor makes that their runtime, which has none.
std::vector<fs::path> loader_search_path() {
  void* program = dlopen(nullptr, RTLD_NOW);
  if (program == nullptr) return {};
  Dl_serinfo size{};
  if (dlinfo(program, RTLD_DI_SERINFOSIZE, &size) != 0 || size.dls_size < sizeof(Dl_serinfo)) return {};
  std::vector<std::max_align_t> storage(size.dls_size / sizeof(std::max_align_t) + 1);
  auto* info = reinterpret_cast<Dl_serinfo*>(storage.data());
  info->dls_size = size.dls_size;
  info->dls_cnt = size.dls_cnt;
  if (dlinfo(program, RTLD_DI_SERINFO, info) != 0) return {};
  std::vector<fs::path> directories;
  for (unsigned i = 0; i < info->dls_cnt; ++i) directories.emplace_back(info->dls_serpath[i].dls_name);
  return directories;
}

const ImageIoModule* open_module(std::string& failure) {
  // The chosen module alone; else beside the library (or the statically linked program) first,
  // then in the loader's search path of the program.
  const fs::path& chosen = chosen_module();
  const fs::path beside = chosen.empty() ? own_directory() / detail::kImageIoModuleFile : chosen;
  void* handle = dlopen(beside.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) failure = dlerror();
  if (handle == nullptr && chosen.empty()) {
    for (const fs::path& directory : loader_search_path()) {
      const fs::path candidate = directory / detail::kImageIoModuleFile;
      std::error_code missing;
      if (!fs::exists(candidate, missing)) continue;
      handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (handle == nullptr) failure = dlerror();  // there, but it does not load: say why
      if (handle != nullptr) break;
    }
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
  static const ImageIoModule* module = nullptr;
  const std::lock_guard lock(module_mutex());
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

void set_image_io_module(const std::filesystem::path& module) {
  const std::lock_guard lock(module_mutex());
  chosen_module() = module;
}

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

void write_aov_exr(const Frame& frame, const fs::path& path, AovColorFormat color, AovChannels channels) {
  detail::write_aov_exr_file(frame, path, color, channels);
}

std::vector<Rgba8> read_rgba8_image(const fs::path& path, int& width, int& height) {
  return image_io(path).read_rgba8_image(path, width, height);
}

std::vector<double> read_depth_image(const fs::path& path, int& width, int& height, bool& integer) {
  return image_io(path).read_depth_image(path, width, height, integer);
}

Frame read_aov_exr(const fs::path& path, AovChannels* present) { return detail::read_aov_exr_file(path, present); }

}  // namespace sightline::raster
