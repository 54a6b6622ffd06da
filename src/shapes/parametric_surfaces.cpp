// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/shapes/parametric_surfaces.h>

#include <cmath>

namespace ReSy {

namespace {

Point_3d normalized(const Point_3d& a)
{
  const double l = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  return {a[0] / l, a[1] / l, a[2] / l};
}

Point_3d cross(const Point_3d& a, const Point_3d& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

} // namespace

Point_3d disk_point(double r, double phi) { return {r * std::cos(phi), r * std::sin(phi), 0.}; }

Point_3d sphere_point(double u, double v)
{
  return {std::sin(v) * std::cos(u), std::sin(v) * std::sin(u), std::cos(v)};
}

Point_3d torus_point(double u, double v, double major_radius, double minor_radius)
{
  const double c = major_radius + minor_radius * std::cos(v);
  return {c * std::cos(u), c * std::sin(u), minor_radius * std::sin(v)};
}

Point_3d cylinder_point(double u, double v) { return {std::cos(u), std::sin(u), v}; }

Point_3d mobius_point(double u, double v)
{
  const double r = 1. + 0.5 * v * std::cos(0.5 * u);
  return {r * std::cos(u), r * std::sin(u), 0.5 * v * std::sin(0.5 * u)};
}

Point_3d klein_figure8_point(double u, double v, double major_radius)
{
  const double ch = std::cos(0.5 * u), sh = std::sin(0.5 * u);
  const double c = major_radius + ch * std::sin(v) - sh * std::sin(2. * v);
  return {c * std::cos(u), c * std::sin(u), sh * std::sin(v) + ch * std::sin(2. * v)};
}

Point_3d klein_bottle_point(double u, double v)
{
  const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
  const double c2 = cu * cu, c3 = c2 * cu, c4 = c2 * c2, c5 = c4 * cu, c6 = c4 * c2, c7 = c6 * cu;
  const double x = -2. / 15. * cu * (3. * cv - 30. * su + 90. * c4 * su - 60. * c6 * su + 5. * cu * cv * su);
  const double y = -1. / 15. * su *
                   (3. * cv - 3. * c2 * cv - 48. * c4 * cv + 48. * c6 * cv - 60. * su + 5. * cu * cv * su -
                    5. * c3 * cv * su - 80. * c5 * cv * su + 80. * c7 * cv * su);
  const double z = 2. / 15. * (3. + 5. * cu * su) * sv;
  return {x, y, z};
}

Point_3d boy_apery_point(double u, double v)
{
  const double a = 2. / 3., b = std::sqrt(2.);
  const double cu = std::cos(u), su = std::sin(u);
  const double d = b - std::sin(2. * u) * std::sin(3. * v); // >= sqrt(2) - 1 > 0
  const double x = a * (cu * std::cos(2. * v) + b * su * std::cos(v)) * cu / d;
  const double y = a * (cu * std::sin(2. * v) - b * su * std::sin(v)) * cu / d;
  const double z = b * cu * cu / d;
  return {x, y, z};
}

Point_3d boy_bryant_kusner_point(std::complex<double> w)
{
  const std::complex<double> w3 = w * w * w, w4 = w3 * w, w6 = w3 * w3;
  const std::complex<double> den = w6 + std::sqrt(5.) * w3 - 1.;
  // At the three poles of den the map tends to the origin (the inversion below of an infinite g).
  if(std::abs(den) < 1e-300)
    return {0., 0., 0.};
  const double g1 = -1.5 * std::imag(w * (1. - w4) / den);
  const double g2 = -1.5 * std::real(w * (1. + w4) / den);
  const double g3 = std::imag((1. + w6) / den) - 0.5;
  const double g = g1 * g1 + g2 * g2 + g3 * g3;
  return {g1 / g, g2 / g, g3 / g};
}

Point_3d roman_point(const Point_3d& p) { return {p[1] * p[2], p[0] * p[2], p[0] * p[1]}; }

Point_3d cross_cap_point(const Point_3d& p) { return {p[1] * p[2], 2. * p[0] * p[1], p[0] * p[0] - p[1] * p[1]}; }

Knot_frame torus_knot_frame(int p, int q, double major_radius, double minor_radius, double t)
{
  const double theta = p * t, phi = q * t;
  const double ct = std::cos(theta), st = std::sin(theta), cp = std::cos(phi), sp = std::sin(phi);
  const double c = major_radius + minor_radius * cp;
  Knot_frame f;
  f.point = {c * ct, c * st, minor_radius * sp};
  // c'(t) = p ∂θ + q ∂φ of the torus; both are orthogonal to the torus normal.
  f.tangent = normalized(
      {-p * c * st - q * minor_radius * sp * ct, p * c * ct - q * minor_radius * sp * st, q * minor_radius * cp});
  const Point_3d torus_normal = {cp * ct, cp * st, sp};
  f.binormal = normalized(cross(f.tangent, torus_normal));
  f.normal = cross(f.binormal, f.tangent);
  return f;
}

} // namespace ReSy
