// Sightline: what does a viewer see? The whole public API in one include.
//
//   #include <sightline/sightline.hpp>
//   sightline::Renderer renderer(sightline::load_scene("scene.json"));
//   sightline::Checker checker(renderer);
//   auto view = checker.check_view("main", camera, sightline::all_methods());
//
// Layers, conventions and formats: docs/ (cpp-api.md first). Every header states its own contract.
#pragma once

#include <sightline/bounds.hpp>
#include <sightline/bsp.hpp>
#include <sightline/camera.hpp>
#include <sightline/camera_files.hpp>
#include <sightline/checker.hpp>
#include <sightline/error.hpp>
#include <sightline/frame.hpp>
#include <sightline/memory.hpp>
#include <sightline/method.hpp>
#include <sightline/options.hpp>
#include <sightline/progress.hpp>
#include <sightline/renderer.hpp>
#include <sightline/scene.hpp>
#include <sightline/stats.hpp>
#include <sightline/version.hpp>
#include <sightline/visibility.hpp>
