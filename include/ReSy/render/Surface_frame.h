// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_RENDER_SURFACE_FRAME_H
#define RESY_RENDER_SURFACE_FRAME_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/surface/Surface.h>
#include <ReSy/render/Camera.h>

#include <cstdint>
#include <limits>
#include <vector>

namespace ReSy {

/*!
 * \ingroup PkgReSyClasses
 * The visibility buffer of a rasterized soup: for every sample (pixel centre of `camera`'s raster)
 * the nearest triangle and its depth. It is what shading, line overlays, hidden-line removal for
 * hatching and image-space LIC all read. Rasterization ignores vertex order (both sides are
 * drawn) and is watertight (a sample on a shared edge belongs to exactly one triangle), and every
 * sample keeps the smallest (depth, face) pair, so the result is the same for any thread count and
 * for any stored vertex order of the triangles.
 */
struct Surface_frame
{
  static constexpr std::uint64_t empty_key = std::numeric_limits<std::uint64_t>::max();
  static constexpr std::uint32_t no_face = std::numeric_limits<std::uint32_t>::max();

  Camera camera;
  /// per sample, row-major: (depth key << 32) | face, or `empty_key`
  std::vector<std::uint64_t> keys;
  /// every soup point projected by `camera` (pixel x, y and depth)
  std::vector<Camera::Projection> projected;
  /// faces that are nearest at one sample at least
  std::size_t visible_faces = 0;

  int width() const { return camera.width; }
  int height() const { return camera.height; }
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * camera.width + x; }
  bool covered(std::size_t sample) const { return keys[sample] != empty_key; }
  std::uint32_t face(std::size_t sample) const
  {
    return keys[sample] == empty_key ? no_face : static_cast<std::uint32_t>(keys[sample] & 0xffffffffu);
  }
  /// the depth at a sample, +infinity where nothing was drawn
  double depth(std::size_t sample) const;
  /// the key a point at `depth` would have (smaller is nearer), for depth tests of overlays
  std::uint32_t depth_key(double depth) const;
};

/*!
 * \ingroup PkgReSyFunctions
 * rasterizes every triangle of `surface` (with three distinct vertices) into `frame` with
 * the given camera, using `threads` worker threads (0: the hardware concurrency, at most 8), each
 * owning a band of rows. Samples are pixel centres; edges are exact in 1/256-pixel fixed point
 * with a top-left tie rule.
 * \returns `Error_code::OK`, `ERROR_INVALID_ARGUMENT` for a raster of size 0 or above 65536 per
 * side, or `ERROR_NON_FINITE_COORDINATE` for a used point that projects to infinity or behind the eye
 */
Error_code rasterize_surface(const Surface& surface, const Camera& camera, Surface_frame& frame, int threads = 0);

} // namespace ReSy

#endif // RESY_RENDER_SURFACE_FRAME_H
