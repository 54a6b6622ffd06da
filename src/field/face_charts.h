// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_FACE_CHARTS_H
#define RESY_FIELD_FACE_CHARTS_H

// Private to the compiled core (the field, topology and render layers include it as
// "field/face_charts.h"): the planar chart of every triangle and the hinge map between the charts
// of neighbours, the geometry under every tracer (see surface_walker.h).

#include <ReSy/Triangle_soup.h>
#include <ReSy/field/Field_surface.h>
#include <ReSy/surface/Surface.h>

#include <array>
#include <cstdint>
#include <vector>

namespace ReSy {
namespace internal {

using Point_2d = std::array<double, 2>;

/// the exact sign of the orientation of `(p, q, r)` in the plane: +1 for a left turn
/// (counter-clockwise), −1 for a right turn, 0 when collinear. Filtered EPICK predicate, kept in
/// one translation unit so that the kernel headers stay out of the tracers.
int orientation_2(const Point_2d& p, const Point_2d& q, const Point_2d& r);

/// the face frame of `Field_surface` for the triangle `(p0, p1, p2)` as stored: `e1 = (p1−p0)/|p1−p0|`,
/// `n` from the stored order, `e2 = n × e1` (with the same fallbacks for degenerate triangles)
void face_frame(const Point_3d& p0, const Point_3d& p1, const Point_3d& p2, Vector_3d& e1, Vector_3d& e2);

/// the chart of a triangle in the frame `(e1, e2)` with origin at `p0`: `{(0, 0), (p1−p0)·(e1, e2), (p2−p0)·(e1, e2)}`
std::array<Point_2d, 3> chart_corners(const Point_3d& p0, const Point_3d& p1, const Point_3d& p2, const Vector_3d& e1,
                                      const Vector_3d& e2);

/// the point at barycentric coordinates `b` (weights of the stored vertices) of triangle `f`
inline Point_3d point_on(const Triangle_soup& soup, std::uint32_t f, const std::array<double, 3>& b)
{
  const auto& t = soup.triangles[f];
  Point_3d p{0., 0., 0.};
  for(int k = 0; k < 3; ++k)
    for(int d = 0; d < 3; ++d)
      p[d] += b[k] * soup.points[t[k]][d];
  return p;
}

/// twice the signed area of a chart triangle (rounded; decisions use `orientation_2`)
inline double twice_signed_area(const std::array<Point_2d, 3>& q)
{
  return (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[1][1] - q[0][1]) * (q[2][0] - q[0][0]);
}

/// the gradients of the three barycentric coordinates of a chart triangle (zero when its area is)
std::array<Point_2d, 3> barycentric_gradients(const std::array<Point_2d, 3>& q);

/*!
 * Per-triangle planar charts and the adjacency of triangle sides, without any orientation.
 * The chart of face `f` is its own frame (`face_frame()`, origin at vertex 0), so a chart
 * direction `(x, y)` has the face angle `atan2(y, x)` of the field layer, and a chart triangle
 * with positive area is counter-clockwise. Crossing side `3f+k` into the neighbour `g` uses the
 * hinge map: the component along the edge is kept and the in-plane perpendicular that leaves `f`
 * becomes the one that enters `g`. This is the unfolding of the pair `(f, g)` into one plane
 * followed by a rigid motion into `g`'s chart, and needs no normals, so it is the same across
 * orientation seams. Built from any `Surface` (a soup may have boundary and non-manifold edges:
 * they have no opposite side, and triangles with a repeated vertex have degenerate charts).
 */
class Face_charts
{
public:
  static constexpr std::uint32_t invalid = Surface::invalid;

  /// the charts of the soup's triangles, in the frames `face_frame()` computes
  explicit Face_charts(const Surface& surface);
  /// the charts in the frames of `surface` (the same definition), so that chart angles are the
  /// face angles of fields on it
  explicit Face_charts(const Field_surface& surface);

  const Surface& surface() const { return *m_surface; }
  std::size_t number_of_faces() const { return m_proper.size(); }
  /// vertex `k` of face `f` in the chart of `f` (vertex 0 is the origin)
  Point_2d corner(std::uint32_t f, int k) const
  {
    return k == 0 ? Point_2d{0., 0.} : m_corner[2 * f + static_cast<std::uint32_t>(k) - 1];
  }
  /// the three corners of the chart of `f`
  std::array<Point_2d, 3> corners(std::uint32_t f) const { return {{corner(f, 0), corner(f, 1), corner(f, 2)}}; }
  /// true if the chart triangle of `f` has a positive orientation (exact test)
  bool is_proper(std::uint32_t f) const { return m_proper[f] != 0; }
  /// the side of the other triangle on the (manifold, interior) edge under side `3f+k`, or
  /// `invalid` on a boundary or non-manifold edge
  std::uint32_t opposite_side(std::uint32_t side) const { return m_opposite[side]; }
  /// true if both triangles of the side's edge traverse it in the same direction (an orientation seam as stored)
  bool is_seam_side(std::uint32_t side) const;
  /// the same for an interior side whose opposite side `other` is known
  bool is_seam_side(std::uint32_t side, std::uint32_t other) const
  {
    const auto& t = m_surface->triangles();
    return t[side / 3][side % 3] == t[other / 3][other % 3];
  }

  Point_2d to_chart(std::uint32_t f, const std::array<double, 3>& b) const;
  /// barycentric coordinates of a chart point (not clamped; they sum to 1)
  std::array<double, 3> to_barycentric(std::uint32_t f, const Point_2d& x) const;
  /// the gradients of the three barycentric coordinates in the chart
  std::array<Point_2d, 3> barycentric_gradients(std::uint32_t f) const
  {
    return internal::barycentric_gradients(corners(f));
  }
  Point_3d point(std::uint32_t f, const std::array<double, 3>& b) const { return point_on(m_surface->soup(), f, b); }
  /// the 3D vector of a chart vector of `f`
  Vector_3d to_3d(std::uint32_t f, const Point_2d& d) const;
  /// the chart vector of the projection of a 3D vector into the plane of `f`
  Point_2d to_2d(std::uint32_t f, const Vector_3d& d) const;
  /// the hinge map across `side` (see the class comment): a chart vector of the side's face in
  /// the chart of the opposite face; `side` must be interior
  Point_2d hinge(std::uint32_t side, const Point_2d& d) const { return hinge(side, opposite_side(side), d); }
  /// the same with `other = opposite_side(side)` known
  Point_2d hinge(std::uint32_t side, std::uint32_t other, const Point_2d& d) const;
  /// barycentric coordinates in the opposite face `other / 3` (`other = opposite_side(side)`) of
  /// the point at parameter `s` along `side` (from `v_k` towards `v_{k+1}` of the side's face)
  std::array<double, 3> across(std::uint32_t side, std::uint32_t other, double s) const;

  /// the frame `(e1, e2)` of the chart of `f`
  void frame(std::uint32_t f, Vector_3d& e1, Vector_3d& e2) const;

private:
  const Surface* m_surface;
  const Field_surface* m_field_surface = nullptr; ///< whose frames the charts use, if any
  std::vector<Point_2d> m_corner;                 ///< corners 1 and 2 of every chart (frames are not stored)
  std::vector<std::uint32_t> m_opposite;          ///< `Soup_connectivity::opposite_side()` of every side
  std::vector<std::uint8_t> m_proper;
};

} // namespace internal
} // namespace ReSy

#endif // RESY_FIELD_FACE_CHARTS_H
