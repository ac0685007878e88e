#include "check/diff_image.hpp"

#include "core/composite.hpp"

#include <algorithm>

#include "raster/circle_midpoint.hpp"
#include "raster/line_midpoint.hpp"
#include "raster/span_fill.hpp"

namespace sightline::check {
namespace {

Rgba8 class_color(PixelClass c) {
  switch (c) {
    case PixelClass::Edge: return kEdgeColor;
    case PixelClass::DepthTie: return kDepthTieColor;
    case PixelClass::Error: return kErrorColor;
    case PixelClass::Depth: return kDepthColor;
    case PixelClass::Coverage: return kCoverageColor;
    case PixelClass::Agree: break;
  }
  return {};
}

// Severity for choosing a region's colour: error > coverage > depth > depth_tie > edge.
int severity(PixelClass c) {
  switch (c) {
    case PixelClass::Error: return 5;
    case PixelClass::Coverage: return 4;
    case PixelClass::Depth: return 3;
    case PixelClass::DepthTie: return 2;
    case PixelClass::Edge: return 1;
    case PixelClass::Agree: break;
  }
  return 0;
}

struct Region {
  int min_x, min_y, max_x, max_y;
  PixelClass worst;
};

// Every 8-connected region of non-agreeing pixels, labelled with the span flood fill on a byte
// mask (1 = not yet labelled, 2 = the region being labelled, 3 = done), in row-major seed order.
std::vector<Region> disagreement_regions(int width, int height, const std::vector<PixelClass>& classes) {
  std::vector<std::uint8_t> mask(classes.size());
  for (std::size_t i = 0; i < classes.size(); ++i) mask[i] = classes[i] == PixelClass::Agree ? 0 : 1;
  std::vector<Region> regions;
  const auto row = static_cast<std::size_t>(width);
  for (std::size_t seed = 0; seed < mask.size(); ++seed) {
    if (mask[seed] != 1) continue;
    const int sx = static_cast<int>(seed % row), sy = static_cast<int>(seed / row);
    const raster::FillStats fill = raster::flood_fill(mask, width, height, sx, sy, 2, raster::Connectivity::Eight);
    Region region{fill.min_x, fill.min_y, fill.max_x, fill.max_y, classes[seed]};
    for (int y = fill.min_y; y <= fill.max_y; ++y)
      for (int x = fill.min_x; x <= fill.max_x; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * row + static_cast<std::size_t>(x);
        if (mask[i] != 2) continue;
        mask[i] = 3;
        if (severity(classes[i]) > severity(region.worst)) region.worst = classes[i];
      }
    regions.push_back(region);
  }
  return regions;
}

// Draws a ring or box around the region, over agreeing pixels only.
void outline_region(const Region& r, int width, int height, const std::vector<PixelClass>& classes,
                    std::vector<Rgba8>& image) {
  const Rgba8 color = class_color(r.worst);
  const auto plot = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
    if (classes[i] == PixelClass::Agree) image[i] = color;
  };
  const int w = r.max_x - r.min_x + 1, h = r.max_y - r.min_y + 1;
  if (std::max(w, h) <= kRingMaxSide) {
    // A circle clear of the region: radius beyond its bounding box's half-diagonal.
    const int radius = (std::max(w, h) + 1) / 2 + 3;
    raster::for_each_circle_pixel((r.min_x + r.max_x) / 2, (r.min_y + r.max_y) / 2, radius, plot);
    return;
  }
  const int x0 = r.min_x - 2, y0 = r.min_y - 2, x1 = r.max_x + 2, y1 = r.max_y + 2;
  raster::for_each_midpoint_line_pixel(x0, y0, x1, y0, plot);
  raster::for_each_midpoint_line_pixel(x1, y0, x1, y1, plot);
  raster::for_each_midpoint_line_pixel(x1, y1, x0, y1, plot);
  raster::for_each_midpoint_line_pixel(x0, y1, x0, y0, plot);
}

}  // namespace

std::vector<Rgba8> make_diff_image(const Frame& reference, const std::vector<PixelClass>& classes,
                                   DiffImageStats* stats) {
  std::vector<Rgba8> image(reference.pixel_count());
  for (std::size_t i = 0; i < image.size(); ++i) {
    if (classes[i] != PixelClass::Agree) {
      image[i] = class_color(classes[i]);
      continue;
    }
    const Rgba8 c = reference.color.empty() ? kBackgroundSrgb8 : encode_srgb8(reference.color[i]);
    const auto grey = static_cast<std::uint8_t>((c.r * 77 + c.g * 150 + c.b * 29) / 256 * 2 / 5 + 20);
    image[i] = {grey, grey, grey, 255};
  }
  const std::vector<Region> regions = disagreement_regions(reference.width, reference.height, classes);
  for (const Region& r : regions) outline_region(r, reference.width, reference.height, classes, image);
  if (stats) stats->regions = regions.size();
  return image;
}

}  // namespace sightline::check
