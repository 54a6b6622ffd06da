// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_DESIGN_SELF_INTERSECTION_CONTROL_H
#define RESY_DESIGN_SELF_INTERSECTION_CONTROL_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>

#include <array>
#include <cstdint>
#include <vector>

namespace ReSy {

class Surface;
class Section;

/// Two triangles of a soup that intersect, `first < second`.
struct Face_pair
{
  std::uint32_t first = 0, second = 0;
  bool operator<(const Face_pair& o) const { return first < o.first || (first == o.first && second < o.second); }
  bool operator==(const Face_pair& o) const { return first == o.first && second == o.second; }
};

/*!
 * \ingroup PkgReSyFunctions
 * the pairs of triangles that share no vertex index and intersect (touching counts), decided with
 * exact predicates (`CGAL::do_intersect` on `Epick` triangles, a triangle with collinear corners
 * tested as its segment) after a box broad phase; the pairs `count_self_intersections()` counts.
 * With `subset` (one flag per triangle), only pairs with at least one flagged triangle are listed.
 * `points` must be finite. The result is sorted.
 */
void find_intersecting_pairs(const std::vector<Point_3d>& points, const std::vector<Triangle_indices>& triangles,
                             std::vector<Face_pair>& pairs, const std::vector<std::uint8_t>* subset = nullptr);

/// the number of `pairs` with a triangle outside `allowed` (one flag per triangle)
std::size_t count_pairs_outside(const std::vector<Face_pair>& pairs, const std::vector<std::uint8_t>& allowed);

/*!
 * \ingroup PkgReSyFunctions
 * an allowed set for self-intersection control: the triangles within `rings` rings (sharing a
 * vertex, repeatedly) of the seam edges of `section`
 */
std::vector<std::uint8_t> faces_near_seam(const Surface& surface, const Section& section, int rings);

/*!
 * \ingroup PkgReSyFunctions
 * an allowed set: the triangles in an intersecting pair (the double curve as it is) and those within
 * `rings` rings of them
 */
std::vector<std::uint8_t> faces_near_double_curve(const Surface& surface, int rings);

/// one segment of the double curve: where two triangles of an intersecting pair meet
struct Double_curve_segment
{
  Face_pair faces;
  std::array<Point_3d, 2> ends; ///< equal for a pair that touches in a point
};

/*!
 * \ingroup PkgReSyFunctions
 * the double curve of a soup as the segments in which its intersecting pairs meet (CGAL's
 * `intersection` of the two `Epick` triangles, reduced to its two farthest points when it is a
 * polygon of coplanar triangles), one per pair of `find_intersecting_pairs()`
 */
void double_curve_segments(const Triangle_soup& soup, std::vector<Double_curve_segment>& segments);

/// How far the double curve lies from the seam (the paper's "self-intersections match the seams").
struct Curve_seam_distance
{
  std::size_t curve_segments = 0; ///< segments of the double curve
  std::size_t seam_edges = 0;
  double curve_to_seam_max = 0.;  ///< largest distance from a sample of the double curve to the seam
  double curve_to_seam_mean = 0.; ///< mean of those distances (samples uniform along the curve)
  double seam_to_curve_max = 0.;  ///< largest distance from a sample of the seam to the double curve
  double seam_to_curve_mean = 0.;
  double hausdorff = 0.;         ///< the larger of the two maxima
  double bounding_diagonal = 0.; ///< of the surface, the natural unit of the distances
};

/*!
 * \ingroup PkgReSyFunctions
 * measures the distance between the double curve of `surface` and the seam of `section`, sampling
 * both at `samples_per_segment` points per segment and edge (distances to segments are exact
 * point–segment distances in doubles). Both sets empty: all zero; one empty: infinite distances.
 */
Curve_seam_distance double_curve_seam_distance(const Surface& surface, const Section& section,
                                               int samples_per_segment = 4);

} // namespace ReSy

#endif // RESY_DESIGN_SELF_INTERSECTION_CONTROL_H
