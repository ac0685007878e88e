// views.jsonl as the survey's journal: one record per line, appended as each view finishes (in
// finishing order), so that a survey killed at any point can be started again and skip what is
// recorded. Only complete lines count: a last line without its newline (the process died while
// writing it) is ignored and cut off before new records are appended.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "survey/view_record.hpp"

namespace sightline::survey {

struct JournalScan {
  std::vector<bool> done;          // per view index: recorded
  std::uint64_t records = 0;       // complete lines
  std::uint64_t failed = 0;        // ... that are error records
  std::uint64_t valid_bytes = 0;   // the file up to the end of its last complete line
  std::uint64_t torn_bytes = 0;    // after that: a torn last line, to be cut off
};

// Reads the journal (a missing file is an empty journal). Every complete line must be a view
// record of an index below view_count, each index once; throws Error(FileFormat, "<path>:<line>",
// ...) naming the first line that is not (a damaged journal is never silently dropped), and
// FileIo errors when the file cannot be read.
// `check_record`, when given, sees each record (and its "<path>:<line>") and may throw to refuse it.
JournalScan scan_journal(const std::filesystem::path& path, std::uint64_t view_count,
                         const std::function<void(const ViewRecord&, const std::string&)>& check_record = {});

// Appends records to the journal. Each append is one write(2) of whole lines, so a record is in the
// file (the kernel's page cache) as soon as append returns, whatever happens to the process later.
class JournalWriter {
 public:
  // Opens `path` for appending after cutting it to `valid_bytes` (JournalScan::valid_bytes).
  // Throws Error(FileIo, path, ...).
  JournalWriter(const std::filesystem::path& path, std::uint64_t valid_bytes);
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;

  // `lines`: zero or more records, each ending with '\n'. Not thread-safe (the caller serialises).
  void append(std::string_view lines);
  std::uint64_t bytes_written() const { return bytes_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::uint64_t bytes_ = 0;
};

// A read-only view of a whole file (memory-mapped), for the passes over a journal that may be
// larger than one wants to copy.
class MappedFile {
 public:
  explicit MappedFile(const std::filesystem::path& path);  // throws Error(FileIo, path, ...)
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  std::string_view text() const { return {data_, size_}; }

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace sightline::survey
