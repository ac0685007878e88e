// Peer: Mesa's llvmpipe software rasterizer through OSMesa (Debian libosmesa6-dev), rendering
// the benchmark scenes with the same camera into an off-screen framebuffer with a 32-bit float
// depth buffer and a 32-bit unsigned colour buffer holding gl_PrimitiveID (= our primitive id,
// one draw call in scene order). A frame is clear + draw + read back of depth and ids.
//
// Depth is reversed (GL_ZERO_TO_ONE clip control, clip z = near, depth test GREATER), the GL
// analogue of our float 1/w buffer; vertices are float32 relative to the scene's bounding-box
// centre, as for Embree. No face culling: llvmpipe does not know which meshes are closed.
// llvmpipe runs its own threads (LP_NUM_THREADS, default: all cores).
#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <benchmark/benchmark.h>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "bench/bench_accuracy.hpp"
#include "bench/bench_registry.hpp"
#include "bench/peers/peers.hpp"
#include <sightline/error.hpp>

namespace sightline::bench {
namespace {

GLuint compile(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw Error(ErrorKind::Internal, "llvmpipe", std::string("shader: ") + log);
  }
  return shader;
}

// One OSMesa context with an id + depth framebuffer of the camera's size and the scene uploaded.
class Llvmpipe {
 public:
  Llvmpipe(const BenchScene& b) : width_(b.camera.width), height_(b.camera.height) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!context_) throw Error(ErrorKind::InvalidArgument, "llvmpipe", "OSMesaCreateContextAttribs failed (no GL 4.5 core)");
    window_.resize(static_cast<std::size_t>(width_) * height_);
    if (!OSMesaMakeCurrent(context_, window_.data(), GL_UNSIGNED_BYTE, width_, height_))
      throw Error(ErrorKind::InvalidArgument, "llvmpipe", "OSMesaMakeCurrent failed");
    renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    make_framebuffer();
    make_program();
    upload(b);
  }
  ~Llvmpipe() { OSMesaDestroyContext(context_); }
  Llvmpipe(const Llvmpipe&) = delete;
  Llvmpipe& operator=(const Llvmpipe&) = delete;

  // Renders and reads back ids (row 0 at the top: the projection flips y) and reversed depth.
  void render(std::vector<std::uint32_t>& ids, std::vector<float>& depth) {
    const GLuint no_hit[4] = {kNoHit, 0, 0, 0};
    const GLfloat far_depth = 0.0f;
    glClearBufferuiv(GL_COLOR, 0, no_hit);
    glClearBufferfv(GL_DEPTH, 0, &far_depth);
    glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
    ids.resize(static_cast<std::size_t>(width_) * height_);
    depth.resize(ids.size());
    glReadPixels(0, 0, width_, height_, GL_RED_INTEGER, GL_UNSIGNED_INT, ids.data());
    glReadPixels(0, 0, width_, height_, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  }

  // A Frame from a read-back: linear depth = near / reversed depth.
  Frame frame_of(const std::vector<std::uint32_t>& ids, const std::vector<float>& depth) const {
    Frame f = make_frame(width_, height_);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      f.id[i] = ids[i];
      f.depth[i] = ids[i] == kNoHit ? kNoDepth : static_cast<float>(near_ / static_cast<double>(depth[i]));
    }
    return f;
  }

  const std::string& renderer() const { return renderer_; }

 private:
  void make_framebuffer() {
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    GLuint rb[2];
    glGenRenderbuffers(2, rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_R32UI, width_, height_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width_, height_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw Error(ErrorKind::InvalidArgument, "llvmpipe", "framebuffer with R32UI + DEPTH32F is incomplete");
    glViewport(0, 0, width_, height_);
    // GL 4.5: not exported by libOSMesa, so fetched by name.
    const auto clip_control = reinterpret_cast<PFNGLCLIPCONTROLPROC>(OSMesaGetProcAddress("glClipControl"));
    if (!clip_control) throw Error(ErrorKind::InvalidArgument, "llvmpipe", "no glClipControl");
    clip_control(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    glDisable(GL_CULL_FACE);
  }

  void make_program() {
    const char* vs = "#version 450 core\nlayout(location = 0) in vec3 p;\nuniform mat4 mvp;\n"
                     "void main() { gl_Position = mvp * vec4(p, 1.0); }\n";
    const char* fs = "#version 450 core\nlayout(location = 0) out uint id;\n"
                     "void main() { id = uint(gl_PrimitiveID); }\n";
    const GLuint program = glCreateProgram();
    glAttachShader(program, compile(GL_VERTEX_SHADER, vs));
    glAttachShader(program, compile(GL_FRAGMENT_SHADER, fs));
    glLinkProgram(program);
    glUseProgram(program);
    mvp_location_ = glGetUniformLocation(program, "mvp");
  }

  void upload(const BenchScene& b) {
    const glm::dvec3 origin = b.scene.bounds.center();
    std::vector<float> positions;
    positions.reserve(3 * b.scene.vertices.size());
    for (const glm::dvec3& v : b.scene.vertices)
      for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(v[k] - origin[k]));
    std::vector<std::uint32_t> indices;
    indices.reserve(3 * b.scene.triangles.size());
    for (const Triangle& t : b.scene.triangles) indices.insert(indices.end(), t.begin(), t.end());
    GLuint vao, buffers[2];
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(2, buffers);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(positions.size() * sizeof(float)), positions.data(), GL_STATIC_DRAW);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
                 indices.data(), GL_STATIC_DRAW);
    index_count_ = static_cast<GLsizei>(indices.size());

    // Same view as ViewTransform; reversed-z perspective: clip z = near, clip w = -z_view,
    // and y flipped so that framebuffer row 0 is the image's top row.
    const Camera& c = b.camera;
    near_ = c.near;
    const glm::dmat4 view = glm::lookAt(c.eye - origin, c.target - origin, c.up);
    const double f = 1.0 / std::tan(0.5 * c.fov_y_deg * std::numbers::pi / 180.0);
    const double aspect = static_cast<double>(c.width) / c.height;
    glm::dmat4 projection(0.0);
    projection[0][0] = f / aspect;
    projection[1][1] = -f;
    projection[3][2] = c.near;
    projection[2][3] = -1.0;
    const glm::mat4 mvp(projection * view);
    glUniformMatrix4fv(mvp_location_, 1, GL_FALSE, &mvp[0][0]);
  }

  int width_, height_;
  OSMesaContext context_ = nullptr;
  std::vector<std::uint32_t> window_;  // the default framebuffer OSMesa needs; unused
  GLuint fbo_ = 0;
  GLint mvp_location_ = -1;
  GLsizei index_count_ = 0;
  double near_ = 0.1;
  std::string renderer_;
};

