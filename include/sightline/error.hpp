// The errors Sightline throws. Every error a user can cause (a file, an option, a camera, a BSP
// file, the memory budget) is a sightline::Error carrying an ErrorKind a program can branch on,
// and a message "<subject>: <detail>" for people, the subject naming the file or the option field.
// The library never prints and never exits.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include <sightline/export.hpp>

namespace sightline {

// What went wrong, for programs to branch on (the message is for people and may change). Python
// raises a matching sightline.<Kind>Error that also derives from the built-in named below.
enum class ErrorKind : std::uint8_t {
  InvalidArgument,  // an option, camera, array or value given to a call is out of range or malformed (ValueError)
  FileIo,           // a file cannot be found, opened, read or written (OSError)
  FileFormat,       // a file's or a byte buffer's content is malformed, truncated or unsupported (OSError, ValueError)
  FileStale,        // a cache file (a BSP tree) is valid but was made for another scene: rebuild it (OSError)
  BudgetExceeded,   // the work would need more memory than the budget allows (MemoryError)
  Cancelled,        // a progress callback returned false, or Python's Ctrl-C (sightline.Cancelled)
  Internal,         // a broken invariant: a bug in Sightline, never the user's input (RuntimeError)
};

// "invalid argument", "file I/O", "file format", "stale file", "budget exceeded", "cancelled",
// "internal".
SL_API std::string_view error_kind_name(ErrorKind kind);

// A user-facing error about one subject (a file path, an option field such as
// "RenderOptions::subpixel_bits"): what() is "<subject>: <detail>".
class SL_API Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, std::string subject, std::string detail);
  ~Error() override;  // out of line: the type's vtable and type info live in the library

  ErrorKind kind() const { return kind_; }
  const std::string& subject() const { return subject_; }
  const std::string& detail() const { return detail_; }

 private:
  ErrorKind kind_;
  std::string subject_;
  std::string detail_;
};

// Long work stopped because its progress callback returned false (sightline/progress.hpp).
class SL_API Cancelled : public Error {
 public:
  explicit Cancelled(std::string what_was_running);
  ~Cancelled() override;
};

// A broken internal invariant: a bug in Sightline, never the user's input. Its kind is Internal.
class SL_API InternalError : public Error {
 public:
  explicit InternalError(const std::string& what);
  ~InternalError() override;
};

}  // namespace sightline
