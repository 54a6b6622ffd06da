// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_SINGULARITIES_H
#define RESY_FIELD_SINGULARITIES_H

#include <ReSy/Error_code.h>
#include <ReSy/field/Reflection_field.h>

#include <array>
#include <cstdint>
#include <vector>

namespace ReSy {

/// A triangle whose index is nonzero.
struct Singularity
{
  std::uint32_t face = 0;
  int index_numerator = 0;                                     ///< k: the index is k/N
  std::array<double, 3> barycentric{{1. / 3, 1. / 3, 1. / 3}}; ///< the zero of the interpolated representative
  Point_3d position{{0., 0., 0.}};
  bool zero_inside = false; ///< false when the zero fell outside and was clamped (or the solve was singular)
};

/// Indices of a field, triangle by triangle, with the identities they satisfy.
struct Singularity_report
{
  int n = 0;
  std::vector<int> face_numerators;       ///< N·I(f) for every triangle
  std::vector<Singularity> singularities; ///< the triangles with N·I(f) ≠ 0, by face
  long numerator_sum = 0;                 ///< Σ_f N·I(f)
  long euler_characteristic = 0;          ///< V − E + F of the surface
  /// per boundary loop: (1/2π) Σ Δ over its edges, rounded: the turning of the field against the
  /// transport along the loop; `numerator_sum = N·χ + Σ boundary_turning` holds exactly
  std::vector<long> boundary_turning;
  long boundary_turning_sum = 0;
  double max_rounding_residual = 0.;         ///< largest |x − round(x)| of a triangle (and of a boundary loop)
  std::size_t inexact_faces = 0;             ///< triangles whose residual exceeds `index_rounding_tolerance`
  std::size_t substituted_zero_vertices = 0; ///< vertices with u = 0 exactly, read as direction 0
};

/// the rounding residual above which a triangle's index counts as inexact
constexpr double index_rounding_tolerance = 1e-9;

/*!
 * \ingroup PkgReSyFunctions
 * computes the index of every triangle (math.md §2.2, Palacios–Zhang / `computeFaceIndex`):
 * `N·I(f) = (N K_f + Σ_{3 edges} Δ_ij)/2π`, `K_f` from the flattened frames and
 * `Δ_ij = Arg(u_j conj(T_ij(u_i)))` taken in the handedness of `f` (seam-aware transport). Each `Δ`
 * is computed once per edge and enters its two triangles with opposite signs, so the numerators
 * sum to `N·χ` exactly on a closed surface, and to `N·χ + Σ boundary_turning` with boundary
 * (`boundary_turning` is 0 with the aligned boundary condition). The value is an integer up to
 * rounding noise; the residual is recorded. A representative that is exactly zero is read as
 * the direction 0 of its frame (a zero at a vertex has no index of its own).
 * \returns `OK`, or `ERROR_INVALID_ARGUMENT` for an empty field.
 */
Error_code compute_singularities(const Reflection_field& field, Singularity_report& report);

/// the zero of the linear interpolation of the face values of `f`, clamped into the triangle
std::array<double, 3> locate_zero_in_face(const Reflection_field& field, std::uint32_t f, bool& inside);

} // namespace ReSy

#endif // RESY_FIELD_SINGULARITIES_H
