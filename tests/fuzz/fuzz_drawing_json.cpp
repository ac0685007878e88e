// libFuzzer target: drawing JSON (sightline draw), parsed and then drawn.
#include "app/draw/drawing.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = sightline::fuzz::as_string(data, size);
  return sightline::fuzz::expect_result_or_error([&] {
    const sightline::draw::Drawing drawing = sightline::draw::parse_drawing(text, "fuzz.json");
    (void)sightline::draw::render_drawing(drawing);
  });
}
