// `sightline check SCENE --camera CAM --frame FILE` (or --frames DIR): frames made by other
// renderers checked per pixel against the reference (Checker::check_frame), with the flags that say
// how the frame writes depth and ids.
#pragma once

#include <string>
#include <vector>

#include <sightline/frame_check.hpp>
#include <sightline/renderer.hpp>

#include "app/scene_input.hpp"

namespace CLI {
class App;
}

namespace sightline::app {

struct FrameCheckArgs {
  std::string frame;       // one frame for the one camera
  std::string frames_dir;  // one frame per camera: DIR/<camera name's stem>.<exr|pfm|npy|png|tif|tiff>
  std::string depth_kind = "z";
  std::optional<double> depth_scale, near, far, no_hit_depth;
  std::optional<int> depth_bits;
  std::string ids = "triangle";  // what the frame's ids count: triangle or face
  std::uint32_t id_offset = 0;
  std::optional<std::uint32_t> no_hit_id;
  double edge_px = 0.0;
  bool given() const { return !frame.empty() || !frames_dir.empty(); }
};

void add_frame_check_flags(CLI::App& command, FrameCheckArgs& args);

// Flags that would change nothing are refused (UsageError) rather than ignored: a frame's flags
// without a frame, the methods' flags with one, clip planes for depth that has none.
void reject_flags_without_effect(const CLI::App& command, const FrameCheckArgs& args);

struct FrameCheckOutputs {
  std::string scene, report, diff_dir;
  int subpixel_bits = 8;
};

// Checks every camera's frame; prints a summary per frame and writes the report and difference
// images asked for. Returns the exit status: 1 when any pixel is depth, coverage or error.
int run_frame_checks(const Renderer& renderer, const std::vector<ChosenCamera>& cameras, const FrameCheckArgs& args,
                     const FrameCheckOutputs& outputs);

}  // namespace sightline::app
