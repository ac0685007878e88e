// The one file that includes OpenMesh: an importer that records OpenMesh's reader calls verbatim.
#include "mesh/openmesh_importer_p.hpp"

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <cctype>
#include <mutex>
#include <sstream>
#include <streambuf>

#include <sightline/error.hpp>

namespace sightline {
namespace {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

// Records vertices and faces in call order. Everything a half-edge mesh would do (edges,
// normals, colours, texture coordinates, status) is ignored: we only need positions and faces.
class RecordingImporter final : public OpenMesh::IO::BaseImporter {
 public:
  explicit RecordingImporter(MeshData& mesh) : mesh_(mesh) { mesh_.face_starts.assign(1, 0); }

  VertexHandle add_vertex(const OpenMesh::Vec3f& p) override { return push_vertex({p[0], p[1], p[2]}); }
  VertexHandle add_vertex(const OpenMesh::Vec3d& p) override { return push_vertex({p[0], p[1], p[2]}); }
  VertexHandle add_vertex() override { return push_vertex({0.0, 0.0, 0.0}); }
  void set_point(VertexHandle vh, const OpenMesh::Vec3f& p) override {
    // Readers only set points of vertices they just added; anything else is ignored, not trusted.
    if (vh.is_valid() && static_cast<std::size_t>(vh.idx()) < mesh_.positions.size())
      mesh_.positions[static_cast<std::size_t>(vh.idx())] = {p[0], p[1], p[2]};
  }

  FaceHandle add_face(const VHandles& indices) override {
    for (const VertexHandle& vh : indices)
      // A negative handle becomes an index no mesh has, so the range check downstream reports it.
      mesh_.face_indices.push_back(vh.idx() < 0 ? 0xFFFFFFFFu : static_cast<std::uint32_t>(vh.idx()));
    mesh_.face_starts.push_back(static_cast<std::uint32_t>(mesh_.face_indices.size()));
    return FaceHandle(static_cast<int>(mesh_.face_count() - 1));
  }

  void reserve(unsigned int vertices, unsigned int /*edges*/, unsigned int faces) override {
    // Counts were checked against the file size before OpenMesh ran, so this cannot explode.
    mesh_.positions.reserve(vertices);
    mesh_.face_starts.reserve(std::size_t{faces} + 1);
    mesh_.face_indices.reserve(3 * std::size_t{faces});  // exact for triangle meshes
  }

  std::size_t n_vertices() const override { return mesh_.positions.size(); }
  std::size_t n_faces() const override { return mesh_.face_count(); }
  std::size_t n_edges() const override { return 0; }

  // Half-edge construction is only used by OpenMesh's own .om format.
  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }

  // Attributes we do not keep.
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3d&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec4f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec2f&) override {}
  void set_status(VertexHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec2f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec3f&) override {}
  void set_status(HalfedgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3f&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4f&) override {}
  void set_status(EdgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3d&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4f&) override {}
  void set_status(FaceHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}

 private:
  VertexHandle push_vertex(const glm::dvec3& p) {
    mesh_.positions.push_back(p);
    return VertexHandle(static_cast<int>(mesh_.positions.size() - 1));
  }

  MeshData& mesh_;
};

// A read-only, seekable stream buffer over bytes in memory (OpenMesh's PLY reader seeks back
// after the header), so OpenMesh reads exactly the bytes that were pre-scanned.
class MemoryBuffer final : public std::streambuf {
 public:
  explicit MemoryBuffer(std::string_view bytes) {
    char* begin = const_cast<char*>(bytes.data());  // never written: this buffer has no put area
    setg(begin, begin, begin + bytes.size());
  }

 protected:
  pos_type seekoff(off_type offset, std::ios_base::seekdir dir, std::ios_base::openmode which) override {
    if (!(which & std::ios_base::in)) return pos_type(off_type(-1));
    const off_type base = dir == std::ios_base::beg   ? 0
                          : dir == std::ios_base::cur ? gptr() - eback()
                                                      : egptr() - eback();
    const off_type target = base + offset;
    if (target < 0 || target > egptr() - eback()) return pos_type(off_type(-1));
    setg(eback(), eback() + target, egptr());
    return pos_type(target);
  }
  pos_type seekpos(pos_type pos, std::ios_base::openmode which) override {
    return seekoff(off_type(pos), std::ios_base::beg, which);
  }
};

// Routes OpenMesh's error stream into a string for the duration of one read, away from stderr:
// its messages end up in our Error text instead. The stream's buffer is swapped rather than a
// target connected, because OpenMesh's mostream::disconnect leaks the target connect allocated.
class CapturedOpenMeshErrors {
 public:
  CapturedOpenMeshErrors() : previous_(::omerr().rdbuf(&text_)) {}
  ~CapturedOpenMeshErrors() { ::omerr().rdbuf(previous_); }
  CapturedOpenMeshErrors(const CapturedOpenMeshErrors&) = delete;
  CapturedOpenMeshErrors& operator=(const CapturedOpenMeshErrors&) = delete;

  std::string text() const {
    std::string s = text_.str();
    // One line: newlines become "; ", trailing separators go.
    std::string out;
    for (const char c : s) {
      if (c == '\r') continue;
      out += c == '\n' ? std::string("; ") : std::string(1, c);
    }
    while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
    return out;
  }

 private:
  std::stringbuf text_;
  std::streambuf* previous_;
};

std::mutex& openmesh_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

MeshData read_with_openmesh(std::string_view bytes, const std::string& extension, const std::string& subject) {
  const std::lock_guard<std::mutex> lock(openmesh_mutex());
  MeshData mesh;
  RecordingImporter importer(mesh);
  MemoryBuffer buffer(bytes);
  std::istream stream(&buffer);
  CapturedOpenMeshErrors errors;
  // Default options: in particular no Options::Custom, whose PLY path writes custom properties
  // through importer.kernel(), which a recording importer does not have.
  OpenMesh::IO::Options options;
  const bool ok = OpenMesh::IO::IOManager().read(stream, extension, importer, options);
  if (!ok) {
    const std::string messages = errors.text();
    std::string format = extension;
    for (char& c : format) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    throw Error(ErrorKind::FileFormat, subject,
                "OpenMesh's " + format + " reader failed" + (messages.empty() ? std::string() : ": " + messages));
  }
  return mesh;
}

}  // namespace sightline
