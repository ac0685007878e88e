// libFuzzer target: the OFF reader on arbitrary bytes, then the checks every mesh gets.
#include "mesh/mesh_readers_p.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes = sightline::fuzz::as_string(data, size);
  return sightline::fuzz::expect_result_or_error([&] {
    const sightline::MeshData mesh = sightline::read_off(bytes, "fuzz.off");
    sightline::check_mesh_data(mesh, "fuzz.off");
    (void)sightline::triangulate_faces(mesh);
  });
}
