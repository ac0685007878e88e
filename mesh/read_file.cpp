#include "mesh/read_file_p.hpp"

#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <system_error>

#include <sightline/error.hpp>

namespace sightline {

std::uintmax_t input_file_size(const std::filesystem::path& path) {
  const std::string subject = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)  // a link loop, a folder without search permission
    throw Error(ErrorKind::FileIo, subject, "cannot open: " + ec.message());
  if (!std::filesystem::exists(status)) throw Error(ErrorKind::FileIo, subject, "file not found");
  if (std::filesystem::is_directory(status)) throw Error(ErrorKind::FileIo, subject, "is a directory, not a file");
  if (!std::filesystem::is_regular_file(status))
    throw Error(ErrorKind::FileIo, subject, "is not a regular file (a device, pipe or socket): give a file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw Error(ErrorKind::FileIo, subject, "cannot read: " + ec.message());
  if (size > kMaxInputFileBytes)
    throw Error(ErrorKind::FileIo, subject,
                fmt::format("file is {} bytes, more than the {} accepted", size, kMaxInputFileBytes));
  return size;
}

std::string read_file_bytes(const std::filesystem::path& path) {
  const std::string subject = path.string();
  const std::uintmax_t size = input_file_size(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorKind::FileIo, subject, std::string("cannot open: ") + std::strerror(errno));
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size))
    throw Error(ErrorKind::FileIo, subject, "cannot read: the file changed size while being read");
  return bytes;
}

}  // namespace sightline
