// Content hashing: a 64-bit digest of a scene's geometry (the identity of a BSP cache) and a
// streaming hasher for file checksums.
//
// The hasher is a four-lane multiply-rotate hash in the style of xxHash64 (not bit-compatible with
// it, not cryptographic): it detects accidental corruption and stale caches, not tampering.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include <sightline/scene.hpp>

namespace sightline {

class ContentHasher {
 public:
  ContentHasher();
  void add_bytes(const void* data, std::size_t size);
  template <class T>
  void add(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    add_bytes(&value, sizeof(T));
  }
  // The digest of everything added so far (the hasher may keep going afterwards).
  std::uint64_t digest() const;

 private:
  void consume_block(const unsigned char* block);

  std::array<std::uint64_t, 4> lanes_;
  std::array<unsigned char, 32> pending_{};
  std::size_t pending_size_ = 0;
  std::uint64_t total_size_ = 0;
};

// Digest of what a BSP tree built from the scene depends on: the world-space vertices (bit
// patterns), the triangles (vertex indices, in primitive-id order) and each mesh's vertex and
// triangle ranges. Colours, opacities, names and cameras are left out: changing them does not
// invalidate a tree.
std::uint64_t scene_content_hash(const Scene& scene);

}  // namespace sightline
