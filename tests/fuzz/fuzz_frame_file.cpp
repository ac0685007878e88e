// libFuzzer target: the frame file parsers (PFM, .npy) of `check --frame` on arbitrary bytes; the
// first byte picks the parser. Every parsed frame must have width * height depth values.
#include <cstdlib>

#include "raster/frame_file_p.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string bytes = sightline::fuzz::as_string(data + 1, size - 1);
  return sightline::fuzz::expect_result_or_error([&] {
    bool integer = false;
    const sightline::ExternalFrame frame = (data[0] & 1) ? sightline::raster::detail::parse_npy(bytes, "fuzz.npy", &integer)
                                                         : sightline::raster::detail::parse_pfm(bytes, "fuzz.pfm");
    if (frame.depth.size() != static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height)) std::abort();
  });
}
