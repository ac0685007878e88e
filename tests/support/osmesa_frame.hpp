// Frames of a Scene drawn by Mesa's llvmpipe through OSMesa the way a typical OpenGL program draws
// them: float32 world-space vertices (not re-centred), one glDrawElements of every triangle in
// scene order (so gl_PrimitiveID is the scene's triangle id) into a GL_R32UI colour attachment, a
// glFrustum projection from the camera's K with its near and far, depth test LESS, no culling, and
// glReadPixels with its rows flipped so that row 0 is the top. For checking with
// Checker::check_frame; needs libosmesa6-dev (pkg-config osmesa).
#pragma once

#include <glm/mat4x4.hpp>
#include <string>

#include <sightline/camera.hpp>
#include <sightline/frame_check.hpp>
#include <sightline/scene.hpp>

namespace sightline::testing {

// The depth attachment a frame is drawn with.
enum class GlDepthBuffer {
  Fixed24,  // GL_DEPTH_COMPONENT24, read back as GL_UNSIGNED_INT (the top 24 bits are the value)
  Float32,  // GL_DEPTH_COMPONENT32F, read back as GL_FLOAT
};

// "depth24" or "depth32f".
const char* gl_depth_buffer_name(GlDepthBuffer depth);

// How a frame drawn with `depth` from `camera` stores what it saw: window depth with the camera's
// near and far (24 bits or float32), ids as the scene's, 0xFFFFFFFF for no hit, GL's 8 sub-pixel bits.
FrameConvention gl_frame_convention(const Camera& camera, GlDepthBuffer depth);

// OpenGL's clip-from-world matrix for `camera` (a pinhole without distortion): glFrustum's
// projection of the camera's K in the half-integer pixel-centre convention (the image's top-left
// corner is (0, 0), as glViewport puts it), with the camera's near and far, times the view matrix
// (OpenCV's world-to-camera with y and z negated). Window row 0 is then the image's bottom row.
glm::dmat4 gl_clip_from_world(const Camera& camera);

// What a frame is drawn with and what is read back of it.
struct GlReadBack {
  GlDepthBuffer depth_buffer = GlDepthBuffer::Fixed24;
  bool depth = true;      // window depth in [0, 1] (1: no hit), as doubles
  bool ids = true;        // gl_PrimitiveID, 0xFFFFFFFF where nothing was drawn
  bool flip_rows = true;  // false: glReadPixels' order, bottom row first (testing the check's diagnosis)
};

// The same matrix as most programs compute it: glm::perspective * glm::lookAt in float from the
// look-at camera's eye, target, up, fov_y_deg, near and far (the camera must not have a pinhole).
glm::mat4 glm_float_clip_from_world(const Camera& camera);

class OsmesaFrameRenderer {
 public:
  // Makes an OSMesa context (OpenGL 3.3 core) and uploads the scene's vertices as float32 and its
  // triangles as one index buffer. Each call makes the context current on the calling thread.
  // Throws std::runtime_error when OSMesa cannot make the context or the program does not build.
  explicit OsmesaFrameRenderer(const Scene& scene);
  ~OsmesaFrameRenderer();
  OsmesaFrameRenderer(const OsmesaFrameRenderer&) = delete;
  OsmesaFrameRenderer& operator=(const OsmesaFrameRenderer&) = delete;

  // Draws the scene from `camera` into a framebuffer of the camera's size and reads back what
  // `read` asks for. Precondition: the camera has no distortion. Throws std::runtime_error when the
  // framebuffer is incomplete or GL reports an error.
  ExternalFrame render(const Camera& camera, const GlReadBack& read);
  // The same with a clip-from-world matrix of the caller's (a program's own, or a wrong one).
  ExternalFrame render(const glm::mat4& clip_from_world, int width, int height, const GlReadBack& read);

  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& renderer_name() const { return renderer_name_; }

 private:
  void make_current();
  void set_up(const Scene& scene);

  void* context_ = nullptr;  // OSMesaContext
  unsigned program_ = 0, vertex_array_ = 0, buffers_[2] = {0, 0};
  int mvp_location_ = -1;
  int index_count_ = 0;
  unsigned char window_[4] = {};  // the 1x1 default framebuffer OSMesa needs; frames go to FBOs
  std::string renderer_name_;
};

}  // namespace sightline::testing
