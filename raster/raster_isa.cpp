#include "raster/raster_isa.hpp"

#include <fmt/format.h>

#include <sightline/error.hpp>

namespace sightline::raster {
const char* isa_name(RasterIsa isa) {
  switch (isa) {
    case RasterIsa::Auto: return "auto";
    case RasterIsa::Scalar: return "scalar";
    case RasterIsa::Avx2: return "avx2";
    case RasterIsa::Avx512: return "avx512";
  }
  return "?";
}

std::optional<RasterIsa> parse_isa(std::string_view name) {
  for (RasterIsa isa : {RasterIsa::Auto, RasterIsa::Scalar, RasterIsa::Avx2, RasterIsa::Avx512})
    if (name == isa_name(isa)) return isa;
  return std::nullopt;
}

bool isa_supported(RasterIsa isa) {
  __builtin_cpu_init();
  switch (isa) {
    case RasterIsa::Auto:
    case RasterIsa::Scalar: return true;
    case RasterIsa::Avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt");
    case RasterIsa::Avx512:
      return isa_supported(RasterIsa::Avx2) && __builtin_cpu_supports("avx512f") &&
             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("avx512bw");
  }
  return false;
}

RasterIsa resolve_isa(RasterIsa requested) {
  if (requested == RasterIsa::Auto) {
    if (isa_supported(RasterIsa::Avx512)) return RasterIsa::Avx512;
    if (isa_supported(RasterIsa::Avx2)) return RasterIsa::Avx2;
    return RasterIsa::Scalar;
  }
  if (!isa_supported(requested))
    throw Error(ErrorKind::InvalidArgument, "RenderOptions::isa",
                fmt::format("this CPU cannot run the {} kernels", isa_name(requested)));
  return requested;
}

}  // namespace sightline::raster
