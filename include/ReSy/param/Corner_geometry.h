// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_PARAM_CORNER_GEOMETRY_H
#define RESY_PARAM_CORNER_GEOMETRY_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/field/Field_surface.h>
#include <ReSy/surface/Surface.h>

#include <array>
#include <cstdint>
#include <vector>

namespace ReSy {

/*!
 * \ingroup PkgReSyClasses
 * The intrinsic geometry the parameterization layer works with: the position of every corner
 * `3f+k` of every triangle, in the stored vertex order. For a surface embedded by its points
 * (`corner_geometry(surface)`) corner `3f+k` sits at `points[triangles[f][k]]`. A quotient surface
 * (a flat Klein bottle unfolded in the plane, RP² as a hemicube modulo the antipodal map) may put
 * the corners of one vertex at different places in different triangles: only the triangles'
 * shapes matter, and they agree across every edge when the identifications are isometries
 * (`check_corner_geometry()`).
 *
 * **Face frame** of triangle `f` (the same as `Field_surface`'s): `e1 = (c1 − c0)/|c1 − c0|`,
 * `n = (c1 − c0) × (c2 − c0)` normalized (so it follows the stored order), `e2 = n × e1`. A tangent
 * direction of `f` has the angle `atan2(⟨d, e2⟩, ⟨d, e1⟩)`; the chart of `f` (corner `k` at
 * `(⟨c_k − c0, e1⟩, ⟨c_k − c0, e2⟩)`) is counter-clockwise.
 */
struct Corner_geometry
{
  /// per triangle, its three corners in stored order
  std::vector<std::array<Point_3d, 3>> corners;
};

/// the corner geometry of a surface embedded by its points
Corner_geometry corner_geometry(const Surface& surface);

/*!
 * \ingroup PkgReSyFunctions
 * checks that `geometry` fits `surface`: one entry per triangle, finite coordinates, and on every
 * manifold interior edge the same length in both triangles up to `relative_tolerance` times the
 * longer of the two.
 * \returns `OK` or `ERROR_INVALID_ARGUMENT` (size), `ERROR_NON_FINITE_COORDINATE`, with `detail`
 * naming the triangle or edge
 */
Error_code check_corner_geometry(const Surface& surface, const Corner_geometry& geometry,
                                 double relative_tolerance = 1e-9, Error_detail* detail = nullptr);

/// the 3D unit vector with angle `angle` in the face frame of triangle `f`
Vector_3d face_frame_direction(const Corner_geometry& geometry, std::uint32_t f, double angle);

} // namespace ReSy

#endif // RESY_PARAM_CORNER_GEOMETRY_H
