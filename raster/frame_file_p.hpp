// Private to raster/ (and the fuzzers): the PFM and .npy frame parsers of read_frame_file on bytes
// already read, `path` naming them in errors. They throw as read_frame_file does.
#pragma once

#include <filesystem>
#include <string>

#include <sightline/frame_check.hpp>

namespace sightline::raster::detail {

ExternalFrame parse_pfm(const std::string& bytes, const std::filesystem::path& path);
ExternalFrame parse_npy(const std::string& bytes, const std::filesystem::path& path, bool* integer);

}  // namespace sightline::raster::detail
