// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SRC_INTERNAL_TRIANGLE_INTERSECTION_H
#define RESY_SRC_INTERNAL_TRIANGLE_INTERSECTION_H

// Private to the compiled core: whether two triangles of a soup intersect, decided with CGAL's
// exact predicates (Epick), for degenerate triangles too. Used by count_self_intersections()
// (surface) and self-intersection control (design). Include only where CGAL's kernel is wanted.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>

namespace ReSy {
namespace internal {

using Intersection_kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

/// A triangle as the simplex it really spans: CGAL's triangle tests require non-degenerate input.
struct Simplex
{
  int dimension = 2; // 2 triangle, 1 segment, 0 point
  Intersection_kernel::Triangle_3 triangle;
  Intersection_kernel::Segment_3 segment;
  Intersection_kernel::Point_3 point;
};

inline Simplex make_simplex(const Intersection_kernel::Point_3& a, const Intersection_kernel::Point_3& b,
                            const Intersection_kernel::Point_3& c)
{
  using Point_3 = Intersection_kernel::Point_3;
  Simplex s;
  if(!CGAL::collinear(a, b, c)) {
    s.triangle = Intersection_kernel::Triangle_3(a, b, c);
    return s;
  }
  // Collinear: the lexicographic extremes are the segment's ends (exact comparisons).
  const Point_3* p[3] = {&a, &b, &c};
  const auto less = [](const Point_3* x, const Point_3* y) { return CGAL::compare_xyz(*x, *y) == CGAL::SMALLER; };
  const Point_3* lo = *std::min_element(p, p + 3, less);
  const Point_3* hi = *std::max_element(p, p + 3, less);
  if(*lo == *hi) {
    s.dimension = 0;
    s.point = *lo;
  } else {
    s.dimension = 1;
    s.segment = Intersection_kernel::Segment_3(*lo, *hi);
  }
  return s;
}

/// whether the two simplices share a point (exact)
inline bool intersect(const Simplex& x, const Simplex& y)
{
  if(x.dimension < y.dimension)
    return intersect(y, x);
  switch(x.dimension * 3 + y.dimension) {
  case 8: return CGAL::do_intersect(x.triangle, y.triangle);
  case 7: return CGAL::do_intersect(x.triangle, y.segment);
  case 6: return x.triangle.has_on(y.point);
  case 4: return CGAL::do_intersect(x.segment, y.segment);
  case 3: return x.segment.has_on(y.point);
  default: return x.point == y.point;
  }
}

} // namespace internal
} // namespace ReSy

#endif // RESY_SRC_INTERNAL_TRIANGLE_INTERSECTION_H
