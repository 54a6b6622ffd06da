// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SRC_DESIGN_PLACEMENT_H
#define RESY_SRC_DESIGN_PLACEMENT_H

// Private to the design layer: the similarity transform that best maps a part's boundary onto a
// loop (Umeyama's least squares over every cyclic shift and both directions), and collar relaxation.

#include <ReSy/Triangle_soup.h>
#include <ReSy/design/self_intersection_control.h>

#include <array>
#include <cstdint>
#include <vector>

namespace ReSy {
namespace design_internal {

/// x -> scale R x + translation, with R a rotation
struct Similarity
{
  std::array<double, 9> rotation{{1., 0., 0., 0., 1., 0., 0., 0., 1.}}; ///< row-major
  double scale = 1.;
  Point_3d translation{0., 0., 0.};
  Point_3d apply(const Point_3d& x) const;
};

struct Boundary_fit
{
  Similarity transform;
  std::size_t shift = 0; ///< loop vertex i takes part boundary vertex (shift + direction i) mod m
  int direction = 1;     ///< +1 or -1
  double rms = 0.;       ///< root mean square distance of the mapped boundary to the loop
};

/// fits `part` (boundary points in order) onto `loop` (same count) over every cyclic shift and the
/// directions allowed (`direction` 0: both, +1 or -1: that one)
Boundary_fit fit_boundary(const std::vector<Point_3d>& part, const std::vector<Point_3d>& loop, int direction);

/// the Newell normal (area vector) and centroid of a closed polygon
void polygon_plane(const std::vector<Point_3d>& polygon, Point_3d& centroid, Point_3d& area_vector);

/// What `relax_vertices()` did.
struct Relax_result
{
  int iterations = 0; ///< iterations that moved the vertices
  int halvings = 0;   ///< steps shortened by self-intersection control
  int rejected = 0;   ///< steps rejected (then relaxation stops)
};

/*!
 * uniform Laplacian smoothing of the `movable` vertices of `soup` (explicit steps of size `step`,
 * neighbours through the soup's edges, orientation-free). With `allowed` (one flag per triangle), a
 * step that creates an intersecting pair with a triangle outside `allowed` is halved up to
 * `max_halvings` times, then rejected.
 */
Relax_result relax_vertices(Triangle_soup& soup, const std::vector<std::uint8_t>& movable, int iterations, double step,
                            const std::vector<std::uint8_t>* allowed, int max_halvings);

/// the pairs of `pairs_after` not in `pairs_before` with a triangle outside `allowed` (both sorted)
std::size_t new_pairs_outside(const std::vector<Face_pair>& pairs_before, const std::vector<Face_pair>& pairs_after,
                              const std::vector<std::uint8_t>& allowed);

} // namespace design_internal
} // namespace ReSy

#endif // RESY_SRC_DESIGN_PLACEMENT_H
