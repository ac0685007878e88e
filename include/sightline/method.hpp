// The renderers: one enum and one set of names, used by the library, the command and Python.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include <sightline/export.hpp>

namespace sightline {

enum class Method {
  ZBuffer,    // exact fixed-point z-buffer (tiled SIMD path, or the scalar reference)
  RayCast,    // Embree, one ray per pixel centre: the reference the check compares against
  Bsp,        // BSP tree drawn back to front with no depth buffer (painter), with transparency
  DepthSort,  // Newell, Newell and Sancha's depth sort
  Scanline,   // Watkins' scanline
  Warnock,    // Warnock's area subdivision
};

// Every method, in the order the command lists them: zbuffer raycast bsp depthsort scanline warnock.
SL_API const std::vector<Method>& all_methods();

// "zbuffer", "raycast", "bsp", "depthsort", "scanline", "warnock".
SL_API std::string_view method_name(Method method);

// The method of a name (exactly as method_name spells it), or nullopt.
SL_API std::optional<Method> parse_method(std::string_view name);

}  // namespace sightline
