// Frames made by other renderers, checked per pixel: how their depth and ids are written, and what
// the check says about each pixel (Checker::check_frame).
//
// A frame is a depth map, an id map, or both, row-major with row 0 at the top, of the camera's size.
// Depth is stored in one of the DepthKinds; ids are the scene's triangle ids (or its file face ids,
// FrameIds::Faces) plus `id_offset`. The
// check turns the stored depth into linear view depth, with the interval of depths the stored
// value stands for (its precision: the quantum of the format and the float32 arithmetic that made
// it), and classifies every pixel against the ray-cast reference with exact predicates:
// - agree: the same surface (or both background), the depth within its precision;
// - edge: the pixel centre lies within the rasterization tolerance of an edge of the frame's or the
//   reference's triangle (`subpixel_bits` of snapping, or `edge_tolerance_px`, plus the float32
//   error of both renderers' vertex transforms);
// - depth_tie: another surface, within float32 reach of the reference's at the pixel centre;
// - depth: the right surface, its depth off by more than the precision;
// - coverage: a hit where the exact answer is background, or the reverse, away from edges;
// - error: another surface, away from edges and ties.
// For a depth-only frame the surface is the candidate whose plane depth is nearest the frame's: a
// triangle on the pixel-centre ray or on rays just around it (twice the edge tolerance away), or
// one the reference shows in the 3x3 neighbourhood.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <sightline/export.hpp>
#include <sightline/scene.hpp>
#include <sightline/stats.hpp>

namespace sightline {

// What a stored depth value is.
enum class DepthKind : std::uint8_t {
  Z,         // linear view depth along the optical axis, in scene units (times depth_scale)
  Distance,  // distance from the eye along the pixel-centre ray (Open3D's t_hit for unit rays)
  Window,    // OpenGL's depth buffer: 0 at near, 1 at far, perspective (glOrtho's affine one for an
             // orthographic camera; needs near and far)
  Reversed,  // reversed-Z: 1 - Window (needs near and far)
};

// "z", "distance", "window", "reversed".
SL_API const char* depth_kind_name(DepthKind kind);
// The inverse of depth_kind_name; nullopt for any other text.
SL_API std::optional<DepthKind> depth_kind_from_name(const std::string& name);

// What a frame's ids count.
enum class FrameIds : std::uint8_t {
  Triangles,  // the scene's primitive ids (sightline/scene.hpp)
  // The mesh files' faces (Scene::face_of): for renderers that drew the polygons themselves. A
  // face's triangle at a pixel is the reference's when it shows that face, else the one under (or
  // nearest to) the pixel centre, so the diagonals Sightline adds inside a polygon are no edges.
  Faces,
};

// "triangle", "face".
SL_API const char* frame_ids_name(FrameIds ids);
// The inverse of frame_ids_name; nullopt for any other text.
SL_API std::optional<FrameIds> frame_ids_from_name(const std::string& name);

// How a frame writes what it saw.
struct FrameConvention {
  DepthKind depth_kind = DepthKind::Z;
  // Z and Distance: scene units per stored unit (0.001 for a millimetre PNG in metres).
  double depth_scale = 1.0;
  // Window and Reversed: the projection's clip planes, in scene units.
  std::optional<double> near = std::nullopt, far = std::nullopt;  // (initialized: designated initializers may leave them out)
  // The stored depth's resolution: 16 or 24 for fixed-point window depth (and integer images such
  // as 16-bit PNG, whose quantum is one stored unit), 0 for float32 (the default).
  int depth_bits = 0;
  // A stored depth that means "no hit", besides +inf, 0 (Z, Distance), 1 (Window) and 0 (Reversed).
  std::optional<double> no_hit_depth = std::nullopt;
  FrameIds ids = FrameIds::Triangles;
  std::uint32_t id_offset = 0;             // the frame's id of triangle (or face) 0 (1 for nvdiffrast)
  std::uint32_t no_hit_id = 0xFFFFFFFFu;   // the frame's id for "no hit"
  // Edge tolerance: the renderer's sub-pixel snapping (8 bits for OpenGL), or a distance in pixels
  // when edge_tolerance_px > 0.
  int subpixel_bits = 8;
  double edge_tolerance_px = 0.0;
};

// A frame from outside, as stored: `depth` and `id` each empty or width * height values.
struct ExternalFrame {
  int width = 0, height = 0;
  std::vector<double> depth;
  std::vector<std::uint32_t> id;
};

// Reads a frame file:
// - .exr: channels Z (float32) and id (uint32), the layout `render --aov` writes, either alone;
// - a depth map alone: .pfm (float), .npy (float32, float64, uint16 or uint32, shape (H, W)), .tif
//   or .tiff (float32 or 16-bit), .png (16-bit).
// `integer_depth`, when given, says whether the depth is integer-valued (16-bit PNG or TIFF, integer
// .npy), whose scale the caller must state. Throws Error(FileIo, path, ...) when it cannot be read
// and Error(FileFormat, path, ...) naming what is wrong (no depth or id channel, an 8-bit image,
// colour channels, a truncated file, an unsupported dtype or shape).
SL_API ExternalFrame read_frame_file(const std::filesystem::path& path, bool* integer_depth = nullptr);

enum class PixelClass : std::uint8_t { Agree, Edge, DepthTie, Error, Depth, Coverage };
inline constexpr std::size_t kPixelClassCount = 6;

// "agree", "edge", "depth_tie", "error", "depth", "coverage".
SL_API const char* pixel_class_name(PixelClass c);

// A pixel the frame got wrong (depth, coverage or error), as the report lists it.
struct FramePixel {
  int x = 0, y = 0;
  PixelClass cls = PixelClass::Error;
  // Primitive ids (kNoHit: none, or depth only); for a face-id frame, its face's triangle there.
  std::uint32_t frame_id = kNoHit, reference_id = kNoHit;
  double frame_depth = 0.0, reference_depth = 0.0;         // linear view depth (+inf: no hit)
  double depth_tolerance = 0.0;                            // the frame depth's precision there
  double edge_distance_px = 0.0;  // from the centre to the nearest edge of either triangle (+inf: none)
  std::string reason;
};

struct SL_API FrameCheck {
  int width = 0, height = 0;
  std::array<std::uint64_t, kPixelClassCount> counts{};  // pixels per PixelClass
  std::vector<PixelClass> classes;                       // per pixel, row-major
  // The max_listed worst wrong pixels, worst first: error, then coverage (each farthest from an edge
  // first), then depth (largest relative error first); ties row-major.
  std::vector<FramePixel> listed;
  // A likely cause of many wrong pixels, when one explains them: the frame flipped vertically
  // (row 0 at the bottom, as glReadPixels returns it). Empty otherwise.
  std::string diagnosis;
  ReferenceStats reference;  // the certified reference's work: where float32 alone was wrong

  std::uint64_t count(PixelClass c) const { return counts[static_cast<std::size_t>(c)]; }
  // Pixels classed depth, coverage or error.
  std::uint64_t wrong_pixels() const {
    return count(PixelClass::Depth) + count(PixelClass::Coverage) + count(PixelClass::Error);
  }
};

}  // namespace sightline
