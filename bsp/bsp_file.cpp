// Reading and writing .bsp files: explicit little-endian encoding field by field (no struct
// dumps), streamed in blocks through the checksum, validated before anything is trusted.
#include "bsp/bsp_file.hpp"

#include <array>
#include <bit>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <vector>

#include "core/invariant.hpp"
#include "core/output_file.hpp"
#include "mesh/scene_hash.hpp"

namespace sightline::bsp {
namespace {

constexpr std::array<unsigned char, 8> kMagic{'S', 'L', 'B', 'S', 'P', '\r', '\n', 0x1a};
constexpr std::size_t kHeaderBytes = 184;
constexpr std::size_t kNodeBytes = 40, kFragmentBytes = 12, kCornerBytes = 32, kStepBytes = 8, kChordBytes = 52;
constexpr std::size_t kTrailerBytes = 8;
constexpr std::uint32_t kFrontBit = 0x80000000u;

// ---- Little-endian encoding ----

struct Encoder {
  std::vector<unsigned char> bytes;
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<unsigned char>(v >> (8 * i)));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) bytes.push_back(static_cast<unsigned char>(v >> (8 * i)));
  }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void vec(const glm::dvec3& v) {
    f64(v.x);
    f64(v.y);
    f64(v.z);
  }
};

struct Decoder {
  const unsigned char* p;
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | p[i];
    p += 4;
    return v;
  }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
    p += 8;
    return v;
  }
  float f32() { return std::bit_cast<float>(u32()); }
  double f64() { return std::bit_cast<double>(u64()); }
  glm::dvec3 vec() {
    const double x = f64(), y = f64();
    return {x, y, f64()};
  }
};

void encode_header(Encoder& e, const Tree& tree, std::uint64_t scene_triangles, std::uint64_t scene_vertices) {
  e.bytes.insert(e.bytes.end(), kMagic.begin(), kMagic.end());
  e.u32(kBspFormatVersion);
  e.u32(static_cast<std::uint32_t>(kHeaderBytes));
  e.u64(tree.scene_hash);
  e.u64(scene_triangles);
  e.u64(scene_vertices);
  for (const std::size_t n : {tree.nodes.size(), tree.fragments.size(), tree.corners.size(), tree.lineage.size(), tree.chords.size()})
    e.u64(n);
  const BspBuildOptions& p = tree.parameters;
  e.u32(p.candidates);
  e.u32(tree.stats.threads);
  e.u64(p.seed);
  e.f64(p.max_fragment_ratio);
  const BspBuildStats& s = tree.stats;
  for (const std::uint64_t v : {s.input_triangles, s.degenerate_triangles, s.splits, s.max_depth}) e.u64(v);
  e.f64(s.mean_depth);
  for (const std::uint64_t v : {s.predicates.calls, s.predicates.exact, s.constructions.calls, s.constructions.exact}) e.u64(v);
  e.f64(s.build_ms);
  SL_CHECK(e.bytes.size() == kHeaderBytes);
}

// ---- Writing ----

class BlockWriter {
 public:
  explicit BlockWriter(std::ostream& out) : out_(out) {}
  // Appends the encoder's bytes to the file and the checksum once they fill a block.
  void flush(Encoder& e, bool force = false) {
    if (!force && e.bytes.size() < (1u << 20)) return;
    hasher_.add_bytes(e.bytes.data(), e.bytes.size());
    out_.write(reinterpret_cast<const char*>(e.bytes.data()), static_cast<std::streamsize>(e.bytes.size()));
    e.bytes.clear();
  }
  std::uint64_t digest() const { return hasher_.digest(); }

 private:
  std::ostream& out_;
  ContentHasher hasher_;
};

