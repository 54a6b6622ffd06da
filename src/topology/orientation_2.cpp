// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "topology/orientation_2.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace ReSy {
namespace internal {

int orientation_2(const Point_2d& p, const Point_2d& q, const Point_2d& r)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const CGAL::Orientation o = CGAL::orientation(K::Point_2(p[0], p[1]), K::Point_2(q[0], q[1]), K::Point_2(r[0], r[1]));
  return o == CGAL::LEFT_TURN ? 1 : (o == CGAL::RIGHT_TURN ? -1 : 0);
}

} // namespace internal
} // namespace ReSy
