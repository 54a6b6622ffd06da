// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_SURFACE_WALKER_H
#define RESY_FIELD_SURFACE_WALKER_H

// Private to the compiled core: the one way ReSy moves a point straight along a triangulated
// surface, used by the streamline tracer (topology/) and the surface tracer of pictures (render/).

#include "field/face_charts.h"

#include <array>
#include <cstdint>

namespace ReSy {
namespace internal {

/// Where a walker is: a face, barycentric coordinates in it, the same point in the face's chart,
/// and the side `k` of the face it entered through (−1 once it has moved into the interior).
struct Walker_position
{
  std::uint32_t face = 0;
  std::array<double, 3> barycentric{{1. / 3, 1. / 3, 1. / 3}};
  Point_2d x{{0., 0.}};
  int entry = -1;
};

/// How a straight move leaves the face of a walker.
struct Walk_exit
{
  int side = -1;                               ///< local side k (edge v_k -> v_{k+1}), −1 if the move ends inside
  double s = 0.;                               ///< parameter of the crossing along the side
  double t = 0.;                               ///< distance along the ray to the crossing
  std::array<double, 3> on_edge{{0., 0., 0.}}; ///< barycentric coordinates of the crossing
  Point_2d crossing{{0., 0.}};                 ///< the crossing in the chart
  double travelled = 0.;                       ///< the chart distance to the crossing (at most the move)
};

/// What a walk ended with.
enum class Walk_event
{
  MOVED,           ///< the whole distance, or the crossing of `cross()`
  BOUNDARY,        ///< reached a boundary or non-manifold edge (the walker stops on it)
  DEGENERATE_FACE, ///< entered a triangle whose chart has no positive area
  STUCK            ///< no progress: the crossing budget ran out, or the carried direction vanished
};

/// parameters along an edge stay this far from its ends, so a walker never sits on a vertex
constexpr double walker_vertex_margin = 1e-7;

/*!
 * Moves points straight along the surface of a `Face_charts`: in a chart along a line, and across
 * an edge into the neighbouring chart with the direction carried by the hinge map. The decisions
 * (where a ray leaves a triangle) are exact orientation tests on chart coordinates; where it
 * leaves is computed from the barycentric coordinate that vanishes on the exit side. A crossing
 * is kept `walker_vertex_margin` (relative) away from the edge's ends. Directions are chart
 * vectors of the walker's face.
 */
class Surface_walker
{
public:
  /// `charts` must outlive the walker
  explicit Surface_walker(const Face_charts& charts)
    : m_charts(&charts)
  {}

  const Face_charts& charts() const { return *m_charts; }
  /// the walker at barycentric coordinates `b` of `face`, not on an entry side
  Walker_position position(std::uint32_t face, const std::array<double, 3>& b) const;
  /*!
   * the exit of the straight move from `p` along the unit chart vector `v` by `distance`: none
   * (`side` −1) when it ends inside the face. The entry side of `p` is skipped when `v` enters the
   * face there, and is the exit (at distance 0) when `v` points back out.
   */
  Walk_exit exit(const Walker_position& p, const Point_2d& v, double distance) const;
  /// moves `p` by `distance` along `v` inside its face (an exit of side −1); the coordinates are clamped
  void advance(Walker_position& p, const Point_2d& v, double distance) const;
  /*!
   * crosses the side of `exit`: `p` moves to the crossing in the neighbour, with that side as its
   * entry, and the chart vector `d` is carried there by the hinge map and normalized. Returns
   * `MOVED`; `BOUNDARY` when the side has no neighbour (`p` then stops at the crossing in its
   * face); `STUCK` when the carried vector cannot be normalized.
   */
  Walk_event cross(Walker_position& p, const Walk_exit& exit, Point_2d& d) const;
  /// forgets the entry side once the walker has moved off it into the interior
  static void settle(Walker_position& p)
  {
    if(p.entry >= 0 && p.barycentric[(p.entry + 2) % 3] > 0.)
      p.entry = -1;
  }
  /*!
   * walks the arc length `distance` along the unit chart vector `d` (a geodesic of the
   * triangulation), updating `p` and `d`. Stops with `BOUNDARY` on a boundary or non-manifold
   * edge, `DEGENERATE_FACE` in a triangle with a degenerate chart, `STUCK` after `max_crossings`
   * edge crossings.
   */
  Walk_event move(Walker_position& p, Point_2d& d, double distance, int max_crossings) const;

private:
  const Face_charts* m_charts;
};

inline double dot_2(const Point_2d& a, const Point_2d& b) { return a[0] * b[0] + a[1] * b[1]; }
/// `a + t v`
inline Point_2d add_scaled(const Point_2d& a, double t, const Point_2d& v)
{
  return {a[0] + t * v[0], a[1] + t * v[1]};
}

/// barycentric coordinates with negative entries set to zero and rescaled to sum 1 (the centroid
/// when nothing is left)
std::array<double, 3> clamp_barycentric(std::array<double, 3> b);

/// `a` scaled to unit length, or false (and `a` unchanged) when its length is zero or not finite
bool normalize_2(Point_2d& a);

} // namespace internal
} // namespace ReSy

#endif // RESY_FIELD_SURFACE_WALKER_H
