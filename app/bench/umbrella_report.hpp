// `sightline bench` (no subcommand): one report, out/bench/report.md with its plots, on run time
// against error for every knob the engine has, each section measured in the same run:
// anti-aliasing method and samples, sub-pixel bits, depth formats, BSP split candidates, exact
// against plain-double BSP predicates. The report names the machine and the load it ran under.
#pragma once

#include <filesystem>
#include <string>

namespace sightline::bench {

struct UmbrellaOptions {
  std::string scene = "data/default/scene.json";  // AA and sub-pixel sections
  std::string bsp_scene;                          // BSP sections ("" = scene)
  std::filesystem::path out = "out/bench";
  int repeat = 3;
  bool quick = false;  // small images and few settings: a smoke run in well under a minute
};

// Runs every section, writes report.md (and each section's CSV and PNG files) into options.out,
// prints progress to stderr; returns the path of the report.
std::filesystem::path run_umbrella_bench(const UmbrellaOptions& options);

}  // namespace sightline::bench
