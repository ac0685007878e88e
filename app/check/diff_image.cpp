#include "app/check/diff_image.hpp"

namespace sightline::check {

std::vector<Rgba8> make_diff_image(const Frame& reference, const std::vector<PixelClass>& classes) {
  std::vector<Rgba8> image(reference.pixel_count());
  for (std::size_t i = 0; i < image.size(); ++i) {
    switch (classes[i]) {
      case PixelClass::Edge: image[i] = kEdgeColor; continue;
      case PixelClass::DepthTie: image[i] = kDepthTieColor; continue;
      case PixelClass::Error: image[i] = kErrorColor; continue;
      case PixelClass::Agree: break;
    }
    const Rgba8 c = reference.color[i];
    const auto grey = static_cast<std::uint8_t>((c.r * 77 + c.g * 150 + c.b * 29) / 256 * 2 / 5 + 20);
    image[i] = {grey, grey, grey, 255};
  }
  return image;
}

}  // namespace sightline::check
