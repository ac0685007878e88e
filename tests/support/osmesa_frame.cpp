// An OpenGL program drawing a Scene's ids and depth with Mesa's llvmpipe (OSMesa), written as a GL
// user writes one: float matrices uploaded once per frame, float32 world-space vertices, an FBO.
#include "tests/support/osmesa_frame.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstdint>
#include <glm/gtc/matrix_transform.hpp>
#include <stdexcept>
#include <vector>

namespace sightline::testing {
namespace {

constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 clip_from_world;
void main() { gl_Position = clip_from_world * vec4(position, 1.0); }
)";

// gl_PrimitiveID counts the triangles of the draw call: the scene's ids, drawn in order.
constexpr const char* kFragmentShader = R"(#version 330 core
layout(location = 0) out uint id;
void main() { id = uint(gl_PrimitiveID); }
)";

GLuint compile(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("osmesa: shader does not compile: ") + log);
  }
  return shader;
}

void throw_on_gl_error(const char* what) {
  if (const GLenum e = glGetError(); e != GL_NO_ERROR)
    throw std::runtime_error(std::string("osmesa: GL error ") + std::to_string(e) + " in " + what);
}

// glReadPixels returns the bottom row first; the check wants the top row first.
template <typename T>
void flip_rows_in_place(std::vector<T>& pixels, int width, int height) {
  for (int y = 0; y < height / 2; ++y)
    std::swap_ranges(pixels.begin() + std::ptrdiff_t(y) * width, pixels.begin() + std::ptrdiff_t(y + 1) * width,
                     pixels.begin() + std::ptrdiff_t(height - 1 - y) * width);
}

// A framebuffer object with an R32UI id attachment and the depth attachment asked for; bound while
// it lives.
class Framebuffer {
 public:
  Framebuffer(int width, int height, GlDepthBuffer depth) {
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glGenRenderbuffers(2, renderbuffers_);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_R32UI, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers_[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, depth == GlDepthBuffer::Fixed24 ? GL_DEPTH_COMPONENT24 : GL_DEPTH_COMPONENT32F,
                          width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, renderbuffers_[1]);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error(std::string("osmesa: framebuffer with R32UI and ") + gl_depth_buffer_name(depth) +
                               " is incomplete");
  }
  ~Framebuffer() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteRenderbuffers(2, renderbuffers_);
    glDeleteFramebuffers(1, &fbo_);
  }
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

 private:
  GLuint fbo_ = 0, renderbuffers_[2] = {0, 0};
};

}  // namespace

const char* gl_depth_buffer_name(GlDepthBuffer depth) {
  return depth == GlDepthBuffer::Fixed24 ? "depth24" : "depth32f";
}

FrameConvention gl_frame_convention(const Camera& camera, GlDepthBuffer depth) {
  FrameConvention convention;
  convention.depth_kind = DepthKind::Window;
  convention.near = camera.near;
  convention.far = camera.far;
  convention.depth_bits = depth == GlDepthBuffer::Fixed24 ? 24 : 0;
  convention.id_offset = 0;
  convention.no_hit_id = 0xFFFFFFFFu;
  convention.subpixel_bits = 8;  // llvmpipe's (and the GL norm's) sub-pixel precision
  return convention;
}

glm::dmat4 gl_clip_from_world(const Camera& camera) {
  // View: OpenCV's camera axes (x right, y down, z forward) turned into GL's (y up, looking down -z).
  const CameraIntrinsics k = intrinsics_of(camera, PixelCenters::Half);
  glm::dmat4 view = k.world_to_camera;
  for (int column = 0; column < 4; ++column) {
    view[column][1] = -view[column][1];
    view[column][2] = -view[column][2];
  }
  // Projection: glFrustum's, its window on the near plane spanning the image's pixel positions
  // u in [0, width] (left to right) and v in [0, height] (top to bottom).
  const double fx = k.k[0][0], fy = k.k[1][1], cx = k.k[2][0], cy = k.k[2][1];
  const double n = camera.near, f = camera.far;
  const double left = n * (0.0 - cx) / fx, right = n * (camera.width - cx) / fx;
  const double top = n * cy / fy, bottom = n * (cy - camera.height) / fy;
  glm::dmat4 projection(0.0);  // column-major: projection[column][row]
  projection[0][0] = 2.0 * n / (right - left);
  projection[1][1] = 2.0 * n / (top - bottom);
  projection[2][0] = (right + left) / (right - left);
  projection[2][1] = (top + bottom) / (top - bottom);
  projection[2][2] = -(f + n) / (f - n);
  projection[2][3] = -1.0;
  projection[3][2] = -2.0 * f * n / (f - n);
  return projection * view;
}

glm::mat4 glm_float_clip_from_world(const Camera& camera) {
  const glm::mat4 view = glm::lookAt(glm::vec3(camera.eye), glm::vec3(camera.target), glm::vec3(camera.up));
  const glm::mat4 projection = glm::perspective(glm::radians(float(camera.fov_y_deg)), float(camera.width) / float(camera.height),
                                                float(camera.near), float(camera.far));
  return projection * view;
}

