// libFuzzer target: the glTF reader on arbitrary bytes, .gltf JSON or .glb (told apart by the
// magic): container checks, tinygltf's parse, accessor decoding, the node walk, cameras.
// Buffer URIs resolve in a folder that does not exist, so no input reaches the file system.
#include <cstdlib>

#include "mesh/read_gltf.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  // Decoded primitives are bounded by the memory budget: keep it well under -rss_limit_mb=2048.
  setenv("SIGHTLINE_MEMORY_LIMIT_MB", "512", 0);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes = sightline::fuzz::as_string(data, size);
  return sightline::fuzz::expect_result_or_error(
      [&] { (void)sightline::read_gltf_bytes(bytes, "fuzz.gltf", "/nonexistent-sightline-fuzz/scene"); });
}
