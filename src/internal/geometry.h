// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SRC_INTERNAL_GEOMETRY_H
#define RESY_SRC_INTERNAL_GEOMETRY_H

// Private to the compiled core: the small vector helpers, pi and angle wrapping that every layer
// needs. Include as "internal/geometry.h" (src/ is a private include directory of every layer).

#include <ReSy/Triangle_soup.h>

#include <array>
#include <cmath>

namespace ReSy {
namespace internal {

constexpr double pi = 3.14159265358979323846;
constexpr double two_pi = 2 * pi;

using Vec3 = std::array<double, 3>;

inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline double distance(const Vec3& a, const Vec3& b) { return norm(sub(a, b)); }
/// `a + t (b − a)`
inline Vec3 lerp(const Vec3& a, const Vec3& b, double t)
{
  return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
}
/// `a/|a|`, or false (and `a` unchanged) when the length is zero or the division overflows
inline bool normalize(Vec3& a)
{
  const double n = norm(a);
  if(!(n > 0.) || !std::isfinite(1. / n))
    return false;
  a = scale(a, 1. / n);
  return true;
}
/// `a/|a|`, or `a` itself when its length is zero
inline Vec3 unit(const Vec3& a)
{
  const double n = norm(a);
  return n > 0. ? scale(a, 1. / n) : a;
}
/// the unnormalized normal `(p1 − p0) × (p2 − p0)` of a triangle in its stored order
inline Vec3 triangle_normal(const Point_3d& p0, const Point_3d& p1, const Point_3d& p2)
{
  return cross(sub(p1, p0), sub(p2, p0));
}

/// the angle in [0, 2π)
inline double wrap_to_two_pi(double a)
{
  a = std::fmod(a, two_pi);
  return a < 0 ? a + two_pi : a;
}
/// the angle in [−π, π] nearest to `a` modulo 2π
inline double wrap_angle(double a) { return a - two_pi * std::round(a / two_pi); }
/// the distance of two angles on the circle, in [0, π]
inline double circle_distance(double a, double b)
{
  const double d = wrap_to_two_pi(a - b);
  return d < two_pi - d ? d : two_pi - d;
}

} // namespace internal
} // namespace ReSy

#endif // RESY_SRC_INTERNAL_GEOMETRY_H