void BM_Llvmpipe(benchmark::State& state, const std::string& key) {
  try {
    const BenchScene& b = bench_scene(key);
    Llvmpipe gl(b);
    std::vector<std::uint32_t> ids;
    std::vector<float> depth;
    gl.render(ids, depth);
    for (auto _ : state) {
      gl.render(ids, depth);
      benchmark::DoNotOptimize(ids.data());
    }
    const Frame frame = gl.frame_of(ids, depth);
    state.counters["triangles"] = static_cast<double>(b.scene.triangles.size());
    state.counters["mtri_per_s"] =
        benchmark::Counter(static_cast<double>(b.scene.triangles.size()) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["id_mismatch_vs_zbuffer"] = static_cast<double>(id_mismatches(frame, fast_frame(b)));
    state.counters["error_vs_embree"] = static_cast<double>(errors_vs_raycast(b, frame));
    state.counters["peak_rss_mb"] = peak_rss_mb();
    state.SetLabel(b.name + " " + gl.renderer());
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Internal) throw;
    state.SkipWithError(e.what());
  }
}

}  // namespace

void register_llvmpipe_benchmarks() {
  for (const std::string& key : comparison_scene_keys())
    benchmark::RegisterBenchmark(("llvmpipe/" + key).c_str(), BM_Llvmpipe, key)->Unit(benchmark::kMillisecond)->UseRealTime();
}

}  // namespace sightline::bench
