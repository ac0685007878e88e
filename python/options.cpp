// Keyword arguments -> the engine's typed options (python/options.hpp).
#include "options.hpp"

#include <array>
#include <utility>

#include "errors.hpp"

namespace sightline::python {
namespace {

template <class Enum, std::size_t N>
Enum enum_from(const std::array<std::pair<const char*, Enum>, N>& names, const std::string& value, const char* field) {
  std::string known;
  for (const auto& [name, e] : names) {
    if (value == name) return e;
    known += (known.empty() ? "" : ", ") + std::string(name);
  }
  raise_invalid_argument(field, "unknown value '" + value + "' (known: " + known + ")");
}

const std::array<std::pair<const char*, CullMode>, 3> kCull{{{"auto", CullMode::Auto}, {"on", CullMode::On}, {"off", CullMode::Off}}};
const std::array<std::pair<const char*, RasterPath>, 2> kRaster{{{"fast", RasterPath::Fast}, {"reference", RasterPath::Reference}}};
const std::array<std::pair<const char*, RasterIsa>, 4> kIsa{
    {{"auto", RasterIsa::Auto}, {"scalar", RasterIsa::Scalar}, {"avx2", RasterIsa::Avx2}, {"avx512", RasterIsa::Avx512}}};
const std::array<std::pair<const char*, DepthFormat>, 5> kDepthFormat{{{"inverse-w", DepthFormat::InverseW},
                                                                        {"fixed16", DepthFormat::Fixed16},
                                                                        {"fixed24", DepthFormat::Fixed24},
                                                                        {"float32", DepthFormat::Float32Standard},
                                                                        {"float32-reversed", DepthFormat::Float32Reversed}}};
const std::array<std::pair<const char*, BvhQuality>, 3> kBvhQuality{
    {{"low", BvhQuality::Low}, {"medium", BvhQuality::Medium}, {"high", BvhQuality::High}}};

const std::array<const char*, 8> kRenderKeywords{"color", "subpixel_bits", "cull", "raster", "isa", "depth_format",
                                                 "threads", "memory_budget_bytes"};

template <class T>
T value_of(py::handle value, const char* key, const char* type) {
  try {
    return value.cast<T>();
  } catch (const py::cast_error&) {
    // An int that does not fit says so, not "expected int, got int".
    if (py::isinstance<py::int_>(value) && !py::isinstance<py::bool_>(value))
      raise_invalid_argument(key, std::string("expected ") + type + ", got " + py::repr(value).cast<std::string>() + ", out of range");
    raise_invalid_argument(key, std::string("expected ") + type + ", got " +
                                    py::str(py::type::of(value).attr("__name__")).cast<std::string>());
  }
}

}  // namespace

const char* const kRenderOptionsDoc =
    "color (bool, True): shade the colour buffer (False: ids and depth only, `color` is None); "
    "subpixel_bits (int, 8): fixed-point snapping, 1..16; cull ('auto'|'on'|'off'): back-face culling; "
    "raster ('fast'|'reference'): the z-buffer's path (identical ids and depth); "
    "isa ('auto'|'scalar'|'avx2'|'avx512'): the fast z-buffer's kernels; "
    "depth_format ('inverse-w'|'fixed16'|'fixed24'|'float32'|'float32-reversed'); "
    "threads (int, 0 = all cores); memory_budget_bytes (int, 0 = the default budget shared by every call: 80% of the memory the process may use, cgroup limits included).";

Method method_from(const std::string& name) {
  if (const std::optional<Method> m = parse_method(name)) return *m;
  std::string known;
  for (const Method m : all_methods()) known += (known.empty() ? "" : ", ") + std::string(method_name(m));
  raise_invalid_argument("method", "unknown method '" + name + "' (known: " + known + ")");
}

std::vector<Method> methods_from(py::handle names) {
  if (py::isinstance<py::str>(names)) {
    const std::string name = names.cast<std::string>();
    if (name == "all") return all_methods();
    return {method_from(name)};
  }
  std::vector<Method> methods;
  for (const py::handle name : names) methods.push_back(method_from(value_of<std::string>(name, "methods", "str")));
  if (methods.empty()) raise_invalid_argument("methods", "empty list");
  return methods;
}

RenderOptions render_options_from(const py::kwargs& kwargs, const char* function) {
  RenderOptions o;
  for (const auto& [key_handle, value] : kwargs) {
    const std::string key = key_handle.cast<std::string>();
    if (key == "color") o.color = value_of<bool>(value, "color", "bool");
    else if (key == "subpixel_bits") o.subpixel_bits = value_of<int>(value, "subpixel_bits", "int");
    else if (key == "cull") o.cull = enum_from(kCull, value_of<std::string>(value, "cull", "str"), "cull");
    else if (key == "raster") o.experimental.raster = enum_from(kRaster, value_of<std::string>(value, "raster", "str"), "raster");
    else if (key == "isa") o.experimental.isa = enum_from(kIsa, value_of<std::string>(value, "isa", "str"), "isa");
    else if (key == "depth_format")
      o.depth_format = enum_from(kDepthFormat, value_of<std::string>(value, "depth_format", "str"), "depth_format");
    else if (key == "threads") o.threads = value_of<int>(value, "threads", "int");
    else if (key == "memory_budget_bytes") o.memory_budget_bytes = value_of<std::uint64_t>(value, "memory_budget_bytes", "int >= 0");
    else {
      std::string known;
      for (const char* k : kRenderKeywords) known += (known.empty() ? "" : ", ") + std::string(k);
      throw py::type_error(std::string(function) + "() got an unexpected keyword argument '" + key + "' (render options: " +
                           known + ")");
    }
  }
  return o;
}

BvhQuality bvh_quality_from(const std::string& name) { return enum_from(kBvhQuality, name, "bvh_quality"); }

const char* bvh_quality_name(BvhQuality quality) {
  for (const auto& [name, q] : kBvhQuality)
    if (q == quality) return name;
  return "?";
}

}  // namespace sightline::python
