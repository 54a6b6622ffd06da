// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_CONNECTION_LAPLACIAN_H
#define RESY_FIELD_CONNECTION_LAPLACIAN_H

#include <ReSy/field/Field_surface.h>
#include <ReSy/field/Reflection_field.h>

#include <array>
#include <cstdint>
#include <vector>

namespace ReSy {

/// Edge weights of the connection Laplacian.
enum class Laplacian_weights
{
  COTAN = 0,  ///< `(cot α + cot β)/2`, clamped as `Field_surface::edge_cotan_weight()` says
  UNIFORM = 1 ///< 1 on every edge (robust on meshes with slivers, e.g. near pinch points)
};

/// one entry of a sparse matrix
struct Matrix_entry
{
  std::uint32_t row;
  std::uint32_t column;
  double value;
};

/// the weight of edge `e`
double edge_weight(const Field_surface& surface, std::uint32_t e, Laplacian_weights weights);

/// the 2×2 matrix `Q_e` (row-major) that maps `[Re u_i, Im u_i]` to the power representative seen
/// from `j`, for `e = (i, j)`, `i < j`: `R(exp(iNκ_e))`, times `C = diag(1, −1)` when the edge flips
std::array<double, 4> edge_transport_matrix(const Field_surface& surface, std::uint32_t e, int n);

/// `u_i` carried along `e` into the frame of its other endpoint (power representatives)
std::complex<double> transport_along_edge(const Field_surface& surface, std::uint32_t e, int n, std::uint32_t from,
                                          std::complex<double> u);

/*!
 * \ingroup PkgReSyFunctions
 * assembles the real 2V×2V O(2) connection Laplacian `L` of `Σ_e w_e |u_j − T_e(u_i)|²`
 * (math.md §1.3 applied to vertex frames): unknowns `2v` and `2v+1` hold the real and imaginary
 * part of `u_v`; blocks `L_ii += w I`, `L_jj += w I`, `L_ji −= w Q_e`, `L_ij −= w Q_eᵀ`. Both
 * triangles are written, duplicates are not summed. `mass` receives the vertex masses (the
 * diagonal of `M`, once per vertex; `M = diag(mass) ⊗ I₂`).
 */
void assemble_connection_laplacian(const Field_surface& surface, int n, Laplacian_weights weights,
                                   std::vector<Matrix_entry>& laplacian, std::vector<double>& mass);

/// `uᵀ L u` for the field's representatives
double connection_energy(const Reflection_field& field, Laplacian_weights weights);
/// `uᵀ M u`
double mass_norm_squared(const Reflection_field& field);

} // namespace ReSy

#endif // RESY_FIELD_CONNECTION_LAPLACIAN_H