void write_body(const Tree& tree, BlockWriter& w, Encoder& e) {
  for (const Node& n : tree.nodes) {
    e.u32(n.splitter);
    e.u32(n.child[0]);
    e.u32(n.child[1]);
    e.u32(n.fragment_count);
    for (const float v : n.lo) e.f32(v);
    for (const float v : n.hi) e.f32(v);
    w.flush(e);
  }
  for (const Fragment& f : tree.fragments) {
    e.u32(f.triangle);
    e.u32(f.corner_count);
    e.u32(f.lineage);
    w.flush(e);
  }
  for (const FragmentCorner& c : tree.corners) {
    e.vec(c.point);
    e.f32(c.radius);
    e.u32(c.edge.bits);
    w.flush(e);
  }
  for (const LineageStep& s : tree.lineage) {
    e.u32(s.parent);
    e.u32(s.chord | (s.front ? kFrontBit : 0u));
    w.flush(e);
  }
  for (const Chord& c : tree.chords) {
    e.u32(c.splitter);
    e.vec(c.point);
    e.vec(c.direction);
    w.flush(e);
  }
}

// ---- Reading ----

class BlockReader {
 public:
  BlockReader(std::istream& in, const std::string& subject) : in_(in), subject_(subject) {}
  // The next `size` bytes (valid until the next call), added to the checksum.
  const unsigned char* take(std::size_t size) {
    buffer_.resize(size);
    in_.read(reinterpret_cast<char*>(buffer_.data()), static_cast<std::streamsize>(size));
    if (in_.gcount() != static_cast<std::streamsize>(size))
      throw Error(ErrorKind::FileFormat, subject_, "truncated: the file ended early while reading");
    hasher_.add_bytes(buffer_.data(), size);
    return buffer_.data();
  }
  std::uint64_t digest() const { return hasher_.digest(); }

 private:
  std::istream& in_;
  const std::string& subject_;
  std::vector<unsigned char> buffer_;
  ContentHasher hasher_;
};

// Reads `count` records of `record` bytes in blocks, calling decode(Decoder&, index) for each.
template <class Decode>
void read_records(BlockReader& reader, std::uint64_t count, std::size_t record, Decode&& decode) {
  constexpr std::uint64_t kBlockRecords = 1 << 15;
  for (std::uint64_t first = 0; first < count; first += kBlockRecords) {
    const std::uint64_t n = std::min(kBlockRecords, count - first);
    Decoder d{reader.take(static_cast<std::size_t>(n) * record)};
    for (std::uint64_t i = 0; i < n; ++i) decode(d, static_cast<std::size_t>(first + i));
  }
}

BspFileHeader decode_header(const unsigned char* bytes, const std::string& subject) {
  if (std::memcmp(bytes, kMagic.data(), kMagic.size()) != 0)
    throw Error(ErrorKind::FileFormat, subject, "not a Sightline BSP file (the magic bytes are missing)");
  Decoder d{bytes + kMagic.size()};
  BspFileHeader h;
  h.version = d.u32();
  if (h.version != kBspFormatVersion)
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("unsupported format version {} (this sightline reads version {}); rebuild it with "
                            "'sightline bsp build'",
                            h.version, kBspFormatVersion));
  if (d.u32() != kHeaderBytes) throw Error(ErrorKind::FileFormat, subject, "corrupted: wrong header size");
  h.scene_hash = d.u64();
  h.scene_triangles = d.u64();
  h.scene_vertices = d.u64();
  h.nodes = d.u64();
  h.fragments = d.u64();
  h.corners = d.u64();
  h.lineage = d.u64();
  h.chords = d.u64();
  h.parameters.candidates = d.u32();
  h.stats.threads = d.u32();
  h.parameters.seed = d.u64();
  h.parameters.max_fragment_ratio = d.f64();
  BspBuildStats& s = h.stats;
  s.input_triangles = d.u64();
  s.degenerate_triangles = d.u64();
  s.splits = d.u64();
  s.max_depth = d.u64();
  s.mean_depth = d.f64();
  s.predicates.calls = d.u64();
  s.predicates.exact = d.u64();
  s.constructions.calls = d.u64();
  s.constructions.exact = d.u64();
  s.build_ms = d.f64();
  s.nodes = h.nodes;
  s.fragments = h.fragments;
  return h;
}

