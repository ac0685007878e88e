#include "survey/survey_files.hpp"

#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <iterator>

#include <sightline/error.hpp>

#include "mesh/scene_hash.hpp"
#include "survey/id_codec.hpp"

namespace sightline::survey {
namespace {

constexpr char kFacesMagic[8] = {'S', 'L', 'F', 'A', 'C', 'E', 'S', '\0'};
constexpr char kPvsMagic[8] = {'S', 'L', 'P', 'V', 'S', '\0', '\0', '\0'};
constexpr std::uint32_t kVersion = 1;

struct Writer {
  std::vector<std::uint8_t> bytes;
  void raw(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::uint8_t*>(p);
    bytes.insert(bytes.end(), b, b + n);
  }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) bytes.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void f64(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, 8);
    u64(bits);
  }
  void seal() {  // the checksum of everything so far
    ContentHasher h;
    h.add_bytes(bytes.data(), bytes.size());
    u64(h.digest());
  }
};

struct Reader {
  std::span<const std::uint8_t> bytes;
  const std::string& subject;
  std::size_t at = 0;
  void need(std::size_t n) const {
    if (bytes.size() - at < n) throw Error(ErrorKind::FileFormat, subject, fmt::format("truncated: {} bytes needed at offset {}", n, at));
  }
  std::uint32_t u32() {
    need(4);
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | bytes[at + static_cast<std::size_t>(i)];
    at += 4;
    return v;
  }
  std::uint64_t u64() {
    need(8);
    std::uint64_t v = 0;
    for (int i = 7; i >= 0; --i) v = (v << 8) | bytes[at + static_cast<std::size_t>(i)];
    at += 8;
    return v;
  }
  double f64() {
    const std::uint64_t bits = u64();
    double v = 0;
    std::memcpy(&v, &bits, 8);
    return v;
  }
};

// Magic, version and checksum first: nothing else is read from bytes that are not such a file.
Reader open_checked(std::span<const std::uint8_t> bytes, const std::string& subject, const char (&magic)[8],
                    const char* kind) {
  if (bytes.size() < 8 || std::memcmp(bytes.data(), magic, 8) != 0)
    throw Error(ErrorKind::FileFormat, subject, fmt::format("not a Sightline {} file", kind));
  if (bytes.size() < 20) throw Error(ErrorKind::FileFormat, subject, "truncated: shorter than the header");
  Reader version{bytes, subject, 8};
  if (const std::uint32_t v = version.u32(); v != kVersion)
    throw Error(ErrorKind::FileFormat, subject, fmt::format("unsupported format version {} (this build reads {})", v, kVersion));
  ContentHasher h;
  h.add_bytes(bytes.data(), bytes.size() - 8);
  Reader trailer{bytes, subject, bytes.size() - 8};
  if (trailer.u64() != h.digest())
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("corrupted or truncated: the checksum over its {} bytes does not match", bytes.size()));
  return Reader{bytes.first(bytes.size() - 8), subject, 12};
}

}  // namespace

std::vector<std::uint8_t> faces_to_bytes(const FacesFile& f) {
  Writer w;
  w.raw(kFacesMagic, 8);
  w.u32(kVersion);
  w.u32(static_cast<std::uint32_t>(f.method.size()));
  w.raw(f.method.data(), f.method.size());
  w.u64(f.counts.size());
  w.u64(f.views);
  w.u64(f.scene_hash);
  w.bytes.reserve(w.bytes.size() + 4 * f.counts.size() + 8);
  for (const std::uint32_t c : f.counts) w.u32(c);
  w.seal();
  return std::move(w.bytes);
}

FacesFile faces_from_bytes(std::span<const std::uint8_t> bytes, const std::string& subject) {
  Reader r = open_checked(bytes, subject, kFacesMagic, "faces");
  FacesFile f;
  const std::uint32_t name_length = r.u32();
  if (name_length > 64) throw Error(ErrorKind::FileFormat, subject, fmt::format("corrupted: a method name of {} bytes", name_length));
  r.need(name_length);
  f.method.assign(reinterpret_cast<const char*>(bytes.data() + r.at), name_length);
  r.at += name_length;
  const std::uint64_t triangles = r.u64();
  f.views = r.u64();
  f.scene_hash = r.u64();
  if (triangles != (r.bytes.size() - r.at) / 4 || (r.bytes.size() - r.at) % 4 != 0)
    throw Error(ErrorKind::FileFormat, subject,
                fmt::format("corrupted: {} triangles do not fit the {} bytes of counts", triangles, r.bytes.size() - r.at));
  f.counts.resize(triangles);
  for (std::uint32_t& c : f.counts) {
    c = r.u32();
    if (c > f.views) throw Error(ErrorKind::FileFormat, subject, fmt::format("corrupted: a triangle seen by {} of {} views", c, f.views));
  }
  return f;
}

