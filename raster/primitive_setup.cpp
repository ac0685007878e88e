#include "raster/primitive_setup.hpp"

#include <fmt/format.h>

namespace sightline::raster {

PreparedView prepare_view(const Scene& scene, const Camera& camera, int subpixel_bits, CullMode cull, MemoryLedger* ledger) {
  if (ledger)
    ledger->reserve(scene.vertices.size() * (sizeof(ClipPoint) + sizeof(std::uint8_t)) + scene.meshes.size(),
                    fmt::format("the view's {} transformed vertices", scene.vertices.size()));
  PreparedView p;
  p.view = make_view_transform(camera);
  p.mapping = make_screen_mapping(camera.width, camera.height, subpixel_bits);
  set_depth_mapping(p.view, p.mapping);
  p.volume = make_clip_volume(p.view, p.mapping);
  p.clip.resize(scene.vertices.size());
  p.outcodes.resize(scene.vertices.size());
  for (std::size_t i = 0; i < scene.vertices.size(); ++i) {
    p.clip[i] = p.view.to_clip(scene.vertices[i]);
    p.outcodes[i] = static_cast<std::uint8_t>(outcode(p.clip[i], p.volume));
  }
  p.culling = decide_culling(scene, camera, cull, p.outcodes);
  return p;
}

std::size_t setup_clip_triangle(const std::array<ClipPoint, 3>& clip, std::uint32_t outcode_or,
                                std::uint32_t outcode_and, const PreparedView& prepared, SetupBatch& out,
                                PrimitiveStats& stats) {
  if (outcode_and != 0) {
    ++stats.rejected_outcode;
    return 0;
  }
  std::size_t written = 0;
  if (outcode_or == 0) {
    // Wholly inside: no clipping work at all.
    if (setup_triangle(clip, prepared.mapping, out[0])) written = 1;
  } else {
    ++stats.clipped;
    ClippedPolygon polygon;
    const std::size_t n = clip_triangle(clip, outcode_or, prepared.volume, polygon);
    if (n < 3) {
      ++stats.clipped_away;
      return 0;
    }
    for (std::size_t k = 1; k + 1 < n; ++k)
      if (setup_triangle({polygon[0], polygon[k], polygon[k + 1]}, prepared.mapping, out[written])) ++written;
  }
  if (written == 0)
    ++stats.degenerate;
  else
    ++stats.rasterized;
  return written;
}

std::size_t setup_primitive(const Scene& scene, const PreparedView& prepared, std::uint32_t id, SetupBatch& out,
                            PrimitiveStats& stats) {
  ++stats.triangles_in;
  const Triangle& t = scene.triangles[id];
  const CulledFaces culling = prepared.culling[scene.triangle_mesh[id]];
  if (culling != CulledFaces::None &&
      is_culled(culling, facing(scene.vertices[t[0]], scene.vertices[t[1]], scene.vertices[t[2]], prepared.view))) {
    ++stats.culled_backface;
    return 0;
  }
  const std::uint32_t c0 = prepared.outcodes[t[0]], c1 = prepared.outcodes[t[1]], c2 = prepared.outcodes[t[2]];
  return setup_clip_triangle({prepared.clip[t[0]], prepared.clip[t[1]], prepared.clip[t[2]]}, c0 | c1 | c2,
                             c0 & c1 & c2, prepared, out, stats);
}

}  // namespace sightline::raster
