#include "raster/render_zbuffer.hpp"

#include "raster/zbuffer_renderer.hpp"

namespace sightline::raster {

Frame render_zbuffer(const Scene& scene, const Camera& camera, const ZBufferOptions& options, ZBufferStats* stats) {
  if (options.path == RasterPath::Reference || options.depth_format != DepthFormat::InverseW) return render_zbuffer_reference(scene, camera, options, stats);
  // One renderer per calling thread keeps its buffers from frame to frame.
  thread_local ZBufferRenderer renderer;
  Frame frame;
  renderer.render(scene, camera, options, frame, stats);
  return frame;
}

}  // namespace sightline::raster
