// Writing text outputs (reports, stats) atomically: a temporary file renamed into place.
#pragma once

#include <filesystem>
#include <string>

namespace sightline::app {

// Throws Error(FileIo, path, what) when the file cannot be written; never leaves a partial file.
void write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace sightline::app
