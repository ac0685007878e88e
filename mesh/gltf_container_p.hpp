// Checks on a glTF file's bytes before tinygltf parses them: the .glb container layout and the
// JSON nesting depth. Private to mesh/.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace sightline {

// Deepest array/object nesting accepted in glTF JSON. tinygltf copies "extras" and "extensions"
// recursively, so a deeper nest would overflow the stack instead of failing cleanly.
inline constexpr std::size_t kMaxGltfJsonNesting = 512;

// True when the bytes start with the .glb magic "glTF".
bool has_glb_magic(std::string_view bytes);

// Checks the binary container (glTF 2.0, chapter 4, "GLB File Format"): a 12-byte header with
// magic "glTF", version 2 and a length equal to the byte count, then a JSON chunk, then chunks
// (BIN first) that each fit in the file. Returns the JSON chunk's text. Throws
// Error(FileFormat, subject, "truncated .glb: ...") when the bytes end early and
// Error(FileFormat, subject, "malformed .glb: ...") for anything else wrong.
std::string_view check_glb_layout(std::string_view bytes, const std::string& subject);

// Throws Error(FileFormat, subject, ...) when the JSON text nests deeper than kMaxGltfJsonNesting. Strings
// (with their escapes) are skipped; no other syntax is checked here.
void check_json_nesting(std::string_view text, const std::string& subject);

}  // namespace sightline
