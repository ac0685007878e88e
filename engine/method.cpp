#include <sightline/method.hpp>

#include <array>
#include <utility>

namespace sightline {
namespace {

// The names, in the order `sightline methods` lists them.
constexpr std::array<std::pair<Method, std::string_view>, 6> kNames{{{Method::ZBuffer, "zbuffer"},
                                                                     {Method::RayCast, "raycast"},
                                                                     {Method::Bsp, "bsp"},
                                                                     {Method::DepthSort, "depthsort"},
                                                                     {Method::Scanline, "scanline"},
                                                                     {Method::Warnock, "warnock"}}};

}  // namespace

const std::vector<Method>& all_methods() {
  static const std::vector<Method> methods = [] {
    std::vector<Method> m;
    for (const auto& [method, name] : kNames) m.push_back(method);
    return m;
  }();
  return methods;
}

std::string_view method_name(Method method) {
  for (const auto& [m, name] : kNames)
    if (m == method) return name;
  return "?";
}

std::optional<Method> parse_method(std::string_view name) {
  for (const auto& [method, n] : kNames)
    if (n == name) return method;
  return std::nullopt;
}

}  // namespace sightline
