// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/render/Surface_frame.h>

#include "render/render_support.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace ReSy {

namespace {

constexpr int subpixel_bits = 8;
constexpr std::int64_t subpixel = 1 << subpixel_bits;

/// floor(v / 256) for any sign
std::int64_t floor_div(std::int64_t v) { return v >= 0 ? v / subpixel : -((-v + subpixel - 1) / subpixel); }

std::uint32_t float_bits(float f)
{
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

float bits_float(std::uint32_t b)
{
  float f;
  std::memcpy(&f, &b, sizeof f);
  return f;
}

} // namespace

namespace internal {

int render_thread_count(int threads)
{
  if(threads > 0)
    return std::min(threads, 64);
  const unsigned hw = std::thread::hardware_concurrency();
  return static_cast<int>(std::clamp(hw, 1u, 8u));
}

} // namespace internal

// Perspective keys store 1/depth (affine in screen space, so it interpolates exactly); larger is
// nearer, hence the complement. Orthographic keys store the depth itself. Both are positive floats,
// whose bit patterns order like their values.
std::uint32_t Surface_frame::depth_key(double depth) const
{
  if(camera.orthographic)
    return float_bits(static_cast<float>(std::max(depth, 0.)));
  return 0xffffffffu - float_bits(static_cast<float>(1. / depth));
}

double Surface_frame::depth(std::size_t sample) const
{
  if(keys[sample] == empty_key)
    return std::numeric_limits<double>::infinity();
  const std::uint32_t k = static_cast<std::uint32_t>(keys[sample] >> 32);
  if(camera.orthographic)
    return bits_float(k);
  return 1. / bits_float(0xffffffffu - k);
}

namespace {

/// The soup's points projected into the raster: fixed-point sample coordinates and depth values.
struct Projected_points
{
  std::vector<Camera::Projection> projected;
  std::vector<std::array<std::int64_t, 2>> fixed;
  std::vector<float> key_value;  ///< depth (orthographic) or 1/depth (perspective)
  std::vector<std::uint8_t> bad; ///< projects to infinity, too far out, or behind the eye
};

Projected_points project_points(const Triangle_soup& soup, const Camera& camera, int workers)
{
  const std::size_t n = soup.points.size();
  Projected_points out;
  out.projected.resize(n);
  out.fixed.resize(n);
  out.key_value.resize(n);
  out.bad.assign(n, 0);
  // The bound keeps every edge-function product inside int64.
  const double bound = 4.0 * std::max(camera.width, camera.height) + 1e6;
  internal::parallel_chunks(n, workers, [&](std::size_t begin, std::size_t end) {
    for(std::size_t i = begin; i < end; ++i) {
      const Camera::Projection q = camera.project(soup.points[i]);
      out.projected[i] = q;
      const bool ok = std::isfinite(q.x) && std::isfinite(q.y) && std::abs(q.x) < bound && std::abs(q.y) < bound &&
                      (camera.orthographic ? std::isfinite(q.depth) : q.depth > 0.);
      out.bad[i] = ok ? 0 : 1;
      if(ok) {
        out.fixed[i] = {std::llround(q.x * subpixel), std::llround(q.y * subpixel)};
        out.key_value[i] = static_cast<float>(camera.orthographic ? q.depth : 1. / q.depth);
      }
    }
  });
  return out;
}

/// Rasterizes triangle `f` (three distinct vertices `v`) into the rows [y_lo, y_hi] of `keys`,
/// keeping the smallest key per sample.
void rasterize_triangle(std::uint32_t f, std::array<std::uint32_t, 3> v, const Projected_points& points, int y_lo,
                        int y_hi, int W, bool ortho, std::uint64_t* keys)
{
  // Canonical vertex order: the raster must not depend on the stored order.
  std::sort(v.begin(), v.end());
  const auto& fixed = points.fixed;
  const std::int64_t x0 = fixed[v[0]][0], y0 = fixed[v[0]][1], x1 = fixed[v[1]][0], y1 = fixed[v[1]][1],
                     x2 = fixed[v[2]][0], y2 = fixed[v[2]][1];
  const std::int64_t ymin = std::min({y0, y1, y2}), ymax = std::max({y0, y1, y2});
  // Sample (i, j) sits at (256 i + 128, 256 j + 128).
  const int j0 = std::max(static_cast<int>(floor_div(ymin - subpixel / 2 + subpixel - 1)), y_lo);
  const int j1 = std::min(static_cast<int>(floor_div(ymax - subpixel / 2)), y_hi);
  if(j0 > j1)
    return;
  const std::int64_t xmin = std::min({x0, x1, x2}), xmax = std::max({x0, x1, x2});
  const int i0 = std::max(static_cast<int>(floor_div(xmin - subpixel / 2 + subpixel - 1)), 0);
  const int i1 = std::min(static_cast<int>(floor_div(xmax - subpixel / 2)), W - 1);
  if(i0 > i1)
    return;
  const std::int64_t area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0);
  if(area == 0)
    return; // seen edge-on
  const std::int64_t sign = area > 0 ? 1 : -1;
  // Edge k is opposite vertex k: w_k(p) = A_k px + B_k py + C_k, positive inside after the sign.
  const std::int64_t ex[3][2] = {{x1, y1}, {x2, y2}, {x0, y0}}, ey[3][2] = {{x2, y2}, {x0, y0}, {x1, y1}};
  std::int64_t A[3], B[3], C[3];
  for(int k = 0; k < 3; ++k) {
    const std::int64_t ax = ex[k][0], ay = ex[k][1], bx = ey[k][0], by = ey[k][1];
    A[k] = sign * (ay - by);
    B[k] = sign * (bx - ax);
    C[k] = sign * (ax * by - ay * bx);
    // Top-left rule: a sample exactly on an edge belongs to the triangle whose inward
    // gradient points right (or down when the edge is horizontal); the neighbour across has
    // the opposite gradient, so exactly one of the two owns it.
    if(!(A[k] > 0 || (A[k] == 0 && B[k] > 0)))
      C[k] -= 1;
  }
  const double inv_area = 1. / static_cast<double>(sign * area);
  const double q0 = points.key_value[v[0]], q1 = points.key_value[v[1]], q2 = points.key_value[v[2]];
  for(int j = j0; j <= j1; ++j) {
    const std::int64_t py = static_cast<std::int64_t>(j) * subpixel + subpixel / 2;
    const std::int64_t px0 = static_cast<std::int64_t>(i0) * subpixel + subpixel / 2;
    std::int64_t w0 = A[0] * px0 + B[0] * py + C[0];
    std::int64_t w1 = A[1] * px0 + B[1] * py + C[1];
    std::int64_t w2 = A[2] * px0 + B[2] * py + C[2];
    std::uint64_t* row = keys + static_cast<std::size_t>(j) * W;
    // Steps of one sample (a multiplication: shifting a negative value left is undefined).
    const std::int64_t s0 = A[0] * subpixel, s1 = A[1] * subpixel, s2 = A[2] * subpixel;
    for(int i = i0; i <= i1; ++i, w0 += s0, w1 += s1, w2 += s2) {
      if((w0 | w1 | w2) < 0)
        continue;
      // Barycentrics of the unbiased edge functions (the bias is below the float resolution).
      const double l0 = static_cast<double>(w0) * inv_area, l1 = static_cast<double>(w1) * inv_area,
                   l2 = static_cast<double>(w2) * inv_area;
      const float value = static_cast<float>(l0 * q0 + l1 * q1 + l2 * q2);
      const std::uint32_t depth_key =
          ortho ? float_bits(std::max(value, 0.f)) : 0xffffffffu - float_bits(std::max(value, 0.f));
      const std::uint64_t key = (static_cast<std::uint64_t>(depth_key) << 32) | f;
      if(key < row[i])
        row[i] = key;
    }
  }
}

} // namespace