// The size the header's counts imply; every count must fit a u32 index first.
std::uint64_t expected_bytes(const BspFileHeader& h, const std::string& subject) {
  for (const std::uint64_t n : {h.nodes, h.fragments, h.corners, h.lineage, h.chords, h.scene_triangles})
    if (n >= kNone) throw Error(ErrorKind::FileFormat, subject, "corrupted: a count in the header is out of range");
  return kHeaderBytes + h.nodes * kNodeBytes + h.fragments * kFragmentBytes + h.corners * kCornerBytes +
         h.lineage * kStepBytes + h.chords * kChordBytes + kTrailerBytes;
}

[[noreturn]] void corrupted(const std::string& subject, const std::string& what) {
  throw Error(ErrorKind::FileFormat, subject, "corrupted: " + what);
}

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Every index in range, every count consistent, children numbered after their parent and each
// referenced once (so the nodes form one tree), every value the renderer divides by sane.
void validate_tree(const Tree& tree, std::uint64_t triangles, const std::string& subject) {
  std::uint64_t fragments = 0;
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const Node& n = tree.nodes[i];
    if (n.splitter >= triangles) corrupted(subject, fmt::format("node {} names triangle {}", i, n.splitter));
    for (const std::uint32_t c : n.child)
      if (c != kNone && (c <= i || c >= tree.nodes.size()))
        corrupted(subject, fmt::format("node {} has child {} (children come after their parent)", i, c));
    if (n.fragment_count == 0) corrupted(subject, fmt::format("node {} has no fragment", i));
    for (int a = 0; a < 3; ++a)
      if (std::isnan(n.lo[a]) || std::isnan(n.hi[a])) corrupted(subject, fmt::format("node {} has NaN bounds", i));
    fragments += n.fragment_count;
  }
  // Preorder, which the traversal and the exact coverage rely on: a node's back subtree starts
  // right after it, its front subtree right after that, and the root's subtree is every node.
  std::vector<std::uint32_t> subtree_end(tree.nodes.size());
  for (std::size_t i = tree.nodes.size(); i-- > 0;) {
    const auto [back, front] = tree.nodes[i].child;
    const std::size_t after_back = back == kNone ? i + 1 : subtree_end[back];
    if ((back != kNone && back != i + 1) || (front != kNone && front != after_back))
      corrupted(subject, fmt::format("node {} has children {} and {} out of preorder", i, back, front));
    subtree_end[i] = static_cast<std::uint32_t>(front == kNone ? after_back : subtree_end[front]);
  }
  if (!tree.nodes.empty() && subtree_end[0] != tree.nodes.size())
    corrupted(subject, fmt::format("node {} is not in the tree", subtree_end[0]));
  if (fragments != tree.fragments.size()) corrupted(subject, "the nodes' fragment counts do not add up");
  std::uint64_t corners = 0;
  for (std::size_t i = 0; i < tree.fragments.size(); ++i) {
    const Fragment& f = tree.fragments[i];
    if (f.triangle >= triangles) corrupted(subject, fmt::format("fragment {} names triangle {}", i, f.triangle));
    if (f.corner_count < 3) corrupted(subject, fmt::format("fragment {} has {} corners", i, f.corner_count));
    if (f.lineage != kNone && f.lineage >= tree.lineage.size()) corrupted(subject, fmt::format("fragment {} lineage", i));
    for (std::uint32_t k = f.first_corner; k < f.first_corner + f.corner_count && k < tree.corners.size(); ++k) {
      const FragmentCorner& c = tree.corners[k];
      const bool bad_ref = c.edge.kind() > PlaneKind::SplitterBack || c.edge.triangle() >= triangles ||
                           (c.edge.is_edge() && c.edge.triangle() != f.triangle);
      if (bad_ref || !finite(c.point) || !(c.radius >= 0.0f)) corrupted(subject, fmt::format("corner {} of fragment {}", k, i));
    }
    corners += f.corner_count;
  }
  if (corners != tree.corners.size()) corrupted(subject, "the fragments' corner counts do not add up");
  for (std::size_t i = 0; i < tree.lineage.size(); ++i) {
    const LineageStep& s = tree.lineage[i];
    if ((s.parent != kNone && s.parent >= i) || s.chord >= tree.chords.size())
      corrupted(subject, fmt::format("lineage step {}", i));
  }
  for (std::size_t i = 0; i < tree.chords.size(); ++i) {
    const Chord& c = tree.chords[i];
    // A chord is where two planes meet: its direction is never zero.
    const bool direction_ok = finite(c.direction) && (c.direction.x != 0.0 || c.direction.y != 0.0 || c.direction.z != 0.0);
    if (c.splitter >= triangles || !finite(c.point) || !direction_ok) corrupted(subject, fmt::format("chord {}", i));
  }
}

}  // namespace

