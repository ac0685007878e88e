#include "raster/fast_setup_p.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace sightline::raster {

void prepare_view_into(const Scene& scene, const Camera& camera, int subpixel_bits, CullMode cull, PreparedView& out) {
  out.view = make_view_transform(camera);
  out.mapping = make_screen_mapping(camera.width, camera.height, subpixel_bits);
  out.volume = make_clip_volume(out.view, out.mapping);
  out.clip.resize(scene.vertices.size());
  out.outcodes.resize(scene.vertices.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, scene.vertices.size(), 16384),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i < range.end(); ++i) {
                        out.clip[i] = out.view.to_clip(scene.vertices[i]);
                        out.outcodes[i] = static_cast<std::uint8_t>(outcode(out.clip[i], out.volume));
                      }
                    });
  out.culling = decide_culling(scene, camera, cull);
}

void setup_chunk(const Scene& scene, const PreparedView& prepared, const TileGrid& grid, SetupChunk& chunk) {
  chunk.records.clear();
  chunk.primitives = {};
  chunk.tile_edge_rejected = 0;
  chunk.tile_count.assign(static_cast<std::size_t>(grid.count()), 0);
  SetupBatch batch;
  for (std::uint32_t id = chunk.begin; id < chunk.end; ++id) {
    const std::size_t n = setup_primitive(scene, prepared, id, batch, chunk.primitives);
    for (std::size_t k = 0; k < n; ++k) {
      chunk.records.push_back(make_record(batch[k], id, grid.subpixel_bits));
      chunk.tile_edge_rejected +=
          for_each_binned_tile(chunk.records.back(), grid, [&](int tile) { ++chunk.tile_count[tile]; });
    }
  }
}

}  // namespace sightline::raster
