// The one error type Sightline throws at its boundaries (files, CLI, cameras, caches),
// plus an always-on invariant check for internal bugs.
#pragma once

#include <stdexcept>
#include <string>

namespace sightline {

// A user-facing error about one subject (usually a file path): what() is "<subject>: <detail>".
class Error : public std::runtime_error {
 public:
  Error(std::string subject, std::string detail)
      : std::runtime_error(subject.empty() ? detail : subject + ": " + detail),
        subject_(std::move(subject)),
        detail_(std::move(detail)) {}

  const std::string& subject() const { return subject_; }
  const std::string& detail() const { return detail_; }

 private:
  std::string subject_;
  std::string detail_;
};

// A command-line usage error (the CLI exits with status 2 for these).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A broken internal invariant: a bug in Sightline, never the user's input.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void throw_internal_error(const char* file, int line, const char* condition);

}  // namespace sightline

// Always-on invariant check; throws InternalError naming file:line. Not for hot loops.
#define SL_CHECK(condition)                                                         \
  do {                                                                              \
    if (!(condition)) ::sightline::throw_internal_error(__FILE__, __LINE__, #condition); \
  } while (false)

// Debug-only check, allowed in per-pixel loops.
#ifdef NDEBUG
#define SL_DCHECK(condition) ((void)0)
#else
#define SL_DCHECK(condition) SL_CHECK(condition)
#endif
