// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_REPAIR_INTERNAL_REPAIR_STEPS_H
#define RESY_REPAIR_INTERNAL_REPAIR_STEPS_H

#include <ReSy/Triangle_soup.h>

#include <cstdint>
#include <vector>

namespace ReSy {
namespace internal {

/*!
 * merges the points of `points`: always those with exactly equal coordinates, and when
 * `distance > 0` also those at distance at most `distance` (exact comparison), transitively. Writes
 * the class of every point to `point_class` (classes numbered in the order of their smallest
 * member) and the smallest member of each class to `representative`; returns the largest distance
 * from a point to its representative. Runs in O(n log n) plus the pairs of close points checked.
 */
double weld_points(const std::vector<Point_3d>& points, double distance, std::vector<std::uint32_t>& point_class,
                   std::vector<std::uint32_t>& representative);

/*!
 * pairs the faces around one edge so that the sheets continue: `angles[i]` is the direction (in
 * radians, any range) of face `i` around the edge. Pairs whose dihedral angle is closest to flat
 * (pi) are taken first; ties go to the smaller angles, then the smaller positions. Returns the
 * partner of every face, or -1 for the face left alone when their number is odd.
 */
std::vector<int> pair_faces_around_edge(const std::vector<double>& angles);

} // namespace internal
} // namespace ReSy

#endif // RESY_REPAIR_INTERNAL_REPAIR_STEPS_H
