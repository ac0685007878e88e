// The `sightline` Python module (imported as sightline._sightline, re-exported by
// sightline/__init__.py): a thin pybind11 layer over the public C++ API, nothing reimplemented.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sightline/method.hpp>
#include <sightline/scene.hpp>
#include <sightline/version.hpp>

#include "bindings.hpp"

PYBIND11_MODULE(_sightline, m) {
  using namespace sightline::python;
  m.doc() =
      "Sightline: what does a viewer see? Exact z-buffer, BSP painter and Embree ray caster, checked per pixel.";
  m.attr("__version__") = sightline::kVersion;
  m.attr("NO_HIT") = sightline::kNoHit;
  m.def(
      "methods",
      [] {
        std::vector<std::string> names;
        for (const sightline::Method method : sightline::all_methods()) names.emplace_back(sightline::method_name(method));
        return names;
      },
      "The renderer names, in the command's order: zbuffer raycast bsp depthsort scanline warnock.");
  // In dependency order: the Renderer's methods refer to Scene, Camera and BspTree.
  bind_errors(m);
  bind_scene(m);
  bind_camera(m);
  bind_bsp(m);
  bind_renderer(m);
  bind_check(m);
  bind_check_frame(m);
  bind_visibility(m);
  bind_timing(m);
}
