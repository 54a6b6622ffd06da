// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_INTERNAL_GATHER_TRIANGLE_SOUP_H
#define RESY_INTERNAL_GATHER_TRIANGLE_SOUP_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>

#include <CGAL/number_utils.h>

#include <array>
#include <cstdint>

namespace ReSy {
namespace internal {

/// Copies a CGAL-style soup (points with x(), y(), z(); ranges of three indices) into the compiled
/// core's arrays, converting coordinates with `CGAL::to_double`. Returns `ERROR_DEGENERATE_POLYGON`
/// for a polygon that is not a triangle; indices are not checked (callers report them their way).
template <typename PointRange, typename TriangleRange>
Error_code gather_triangle_soup(const PointRange& points, const TriangleRange& triangles, Triangle_soup& soup)
{
  soup.points.clear();
  soup.triangles.clear();
  soup.points.reserve(points.size());
  for(const auto& p : points)
    soup.points.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
  soup.triangles.reserve(triangles.size());
  for(const auto& t : triangles) {
    Triangle_indices idx{};
    std::size_t n = 0;
    for(auto i : t) {
      if(n == 3)
        return Error_code::ERROR_DEGENERATE_POLYGON;
      idx[n++] = static_cast<std::uint32_t>(i);
    }
    if(n != 3)
      return Error_code::ERROR_DEGENERATE_POLYGON;
    soup.triangles.push_back(idx);
  }
  return Error_code::OK;
}

} // namespace internal
} // namespace ReSy

#endif // RESY_INTERNAL_GATHER_TRIANGLE_SOUP_H