Tree read_bsp(std::istream& in, std::uint64_t file_bytes, const std::string& subject, const Scene* scene,
              BspFileHeader* header_out) {
  // Header: magic and version first, then the counts against the file length.
  if (file_bytes < kMagic.size() + 4)
    throw Error(ErrorKind::FileFormat, subject, fmt::format("truncated: {} bytes, shorter than any BSP file header", file_bytes));
  BlockReader reader(in, subject);
  std::array<unsigned char, kHeaderBytes> header_bytes{};
  const std::size_t available = static_cast<std::size_t>(std::min<std::uint64_t>(file_bytes, kHeaderBytes));
  std::memcpy(header_bytes.data(), reader.take(available), available);
  if (std::memcmp(header_bytes.data(), kMagic.data(), kMagic.size()) != 0) decode_header(header_bytes.data(), subject);
  Decoder version{header_bytes.data() + kMagic.size()};
  if (version.u32() != kBspFormatVersion) decode_header(header_bytes.data(), subject);  // throws the version error
  if (available < kHeaderBytes)
    throw Error(ErrorKind::FileFormat, subject, fmt::format("truncated: {} bytes, shorter than the {}-byte header", file_bytes, kHeaderBytes));
  BspFileHeader h = decode_header(header_bytes.data(), subject);
  h.file_bytes = file_bytes;
  const std::uint64_t expected = expected_bytes(h, subject);
  if (file_bytes < expected)
    throw Error(ErrorKind::FileFormat, subject, fmt::format("truncated: the header promises {} bytes, the file has {}", expected, file_bytes));
  if (file_bytes > expected) corrupted(subject, fmt::format("{} bytes after the end the header promises", file_bytes - expected));

  // Body, then the checksum over everything before it.
  Tree tree;
  tree.nodes.resize(h.nodes);
  read_records(reader, h.nodes, kNodeBytes, [&](Decoder& d, std::size_t i) {
    Node& n = tree.nodes[i];
    n.splitter = d.u32();
    n.child[0] = d.u32();
    n.child[1] = d.u32();
    n.fragment_count = d.u32();
    for (float& v : n.lo) v = d.f32();
    for (float& v : n.hi) v = d.f32();
  });
  tree.fragments.resize(h.fragments);
  read_records(reader, h.fragments, kFragmentBytes, [&](Decoder& d, std::size_t i) {
    Fragment& f = tree.fragments[i];
    f.triangle = d.u32();
    f.corner_count = d.u32();
    f.lineage = d.u32();
  });
  tree.corners.resize(h.corners);
  read_records(reader, h.corners, kCornerBytes, [&](Decoder& d, std::size_t i) {
    FragmentCorner& c = tree.corners[i];
    c.point = d.vec();
    c.radius = d.f32();
    c.edge.bits = d.u32();
  });
  tree.lineage.resize(h.lineage);
  read_records(reader, h.lineage, kStepBytes, [&](Decoder& d, std::size_t i) {
    LineageStep& s = tree.lineage[i];
    s.parent = d.u32();
    const std::uint32_t chord = d.u32();
    s.chord = chord & ~kFrontBit;
    s.front = (chord & kFrontBit) != 0;
  });
  tree.chords.resize(h.chords);
  read_records(reader, h.chords, kChordBytes, [&](Decoder& d, std::size_t i) {
    Chord& c = tree.chords[i];
    c.splitter = d.u32();
    c.point = d.vec();
    c.direction = d.vec();
  });
  const std::uint64_t computed = reader.digest();
  Decoder trailer{reader.take(kTrailerBytes)};
  const std::uint64_t stored = trailer.u64();
  if (stored != computed) corrupted(subject, fmt::format("checksum mismatch (stored {:016x}, computed {:016x})", stored, computed));

  // Which scene it belongs to, then the structure.
  if (scene) {
    const std::uint64_t hash = scene_content_hash(*scene);
    if (h.scene_hash != hash || h.scene_triangles != scene->triangles.size() || h.scene_vertices != scene->vertices.size())
      throw Error(ErrorKind::FileStale, subject,
                  fmt::format("stale: built from a different scene (scene hash {:016x}, {} triangles; this scene "
                              "has {:016x}, {} triangles); rebuild it with 'sightline bsp build'",
                              h.scene_hash, h.scene_triangles, hash, scene->triangles.size()));
  }
  std::uint32_t first = 0;
  for (Node& n : tree.nodes) {
    n.first_fragment = first;
    first += n.fragment_count;  // u32 wrap is caught below: the sum must equal the count
  }
  first = 0;
  for (Fragment& f : tree.fragments) {
    f.first_corner = first;
    first += f.corner_count;
  }
  validate_tree(tree, h.scene_triangles, subject);
  tree.scene_hash = h.scene_hash;
  tree.parameters = h.parameters;
  tree.stats = h.stats;
  if (scene) attach_scene_planes(tree, *scene);
  if (header_out) *header_out = h;
  return tree;
}

