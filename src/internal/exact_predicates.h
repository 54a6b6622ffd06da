// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_INTERNAL_EXACT_PREDICATES_H
#define RESY_INTERNAL_EXACT_PREDICATES_H

#include <ReSy/Triangle_soup.h>

namespace ReSy {
namespace internal {

/// exact (filtered EPICK) test that three points are collinear, i.e. the triangle has zero area;
/// compiled in one translation unit so that CGAL's kernel headers stay out of the rest of the core
bool are_collinear(const Point_3d& p, const Point_3d& q, const Point_3d& r);

} // namespace internal
} // namespace ReSy

#endif // RESY_INTERNAL_EXACT_PREDICATES_H
