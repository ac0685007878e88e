// nlohmann::json's exception text without its "[json.exception.out_of_range.403] " tag: the rest
// ("key 'source' not found", "type must be number, but is string") is for users, the tag is not.
#pragma once

#include <exception>
#include <string>

namespace sightline::survey {

inline std::string without_json_tag(const std::exception& e) {
  std::string what = e.what();
  if (what.rfind("[json.exception.", 0) == 0)
    if (const std::size_t tag = what.find("] "); tag != std::string::npos) what = what.substr(tag + 2);
  return what;
}

}  // namespace sightline::survey
