// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_PARAM_GRID_LINES_H
#define RESY_PARAM_GRID_LINES_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/param/Corner_geometry.h>
#include <ReSy/param/seamless_map.h>
#include <ReSy/surface/Surface.h>

#include <cstdint>
#include <vector>

namespace ReSy {

/// One piece of a grid line inside one triangle.
struct Grid_line_segment
{
  std::uint32_t face = 0;
  int family =
      0; ///< N = 4: 0 for `u ∈ Z`, 1 for `v ∈ Z`; N = 6: 0 for `a`, 1 for `b`, 2 for `a + b` (lattice coordinates)
  long value = 0;                            ///< the integer value of the family's coordinate on the line
  Point_3d a{{0., 0., 0.}}, b{{0., 0., 0.}}; ///< the ends on the triangle's sides (positions from `geometry`)
};

/*!
 * \ingroup PkgReSyFunctions
 * the grid lines of a seamless map on the surface: in every triangle, for every family of lattice
 * lines (see `Grid_line_segment::family`) and every integer value strictly between, or equal to, the
 * values at its corners, the segment where the line crosses the triangle (crossings found from the
 * exact corner values; the ends are interpolated in `geometry`). A line along a triangle side is
 * reported once, by the triangle of smaller index. Because the transitions map lattice lines to lattice
 * lines, the segments join across every cut edge: they draw the grid across the seam.
 * \returns `OK`, or `ERROR_INVALID_ARGUMENT` if `map` or `geometry` does not fit `surface`
 */
Error_code compute_grid_lines(const Surface& surface, const Corner_geometry& geometry, const Seamless_map& map,
                              std::vector<Grid_line_segment>& segments, Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_PARAM_GRID_LINES_H
