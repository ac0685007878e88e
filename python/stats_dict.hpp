// The engine's statistics as plain Python dicts, keyed by the C++ field names (sightline/stats.hpp
// documents each one), so they print, compare and serialise to JSON as they are.
#pragma once

#include <pybind11/pybind11.h>

#include <sightline/bsp.hpp>
#include <sightline/stats.hpp>

namespace sightline::python {

namespace py = pybind11;

// {"method": "zbuffer", "ms": ..., <the method's own counters and stage times>}.
py::dict stats_dict(const RenderStats& stats);
py::dict bsp_info_dict(const BspInfo& info);

}  // namespace sightline::python
