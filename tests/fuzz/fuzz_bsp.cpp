// libFuzzer target: the .bsp reader on arbitrary bytes, with and without its scene (a small fixed
// scene, tests/fuzz/bsp_scene.obj; corpus/bsp/scene.bsp is its tree). The reader works on files,
// so each input goes through one per-process file in memory-backed /dev/shm when there is one.
// A file that loads is also traversed, as the painter would. Most mutations only break the
// checksum; so every input is also tried with its trailer recomputed, which takes the mutation
// past the checksum into the structural validation behind it.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "bsp/bsp_file.hpp"
#include "bsp/traversal.hpp"
#include "mesh/scene_hash.hpp"
#include <sightline/scene.hpp>
#include "tests/fuzz/fuzz_support.hpp"

namespace {

const sightline::Scene& fuzz_scene() {
  static const sightline::Scene scene = sightline::load_scene(SIGHTLINE_SOURCE_DIR "/tests/fuzz/bsp_scene.obj");
  return scene;
}

const std::filesystem::path& input_path() {
  static const std::filesystem::path path = [] {
    const std::filesystem::path dir = std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    return dir / ("sightline_fuzz_bsp_" + std::to_string(::getpid()) + ".bsp");
  }();
  return path;
}

void traverse(const sightline::bsp::Tree& tree) {
  sightline::TraversalStats stats;
  std::size_t visited = 0;
  sightline::bsp::visit_fragments(tree, glm::dvec3(3.0, 2.0, 5.0), sightline::bsp::VisitOrder::BackToFront, nullptr,
                                  [&](std::uint32_t) { ++visited; }, stats);
  if (visited > tree.fragments.size()) __builtin_trap();
}

void read_every_way(const std::string& bytes) {
  {
    std::ofstream out(input_path(), std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  sightline::fuzz::expect_result_or_error([&] { (void)sightline::bsp::read_bsp_header(input_path()); });
  sightline::fuzz::expect_result_or_error([&] { (void)sightline::bsp::read_bsp_file(input_path(), nullptr); });
  sightline::fuzz::expect_result_or_error([&] { traverse(sightline::bsp::read_bsp_file(input_path(), &fuzz_scene())); });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes = sightline::fuzz::as_string(data, size);
  read_every_way(bytes);
  constexpr std::size_t kTrailer = 8;
  if (bytes.size() > kTrailer) {
    sightline::ContentHasher hasher;
    hasher.add_bytes(bytes.data(), bytes.size() - kTrailer);
    const std::uint64_t digest = hasher.digest();
    for (std::size_t i = 0; i < kTrailer; ++i) bytes[bytes.size() - kTrailer + i] = static_cast<char>((digest >> (8 * i)) & 0xFF);
    read_every_way(bytes);
  }
  return 0;
}
