// libFuzzer target: camera JSON, parsed and then completed and validated as the CLI does.
#include "mesh/camera_fit.hpp"
#include "mesh/camera_json.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = sightline::fuzz::as_string(data, size);
  return sightline::fuzz::expect_result_or_error([&] {
    const sightline::CameraSpec spec = sightline::parse_camera_json(text, "fuzz.json");
    sightline::Bounds bounds;
    bounds.extend({-1, -1, -1});
    bounds.extend({1, 1, 1});
    (void)sightline::resolve_camera(spec, bounds, "fuzz.json");
  });
}