Error_code rasterize_surface(const Surface& surface, const Camera& camera, Surface_frame& frame, int threads)
{
  if(camera.width <= 0 || camera.height <= 0 || camera.width > 65536 || camera.height > 65536)
    return Error_code::ERROR_INVALID_ARGUMENT;
  const Triangle_soup& soup = surface.soup();
  const int workers = internal::render_thread_count(threads);
  Projected_points points = project_points(soup, camera, workers);
  for(const auto& t : soup.triangles)
    if(internal::has_distinct_vertices(t) && (points.bad[t[0]] || points.bad[t[1]] || points.bad[t[2]]))
      return Error_code::ERROR_NON_FINITE_COORDINATE;

  Surface_frame result;
  result.camera = camera;
  const int W = camera.width, H = camera.height;
  result.keys.assign(static_cast<std::size_t>(W) * H, Surface_frame::empty_key);
  // Each worker owns a band of rows and walks all triangles, so writes never overlap.
  internal::parallel_chunks(static_cast<std::size_t>(H), workers, [&](std::size_t row_begin, std::size_t row_end) {
    for(std::uint32_t f = 0; f < soup.triangles.size(); ++f)
      if(internal::has_distinct_vertices(soup.triangles[f]))
        rasterize_triangle(f, soup.triangles[f], points, static_cast<int>(row_begin), static_cast<int>(row_end) - 1, W,
                           camera.orthographic, result.keys.data());
  });
  std::vector<std::uint8_t> visible(soup.triangles.size(), 0);
  for(const std::uint64_t key : result.keys)
    if(key != Surface_frame::empty_key)
      visible[key & 0xffffffffu] = 1;
  result.visible_faces = static_cast<std::size_t>(std::count(visible.begin(), visible.end(), 1));
  result.projected = std::move(points.projected);
  frame = std::move(result);
  return Error_code::OK;
}

} // namespace ReSy
