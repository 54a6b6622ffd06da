// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SURFACE_SELF_INTERSECTIONS_H
#define RESY_SURFACE_SELF_INTERSECTIONS_H

#include <ReSy/Triangle_soup.h>

#include <cstddef>

namespace ReSy {

/// The result of `count_self_intersections()`.
struct Self_intersection_report
{
  std::size_t intersecting_pairs = 0; ///< pairs of triangles sharing no vertex index that intersect
  bool embedded = true;               ///< true iff `intersecting_pairs == 0`
  double seconds = 0.;                ///< wall-clock time of the computation
};

/*!
 * \ingroup PkgReSyFunctions
 * counts the pairs of triangles of `soup` that share no vertex index and intersect (touching
 * counts), with exact predicates (`CGAL::do_intersect` on `Epick` triangles after a
 * `CGAL::box_self_intersection_d` broad phase). Pairs sharing a vertex or an edge are never
 * counted: neighbours always touch. A triangle whose corners are collinear (or repeat a vertex)
 * is tested as the segment or point it spans.
 *
 * An immersion such as a Klein bottle or Boy's surface gives a positive count; an embedded
 * surface gives 0 as long as only neighbours touch.
 */
Self_intersection_report count_self_intersections(const Triangle_soup& soup);

} // namespace ReSy

#endif // RESY_SURFACE_SELF_INTERSECTIONS_H
