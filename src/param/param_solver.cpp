// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "param/param_solver.h"

#if defined(RESY_PARAM_HAS_CHOLMOD)
#include <Eigen/CholmodSupport>
#endif
#include <Eigen/SparseCholesky>

namespace ReSy {
namespace internal {

struct Param_spd_solver::Impl
{
#if defined(RESY_PARAM_HAS_CHOLMOD)
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> solver;
#else
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
#endif
};

Param_spd_solver::Param_spd_solver()
  : m_impl(new Impl)
{}
Param_spd_solver::~Param_spd_solver() = default;

bool Param_spd_solver::factorize(const Eigen::SparseMatrix<double>& matrix)
{
  m_impl->solver.compute(matrix);
  return m_impl->solver.info() == Eigen::Success;
}

Eigen::MatrixXd Param_spd_solver::solve(const Eigen::MatrixXd& rhs) const { return m_impl->solver.solve(rhs); }

bool Param_spd_solver::uses_cholmod()
{
#if defined(RESY_PARAM_HAS_CHOLMOD)
  return true;
#else
  return false;
#endif
}

} // namespace internal
} // namespace ReSy
