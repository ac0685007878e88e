// Outputs that appear whole or not at all. A file is written under a temporary name beside its
// target (the same directory, so the final rename is atomic; the same extension, so writers that
// choose the format from the name still do) and renamed into place only when complete: a reader,
// a killed process or a full disk never leaves a partial file under the real name.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string_view>

namespace sightline {

// The temporary file of one output: `.<stem>.tmp<pid><extension>` beside the target, removed
// unless commit() moved it into place.
class TemporaryOutput {
 public:
  explicit TemporaryOutput(const std::filesystem::path& target);
  ~TemporaryOutput();
  TemporaryOutput(const TemporaryOutput&) = delete;
  TemporaryOutput& operator=(const TemporaryOutput&) = delete;

  const std::filesystem::path& path() const { return temp_; }
  // Renames the temporary file to the target. Throws Error(FileIo, target, ...) when it cannot.
  void commit();

 private:
  std::filesystem::path target_, temp_;
  bool committed_ = false;
};

// Creates the directory `dir` (and its parents). Throws Error(FileIo, dir, why) when it cannot,
// naming a file that stands where one of the folders should be.
void create_output_directory(const std::filesystem::path& dir);

// Creates the directory `path` goes in, when it has one. Throws Error(FileIo, path, why) when
// it cannot.
void create_parent_directory(const std::filesystem::path& path);

// Writes `bytes` to `path` (creating its directory) through a TemporaryOutput. Throws
// Error(FileIo, path, what went wrong).
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

// The same for a writer that streams into the file.
void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

}  // namespace sightline
