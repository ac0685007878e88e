#include "core/output_file.hpp"

#include <fmt/format.h>
#include <fstream>
#include <system_error>
#include <unistd.h>

#include <sightline/error.hpp>

namespace sightline {

namespace fs = std::filesystem;

TemporaryOutput::TemporaryOutput(const fs::path& target) : target_(target), temp_(target) {
  std::error_code ignored;
  if (fs::is_directory(target, ignored))
    throw Error(ErrorKind::FileIo, target.string(), "is a directory: give the name of a file to write");
  temp_.replace_filename(fmt::format(".{}.tmp{}{}", target.stem().string(), static_cast<long>(::getpid()),
                                     target.extension().string()));
}

TemporaryOutput::~TemporaryOutput() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove(temp_, ignored);
  }
}

void TemporaryOutput::commit() {
  std::error_code error;
  fs::rename(temp_, target_, error);
  if (error)
    throw Error(ErrorKind::FileIo, target_.string(), "cannot move the finished file into place: " + error.message());
  committed_ = true;
}

void create_parent_directory(const fs::path& path) {
  std::error_code error;
  if (!path.parent_path().empty()) fs::create_directories(path.parent_path(), error);
  if (error) throw Error(ErrorKind::FileIo, path.string(), "cannot create the output directory: " + error.message());
}

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  create_parent_directory(path);
  TemporaryOutput temp(path);
  {
    std::ofstream out(temp.path(), std::ios::binary | std::ios::trunc);
    if (!out) throw Error(ErrorKind::FileIo, path.string(), "cannot open for writing");
    write(out);
    out.close();
    if (!out) throw Error(ErrorKind::FileIo, path.string(), "cannot write the file (disk full?)");
  }
  temp.commit();
}

void write_file_atomically(const fs::path& path, std::string_view bytes) {
  write_file_atomically(path, [&](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

}  // namespace sightline
