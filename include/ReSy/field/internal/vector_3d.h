// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_INTERNAL_VECTOR_3D_H
#define RESY_FIELD_INTERNAL_VECTOR_3D_H

#include <ReSy/field/Field_surface.h>

#include <cmath>

namespace ReSy {
namespace internal {

inline Vector_3d sub(const Point_3d& a, const Point_3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vector_3d add(const Vector_3d& a, const Vector_3d& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vector_3d scale(const Vector_3d& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Vector_3d& a, const Vector_3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vector_3d cross(const Vector_3d& a, const Vector_3d& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vector_3d& a) { return std::sqrt(dot(a, a)); }
/// `a/|a|`, or false (and `a` unchanged) when the length is zero or the division overflows
inline bool normalize(Vector_3d& a)
{
  const double n = norm(a);
  if(!(n > 0.) || !std::isfinite(1. / n))
    return false;
  a = scale(a, 1. / n);
  return true;
}

} // namespace internal
} // namespace ReSy

#endif // RESY_FIELD_INTERNAL_VECTOR_3D_H
