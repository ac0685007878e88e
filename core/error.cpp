#include "core/invariant.hpp"

#include <string>

namespace sightline {

void throw_internal_error(const char* file, int line, const char* condition) {
  throw InternalError(std::string(file) + ":" + std::to_string(line) + ": internal check failed: " + condition);
}

}  // namespace sightline
