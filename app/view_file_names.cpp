#include "app/view_file_names.hpp"

#include <cctype>
#include <filesystem>
#include <map>

namespace sightline::app {
namespace {

std::string safe(std::string name) {
  if (name.empty()) name = "view";
  for (char& c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  if (name.front() == '.') name.front() = '_';
  return name;
}

}  // namespace

std::vector<std::string> distinct_view_file_names(const std::vector<std::string>& views) {
  std::vector<std::string> names;
  std::map<std::string, int> uses;
  for (const std::string& v : views) {
    names.push_back(safe(std::filesystem::path(v).stem().string()));
    ++uses[names.back()];
  }
  for (std::size_t i = 0; i < views.size(); ++i)
    if (uses[safe(std::filesystem::path(views[i]).stem().string())] > 1) {
      const std::filesystem::path whole(views[i]);
      names[i] = safe((whole.parent_path() / whole.stem()).string());
    }
  std::map<std::string, int> seen;
  for (std::string& name : names)
    if (const int n = ++seen[name]; n > 1) name += "-" + std::to_string(n);
  return names;
}

}  // namespace sightline::app
