// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TOPOLOGY_INTERNAL_FACE_CHARTS_H
#define RESY_TOPOLOGY_INTERNAL_FACE_CHARTS_H

#include <ReSy/field/Field_surface.h>
#include "topology/orientation_2.h"

#include <array>
#include <cstdint>
#include <vector>

namespace ReSy {
namespace internal {

/*!
 * Per-triangle planar charts and the adjacency of triangle sides, without any orientation.
 * The chart of face `f` is its own frame (`Field_surface::face_e1/e2`, origin at vertex 0), so a
 * chart direction `(x, y)` has the face angle `atan2(y, x)` of the field layer, and the chart
 * triangle is counter-clockwise. Crossing side `3f+k` into the neighbour `g` uses the hinge map:
 * the component along the edge is kept and the in-plane perpendicular that leaves `f` becomes the
 * one that enters `g`. This is the unfolding of the pair `(f, g)` into one plane followed by a
 * rigid motion into `g`'s chart, and needs no normals, so it is the same across orientation seams.
 */
class Face_charts
{
public:
  static constexpr std::uint32_t invalid = Field_surface::invalid;

  explicit Face_charts(const Field_surface& surface);

  const Field_surface& surface() const { return *m_surface; }
  std::size_t number_of_faces() const { return m_corner.size() / 3; }
  /// vertex `k` of face `f` in the chart of `f`
  const Point_2d& corner(std::uint32_t f, int k) const { return m_corner[3 * f + static_cast<std::uint32_t>(k)]; }
  /// true if the chart triangle of `f` has a positive orientation (exact test)
  bool is_proper(std::uint32_t f) const { return m_proper[f] != 0; }
  /// the side of the other triangle on the edge under side `3f+k`, or `invalid` on the boundary
  std::uint32_t opposite_side(std::uint32_t side) const { return m_opposite[side]; }
  /// true if both triangles of the side's edge traverse it in the same direction (an orientation seam as stored)
  bool is_seam_side(std::uint32_t side) const { return m_seam[side] != 0; }

  Point_2d to_chart(std::uint32_t f, const std::array<double, 3>& b) const;
  /// barycentric coordinates of a chart point (not clamped; they sum to 1)
  std::array<double, 3> to_barycentric(std::uint32_t f, const Point_2d& x) const;
  /// the gradients of the three barycentric coordinates in the chart
  std::array<Point_2d, 3> barycentric_gradients(std::uint32_t f) const;
  Point_3d point(std::uint32_t f, const std::array<double, 3>& b) const;
  /// the 3D vector of a chart vector of `f`
  Vector_3d to_3d(std::uint32_t f, const Point_2d& d) const;
  /// the chart vector of the projection of a 3D vector into the plane of `f`
  Point_2d to_2d(std::uint32_t f, const Vector_3d& d) const;
  /// the hinge map across `side` (see the class comment): a chart vector of the side's face in
  /// the chart of the opposite face; `side` must be interior
  Point_2d hinge(std::uint32_t side, const Point_2d& d) const;
  /// barycentric coordinates in the opposite face of the point at parameter `s` along `side`
  /// (from `v_k` towards `v_{k+1}` of the side's face)
  std::array<double, 3> across(std::uint32_t side, double s) const;

private:
  const Field_surface* m_surface;
  std::vector<Point_2d> m_corner;
  std::vector<std::uint8_t> m_proper;
  std::vector<std::uint32_t> m_opposite;
  std::vector<std::uint8_t> m_seam;
};

} // namespace internal
} // namespace ReSy

#endif // RESY_TOPOLOGY_INTERNAL_FACE_CHARTS_H
