// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_RENDER_RENDER_SUPPORT_H
#define RESY_RENDER_RENDER_SUPPORT_H

// Private to the render layer (include as "render/render_support.h"): worker threads, the pixel
// footprint and the oriented normals that several of its sources share.

#include <ReSy/Triangle_soup.h>
#include <ReSy/render/Camera.h>
#include <ReSy/surface/Section.h>
#include <ReSy/surface/Surface.h>

#include "internal/geometry.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <system_error>
#include <thread>
#include <vector>

namespace ReSy {
namespace internal {

/// the worker count used for `threads` (0 = hardware concurrency, capped at 8)
int render_thread_count(int threads);

/// runs `body(begin, end)` on `count` contiguous chunks of [0, n) in parallel; deterministic work split
template <typename Body>
void parallel_chunks(std::size_t n, int count, const Body& body)
{
  if(count <= 1 || n < 2) {
    body(std::size_t(0), n);
    return;
  }
  std::vector<std::thread> workers;
  for(int t = 0; t < count; ++t) {
    const std::size_t begin = n * t / count, end = n * (t + 1) / count;
    try {
      workers.emplace_back([&body, begin, end] { body(begin, end); });
    } catch(const std::system_error&) {
      body(begin, end); // no thread available: do this chunk here
    }
  }
  for(auto& w : workers)
    w.join();
}

/// world length of one output pixel at `p` (the pixel footprint) for a camera scaled by `supersampling`
inline double footprint(const Camera& camera, int supersampling, const Point_3d& p)
{
  const double depth =
      camera.orthographic ? 1. : std::max(dot(sub(camera.to_camera_units(p), camera.eye), camera.forward), 1e-300);
  return camera.to_world_length(depth * supersampling / camera.scale);
}

/// true if the triangle has three distinct vertex indices
inline bool has_distinct_vertices(const Triangle_indices& t) { return t[0] != t[1] && t[1] != t[2] && t[0] != t[2]; }

/// joins segments between integer nodes into maximal chains: open chains run between nodes where
/// the number of segments is not two (in node order), the remaining segments form closed loops
/// (each repeats its first node at the end); every segment is in exactly one chain
std::vector<std::vector<std::uint32_t>> chain_segments(std::size_t nodes,
                                                       const std::vector<std::array<std::uint32_t, 2>>& segments);

/// one unit normal per cover vertex: the area-weighted normals of the copies around it in the
/// cover's consistent orientation (the two lifts of a base vertex get opposite normals)
std::vector<Point_3d> cover_vertex_normals(const Surface& surface);
/// per triangle, the unit normals at its three stored corners, oriented like its chosen copy:
/// the normals of the cover vertices that copy contains (zero for a triangle with a repeated vertex)
std::vector<std::array<Point_3d, 3>> oriented_corner_normals(const Surface& surface, const Section& section);

} // namespace internal
} // namespace ReSy

#endif // RESY_RENDER_RENDER_SUPPORT_H
