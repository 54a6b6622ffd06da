// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_CURVATURE_FIELD_H
#define RESY_FIELD_CURVATURE_FIELD_H

#include <ReSy/Error_code.h>
#include <ReSy/field/Field_surface.h>
#include <ReSy/field/Reflection_field.h>
#include <ReSy/field/curvature_directions.h>
#include <ReSy/field/solve_reflection_field.h>

#include <complex>
#include <memory>
#include <string>
#include <vector>

namespace ReSy {

/// Which curvature directions a field follows (math.md §4.3). Each choice is orientation
/// independent: none of them asks which principal direction is the "maximal" one.
enum class Curvature_alignment
{
  AUTOMATIC = 0,         ///< `PRINCIPAL_CROSS` when 4 divides N, else `LARGEST_MAGNITUDE`
  PRINCIPAL_CROSS = 1,   ///< both principal directions (N a multiple of 4); weight |k_max − k_min|
  LARGEST_MAGNITUDE = 2, ///< the direction of the curvature of largest |k| (N even); weight ||k_max| − |k_min||
  SMALLEST_MAGNITUDE = 3 ///< the direction of the curvature of smallest |k| (N even); same weight
};

/// Knobs of `compute_curvature_aligned_field()`.
struct Curvature_field_options
{
  Field_options field; ///< N, weights, boundary condition (the eigensolver knobs are unused)
  Curvature_options curvature;
  Curvature_alignment alignment = Curvature_alignment::AUTOMATIC;
  /// μ in `(L + μ·diag(w)·M) x = μ·diag(w)·M·x*`, relative to the spectral scale `tr L / tr M`
  double alignment_weight = 1.;
  /// c in the vertex weight `w = a / (a + c·median(a))`, a the anisotropy: where the curvature is
  /// weak (a ≪ c·median) the field is smoothed rather than aligned; 0 gives w = 1 wherever a > 0
  double weak_anisotropy = 1.;
};

/// What `compute_curvature_aligned_field()` did.
struct Curvature_field_report
{
  Field_report solve;
  Curvature_alignment alignment = Curvature_alignment::AUTOMATIC; ///< the alignment actually used
  std::size_t estimated_vertices = 0;                             ///< vertices with a valid curvature fit
  std::size_t failed_vertices = 0;                                ///< used vertices whose fit failed (no target there)
  double median_anisotropy = 0.;
  double mu = 0.; ///< the absolute alignment weight
  double seconds_curvature = 0.;
  double seconds_solve = 0.;
};

/*!
 * \ingroup PkgReSyFunctions
 * the alignment target of every vertex (power representative in the vertex frame, unit modulus)
 * and its weight in [0, 1), from principal curvatures: for `PRINCIPAL_CROSS` the N-th power
 * `u* = (q/|q|)^(N/2) ` of the 2-direction tensor, i.e. the mean of `e^{iNψ_max}` and
 * `e^{iNψ_min}` (equal for exactly orthogonal directions); otherwise `e^{iNψ_a}` with `ψ_a` the
 * vertex angle of the chosen direction. Invalid fits get weight 0.
 * \returns `OK`, or `ERROR_INVALID_ARGUMENT` when the alignment does not suit N (odd N, or a
 * cross with N not a multiple of 4) or the sizes differ
 */
Error_code curvature_alignment_targets(const Field_surface& surface,
                                       const std::vector<Principal_curvatures>& curvatures, int n,
                                       Curvature_alignment alignment, double weak_anisotropy,
                                       std::vector<std::complex<double>>& targets, std::vector<double>& weights,
                                       double* median_anisotropy = nullptr, Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * computes an N-ReSy field aligned with the principal curvature directions: estimates them
 * (`estimate_principal_curvatures()`), turns them into soft constraints
 * (`curvature_alignment_targets()`) and minimizes the connection energy plus
 * `μ Σ_v w_v m_v |u_v − u*_v|²` with the field layer's solver (hard constraints from an `ALIGNED`
 * boundary are kept). A component without any anisotropic vertex gets the smoothest field.
 * \returns `OK`, `ERROR_INVALID_ARGUMENT` (no surface, bad options, alignment unsuited to N), or
 * `ERROR_CANNOT_SOLVE_LINEAR_SYSTEM`
 */
Error_code compute_curvature_aligned_field(const std::shared_ptr<const Field_surface>& surface,
                                           const Curvature_field_options& options, Reflection_field& field,
                                           Curvature_field_report& report, Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_FIELD_CURVATURE_FIELD_H
