#include "app/output_file.hpp"

#include "core/output_file.hpp"

namespace sightline::app {

void write_text_file(const std::filesystem::path& path, const std::string& text) { write_file_atomically(path, text); }

}  // namespace sightline::app
