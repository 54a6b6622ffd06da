// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_EIGENSOLVER_H
#define RESY_FIELD_EIGENSOLVER_H

// The smallest eigenpair of a generalized symmetric eigenproblem L x = λ M x (M diagonal), block by
// block, by LOBPCG on a preconditioner given by a Linear_solver. Private to src/.

#include <ReSy/Error_code.h>

#include "field/linear_solver.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <vector>

namespace ReSy {
namespace internal {

/// a block of consecutive rows that forms one independent eigenproblem (a component)
struct Block_range
{
  Eigen::Index begin;
  Eigen::Index size;
};

struct Eigensolver_options
{
  double tolerance = 1e-8; ///< relative residual `‖Lx − λMx‖_{M⁻¹} / (|λ| + ε)` that stops a block
  int max_iterations = 500;
  int block_size = 1;                 ///< vectors iterated together per block
  std::uint32_t seed = 1;             ///< seed of the Gaussian start vectors
  int preconditioner_iterations = 20; ///< CG steps per preconditioning (iterative solver only)
  /// start vectors (all rows, one per column; a block where a column is zero takes a random vector
  /// instead): the first Rayleigh–Ritz step runs over all of them and keeps the `block_size`
  /// smallest, so more columns than the block size let a start resolve close eigenvalues that a
  /// coarse approximation may have put in the wrong order; null: every start vector is random
  const Eigen::MatrixXd* start = nullptr;
  /// called after every iteration with (iteration, largest residual of the active blocks)
  std::function<void(int, double)> on_iteration;
};

struct Eigensolver_result
{
  Eigen::VectorXd first; ///< per block the M-normalized eigenvector of the smallest eigenvalue (rows outside blocks 0)
  /// per block its Ritz vectors by increasing Ritz value (`first` is column 0; a block with fewer
  /// Ritz vectors than the columns has zeros in the rest)
  Eigen::MatrixXd vectors;
  std::vector<double> lambdas;   ///< per block
  std::vector<double> residuals; ///< per block
  int iterations = 0;
};

/// inner tolerance of the iterative preconditioner of the eigensolver
constexpr double preconditioner_tolerance = 1e-2;

/// M-orthonormalizes the columns of S in place (Gram–Schmidt, twice) and drops columns whose
/// length falls below `drop` times their length before; returns the number of columns kept (moved
/// to the front). `companion` (same columns), if given, undergoes the same column operations.
int m_orthonormalize(Eigen::MatrixXd& S, const Eigen::VectorXd& m, Eigen::MatrixXd* companion = nullptr,
                     double drop = 1e-8);

/*
 * The smallest eigenpair of L x = λ M x on each block of rows, where `solver` holds
 * A = L + εM (ε = `shift`) and M = diag(`mass`), by the locally optimal block preconditioned
 * inverse iteration (LOBPCG) with A⁻¹ as the preconditioner: each step solves A W = R for the
 * residuals R = LX − MXΛ (one multi-column solve serves every block, A being block diagonal) and
 * takes the Rayleigh–Ritz optimum over span[X, W, P], P the previous update. It converges like
 * inverse iteration accelerated by the square root of the gap ratio, and a block of vectors
 * resolves (nearly) degenerate λ₁. A block stops when its residual is below the tolerance.
 * \returns `OK` (also when the cap was reached: compare the residuals with the tolerance) or
 * `ERROR_CANNOT_SOLVE_LINEAR_SYSTEM` when a solve or product gives non-finite values.
 */
Error_code smallest_eigenvectors(Linear_solver& solver, const Eigen::VectorXd& mass, double shift,
                                 const std::vector<Block_range>& ranges, const Eigensolver_options& options,
                                 Eigensolver_result& result, Error_detail* detail);

} // namespace internal
} // namespace ReSy

#endif // RESY_FIELD_EIGENSOLVER_H
