// libFuzzer target: the PLY reader (our pre-scan, then OpenMesh) on arbitrary bytes.
#include "mesh/mesh_readers_p.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes = sightline::fuzz::as_string(data, size);
  return sightline::fuzz::expect_result_or_error([&] {
    const sightline::MeshData mesh = sightline::read_ply(bytes, "fuzz.ply");
    sightline::check_mesh_data(mesh, "fuzz.ply");
    (void)sightline::triangulate_faces(mesh);
  });
}
