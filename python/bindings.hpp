// The pieces of the `sightline` Python module (sightline_module.cpp calls them in this order) and
// the few handles they share. Everything here is a user of the public API (include/sightline/).
#pragma once

#include <memory>
#include <vector>

#include <pybind11/pybind11.h>

#include <sightline/bsp.hpp>
#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include <sightline/stats.hpp>

namespace sightline::python {

namespace py = pybind11;

// A BSP tree with the scene it was built from: loading its bytes needs that scene (BspTree checks
// the scene hash), so pickling keeps the two together.
struct BspHandle {
  BspTree tree;
  std::shared_ptr<Scene> scene;  // never modified: Python scenes are immutable
};

// A list (or any sequence) of Camera, at least one; with same_size, all of one image size (a
// batch's arrays are [B, H, W]). Error(InvalidArgument) naming the first camera that differs.
std::vector<Camera> cameras_from(py::handle cameras, bool same_size);

// The certified reference's statistics (ReferenceStats) as a dict: ViewReport and FrameReport.
py::dict reference_dict(const ReferenceStats& stats);

void bind_errors(py::module_& m);      // errors.cpp: sightline.Error, its kinds' classes, ErrorKind
void bind_scene(py::module_& m);       // bind_scene.cpp: Scene, Mesh, MeshInfo
void bind_camera(py::module_& m);      // bind_camera.cpp: Camera
void bind_bsp(py::module_& m);         // bind_bsp.cpp: BspTree, build_bsp
void bind_renderer(py::module_& m);    // bind_renderer.cpp: Renderer, Frame, FrameBatch
void bind_check(py::module_& m);       // bind_check.cpp: Renderer.check and its reports
void bind_check_frame(py::module_& m);  // bind_check_frame.cpp: Renderer.check_frame, FrameReport, PixelClass
void bind_visibility(py::module_& m);  // bind_visibility.cpp: Renderer.visible_faces, Renderer.cast_rays
void bind_timing(py::module_& m);      // bind_timing.cpp: _time_render, for bench/python

}  // namespace sightline::python
