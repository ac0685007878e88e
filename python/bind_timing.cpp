// sightline._sightline._time_render: the wall time of Renderer::render measured in C++, in the same
// process as the Python call it is compared with (bench/python/python_overhead.py). Private: not
// in the stub or __all__.
#include <chrono>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include <sightline/renderer.hpp>

#include "bindings.hpp"
#include "options.hpp"

namespace sightline::python {

void bind_timing(py::module_& m) {
  m.def(
      "_time_render",
      [](const Renderer& renderer, const Camera& camera, const std::string& method, int repeat, const py::kwargs& kwargs) {
        const Method which = method_from(method);
        const RenderOptions options = render_options_from(kwargs, "_time_render");
        std::vector<double> ms;
        py::gil_scoped_release release;
        for (int i = 0; i < repeat; ++i) {
          const auto start = std::chrono::steady_clock::now();
          const RenderResult result = renderer.render(camera, which, options);
          ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        }
        return ms;  // each call's frame is freed after its clock stops, as a Python frame outlives the call
      },
      py::arg("renderer"), py::arg("camera"), py::arg("method") = "zbuffer", py::arg("repeat") = 1,
      "Milliseconds of each of `repeat` Renderer::render calls timed in C++ (benchmarks only).");
}

}  // namespace sightline::python