std::vector<std::uint8_t> pvs_to_bytes(const PvsFile& p) {
  Writer w;
  w.raw(kPvsMagic, 8);
  w.u32(kVersion);
  for (const std::uint32_t n : p.cells) w.u32(n);
  w.u32(p.samples_per_cell);
  for (const double v : {p.region.min.x, p.region.min.y, p.region.min.z, p.region.max.x, p.region.max.y, p.region.max.z})
    w.f64(v);
  w.u64(p.triangles);
  w.u64(p.seed);
  w.u64(p.scene_hash);
  // Entries first into their own buffer, so the offsets can go before them.
  std::vector<std::uint8_t> entries;
  std::vector<std::uint64_t> offsets{0};
  for (const std::vector<std::uint32_t>& set : p.sets) {
    for (int i = 0; i < 4; ++i) entries.push_back(static_cast<std::uint8_t>(set.size() >> (8 * i)));
    append_encoded_ids(set, entries);
    offsets.push_back(entries.size());
  }
  for (const std::uint64_t o : offsets) w.u64(o);
  w.raw(entries.data(), entries.size());
  w.seal();
  return std::move(w.bytes);
}

PvsFile pvs_from_bytes(std::span<const std::uint8_t> bytes, const std::string& subject) {
  Reader r = open_checked(bytes, subject, kPvsMagic, "pvs");
  PvsFile p;
  for (std::uint32_t& n : p.cells) n = r.u32();
  p.samples_per_cell = r.u32();
  p.region.min = {r.f64(), r.f64(), r.f64()};
  p.region.max = {r.f64(), r.f64(), r.f64()};
  p.triangles = r.u64();
  p.seed = r.u64();
  p.scene_hash = r.u64();
  const std::uint64_t cells = std::uint64_t{p.cells[0]} * p.cells[1] * p.cells[2];
  if (cells == 0 || cells > (r.bytes.size() - r.at) / 8)
    throw Error(ErrorKind::FileFormat, subject, fmt::format("corrupted: {} cells", cells));
  std::vector<std::uint64_t> offsets(cells + 1);
  for (std::uint64_t& o : offsets) o = r.u64();
  const std::span<const std::uint8_t> entries = r.bytes.subspan(r.at);
  if (offsets.front() != 0 || offsets.back() != entries.size())
    throw Error(ErrorKind::FileFormat, subject, "corrupted: the cell offsets do not cover the entries");
  p.sets.resize(cells);
  for (std::uint64_t c = 0; c < cells; ++c) {
    if (offsets[c + 1] < offsets[c] + 4) throw Error(ErrorKind::FileFormat, subject, fmt::format("corrupted: cell {} has no count", c));
    Reader entry{entries.subspan(offsets[c], offsets[c + 1] - offsets[c]), subject};
    const std::uint32_t count = entry.u32();
    p.sets[c] = decode_ids(entry.bytes.subspan(4), subject);
    if (p.sets[c].size() != count || (!p.sets[c].empty() && p.sets[c].back() >= p.triangles))
      throw Error(ErrorKind::FileFormat, subject,
                  fmt::format("corrupted: cell {} lists {} ids for a count of {}", c, p.sets[c].size(), count));
  }
  return p;
}

std::vector<std::uint8_t> read_file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorKind::FileIo, path.string(), "cannot open the file");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw Error(ErrorKind::FileIo, path.string(), "cannot read the file");
  return bytes;
}

FacesFile read_faces_file(const std::filesystem::path& path) { return faces_from_bytes(read_file_bytes(path), path.string()); }
PvsFile read_pvs_file(const std::filesystem::path& path) { return pvs_from_bytes(read_file_bytes(path), path.string()); }


}  // namespace sightline::survey
