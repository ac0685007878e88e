// libFuzzer target: scene JSON. The input is written into a private folder that also holds a tiny
// valid mesh, m.obj, so mutated scenes can reference a real file as well as missing ones.
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <sightline/scene.hpp>
#include "tests/fuzz/fuzz_support.hpp"

namespace {

std::filesystem::path workspace() {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("sightline_fuzz_scene_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::ofstream(d / "m.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\n";
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path scene = workspace() / "scene.json";
  {
    std::ofstream out(scene, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  return sightline::fuzz::expect_result_or_error([&] { (void)sightline::load_scene(scene); });
}
