// Internal invariant checks: an always-on check that throws InternalError naming file:line, and a
// debug-only check allowed in per-pixel loops. Not part of the public API.
#pragma once

#include <sightline/error.hpp>

namespace sightline {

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
