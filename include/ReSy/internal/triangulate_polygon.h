// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_INTERNAL_TRIANGULATE_POLYGON_H
#define RESY_INTERNAL_TRIANGULATE_POLYGON_H

#include <ReSy/Triangle_soup.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ReSy {
namespace internal {

/// appends the triangles of polygon `v[0..n)` (n >= 3) as every ReSy reader and the CGAL facade split
/// it: a quad along its shorter diagonal (both pairs keep the quad's direction), any other polygon as a
/// fan from its first vertex; the polygon's vertex order is kept. The indices are checked by the caller.
inline void append_triangulated(const std::uint32_t* v, std::size_t n, const std::vector<Point_3d>& points,
                                std::vector<Triangle_indices>& triangles)
{
  if(n == 4) {
    auto squared_distance = [&](std::uint32_t a, std::uint32_t b) {
      const double dx = points[a][0] - points[b][0], dy = points[a][1] - points[b][1], dz = points[a][2] - points[b][2];
      return dx * dx + dy * dy + dz * dz;
    };
    if(squared_distance(v[0], v[2]) <= squared_distance(v[1], v[3])) {
      triangles.push_back({v[0], v[1], v[2]});
      triangles.push_back({v[0], v[2], v[3]});
    } else {
      triangles.push_back({v[1], v[2], v[3]});
      triangles.push_back({v[3], v[0], v[1]});
    }
    return;
  }
  for(std::size_t i = 1; i + 1 < n; ++i)
    triangles.push_back({v[0], v[i], v[i + 1]});
}

} // namespace internal
} // namespace ReSy

#endif // RESY_INTERNAL_TRIANGULATE_POLYGON_H
