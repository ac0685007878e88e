// The body of the lane setup (raster/setup_lanes_p.hpp), included once per instruction set with
// the lane width W (doubles per vector: 8 for AVX-512, 4 for AVX2, 2 for SSE2). Written with GCC
// vector extensions: each operation below is the reference's IEEE operation applied lane by lane,
// in the reference's order, conditionals as selects; the comments name the expression it
// reproduces (raster/triangle_setup.cpp, raster/backface.cpp, raster/view_transform.hpp).
#pragma once

#include <cstddef>
#include <cstdint>

#include "raster/setup_lanes_p.hpp"

namespace sightline::raster::lanes {
namespace {

template <int W>
struct Vec {
  typedef double D __attribute__((vector_size(8 * W)));
  typedef float F __attribute__((vector_size(4 * W)));
  typedef std::int64_t L __attribute__((vector_size(8 * W)));
  typedef std::int32_t I __attribute__((vector_size(4 * W)));
};

template <class V, class T>
inline V load(const T* p) {
  V v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}

template <class V, class T>
inline void store(T* p, const V& v) {
  __builtin_memcpy(p, &v, sizeof v);
}

// int64 -> double with one rounding, as static_cast<double> (AVX2 has no such instruction): the
// two int32 halves convert exactly, scaling by 2^32 is exact, and the one addition rounds.
template <int W>
inline typename Vec<W>::D to_double(typename Vec<W>::L v) {
  using X = Vec<W>;
  const auto low = __builtin_convertvector(v, typename X::I);                      // v mod 2^32, signed
  const typename X::L rest = v - __builtin_convertvector(low, typename X::L);      // a multiple of 2^32
  const auto high = __builtin_convertvector(rest >> 32, typename X::I);            // |high| < 2^30
  return __builtin_convertvector(high, typename X::D) * 4294967296.0 + __builtin_convertvector(low, typename X::D);
}

// backface.cpp: facing = dot(cross(p1 - p0, p2 - p0), eye - p0) in glm's order; is_culled.
template <int W>
inline void cull_lanes(SetupLanes& l, int i, const Constants& k) {
  using D = typename Vec<W>::D;
  using L = typename Vec<W>::L;
  using I = typename Vec<W>::I;
  const D x0 = load<D>(&l.px[0][i]), y0 = load<D>(&l.py[0][i]), z0 = load<D>(&l.pz[0][i]);
  const D e1x = load<D>(&l.px[1][i]) - x0, e1y = load<D>(&l.py[1][i]) - y0, e1z = load<D>(&l.pz[1][i]) - z0;
  const D e2x = load<D>(&l.px[2][i]) - x0, e2y = load<D>(&l.py[2][i]) - y0, e2z = load<D>(&l.pz[2][i]) - z0;
  const D nx = e1y * e2z - e2y * e1z, ny = e1z * e2x - e2z * e1x, nz = e1x * e2y - e2x * e1y;
  // backface.cpp's view facing: towards the viewer for an orthographic view, else the eye.
  const D dx = k.orthographic ? D{} + k.toward_viewer[0] : k.eye[0] - x0;
  const D dy = k.orthographic ? D{} + k.toward_viewer[1] : k.eye[1] - y0;
  const D dz = k.orthographic ? D{} + k.toward_viewer[2] : k.eye[2] - z0;
  const D f = nx * dx + ny * dy + nz * dz;
  const I cull = load<I>(&l.cull[i]);
  const I back = __builtin_convertvector(L(f <= 0.0), I), front = __builtin_convertvector(L(f >= 0.0), I);
  store(&l.culled[i], ((cull == 1) & back) | ((cull == 2) & front));  // -1 where culled
}

// triangle_setup.cpp: area2, mirroring and pixel bounds; the kernels' tier from the edge slopes.
// (The edge functions themselves follow from the snapped vertices: binned_edges_p.hpp.)
template <int W>
inline void edge_lanes(SetupLanes& l, int i, const Constants& k) {
  using L = typename Vec<W>::L;
  using I = typename Vec<W>::I;
  const I x0 = load<I>(&l.fx[0][i]), y0 = load<I>(&l.fy[0][i]);
  I x1 = load<I>(&l.fx[1][i]), y1 = load<I>(&l.fy[1][i]), x2 = load<I>(&l.fx[2][i]), y2 = load<I>(&l.fy[2][i]);
  const auto wide = [](I v) { return __builtin_convertvector(v, L); };
  // Coordinates are within +-2^29: differences fit int32, products int64.
  L area2 = wide(x1 - x0) * wide(y2 - y0) - wide(y1 - y0) * wide(x2 - x0);
  const L negative = area2 < 0;
  const I mirrored = __builtin_convertvector(negative, I);
  const I sx1 = mirrored ? x2 : x1, sy1 = mirrored ? y2 : y1;
  x2 = mirrored ? x1 : x2;
  y2 = mirrored ? y1 : y2;
  x1 = sx1;
  y1 = sy1;
  area2 = negative ? -area2 : area2;
  store(&l.mirrored[i], mirrored);
  store(&l.area2[i], area2);
  store(&l.sx[0][i], x0), store(&l.sx[1][i], x1), store(&l.sx[2][i], x2);
  store(&l.sy[0][i], y0), store(&l.sy[1][i], y1), store(&l.sy[2][i], y2);

  // first_pixel_at_or_after(f) = clamp(ceil(f 2^-S + size / 2 - 1 / 2), -1, size) is, exactly,
  // clamp(ceil((f + (size - 1) 2^(S-1)) / 2^S)): all terms are small dyadic numbers. Likewise
  // floor for last_pixel_at_or_before. (|f| + (size - 1) 2^(S-1) < 2^31.)
  const auto lo = [](I a, I b, I c) { const I m = a < b ? a : b; return m < c ? m : c; };
  const auto hi = [](I a, I b, I c) { const I m = a > b ? a : b; return m > c ? m : c; };
  const auto clamp = [](I v, std::int32_t size) { return v < -1 ? I{} - 1 : (v > size ? I{} + size : v); };
  const int s = k.subpixel_bits;
  const I first_x = clamp(-((-(lo(x0, x1, x2) + k.offset_x)) >> s), k.width_px);  // ceil(n / 2^s) = -floor(-n / 2^s)
  const I last_x = clamp((hi(x0, x1, x2) + k.offset_x) >> s, k.width_px);
  const I first_y = clamp(-((-(lo(y0, y1, y2) + k.offset_y)) >> s), k.height_px);
  const I last_y = clamp((hi(y0, y1, y2) + k.offset_y) >> s, k.height_px);
  const I min_x = first_x > 0 ? first_x : 0, max_x = last_x < k.max_x ? last_x : k.max_x;
  const I min_y = first_y > 0 ? first_y : 0, max_y = last_y < k.max_y ? last_y : k.max_y;
  store(&l.min_x[i], min_x), store(&l.max_x[i], max_x), store(&l.min_y[i], min_y), store(&l.max_y[i], max_y);
  store(&l.valid[i], __builtin_convertvector(area2 != 0, I) & (min_x <= max_x) & (min_y <= max_y));

  // Edge e runs from vertex e + 1 to vertex e + 2. The tier (binning.cpp, tier_of): reach =
  // max_e |a_e| (box width + 7 step) + |b_e| (box height + 7 step) bounds every edge value the
  // kernels compute.
  const I from_x[3] = {x1, x2, x0}, from_y[3] = {y1, y2, y0}, to_x[3] = {x2, x0, x1}, to_y[3] = {y2, y0, y1};
  const L reach_x = wide(hi(x0, x1, x2) - lo(x0, x1, x2)) + 7 * (std::int64_t{1} << s);
  const L reach_y = wide(hi(y0, y1, y2) - lo(y0, y1, y2)) + 7 * (std::int64_t{1} << s);
  // Sample of pixel (min_x, min_y): (2 p + 1 - size) 2^(S-1).
  const L sample_x = wide(2 * min_x + 1 - k.width_px) * (std::int64_t{1} << (s - 1));
  const L sample_y = wide(2 * min_y + 1 - k.height_px) * (std::int64_t{1} << (s - 1));
  L reach{};
  I e_first[3], a[3], b[3];
  for (int e = 0; e < 3; ++e) {
    const I dx = to_x[e] - from_x[e], dy = to_y[e] - from_y[e];
    a[e] = -dy;
    b[e] = dx;
    const L c = wide(dy) * wide(from_x[e]) - wide(dx) * wide(from_y[e]);
    // E at the first sample; kept only in tier 32, where it fits int32.
    e_first[e] = __builtin_convertvector(wide(a[e]) * sample_x + wide(b[e]) * sample_y + c, I);
    const L ax = wide(dy < 0 ? -dy : dy), bx = wide(dx < 0 ? -dx : dx);
    const L r = ax * reach_x + bx * reach_y;
    reach = r > reach ? r : reach;
  }
  const L tier = reach < (std::int64_t{1} << 31) ? L{} : (reach < (std::int64_t{1} << 53) ? L{} + 1 : L{} + 2);
  store(&l.tier[i], __builtin_convertvector(tier, I));
  // binned::Triangle::head: tier 32 starts from E, a, b; the others from the vertices.
  const I tier32 = __builtin_convertvector(tier == 0, I);
  const I vertex_x[3] = {x0, x1, x2}, vertex_y[3] = {y0, y1, y2};
  for (int e = 0; e < 3; ++e) {
    store(&l.head[e][i], tier32 ? e_first[e] : vertex_x[e]);
    store(&l.head[3 + e][i], tier32 ? a[e] : vertex_y[e]);
    store(&l.head[6 + e][i], tier32 ? b[e] : I{});
  }
}

// exact_plane_inv_w and the depth weights, in the setup order; the coarse depth bound z_bound.
template <int W>
inline void depth_lanes(SetupLanes& l, int i) {
  using D = typename Vec<W>::D;
  using F = typename Vec<W>::F;
  using L = typename Vec<W>::L;
  using I = typename Vec<W>::I;
  const L m = __builtin_convertvector(load<I>(&l.mirrored[i]), L);
  // u[i] = clip[mirrored && i > 0 ? 3 - i : i]; inv_w swapped the same way.
  const D u0x = load<D>(&l.ux[0][i]), u0y = load<D>(&l.uy[0][i]);
  const D a1x = load<D>(&l.ux[1][i]), a1y = load<D>(&l.uy[1][i]), a2x = load<D>(&l.ux[2][i]), a2y = load<D>(&l.uy[2][i]);
  const D u1x = m ? a2x : a1x, u1y = m ? a2y : a1y, u2x = m ? a1x : a2x, u2y = m ? a1y : a2y;
  const D b1 = load<D>(&l.iw[1][i]), b2 = load<D>(&l.iw[2][i]);
  const D w[3] = {load<D>(&l.iw[0][i]), m ? b2 : b1, m ? b1 : b2};
  // cross(a, b, px, py) = (b0 - a0) * (py - a1) - (b1 - a1) * (px - a0)
  const D area = (u1x - u0x) * (u2y - u0y) - (u1y - u0y) * (u2x - u0x);
  const L degenerate = ~((area > 0.0) | (area < 0.0));  // !(|area| > 0)
  const D area2 = to_double<W>(load<L>(&l.area2[i]));
  F max_weight{};
  for (int j = 0; j < 3; ++j) {
    const D px = __builtin_convertvector(load<I>(&l.sx[j][i]), D), py = __builtin_convertvector(load<I>(&l.sy[j][i]), D);
    const D l0 = ((u2x - u1x) * (py - u1y) - (u2y - u1y) * (px - u1x)) / area;
    const D l1 = ((u0x - u2x) * (py - u2y) - (u0y - u2y) * (px - u2x)) / area;
    const D l2 = 1.0 - l0 - l1;
    const D value = l0 * w[0] + l1 * w[1] + l2 * w[2];
    const D plane = degenerate ? w[j] : (value > 0.0 ? value : w[j]);
    const F weight = __builtin_convertvector(plane / area2, F);
    store(&l.dw[j][i], weight);
    max_weight = weight > max_weight ? weight : max_weight;
  }
  // binning.cpp depth_bound: max dw * area2 with margins, rounded up to float.
  const D bound = __builtin_convertvector(max_weight, D) * area2 * (1.0 + 0x1p-18) + 0x1p-125;
  F f = __builtin_convertvector(bound, F);
  const I below = __builtin_convertvector(__builtin_convertvector(f, D) < bound, I);
  f = (F)((I)f - below);  // one float ulp up where rounding went down (positive values)
  store(&l.z_bound[i], f);
}

// Point records (binned_triangle_p.hpp): a tier-32 triangle with at most 2 x 2 samples in its
// bounds gets their coverage (E_i >= bias_i, triangle_setup.hpp covers) and depth (inv_w_at:
// (dw0 f(E0) + dw1 f(E1)) + dw2 f(E2)) here. E fits int32 in tier 32 (within 7 pixels of the
// bounds), and int32 -> float rounds as the reference's int64 -> float.
template <int W>
inline void point_lanes(SetupLanes& l, int i, const Constants& k) {
  using F = typename Vec<W>::F;
  using I = typename Vec<W>::I;
  const I min_x = load<I>(&l.min_x[i]), max_x = load<I>(&l.max_x[i]);
  const I min_y = load<I>(&l.min_y[i]), max_y = load<I>(&l.max_y[i]);
  const I eligible = (load<I>(&l.valid[i]) != 0) & (load<I>(&l.tier[i]) == 0) & (max_x - min_x <= 1) & (max_y - min_y <= 1);
  bool any = false;
  for (int j = 0; j < W; ++j) any = any || eligible[j] != 0;
  if (!any) return;
  const std::int32_t step = std::int32_t{1} << k.subpixel_bits;
  I e[3], a_step[3], b_step[3], bias[3];
  F dw[3];
  for (int j = 0; j < 3; ++j) {
    e[j] = load<I>(&l.head[j][i]);
    // Lanes that are not eligible (other tiers) may hold edge steps whose products overflow
    // int32: zero them, so every lane computes in range (their results are discarded anyway).
    const I a = load<I>(&l.head[3 + j][i]) & eligible, b = load<I>(&l.head[6 + j][i]) & eligible;
    a_step[j] = a * step;  // |a| step <= reach < 2^31 in tier 32
    b_step[j] = b * step;
    bias[j] = 1 + ((a > 0) | ((a == 0) & (b > 0)));  // top or left edge: 0
    dw[j] = load<F>(&l.dw[j][i]);
  }
  I covered{};
  F depth[4];
  for (int s = 0; s < 4; ++s) {
    const int dx = s % 2, dy = s / 2;
    const I v0 = e[0] + a_step[0] * dx + b_step[0] * dy, v1 = e[1] + a_step[1] * dx + b_step[1] * dy,
            v2 = e[2] + a_step[2] * dx + b_step[2] * dy;
    const I inside = (v0 >= bias[0]) & (v1 >= bias[1]) & (v2 >= bias[2]) & (min_x + dx <= max_x) & (min_y + dy <= max_y);
    const F z = (dw[0] * __builtin_convertvector(v0, F) + dw[1] * __builtin_convertvector(v1, F)) +
                dw[2] * __builtin_convertvector(v2, F);
    depth[s] = inside ? z : F{};
    covered |= inside & (1 << s);
  }
  for (int s = 0; s < 4; ++s) store(&l.head[s][i], eligible ? (I)depth[s] : load<I>(&l.head[s][i]));
  store(&l.head[4][i], eligible ? covered : load<I>(&l.head[4][i]));
  store(&l.z_bound[i], eligible ? F{} - 1.0f : load<F>(&l.z_bound[i]));
}

template <int W>
void cull_all_lanes(SetupLanes& l, int n, const Constants& k) {
  static_assert(kLanes % W == 0);
  for (int i = 0; i < n; i += W) cull_lanes<W>(l, i, k);
}

template <int W>
void setup_lanes(SetupLanes& l, int n, const Constants& k) {
  static_assert(kLanes % W == 0);
  for (int i = 0; i < n; i += W) {
    edge_lanes<W>(l, i, k);
    depth_lanes<W>(l, i);
    point_lanes<W>(l, i, k);
  }
}

// view_transform.hpp to_clip (glm::dot order), clip_homogeneous.cpp outcode and plane_distance,
// fixed_point.hpp snap_to_fixed, for W vertices at a time (V = Vec<W>, or plain scalars with
// W = 1 for the tail). llrint of |v| < 2^51 under round-to-nearest-even equals
// (v + 1.5 * 2^52) - 1.5 * 2^52.
template <class D, class L>
inline void transform_lanes(D dx, D dy, D dz, const ViewConstants& k, D& ux, D& uy, D& iw, L& code) {
  dx = dx - k.eye[0];
  dy = dy - k.eye[1];
  dz = dz - k.eye[2];
  const D w = dx * k.forward[0] + dy * k.forward[1] + dz * k.forward[2];
  const auto bit = [](auto outside, int b) { return outside ? L{} + b : L{}; };
  if (k.orthographic) {
    // to_clip's orthographic point (x, y, 1, depth w); near and far bound the depth; the stored
    // value is fixed_point.hpp's stored_depth.
    const D x = (dx * k.right[0] + dy * k.right[1] + dz * k.right[2]) * k.scale_x;
    const D y = (dx * k.up[0] + dy * k.up[1] + dz * k.up[2]) * k.scale_y;
    code = bit(w - k.near < 0.0, 1) | bit(k.far - w < 0.0, 2) | bit(k.guard_x * 1.0 + x < 0.0, 4) |
           bit(k.guard_x * 1.0 - x < 0.0, 8) | bit(k.guard_y * 1.0 + y < 0.0, 16) | bit(k.guard_y * 1.0 - y < 0.0, 32);
    const auto inside = code == 0;
    ux = inside ? (x / 1.0) * k.fixed_per_ndc_x : D{} + 0.0;
    uy = inside ? -(y / 1.0) * k.fixed_per_ndc_y : D{} + 0.0;
    iw = inside ? 1.0 + (k.far - w) * k.inverse_depth_range : D{} + 1.0;
    return;
  }
  const D x = (dx * k.right[0] + dy * k.right[1] + dz * k.right[2]) * k.scale_x + k.shift_x * w;
  const D y = (dx * k.up[0] + dy * k.up[1] + dz * k.up[2]) * k.scale_y + k.shift_y * w;
  code = bit(w - k.near < 0.0, 1) | bit(k.far - w < 0.0, 2) | bit(k.guard_x * w + x < 0.0, 4) |
         bit(k.guard_x * w - x < 0.0, 8) | bit(k.guard_y * w + y < 0.0, 16) | bit(k.guard_y * w - y < 0.0, 32);
  const auto inside = code == 0;
  ux = inside ? (x / w) * k.fixed_per_ndc_x : D{} + 0.0;
  uy = inside ? -(y / w) * k.fixed_per_ndc_y : D{} + 0.0;
  iw = inside ? 1.0 / w : D{} + 1.0;
}

template <int W>
void transform_vertices(const double* xyz, std::size_t begin, std::size_t end, const ViewConstants& k,
                        ScreenVertex* screen, std::uint8_t* outcode) {
  using D = typename Vec<W>::D;
  using L = typename Vec<W>::L;
  constexpr double kRound = 0x1.8p52;
  std::size_t i = begin;
  for (; i + W <= end; i += W) {
    D px, py, pz;
    for (int j = 0; j < W; ++j) {  // de-interleave x y z
      px[j] = xyz[3 * (i + j)];
      py[j] = xyz[3 * (i + j) + 1];
      pz[j] = xyz[3 * (i + j) + 2];
    }
    D ux, uy, iw;
    L code;
    transform_lanes<D, L>(px, py, pz, k, ux, uy, iw, code);
    const D sx = (ux + kRound) - kRound, sy = (uy + kRound) - kRound;  // |ux| < 2^30 inside the guard band
    for (int j = 0; j < W; ++j) {
      screen[i + j] = {ux[j], uy[j], iw[j], static_cast<std::int32_t>(sx[j]), static_cast<std::int32_t>(sy[j])};
      outcode[i + j] = static_cast<std::uint8_t>(code[j]);
    }
  }
  for (; i < end; ++i) {  // the same operations one vertex at a time
    double ux, uy, iw;
    std::int64_t code;
    transform_lanes<double, std::int64_t>(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2], k, ux, uy, iw, code);
    screen[i] = {ux, uy, iw, static_cast<std::int32_t>((ux + kRound) - kRound), static_cast<std::int32_t>((uy + kRound) - kRound)};
    outcode[i] = static_cast<std::uint8_t>(code);
  }
}

}  // namespace
}  // namespace sightline::raster::lanes
