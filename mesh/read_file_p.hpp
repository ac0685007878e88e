// Reading a whole input file into memory, with errors that name it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace sightline {

// Largest input file accepted (mesh, scene or camera).
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{8} << 30;

// The file's bytes. Throws Error(FileIo, path, ...) when it does not exist, is a directory, cannot
// be read, or is larger than kMaxInputFileBytes.
std::string read_file_bytes(const std::filesystem::path& path);

}  // namespace sightline