OsmesaFrameRenderer::OsmesaFrameRenderer(const Scene& scene) {
  // Create the context; frames are drawn into framebuffer objects, so the window is one pixel.
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context_) throw std::runtime_error("osmesa: OSMesaCreateContextAttribs failed (no OpenGL 3.3 core)");
  try {
    make_current();
    renderer_name_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    set_up(scene);
  } catch (...) {
    OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
    throw;
  }
}

void OsmesaFrameRenderer::make_current() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), window_, GL_UNSIGNED_BYTE, 1, 1))
    throw std::runtime_error("osmesa: OSMesaMakeCurrent failed");
}

void OsmesaFrameRenderer::set_up(const Scene& scene) {
  // Program: positions through one float matrix, gl_PrimitiveID out.
  const GLuint vertex_shader = compile(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fragment_shader = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  program_ = glCreateProgram();
  glAttachShader(program_, vertex_shader);
  glAttachShader(program_, fragment_shader);
  glLinkProgram(program_);
  glDeleteShader(vertex_shader);  // flagged; freed with the program
  glDeleteShader(fragment_shader);
  GLint linked = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &linked);
  if (!linked) throw std::runtime_error("osmesa: the program does not link");
  glUseProgram(program_);
  mvp_location_ = glGetUniformLocation(program_, "clip_from_world");

  // Upload the geometry as a GL program holds it: float32 world coordinates, 32-bit indices.
  std::vector<float> positions;
  positions.reserve(3 * scene.vertices.size());
  for (const glm::dvec3& v : scene.vertices)
    for (int axis = 0; axis < 3; ++axis) positions.push_back(static_cast<float>(v[axis]));
  std::vector<std::uint32_t> indices;
  indices.reserve(3 * scene.triangles.size());
  for (const Triangle& t : scene.triangles) indices.insert(indices.end(), t.begin(), t.end());
  glGenVertexArrays(1, &vertex_array_);
  glBindVertexArray(vertex_array_);
  glGenBuffers(2, buffers_);
  glBindBuffer(GL_ARRAY_BUFFER, buffers_[0]);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(positions.size() * sizeof(float)), positions.data(), GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers_[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(std::uint32_t)), indices.data(), GL_STATIC_DRAW);
  index_count_ = static_cast<int>(indices.size());

  // State: the usual depth test, both faces drawn (open meshes, levels seen from inside).
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  throw_on_gl_error("set-up");
}

OsmesaFrameRenderer::~OsmesaFrameRenderer() {
  OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), window_, GL_UNSIGNED_BYTE, 1, 1);
  glDeleteBuffers(2, buffers_);
  glDeleteVertexArrays(1, &vertex_array_);
  glDeleteProgram(program_);
  OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

ExternalFrame OsmesaFrameRenderer::render(const Camera& camera, const GlReadBack& read) {
  return render(glm::mat4(gl_clip_from_world(camera)), camera.width, camera.height, read);  // rounded to float once
}

ExternalFrame OsmesaFrameRenderer::render(const glm::mat4& clip_from_world, int width, int height, const GlReadBack& read) {
  make_current();
  const Framebuffer framebuffer(width, height, read.depth_buffer);
  glViewport(0, 0, width, height);
  glUniformMatrix4fv(mvp_location_, 1, GL_FALSE, &clip_from_world[0][0]);

  // Draw: clear ids to "no hit" and depth to far, then every triangle in one call.
  const GLuint no_hit[4] = {0xFFFFFFFFu, 0, 0, 0};
  const GLfloat far_depth = 1.0f;
  glClearBufferuiv(GL_COLOR, 0, no_hit);
  glClearBufferfv(GL_DEPTH, 0, &far_depth);
  glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);

  // Read back.
  const std::size_t pixels = std::size_t(width) * std::size_t(height);
  ExternalFrame frame;
  frame.width = width;
  frame.height = height;
  if (read.ids) {
    frame.id.resize(pixels);
    glReadPixels(0, 0, width, height, GL_RED_INTEGER, GL_UNSIGNED_INT, frame.id.data());
    if (read.flip_rows) flip_rows_in_place(frame.id, width, height);
  }
  if (read.depth) {
    frame.depth.resize(pixels);
    if (read.depth_buffer == GlDepthBuffer::Fixed24) {
      // A normalized 24-bit value read as a 32-bit one: its top 24 bits are the stored value.
      std::vector<GLuint> stored(pixels);
      glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, stored.data());
      for (std::size_t i = 0; i < pixels; ++i) frame.depth[i] = double(stored[i] >> 8) / 16777215.0;
    } else {
      std::vector<GLfloat> stored(pixels);
      glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, stored.data());
      std::copy(stored.begin(), stored.end(), frame.depth.begin());
    }
    if (read.flip_rows) flip_rows_in_place(frame.depth, width, height);
  }
  throw_on_gl_error("render");
  return frame;
}

}  // namespace sightline::testing
