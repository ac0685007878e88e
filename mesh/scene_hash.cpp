#include "mesh/scene_hash.hpp"

#include <algorithm>
#include <bit>

namespace sightline {
namespace {

constexpr std::uint64_t kPrime1 = 0x9E3779B185EBCA87ull;
constexpr std::uint64_t kPrime2 = 0xC2B2AE3D27D4EB4Full;
constexpr std::uint64_t kPrime3 = 0x165667B19E3779F9ull;
constexpr std::uint64_t kPrime4 = 0x85EBCA77C2B2AE63ull;

std::uint64_t load_le64(const unsigned char* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];  // little-endian on every host
  return v;
}

std::uint64_t round(std::uint64_t lane, std::uint64_t input) {
  lane += input * kPrime2;
  return std::rotl(lane, 31) * kPrime1;
}

// Final avalanche: every input bit affects every output bit.
std::uint64_t avalanche(std::uint64_t h) {
  h ^= h >> 33;
  h *= kPrime2;
  h ^= h >> 29;
  h *= kPrime3;
  h ^= h >> 32;
  return h;
}

}  // namespace

ContentHasher::ContentHasher() : lanes_{kPrime1 + kPrime2, kPrime2, 0, 0 - kPrime1} {}

void ContentHasher::consume_block(const unsigned char* block) {
  for (int i = 0; i < 4; ++i) lanes_[i] = round(lanes_[i], load_le64(block + 8 * i));
}

void ContentHasher::add_bytes(const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  total_size_ += size;
  // Top up a partial block first, then whole 32-byte blocks straight from the input.
  if (pending_size_ > 0) {
    const std::size_t take = std::min(size, pending_.size() - pending_size_);
    std::memcpy(pending_.data() + pending_size_, bytes, take);
    pending_size_ += take;
    bytes += take;
    size -= take;
    if (pending_size_ < pending_.size()) return;
    consume_block(pending_.data());
    pending_size_ = 0;
  }
  for (; size >= 32; bytes += 32, size -= 32) consume_block(bytes);
  std::memcpy(pending_.data(), bytes, size);
  pending_size_ = size;
}

std::uint64_t ContentHasher::digest() const {
  std::uint64_t h = std::rotl(lanes_[0], 1) + std::rotl(lanes_[1], 7) + std::rotl(lanes_[2], 12) + std::rotl(lanes_[3], 18);
  for (const std::uint64_t lane : lanes_) h = (h ^ round(0, lane)) * kPrime1 + kPrime4;
  h += total_size_;
  // The tail: whole words, then single bytes.
  std::size_t i = 0;
  for (; i + 8 <= pending_size_; i += 8) h = std::rotl(h ^ round(0, load_le64(pending_.data() + i)), 27) * kPrime1 + kPrime4;
  for (; i < pending_size_; ++i) h = std::rotl(h ^ (pending_[i] * kPrime3), 11) * kPrime1;
  return avalanche(h);
}

std::uint64_t scene_content_hash(const Scene& scene) {
  ContentHasher hasher;
  hasher.add(static_cast<std::uint64_t>(scene.vertices.size()));
  for (const glm::dvec3& v : scene.vertices) {
    hasher.add(std::bit_cast<std::uint64_t>(v.x));
    hasher.add(std::bit_cast<std::uint64_t>(v.y));
    hasher.add(std::bit_cast<std::uint64_t>(v.z));
  }
  hasher.add(static_cast<std::uint64_t>(scene.triangles.size()));
  for (const Triangle& t : scene.triangles) hasher.add(t);
  hasher.add(static_cast<std::uint64_t>(scene.meshes.size()));
  for (const SceneMesh& m : scene.meshes) {
    hasher.add(m.first_vertex);
    hasher.add(m.vertex_count);
    hasher.add(m.first_triangle);
    hasher.add(m.triangle_count);
  }
  return hasher.digest();
}

}  // namespace sightline
