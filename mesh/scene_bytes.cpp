// Scenes as bytes: an explicit little-endian encoding, field by field, with a checksum, for
// sending a scene to other processes (MPI ranks, Python workers) and pickling it. Format version 5:
//   magic "SLSCENE\x1a", u32 version, then the fields of Scene in declaration order (strings as u64
//   length + bytes, vectors as u64 count + elements), then u64 checksum (ContentHasher) of every
//   byte before it.
#include <bit>
#include <cmath>
#include <cstring>
#include <fmt/format.h>

#include <sightline/error.hpp>
#include <sightline/scene.hpp>

#include "mesh/scene_hash.hpp"

namespace sightline {
namespace {

constexpr char kMagic[8] = {'S', 'L', 'S', 'C', 'E', 'N', 'E', 0x1a};
// 2: cameras carry an optional calibrated K; 3: file face ids, glTF sources; 4: orthographic cameras
constexpr std::uint32_t kVersion = 5;

class Writer {
 public:
  std::vector<std::uint8_t> bytes;
  void raw(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::uint8_t*>(p);
    bytes.insert(bytes.end(), b, b + n);
  }
  void u8(std::uint8_t v) { bytes.push_back(v); }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) bytes.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void i32(std::int32_t v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void vec(const glm::dvec3& v) { f64(v.x), f64(v.y), f64(v.z); }
  void str(const std::string& s) {
    u64(s.size());
    raw(s.data(), s.size());
  }
};

class Reader {
 public:
  Reader(std::span<const std::uint8_t> bytes, const std::string& subject) : bytes_(bytes), subject_(subject) {}
  const std::uint8_t* take(std::size_t n) {
    if (n > bytes_.size() - at_)
      throw Error(ErrorKind::FileFormat, subject_, fmt::format("truncated: needs {} more bytes at offset {}", n, at_));
    const std::uint8_t* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  std::uint8_t u8() { return *take(1); }
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(ErrorKind::FileFormat, subject_, fmt::format("{} at offset {}", what, at_));
  }
  std::uint32_t u32() {
    const std::uint8_t* p = take(4);
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | p[i];
    return v;
  }
  std::uint64_t u64() {
    const std::uint8_t* p = take(8);
    std::uint64_t v = 0;
    for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
    return v;
  }
  std::int32_t i32() { return std::bit_cast<std::int32_t>(u32()); }
  float f32() { return std::bit_cast<float>(u32()); }
  double f64() { return std::bit_cast<double>(u64()); }
  glm::dvec3 vec() {
    const double x = f64(), y = f64();
    return {x, y, f64()};
  }
  // A count of elements of at least `min_bytes` each: checked against what is left before anything is allocated.
  std::uint64_t count(std::uint64_t min_bytes, const char* what) {
    const std::uint64_t n = u64();
    if (min_bytes > 0 && n > (bytes_.size() - at_) / min_bytes)
      throw Error(ErrorKind::FileFormat, subject_,
                  fmt::format("corrupted: {} {} cannot fit in the {} bytes left", n, what, bytes_.size() - at_));
    return n;
  }
  std::string str() {
    const std::uint64_t n = count(1, "string bytes");
    const std::uint8_t* p = take(static_cast<std::size_t>(n));
    return {reinterpret_cast<const char*>(p), static_cast<std::size_t>(n)};
  }
  std::size_t offset() const { return at_; }
  std::size_t left() const { return bytes_.size() - at_; }

