#include "raster/surface_list.hpp"

namespace sightline::raster {

std::vector<Surface> make_surface_list(const Scene& scene, const PreparedView& prepared, PrimitiveStats& stats) {
  std::vector<Surface> surfaces;
  SetupBatch batch;
  for (std::uint32_t id = 0; id < scene.triangles.size(); ++id) {
    const std::size_t n = setup_primitive(scene, prepared, id, batch, stats);
    for (std::size_t k = 0; k < n; ++k) surfaces.push_back({batch[k], id});
  }
  return surfaces;
}

}  // namespace sightline::raster
