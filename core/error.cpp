// sightline::Error and its kinds (sightline/error.hpp), and the internal-check failure of
// core/invariant.hpp.
#include "core/invariant.hpp"

#include <string>

#include <sightline/error.hpp>

namespace sightline {

std::string_view error_kind_name(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::InvalidArgument: return "invalid argument";
    case ErrorKind::FileIo: return "file I/O";
    case ErrorKind::FileFormat: return "file format";
    case ErrorKind::FileStale: return "stale file";
    case ErrorKind::BudgetExceeded: return "budget exceeded";
    case ErrorKind::Cancelled: return "cancelled";
    case ErrorKind::Internal: return "internal";
  }
  return "unknown";
}

Error::Error(ErrorKind kind, std::string subject, std::string detail)
    : std::runtime_error(subject.empty() ? detail : subject + ": " + detail),
      kind_(kind),
      subject_(std::move(subject)),
      detail_(std::move(detail)) {}

Error::~Error() = default;

Cancelled::Cancelled(std::string what_was_running)
    : Error(ErrorKind::Cancelled, std::move(what_was_running), "cancelled") {}

Cancelled::~Cancelled() = default;

InternalError::InternalError(const std::string& what) : Error(ErrorKind::Internal, "", what) {}

InternalError::~InternalError() = default;

void throw_internal_error(const char* file, int line, const char* condition) {
  throw InternalError(std::string(file) + ":" + std::to_string(line) + ": internal check failed: " + condition);
}

}  // namespace sightline
