// Reading a whole input file into memory, with errors that name it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace sightline {

// Largest input file accepted (mesh, scene or camera).
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{8} << 30;

// The size of an input file about to be read. Throws Error(FileIo, path, ...) when it does not
// exist, is a directory or no regular file (a device, pipe or socket, which could be read
// forever), cannot be read, or is larger than kMaxInputFileBytes. For readers that open the file
// themselves (image libraries).
std::uintmax_t input_file_size(const std::filesystem::path& path);

// The file's bytes, after input_file_size's checks.
std::string read_file_bytes(const std::filesystem::path& path);

}  // namespace sightline
