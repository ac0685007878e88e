#include "survey/id_codec.hpp"

#include <array>

#include <sightline/error.hpp>
#include <sightline/scene.hpp>

namespace sightline::survey {
namespace {

void put_varint(std::uint64_t v, std::vector<std::uint8_t>& out) {
  while (v >= 0x80) {
    out.push_back(static_cast<std::uint8_t>(v | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<std::uint8_t>(v));
}

std::uint64_t get_varint(std::span<const std::uint8_t> bytes, std::size_t& at, const std::string& subject) {
  std::uint64_t v = 0;
  for (int shift = 0; shift < 64; shift += 7) {
    if (at >= bytes.size()) throw Error(ErrorKind::FileFormat, subject, "truncated id list (a varint runs past the end)");
    const std::uint8_t b = bytes[at++];
    v |= static_cast<std::uint64_t>(b & 0x7F) << shift;
    if (!(b & 0x80)) return v;
  }
  throw Error(ErrorKind::FileFormat, subject, "corrupted id list (a varint longer than 64 bits)");
}

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

}  // namespace

void append_encoded_ids(std::span<const std::uint32_t> ids, std::vector<std::uint8_t>& out) {
  std::uint64_t end = 0;  // one past the previous run
  for (std::size_t i = 0; i < ids.size();) {
    std::size_t j = i + 1;
    while (j < ids.size() && ids[j] == ids[j - 1] + 1) ++j;
    put_varint(ids[i] - end, out);
    put_varint(j - i - 1, out);
    end = static_cast<std::uint64_t>(ids[j - 1]) + 1;
    i = j;
  }
}

std::vector<std::uint8_t> encode_ids(std::span<const std::uint32_t> ids) {
  std::vector<std::uint8_t> out;
  out.reserve(ids.size() + 8);
  append_encoded_ids(ids, out);
  return out;
}

std::vector<std::uint32_t> decode_ids(std::span<const std::uint8_t> bytes, const std::string& subject) {
  std::vector<std::uint32_t> ids;
  ids.reserve(bytes.size());  // about one id a byte on surveyed scans; grows when runs are long
  // One-byte varints are the common case (small gaps, short runs): read without the loop.
  auto next = [&](std::size_t& at) { return bytes[at] < 0x80 ? std::uint64_t{bytes[at++]} : get_varint(bytes, at, subject); };
  std::uint64_t end = 0;
  for (std::size_t at = 0; at < bytes.size();) {
    const std::uint64_t gap = next(at);
    if (at >= bytes.size()) throw Error(ErrorKind::FileFormat, subject, "truncated id list (a run without its length)");
    const std::uint64_t length = next(at) + 1;
    const std::uint64_t first = end + gap;
    // Both checks before the sum: a corrupted gap or length must not wrap around.
    if (gap >= kNoHit || length > kNoHit || first + length > kNoHit)
      throw Error(ErrorKind::FileFormat, subject, "corrupted id list (an id beyond the largest triangle id)");
    for (std::uint64_t id = first; id < first + length; ++id) ids.push_back(static_cast<std::uint32_t>(id));
    end = first + length;
  }
  return ids;
}

std::string base64_encode(std::span<const std::uint8_t> bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t v = (std::uint32_t{bytes[i]} << 16) | (std::uint32_t{bytes[i + 1]} << 8) | bytes[i + 2];
    for (int s = 18; s >= 0; s -= 6) out.push_back(kAlphabet[(v >> s) & 63]);
  }
  if (const std::size_t rest = bytes.size() - i; rest > 0) {
    const std::uint32_t v = (std::uint32_t{bytes[i]} << 16) | (rest == 2 ? std::uint32_t{bytes[i + 1]} << 8 : 0u);
    out.push_back(kAlphabet[(v >> 18) & 63]);
    out.push_back(kAlphabet[(v >> 12) & 63]);
    out.push_back(rest == 2 ? kAlphabet[(v >> 6) & 63] : '=');
    out.push_back('=');
  }
  return out;
}

std::vector<std::uint8_t> base64_decode(std::string_view text, const std::string& subject) {
  static const std::array<int, 256> value = [] {
    std::array<int, 256> v{};
    v.fill(-1);
    for (int i = 0; i < 64; ++i) v[static_cast<unsigned char>(kAlphabet[i])] = i;
    return v;
  }();
  if (text.size() % 4 != 0) throw Error(ErrorKind::FileFormat, subject, "base64 text whose length is not a multiple of 4");
  std::vector<std::uint8_t> out;
  out.reserve(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    const bool last = i + 4 == text.size();
    const int pad = last ? (text[i + 3] == '=') + (text[i + 2] == '=') : 0;
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) {
      const int d = k >= 4 - pad ? 0 : value[static_cast<unsigned char>(text[i + k])];
      if (d < 0) throw Error(ErrorKind::FileFormat, subject, "a character outside the base64 alphabet");
      v = (v << 6) | static_cast<std::uint32_t>(d);
    }
    out.push_back(static_cast<std::uint8_t>(v >> 16));
    if (pad < 2) out.push_back(static_cast<std::uint8_t>(v >> 8));
    if (pad < 1) out.push_back(static_cast<std::uint8_t>(v));
  }
  return out;
}

}  // namespace sightline::survey
