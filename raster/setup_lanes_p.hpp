// Triangle setup of raster/triangle_setup.cpp for 64 unclipped triangles at a time, in structure-
// of-arrays lanes: back-face facing (raster/backface.cpp), snapped area and mirroring, pixel
// bounds, top-left edge functions and the depth weights of the unsnapped plane.
//
// Every lane performs exactly the reference's IEEE operations in the reference's order (the
// conditionals become selects), so the results are bit-identical; the loops are written so that
// the compiler vectorizes them. The header is included by setup_kernels_*.cpp, each compiled with
// its own instruction-set flags; everything is in an anonymous namespace (see tile_loop_p.hpp).
#pragma once

#include <cstddef>
#include <cstdint>

namespace sightline::raster::lanes {

inline constexpr int kLanes = 64;

struct Constants {
  int subpixel_bits = 8;
  std::int32_t offset_x = 0, offset_y = 0;      // (width - 1) 2^(S-1), (height - 1) 2^(S-1)
  std::int32_t width_px = 1, height_px = 1;     // clamp bounds of first/last pixel
  std::int32_t max_x = 0, max_y = 0;            // width - 1, height - 1
  double eye[3] = {0.0, 0.0, 0.0};              // world space
  // An orthographic view: facing is measured towards `toward_viewer` (-forward), not the eye.
  bool orthographic = false;
  double toward_viewer[3] = {0.0, 0.0, 0.0};
};

// Inputs per lane: the triangle's vertices in the caller's (scene) order.
struct alignas(64) SetupLanes {
  std::int32_t fx[3][kLanes], fy[3][kLanes];           // snapped fixed-point position
  double ux[3][kLanes], uy[3][kLanes], iw[3][kLanes];  // unsnapped position (fixed units), 1 / w
  double px[3][kLanes], py[3][kLanes], pz[3][kLanes];  // world position (for culling)
  std::int32_t cull[kLanes];                           // 0: no culling, 1: cull back faces, 2: front faces

  // Outputs: non-zero flags, and the binned record's fields in setup order (mirrored when the
  // snapped area was negative).
  std::int32_t culled[kLanes];
  std::int32_t valid[kLanes];  // non-zero area and pixel bounds inside the image
  std::int32_t head[9][kLanes];  // binned::Triangle::head
  float dw[3][kLanes];
  float z_bound[kLanes];
  std::int32_t tier[kLanes];
  std::int32_t min_x[kLanes], max_x[kLanes], min_y[kLanes], max_y[kLanes];
  // Scratch between the loops.
  std::int32_t sx[3][kLanes], sy[3][kLanes];  // snapped, setup order
  std::int64_t area2[kLanes];
  std::int32_t mirrored[kLanes];
};

// Back-face culling of lanes [0, count): sets culled from px, py, pz, cull.
using CullFunction = void (*)(SetupLanes& lanes, int count, const Constants& k);
// The setup of lanes [0, count): everything but culled, from fx, fy, ux, uy, iw.
using SetupFunction = void (*)(SetupLanes& lanes, int count, const Constants& k);

// The vertex pass: ViewTransform::to_clip, outcode, and for vertices inside every plane the
// unsnapped and snapped (snap_to_fixed) screen positions and 1 / w; zeros elsewhere.
struct ViewConstants {
  double eye[3], right[3], up[3], forward[3];
  double scale_x = 1.0, scale_y = 1.0, shift_x = 0.0, shift_y = 0.0;
  double near = 0.01, far = 100.0, guard_x = 1.0, guard_y = 1.0;
  double fixed_per_ndc_x = 1.0, fixed_per_ndc_y = 1.0;
  // An orthographic view (ViewTransform::to_clip's w = 1): near and far bound the depth, and the
  // stored value is fixed_point.hpp's stored_depth.
  bool orthographic = false;
  double inverse_depth_range = 1.0;
};

// One vertex on screen, as triangle setup gathers it: one load of 32 bytes.
struct alignas(32) ScreenVertex {
  double ux, uy;           // unsnapped position in fixed units
  double iw;               // 1 / w
  std::int32_t fx, fy;     // snapped (llrint of ux, uy)
};

// Transforms world positions xyz[3 i .. 3 i + 2] of vertices [begin, end) into screen[i] and
// outcode[i].
using TransformFunction = void (*)(const double* xyz, std::size_t begin, std::size_t end, const ViewConstants& k,
                                   ScreenVertex* screen, std::uint8_t* outcode);

struct Functions {
  CullFunction cull;
  SetupFunction setup;
  TransformFunction transform;
};

Functions functions_scalar();
Functions functions_avx2();
Functions functions_avx512();

}  // namespace sightline::raster::lanes
