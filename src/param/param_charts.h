// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SRC_PARAM_PARAM_CHARTS_H
#define RESY_SRC_PARAM_PARAM_CHARTS_H

#include <ReSy/param/Corner_geometry.h>
#include <ReSy/surface/Surface.h>

#include <array>
#include <complex>
#include <cstdint>
#include <vector>

namespace ReSy {
namespace internal {

using Chart_point = std::array<double, 2>;

/*!
 * Per-triangle planar charts of a `Corner_geometry` in its face frames (see `Corner_geometry`):
 * corner 0 at the origin, corner 1 on the positive x axis, counter-clockwise in the stored order.
 * Unlike `topology/face_charts.h` (which reads a `Field_surface`), the corners of a vertex may sit
 * at different places in different triangles.
 */
class Param_charts
{
public:
  Param_charts(const Surface& surface, const Corner_geometry& geometry);

  std::size_t number_of_faces() const { return m_area.size(); }
  /// corner `k` of `f` in the chart of `f`
  const Chart_point& corner(std::uint32_t f, int k) const { return m_corner[3 * f + static_cast<std::uint32_t>(k)]; }
  /// the (unsigned) area of `f`
  double area(std::uint32_t f) const { return m_area[f]; }
  /// the Euclidean angle at corner `3f+k`
  double corner_angle(std::uint32_t c) const { return m_angle[c]; }
  /// the unit direction, as a complex number in the chart of the side's face, of the side's edge
  /// from its smaller to its larger vertex index
  std::complex<double> edge_direction(std::uint32_t side) const { return m_edge_direction[side]; }
  /// the 3D frame of `f`
  const Point_3d& e1(std::uint32_t f) const { return m_frame[2 * f]; }
  const Point_3d& e2(std::uint32_t f) const { return m_frame[2 * f + 1]; }

private:
  std::vector<Chart_point> m_corner;
  std::vector<double> m_area;
  std::vector<double> m_angle;
  std::vector<std::complex<double>> m_edge_direction;
  std::vector<Point_3d> m_frame;
};

} // namespace internal
} // namespace ReSy

#endif // RESY_SRC_PARAM_PARAM_CHARTS_H
