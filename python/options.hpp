// Names <-> the engine's enums, and the **options keyword arguments of render, check and
// visible_faces -> RenderOptions. Spelled as the command spells them ("inverse-w", "reference").
#pragma once

#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include <sightline/method.hpp>
#include <sightline/options.hpp>

namespace sightline::python {

namespace py = pybind11;

// The method of a name ("zbuffer", ...); Error(InvalidArgument, "method") listing the names otherwise.
Method method_from(const std::string& name);
// A list of names, or "all".
std::vector<Method> methods_from(py::handle names);

// The RenderOptions keywords, each once: color, subpixel_bits, cull, raster, isa, depth_format,
// threads, memory_budget_bytes. An unknown keyword is a TypeError naming it and the known ones;
// a bad value is an InvalidArgument error (ours or the engine's, when it checks the range itself).
RenderOptions render_options_from(const py::kwargs& kwargs, const char* function);

// The documented keyword list, for docstrings.
extern const char* const kRenderOptionsDoc;

// BVH quality <-> "low", "medium", "high".
BvhQuality bvh_quality_from(const std::string& name);
const char* bvh_quality_name(BvhQuality quality);

}  // namespace sightline::python
