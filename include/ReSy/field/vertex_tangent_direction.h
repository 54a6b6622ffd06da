// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_VERTEX_TANGENT_DIRECTION_H
#define RESY_FIELD_VERTEX_TANGENT_DIRECTION_H

#include <ReSy/field/Reflection_field.h>

#include <cstdint>

namespace ReSy {

/// the shortest projection (of a unit vector) onto the plane of the lift normal that
/// `vertex_tangent_direction()` accepts before it takes a triangle's normal instead
constexpr double min_tangent_projection = 1e-3;

/*!
 * \ingroup PkgReSyFunctions
 * the field at vertex `v` as two unit 3D vectors, the form in which the CGAL facades write it:
 * `normal` is the lift normal of `v` (`vertex_lift_normal()`: the angle-weighted mean of the normals
 * of its fan, each taken with the fan's orientation), and `direction` is the first of the N
 * directions (`Reflection_field::member_directions(v)[0]`) projected onto the plane orthogonal to
 * `normal` and normalized. The N directions are `direction` rotated by `2πj/N` (j = 0..N−1) about
 * `normal` (or about `−normal`: the set is the same); they agree with `member_directions(v)` projected
 * onto that plane where the one-ring is planar, and otherwise up to the flattening of the one-ring
 * (the field lives in the flattened vertex frame, whose angles are the corner angles scaled by `2π/Θ_v`).
 * Where the lift normal vanishes (a folded star) or the first direction lies within
 * `min_tangent_projection` of it, `normal` is instead the normal of the fan triangle whose plane holds
 * the first direction, taken with the fan's orientation, and `direction` is that first direction.
 * \returns false for a vertex on no triangle (the outputs are then unchanged)
 */
bool vertex_tangent_direction(const Reflection_field& field, std::uint32_t v, Vector_3d& normal, Vector_3d& direction);

} // namespace ReSy

#endif // RESY_FIELD_VERTEX_TANGENT_DIRECTION_H
