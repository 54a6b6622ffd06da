// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TOPOLOGY_INTERNAL_ORIENTATION_2_H
#define RESY_TOPOLOGY_INTERNAL_ORIENTATION_2_H

#include <array>

namespace ReSy {
namespace internal {

using Point_2d = std::array<double, 2>;

/// the exact sign of the orientation of `(p, q, r)` in the plane: +1 for a left turn
/// (counter-clockwise), −1 for a right turn, 0 when collinear. Filtered EPICK predicate, kept in
/// one translation unit so that the kernel headers stay out of the tracer.
int orientation_2(const Point_2d& p, const Point_2d& q, const Point_2d& r);

} // namespace internal
} // namespace ReSy

#endif // RESY_TOPOLOGY_INTERNAL_ORIENTATION_2_H