void write_bsp(const Tree& tree, std::uint64_t scene_triangles, std::uint64_t scene_vertices, std::ostream& out) {
  BlockWriter writer(out);
  Encoder e;
  encode_header(e, tree, scene_triangles, scene_vertices);
  write_body(tree, writer, e);
  writer.flush(e, true);
  e.u64(writer.digest());
  out.write(reinterpret_cast<const char*>(e.bytes.data()), static_cast<std::streamsize>(e.bytes.size()));
}

std::uint64_t encoded_bytes(const Tree& tree) {
  return kHeaderBytes + kNodeBytes * tree.nodes.size() + kFragmentBytes * tree.fragments.size() +
         kCornerBytes * tree.corners.size() + kStepBytes * tree.lineage.size() + kChordBytes * tree.chords.size() +
         kTrailerBytes;
}

void write_bsp_file(const Tree& tree, const Scene& scene, const std::filesystem::path& path) {
  write_bsp_file(tree, scene.triangles.size(), scene.vertices.size(), path);
}

void write_bsp_file(const Tree& tree, std::uint64_t scene_triangles, std::uint64_t scene_vertices,
                    const std::filesystem::path& path) {
  write_file_atomically(path, [&](std::ostream& out) { write_bsp(tree, scene_triangles, scene_vertices, out); });
}

namespace {

Tree read_file(const std::filesystem::path& path, const Scene* scene, BspFileHeader* header_out) {
  const std::string subject = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(ErrorKind::FileIo, subject, "is a directory, not a BSP file");
  const std::uint64_t file_bytes = std::filesystem::file_size(path, ec);
  if (ec) throw Error(ErrorKind::FileIo, subject, "cannot read: " + ec.message());
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorKind::FileIo, subject, "cannot open for reading");
  return read_bsp(in, file_bytes, subject, scene, header_out);
}

}  // namespace

Tree read_bsp_file(const std::filesystem::path& path, const Scene* scene) { return read_file(path, scene, nullptr); }

BspFileHeader read_bsp_header(const std::filesystem::path& path) {
  BspFileHeader header;
  read_file(path, nullptr, &header);
  return header;
}

}  // namespace sightline::bsp