 private:
  std::span<const std::uint8_t> bytes_;
  const std::string& subject_;
  std::size_t at_ = 0;
};

void write_bounds(Writer& w, const Bounds& b) { w.vec(b.min), w.vec(b.max); }
Bounds read_bounds(Reader& r) {
  Bounds b;
  b.min = r.vec();
  b.max = r.vec();
  return b;
}

void write_camera(Writer& w, const CameraSpec& spec) {
  const Camera& c = spec.camera;
  w.vec(c.eye), w.vec(c.target), w.vec(c.up);
  w.f64(c.fov_y_deg);
  w.u32(static_cast<std::uint32_t>(c.width)), w.u32(static_cast<std::uint32_t>(c.height));
  w.f64(c.near), w.f64(c.far);
  w.u8(spec.has_size), w.u8(spec.has_clip);
  w.u8(c.pinhole.has_value());
  if (const auto& k = c.pinhole) {
    w.f64(k->fx), w.f64(k->fy), w.f64(k->cx), w.f64(k->cy);
    w.u8(static_cast<std::uint8_t>(k->pixel_centers));
  }
  w.u8(c.distortion.has_value());
  if (const auto& d = c.distortion) {
    w.u8(static_cast<std::uint8_t>(d->model));
    for (const double v : {d->k1, d->k2, d->k3, d->k4, d->k5, d->k6, d->p1, d->p2}) w.f64(v);
  }
  w.u8(c.orthographic.has_value());
  if (const auto& o = c.orthographic) w.f64(o->pixel_size);
}

CameraSpec read_camera(Reader& r) {
  CameraSpec spec;
  Camera& c = spec.camera;
  c.eye = r.vec(), c.target = r.vec(), c.up = r.vec();
  c.fov_y_deg = r.f64();
  c.width = static_cast<int>(r.u32()), c.height = static_cast<int>(r.u32());
  c.near = r.f64(), c.far = r.f64();
  spec.has_size = r.u8() != 0, spec.has_clip = r.u8() != 0;
  if (r.u8() != 0) {
    Pinhole k;
    k.fx = r.f64(), k.fy = r.f64(), k.cx = r.f64(), k.cy = r.f64();
    k.pixel_centers = r.u8() != 0 ? PixelCenters::Half : PixelCenters::Integer;
    c.pinhole = k;
  }
  if (r.u8() != 0) {
    Distortion d;
    d.model = r.u8() != 0 ? Distortion::Model::Fisheye : Distortion::Model::OpenCv;
    for (double* v : {&d.k1, &d.k2, &d.k3, &d.k4, &d.k5, &d.k6, &d.p1, &d.p2}) *v = r.f64();
    c.distortion = d;
  }
  if (r.u8() != 0) c.orthographic = Orthographic{r.f64()};
  return spec;
}

void write_report(Writer& w, const MeshReport& m) {
  w.str(m.format);
  for (const std::size_t v : {m.vertices, m.polygons, m.triangles, m.max_polygon_degree, m.degenerate_triangles,
                              m.duplicate_triangles, m.boundary_edges, m.nonmanifold_edges, m.inconsistent_edges,
                              m.unreferenced_vertices})
    w.u64(v);
  w.u8(m.closed), w.u8(m.consistently_oriented);
  w.f64(m.signed_volume);
  w.u8(static_cast<std::uint8_t>(m.self_intersection));
}

MeshReport read_report(Reader& r) {
  MeshReport m;
  m.format = r.str();
  for (std::size_t* v : {&m.vertices, &m.polygons, &m.triangles, &m.max_polygon_degree, &m.degenerate_triangles,
                         &m.duplicate_triangles, &m.boundary_edges, &m.nonmanifold_edges, &m.inconsistent_edges,
                         &m.unreferenced_vertices})
    *v = static_cast<std::size_t>(r.u64());
  m.closed = r.u8() != 0, m.consistently_oriented = r.u8() != 0;
  m.signed_volume = r.f64();
  const std::uint8_t embedding = r.u8();
  if (embedding > static_cast<std::uint8_t>(SelfIntersection::Undecided)) r.fail("a mesh report's self-intersection value out of range");
  m.self_intersection = static_cast<SelfIntersection>(embedding);
  return m;
}

}  // namespace

std::vector<std::uint8_t> scene_to_bytes(const Scene& scene) {
  Writer w;
  w.raw(kMagic, sizeof kMagic);
  w.u32(kVersion);
  w.str(scene.source.string());
  w.u64(scene.vertices.size());
  for (const glm::dvec3& v : scene.vertices) w.vec(v);
  w.u64(scene.triangles.size());
  for (const Triangle& t : scene.triangles) w.u32(t[0]), w.u32(t[1]), w.u32(t[2]);
  w.u64(scene.triangle_mesh.size());
  for (const std::uint32_t m : scene.triangle_mesh) w.u32(m);
  w.u64(scene.triangle_face.size());
  for (const std::uint32_t f : scene.triangle_face) w.u32(f);
  w.u64(scene.meshes.size());
  for (const SceneMesh& m : scene.meshes) {
    w.str(m.name);
    w.str(m.file.string());
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) w.f64(m.transform[c][r]);
    w.f32(m.color.x), w.f32(m.color.y), w.f32(m.color.z), w.f32(m.opacity);
    w.u32(m.first_vertex), w.u32(m.vertex_count), w.u32(m.first_triangle), w.u32(m.triangle_count);
    w.i32(m.gltf_node), w.i32(m.gltf_mesh), w.i32(m.gltf_primitive);
    write_bounds(w, m.bounds);
    write_report(w, m.report);
  }
  w.u64(scene.cameras.size());
  for (const NamedCamera& c : scene.cameras) {
    w.str(c.name);
    write_camera(w, c.spec);
  }
  write_bounds(w, scene.bounds);
  w.u64(scene.notes.size());
  for (const std::string& note : scene.notes) w.str(note);
  ContentHasher hasher;
  hasher.add_bytes(w.bytes.data(), w.bytes.size());
  w.u64(hasher.digest());
  return std::move(w.bytes);
}

