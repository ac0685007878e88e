#include "survey/journal.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <sightline/error.hpp>

#include "survey/view_record.hpp"

namespace sightline::survey {

MappedFile::MappedFile(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw Error(ErrorKind::FileIo, path.string(), std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    ::close(fd);
    throw Error(ErrorKind::FileIo, path.string(), std::string("cannot read: ") + std::strerror(errno));
  }
  size_ = static_cast<std::size_t>(st.st_size);
  if (size_ > 0) {
    void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (p == MAP_FAILED) {
      ::close(fd);
      throw Error(ErrorKind::FileIo, path.string(), std::string("cannot map: ") + std::strerror(errno));
    }
    data_ = static_cast<const char*>(p);
    ::madvise(p, size_, MADV_SEQUENTIAL);
  }
  ::close(fd);
}

MappedFile::~MappedFile() {
  if (data_) ::munmap(const_cast<char*>(data_), size_);
}

JournalScan scan_journal(const std::filesystem::path& path, std::uint64_t view_count,
                         const std::function<void(const ViewRecord&, const std::string&)>& check_record) {
  JournalScan scan;
  scan.done.assign(view_count, false);
  if (!std::filesystem::exists(path)) return scan;
  const MappedFile file(path);
  const std::string_view text = file.text();
  std::uint64_t line_number = 0;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) {
      scan.torn_bytes = text.size() - at;  // the process died while writing this line
      break;
    }
    ++line_number;
    const std::string subject = fmt::format("{}:{}", path.string(), line_number);
    // The whole record is parsed (ids left encoded) so that damage shows up now, not at the end.
    const ViewRecord r = record_from_line(text.substr(at, end - at), subject, false);
    if (r.index >= view_count)
      throw Error(ErrorKind::FileFormat, subject, fmt::format("view {} is beyond this survey's {} views", r.index, view_count));
    if (scan.done[r.index]) throw Error(ErrorKind::FileFormat, subject, fmt::format("view {} is recorded twice", r.index));
    if (check_record) check_record(r, subject);
    scan.done[r.index] = true;
    ++scan.records;
    if (r.failed()) ++scan.failed;
    at = end + 1;
    scan.valid_bytes = at;
  }
  return scan;
}

JournalWriter::JournalWriter(const std::filesystem::path& path, std::uint64_t valid_bytes) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(ErrorKind::FileIo, path.string(), std::string("cannot open for writing: ") + std::strerror(errno));
  // Cut a torn last line off, then append after the last complete record.
  if (::ftruncate(fd_, static_cast<off_t>(valid_bytes)) != 0 || ::lseek(fd_, 0, SEEK_END) < 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw Error(ErrorKind::FileIo, path.string(), "cannot cut the torn last line: " + why);
  }
}

JournalWriter::~JournalWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void JournalWriter::append(std::string_view lines) {
  while (!lines.empty()) {
    const ssize_t n = ::write(fd_, lines.data(), lines.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw Error(ErrorKind::FileIo, path_.string(), std::string("cannot append a record: ") + std::strerror(errno));
    }
    lines.remove_prefix(static_cast<std::size_t>(n));
    bytes_ += static_cast<std::uint64_t>(n);
  }
}

}  // namespace sightline::survey
