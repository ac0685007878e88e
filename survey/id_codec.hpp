// Compact sets of triangle ids: the visible set of a view (in views.jsonl) and a cell's PVS (in the
// pvs file) are sorted unique ids, stored as runs of consecutive ids in delta-varint form.
//
// Encoding ("runs-varint"): the set is cut into maximal runs [first, first + length) of
// consecutive ids; each run is two LEB128 varints (7 bits a byte, low bits first, high bit set on
// every byte but the last): first - end_of_previous_run (the previous run's first + length, 0 for
// the first run), then length - 1. An empty set is zero bytes. Measured on a 100k-triangle scan at
// 640x480 (21k visible ids, 7.6k runs a view): 15 kB a view, against 21 kB for plain id deltas.
// Text form: standard base64 (RFC 4648, with padding) of those bytes.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sightline::survey {

// Precondition: ids strictly increasing.
std::vector<std::uint8_t> encode_ids(std::span<const std::uint32_t> ids);
void append_encoded_ids(std::span<const std::uint32_t> ids, std::vector<std::uint8_t>& out);

// The ids of encode_ids' bytes. Throws Error(FileFormat, subject, ...) for a truncated or overlong
// varint, or ids beyond 2^32 - 2 (kNoHit is never an id).
std::vector<std::uint32_t> decode_ids(std::span<const std::uint8_t> bytes, const std::string& subject);

std::string base64_encode(std::span<const std::uint8_t> bytes);
// Throws Error(FileFormat, subject, ...) for characters outside the alphabet or a length that is
// not a multiple of 4.
std::vector<std::uint8_t> base64_decode(std::string_view text, const std::string& subject);

}  // namespace sightline::survey