Scene scene_from_bytes(std::span<const std::uint8_t> bytes, const std::string& subject) {
  // Magic, version and checksum first: nothing else is read from bytes that are not a scene.
  if (bytes.size() < sizeof kMagic + 4 + 8 || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw Error(ErrorKind::FileFormat, subject, "not a Sightline scene (the magic bytes are missing)");
  Reader r(bytes, subject);
  r.take(sizeof kMagic);
  if (const std::uint32_t version = r.u32(); version != kVersion)
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("unsupported format version {} (this Sightline reads {})", version, kVersion));
  ContentHasher hasher;
  hasher.add_bytes(bytes.data(), bytes.size() - 8);
  Reader trailer(bytes.subspan(bytes.size() - 8), subject);
  if (trailer.u64() != hasher.digest())
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("corrupted or truncated: the checksum over its {} bytes does not match", bytes.size()));
  Reader body(bytes.first(bytes.size() - 8), subject);
  body.take(sizeof kMagic + 4);

  Scene scene;
  scene.source = body.str();
  scene.vertices.resize(body.count(24, "vertices"));
  for (glm::dvec3& v : scene.vertices) v = body.vec();
  scene.triangles.resize(body.count(12, "triangles"));
  for (Triangle& t : scene.triangles) t = {body.u32(), body.u32(), body.u32()};
  scene.triangle_mesh.resize(body.count(4, "triangle meshes"));
  for (std::uint32_t& m : scene.triangle_mesh) m = body.u32();
  scene.triangle_face.resize(body.count(4, "triangle faces"));
  for (std::uint32_t& f : scene.triangle_face) f = body.u32();
  scene.meshes.resize(body.count(76, "meshes"));
  for (SceneMesh& m : scene.meshes) {
    m.name = body.str();
    m.file = body.str();
    for (int c = 0; c < 4; ++c)
      for (int row = 0; row < 4; ++row) m.transform[c][row] = body.f64();
    m.color.x = body.f32(), m.color.y = body.f32(), m.color.z = body.f32(), m.opacity = body.f32();
    m.first_vertex = body.u32(), m.vertex_count = body.u32(), m.first_triangle = body.u32(), m.triangle_count = body.u32();
    m.gltf_node = body.i32(), m.gltf_mesh = body.i32(), m.gltf_primitive = body.i32();
    m.bounds = read_bounds(body);
    m.report = read_report(body);
  }
  scene.cameras.resize(body.count(16, "cameras"));
  for (NamedCamera& c : scene.cameras) {
    c.name = body.str();
    c.spec = read_camera(body);
  }
  scene.bounds = read_bounds(body);
  scene.notes.resize(body.count(8, "notes"));
  for (std::string& note : scene.notes) note = body.str();
  if (body.left() != 0)
    throw Error(ErrorKind::FileFormat, subject, fmt::format("corrupted: {} bytes after the last field", body.left()));

  // The structure, as every layer relies on it.
  try {
    validate_scene(scene);
    for (const NamedCamera& c : scene.cameras) {
      const Camera& cam = c.spec.camera;
      if (!std::isfinite(cam.eye.x + cam.eye.y + cam.eye.z + cam.target.x + cam.target.y + cam.target.z + cam.up.x +
                         cam.up.y + cam.up.z + cam.fov_y_deg + cam.near + cam.far) ||
          (cam.pinhole && !std::isfinite(cam.pinhole->fx + cam.pinhole->fy + cam.pinhole->cx + cam.pinhole->cy)) ||
          (cam.orthographic && !std::isfinite(cam.orthographic->pixel_size)))
        throw Error(ErrorKind::FileFormat, c.name, "camera with a non-finite value");
    }
  } catch (const Error& e) {
    // The bytes' content is at fault, whatever kind validate_scene gives an in-memory scene.
    if (e.kind() == ErrorKind::Internal) throw;
    throw Error(ErrorKind::FileFormat, subject, "corrupted: " + std::string(e.what()));
  }
  return scene;
}

}  // namespace sightline
