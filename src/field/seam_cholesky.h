// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_SEAM_CHOLESKY_H
#define RESY_FIELD_SEAM_CHOLESKY_H

// The complex Hermitian factorization of a connection Laplacian with a seam of handedness flips:
// CHOLMOD factors the complex-linear part with the seam vertices last, and the exact system is
// solved through the (small, dense, real) Schur complement on the seam. Private to src/field.

#include "field/linear_solver.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <cholmod.h>

#include <cstddef>
#include <vector>

namespace ReSy {
namespace internal {

/*
 * A real symmetric 2V×2V matrix A (lower triangle, vertex unknowns (2v, 2v+1)) written as
 * realform(H) + R: H is complex Hermitian V×V (the complex-linear part of each 2×2 block,
 * ((B₀₀ + B₁₁) + i(B₁₀ − B₀₁))/2), R the anti-linear rest [[p, q], [q, −p]], non-zero only on blocks
 * between `seam` vertices. A block that is exactly a rotation-scaling gives H its entries as they
 * are, so a matrix without flips has an empty seam and H is its exact complex form.
 */
struct Seam_split
{
  std::vector<int> column_begin, rows; ///< the lower triangle of H, compressed columns
  std::vector<double> values;          ///< H's entries, real and imaginary parts interleaved
  std::vector<int> seam;               ///< the vertices touching a block with R ≠ 0, ascending
  struct Rest
  {
    int row, column; ///< vertices, row ≥ column
    double p, q;
  };
  std::vector<Rest> rest; ///< the blocks of R on and below the diagonal
};

/// splits `lower` (2V×2V, compressed) as above; false (split left partly filled) once the seam has
/// more than `max_seam` vertices
bool split_seam(const Sparse_matrix& lower, std::size_t max_seam, Seam_split& split);

/*
 * Solves A x = b for A = realform(H) + R from one complex supernodal factorization P H Pᵀ = L Lᴴ
 * whose order puts the m seam vertices last. With L's trailing m×m block L_SS, the Schur
 * complement of A on the seam is Σ = realform(L_SS L_SSᴴ) + R_SS (2m×2m, real, dense, definite);
 * a solve is a forward solve with L, a dense solve with Σ on the seam rows and a backward solve
 * with Lᴴ. The factor costs what the flip-free complex form costs, plus O(m³) for Σ.
 */
class Seam_cholesky
{
public:
  explicit Seam_cholesky(cholmod_common& common)
    : m_common(common)
  {}
  ~Seam_cholesky();
  Seam_cholesky(const Seam_cholesky&) = delete;
  Seam_cholesky& operator=(const Seam_cholesky&) = delete;

  /// orders (METIS on the vertex graph away from the seam), factors and forms Σ; consumes `split`'s
  /// arrays. `seconds_ordering` receives the ordering and analysis time. False if A is not definite.
  bool factorize(Seam_split& split, double& seconds_ordering);
  /// X = A⁻¹ B (B and X real 2V×k); false on failure
  bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X);
  /// real numbers stored: the complex factor and Σ's triangle
  double factor_entries() const;
  std::size_t seam_size() const { return static_cast<std::size_t>(m_trailing.rows()); }

private:
  bool form_schur_complement(const Seam_split& split);

  cholmod_common& m_common;
  cholmod_factor* m_factor = nullptr;
  int m_interior = 0;                  ///< V − m: the factor's first rows
  std::vector<int> m_seam_position;    ///< per vertex its row in Σ / 2 (−1 off the seam)
  Eigen::MatrixXcd m_trailing;         ///< L_SS
  Eigen::LLT<Eigen::MatrixXd> m_schur; ///< Σ
};

} // namespace internal
} // namespace ReSy

#endif // RESY_FIELD_SEAM_CHOLESKY_H
