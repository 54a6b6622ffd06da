// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "internal/exact_predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace ReSy {
namespace internal {

bool are_collinear(const Point_3d& p, const Point_3d& q, const Point_3d& r)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  return CGAL::collinear(K::Point_3(p[0], p[1], p[2]), K::Point_3(q[0], q[1], q[2]), K::Point_3(r[0], r[1], r[2]));
}

} // namespace internal
} // namespace ReSy
