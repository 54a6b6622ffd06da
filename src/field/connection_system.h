// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_CONNECTION_SYSTEM_H
#define RESY_FIELD_CONNECTION_SYSTEM_H

// The free/constrained split of the connection Laplacian (and of the scalar Laplacian), as sparse
// systems for the solvers of linear_solver.h: used by the field solver and by singularity editing.
// Private to src/.

#include <ReSy/field/Field_surface.h>
#include <ReSy/field/connection_laplacian.h>

#include "field/linear_solver.h"

#include <complex>
#include <cstdint>
#include <vector>

namespace ReSy {
namespace internal {

/// The free unknowns of a split: `id[v]` numbers the free vertices (`Field_surface::invalid` for the others).
struct Free_vertices
{
  std::vector<std::uint32_t> id;
  std::uint32_t count = 0;
};

/// the free vertices numbered in vertex order
Free_vertices number_free_vertices(const std::vector<std::uint8_t>& is_free);

/// A system `A x_F = b` on the free unknowns (two per free vertex for the connection Laplacian:
/// `2 id[v]` and `2 id[v] + 1` hold the real and imaginary part of `u_v`; one for a scalar Laplacian).
struct Split_system
{
  Sparse_matrix lower; ///< lower triangle of A, compressed
  Eigen::VectorXd rhs; ///< b
};

/*
 * The real O(2) connection Laplacian of `Σ_e w_e |u_j − T_e(u_i)|²` split into free (F) and
 * constrained (C) vertices: `lower` = the lower triangle of `L_FF + diag(extra_diagonal) ⊗ I₂`
 * and `rhs` = `−L_FC x_C`, x_C the `values` of the constrained vertices (entries at free vertices
 * are not read). `extra_diagonal` is indexed by vertex (empty: none); zeros add no entry. The
 * Dirichlet (harmonic) extension of the constrained values solves `L_FF x_F = −L_FC x_C`.
 * Without `with_matrix` only `rhs` is computed (`lower` is left alone).
 */
void assemble_connection_system(const Field_surface& surface, int n, Laplacian_weights weights,
                                const Free_vertices& free, const std::vector<std::complex<double>>& values,
                                const std::vector<double>& extra_diagonal, Split_system& system,
                                bool with_matrix = true);

/*
 * The scalar Laplacian of `Σ_e w_e (x_j − x_i − g_e)²` over `edges` (e = (i, j) as in
 * `edge_vertices`), split the same way: `lower` = the lower triangle of `L_FF`, `rhs` = the
 * gradient terms `Σ ± w_e g_e` (`offsets[k]` for `edges[k]`; empty: all zero) minus `L_FC x_C`
 * (`values` at the constrained vertices). Edges with no free end are skipped.
 */
void assemble_scalar_system(const Field_surface& surface, Laplacian_weights weights,
                            const std::vector<std::uint32_t>& edges, const std::vector<double>& offsets,
                            const Free_vertices& free, const std::vector<double>& values, Split_system& system);

/// one factorization of `system.lower` (Eigen SimplicialLDLT, `ordering`) and x = A⁻¹ b; false if it fails
bool solve_split_system(const Split_system& system, Cholesky_ordering ordering, Eigen::VectorXd& x);

} // namespace internal
} // namespace ReSy

#endif // RESY_FIELD_CONNECTION_SYSTEM_H
