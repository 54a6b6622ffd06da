// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SRC_PARAM_PARAM_SOLVER_H
#define RESY_SRC_PARAM_PARAM_SOLVER_H

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <memory>

namespace ReSy {
namespace internal {

/// One sparse symmetric positive definite factorization, solved with many right-hand sides:
/// CHOLMOD's supernodal Cholesky when the layer was built with it, else Eigen's SimplicialLDLT.
class Param_spd_solver
{
public:
  Param_spd_solver();
  ~Param_spd_solver();
  Param_spd_solver(const Param_spd_solver&) = delete;
  Param_spd_solver& operator=(const Param_spd_solver&) = delete;

  /// factorizes `matrix` (both triangles stored); false on failure (not positive definite)
  bool factorize(const Eigen::SparseMatrix<double>& matrix);
  /// solves for every column of `rhs` at once
  Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs) const;
  /// true if CHOLMOD is used
  static bool uses_cholmod();

private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

} // namespace internal
} // namespace ReSy

#endif // RESY_SRC_PARAM_PARAM_SOLVER_H
