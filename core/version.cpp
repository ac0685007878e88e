// sightline::version(): the library's own version, compiled in (sightline/version.hpp).
#include <sightline/version.hpp>

namespace sightline {

const char* version() { return kVersion; }

}  // namespace sightline
