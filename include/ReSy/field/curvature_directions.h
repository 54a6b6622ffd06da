// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_CURVATURE_DIRECTIONS_H
#define RESY_FIELD_CURVATURE_DIRECTIONS_H

#include <ReSy/Error_code.h>
#include <ReSy/field/Field_surface.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ReSy {

/*!
 * \ingroup PkgReSyClasses
 * Principal curvatures at one vertex, relative to `normal`: the normal of the vertex's lift (the
 * orientation of its frame, `Field_surface::vertex_lift()`). Reversing that normal swaps the
 * roles: `k_max ↔ −k_min` and `d_max ↔ d_min`, which is why only orientation-independent
 * quantities (|k|, `k_max − k_min`, the pair of directions) may drive anything global on a
 * non-orientable surface (math.md §4.2).
 */
struct Principal_curvatures
{
  double k_max = 0.; ///< k_max ≥ k_min
  double k_min = 0.;
  Vector_3d d_max{{0., 0., 0.}}; ///< unit tangent directions (defined up to sign)
  Vector_3d d_min{{0., 0., 0.}};
  Vector_3d normal{{0., 0., 0.}};
  bool valid = false;     ///< false for unused vertices and failed fits
  std::size_t points = 0; ///< neighbourhood size used by the fit
  int rings = 0;          ///< the rings gathered

  /// the curvature of largest magnitude and its direction (orientation independent)
  double k_largest_magnitude() const { return std::abs(k_max) >= std::abs(k_min) ? k_max : k_min; }
  const Vector_3d& d_largest_magnitude() const { return std::abs(k_max) >= std::abs(k_min) ? d_max : d_min; }
};

/// Knobs of `estimate_principal_curvatures()`.
struct Curvature_options
{
  int degree = 2;             ///< jet degree of the fit (1 to 4); the Monge form is of degree 2
  int min_rings = 2;          ///< rings gathered at least
  int max_rings = 6;          ///< rings gathered at most (low valence or boundaries grow the ring)
  std::size_t min_points = 0; ///< points needed; 0: max(12, 2·(d+1)(d+2)/2)
};

/*!
 * \ingroup PkgReSyFunctions
 * estimates the principal curvatures of every used vertex by fitting a jet
 * (`CGAL::Monge_via_jet_fitting`) to the vertex and its k-ring, gathered by mesh topology
 * (edges), never by Euclidean proximity: on immersions (Boy, Klein bottle) spatial neighbours may
 * lie on another sheet. The ring grows from `min_rings` until it holds `min_points` points or
 * reaches `max_rings`. The Monge normal is made to agree with the vertex lift's normal.
 * \returns `OK`, or `ERROR_INVALID_ARGUMENT` for options out of range; vertices whose fit fails
 * are marked invalid
 */
Error_code estimate_principal_curvatures(const Field_surface& surface, const Curvature_options& options,
                                         std::vector<Principal_curvatures>& curvatures, Error_detail* detail = nullptr);

/// the unit normal of the lift of `v`: the angle-weighted mean of its fan's face normals, each
/// taken with the fan's orientation (zero for an unused vertex or a flat-folded star)
Vector_3d vertex_lift_normal(const Field_surface& surface, std::uint32_t v);

} // namespace ReSy

#endif // RESY_FIELD_CURVATURE_DIRECTIONS_H
