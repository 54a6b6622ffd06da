// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TRIANGLE_SOUP_H
#define RESY_TRIANGLE_SOUP_H

#include <array>
#include <cstdint>
#include <vector>

namespace ReSy {

/// a point as three doubles; the compiled core works on these, CGAL facades convert
using Point_3d = std::array<double, 3>;

/// one triangle as three vertex indices, in the vertex order in which it was stored
using Triangle_indices = std::array<std::uint32_t, 3>;

/*!
 * \ingroup PkgReSyClasses
 * A triangle soup exactly as stored: points and triangles whose vertex order is kept. No
 * orientation is implied: two triangles sharing an edge may traverse it in the same direction
 * (a *seam as stored*). This is the input of every ReSy algorithm.
 */
struct Triangle_soup
{
  std::vector<Point_3d> points;
  std::vector<Triangle_indices> triangles;

  std::size_t number_of_points() const { return points.size(); }
  std::size_t number_of_triangles() const { return triangles.size(); }
};

} // namespace ReSy

#endif // RESY_TRIANGLE_SOUP_H
