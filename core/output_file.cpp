#include "core/output_file.hpp"

#include <fmt/format.h>
#include <fstream>
#include <system_error>
#include <unistd.h>

#include <sightline/error.hpp>

namespace sightline {

namespace fs = std::filesystem;

namespace {

const char* kind_of(fs::file_type t) {
  switch (t) {
    case fs::file_type::character: return "a character device";
    case fs::file_type::block: return "a block device";
    case fs::file_type::fifo: return "a FIFO (named pipe)";
    case fs::file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}

// The file an output replaces: a symbolic link's target (renaming onto the link would replace the
// link, not the file it names). Refuses what a rename would destroy rather than write: a device
// (as root, --stats /dev/full replaced the device with a file), a FIFO, a socket, a directory.
fs::path output_target(const fs::path& target) {
  std::error_code error;
  fs::path resolved = target;
  if (fs::is_symlink(fs::symlink_status(target, error))) {
    resolved = fs::weakly_canonical(target, error);
    if (error) throw Error(ErrorKind::FileIo, target.string(), "cannot follow the symbolic link: " + error.message());
  }
  const fs::file_status status = fs::status(resolved, error);
  if (fs::is_directory(status)) throw Error(ErrorKind::FileIo, target.string(), "is a directory: give the name of a file to write");
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw Error(ErrorKind::FileIo, target.string(),
                fmt::format("is {}, not a regular file: outputs are written whole to a file (give a file's path)",
                            kind_of(status.type())));
  return resolved;
}

}  // namespace

TemporaryOutput::TemporaryOutput(const fs::path& target) : target_(output_target(target)), temp_(target_) {
  temp_.replace_filename(fmt::format(".{}.tmp{}{}", target_.stem().string(), static_cast<long>(::getpid()),
                                     target_.extension().string()));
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

void create_output_directory(const fs::path& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (!error) return;
  // Name the part of the path in the way: a file where a folder should be is the common mistake.
  for (fs::path part = dir; !part.empty() && part != part.root_path(); part = part.parent_path())
    if (std::error_code e; fs::exists(fs::symlink_status(part, e)) && !fs::is_directory(part, e))
      throw Error(ErrorKind::FileIo, dir.string(), fmt::format("cannot create the output directory: {} is a file", part.string()));
  throw Error(ErrorKind::FileIo, dir.string(), "cannot create the output directory: " + error.message());
}

void create_parent_directory(const fs::path& path) {
  if (path.parent_path().empty()) return;
  try {
    create_output_directory(path.parent_path());
  } catch (const Error& e) {
    throw Error(ErrorKind::FileIo, path.string(), e.detail());
  }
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
