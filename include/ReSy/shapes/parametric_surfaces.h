// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SHAPES_PARAMETRIC_SURFACES_H
#define RESY_SHAPES_PARAMETRIC_SURFACES_H

#include <ReSy/Triangle_soup.h>

#include <complex>

namespace ReSy {

/// \name Closed-form parametrizations of the canonical surfaces
/// Each function evaluates one formula of the design notes (math.md §8); `generate_shape()`
/// samples them on a grid. Angles are in radians.
/// @{

/// unit disk in the plane z = 0: radius `r` in [0,1], angle `phi`
Point_3d disk_point(double r, double phi);

/// unit sphere: longitude `u` in [0,2π], colatitude `v` in [0,π] (v = 0 is the north pole)
Point_3d sphere_point(double u, double v);

/// torus of revolution about the z axis: `u` around the axis, `v` around the tube
Point_3d torus_point(double u, double v, double major_radius, double minor_radius);

/// unit-radius cylinder about the z axis: angle `u`, height `v`
Point_3d cylinder_point(double u, double v);

/// Möbius band: r = 1 + (v/2)cos(u/2); (r cos u, r sin u, (v/2) sin(u/2)), u in [0,2π], v in [-1,1]
Point_3d mobius_point(double u, double v);

/// figure-8 Klein bottle with `major_radius` R > 2, u, v in [0,2π]; (2π, v) meets (0, -v)
Point_3d klein_figure8_point(double u, double v, double major_radius = 3.);

/// the classic "bottle" immersion of the Klein bottle, u in [0,π], v in [0,2π]; (π, v) meets (0, π - v)
Point_3d klein_bottle_point(double u, double v);

/// Boy's surface, Apéry form, u, v in [0,π]; u = π/2 maps to the origin
Point_3d boy_apery_point(double u, double v);

/// Boy's surface, Bryant–Kusner form, for `w` in the closed unit disk; w and -1/conj(w) have the
/// same image (so antipodal points of the unit circle meet). Returns the origin at the three poles.
Point_3d boy_bryant_kusner_point(std::complex<double> w);

/// Steiner's Roman surface F(p) = (yz, xz, xy) of a point `p` of the unit sphere (F(-p) = F(p))
Point_3d roman_point(const Point_3d& p);

/// the cross-cap F(p) = (yz, 2xy, x² - y²) of a point `p` of the unit sphere (F(-p) = F(p))
Point_3d cross_cap_point(const Point_3d& p);

/// a point of the (p,q) torus knot and an orthonormal frame along it
struct Knot_frame
{
  Point_3d point;
  Point_3d tangent;
  Point_3d normal;   ///< the normal of the torus carrying the knot (exactly periodic, never degenerate)
  Point_3d binormal; ///< tangent x normal
};

/// c(t) = ((R + r cos qt) cos pt, (R + r cos qt) sin pt, r sin qt), t in [0,2π], with its frame
Knot_frame torus_knot_frame(int p, int q, double major_radius, double minor_radius, double t);

/// @}

} // namespace ReSy

#endif // RESY_SHAPES_PARAMETRIC_SURFACES_H
