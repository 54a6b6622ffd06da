// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "field/eigensolver.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace ReSy {
namespace internal {

int m_orthonormalize(Eigen::MatrixXd& S, const Eigen::VectorXd& m)
{
  int kept = 0;
  for(Eigen::Index j = 0; j < S.cols(); ++j) {
    const double original = std::sqrt(S.col(j).cwiseAbs2().dot(m));
    if(!(original > 0.) || !std::isfinite(original))
      continue;
    for(int pass = 0; pass < 2; ++pass)
      for(int i = 0; i < kept; ++i)
        S.col(j) -= S.col(i).dot(m.cwiseProduct(S.col(j))) * S.col(i);
    const double length = std::sqrt(S.col(j).cwiseAbs2().dot(m));
    if(!(length > 1e-8 * original))
      continue;
    S.col(kept) = S.col(j) / length;
    ++kept;
  }
  return kept;
}

namespace {

/*
 * The state of the block LOBPCG: per block q the Ritz vectors X (p[q] columns), L·X, the previous
 * update P and L·P, the Ritz values θ. L·S is recomputed after every orthonormalization (tracking
 * it through Gram–Schmidt loses accuracy when W is nearly in span X, the classic LOBPCG breakdown).
 */
class Block_lobpcg
{
public:
  Block_lobpcg(Linear_solver& solver, const Eigen::VectorXd& mass, double shift, const std::vector<Block_range>& ranges,
               const Eigensolver_options& options)
    : m_solver(solver)
    , m_mass(mass)
    , m_shift(shift)
    , m_ranges(ranges)
    , m_options(options)
    , m_blocks(ranges.size())
  {}

  Error_code run(Eigensolver_result& result, Error_detail* detail);

private:
  Eigen::MatrixXd apply_l(const Eigen::MatrixXd& Y) const
  {
    Eigen::MatrixXd AY = m_solver.apply(Y);
    return AY - m_shift * (m_mass.asDiagonal() * Y);
  }
  Error_code start(Error_detail* detail);
  /// the orthonormal basis of [X, W, P] of block q; `x_columns` receives how many columns span X
  Eigen::MatrixXd search_basis(std::size_t q, const Eigen::MatrixXd* W, int& x_columns) const;
  /// one Rayleigh–Ritz step for the active blocks over S_q = [X, W, P] (W, P optional)
  Error_code rayleigh_ritz(const Eigen::MatrixXd* W, Error_detail* detail);
  void ritz_update(std::size_t q, const Eigen::MatrixXd& S, const Eigen::MatrixXd& LS, int x_columns, bool with_w);
  /// residuals of the first Ritz pair of every active block (blocks that converge are retired); true when all are done
  bool residuals(Eigen::MatrixXd& R);

  Linear_solver& m_solver;
  const Eigen::VectorXd& m_mass;
  double m_shift;
  const std::vector<Block_range>& m_ranges;
  const Eigensolver_options& m_options;
  std::size_t m_blocks;
  std::vector<int> m_p; // Ritz vectors per block
  int m_pmax = 1;
  Eigen::MatrixXd m_X, m_LX, m_P, m_LP;
  std::vector<int> m_p_columns; // columns of P in use per block
  std::vector<Eigen::VectorXd> m_theta;
  std::vector<double> m_lambdas, m_residuals;
  std::vector<std::uint8_t> m_active;
};

Error_code Block_lobpcg::start(Error_detail* detail)
{
  const Eigen::Index rows = m_mass.size();
  m_p.assign(m_blocks, 1);
  m_pmax = 1;
  for(std::size_t q = 0; q < m_blocks; ++q) {
    m_p[q] =
        static_cast<int>(std::max<Eigen::Index>(1, std::min<Eigen::Index>(m_options.block_size, m_ranges[q].size / 3)));
    m_pmax = std::max(m_pmax, m_p[q]);
  }
  // Start: deterministic Gaussian vectors after one inverse iteration.
  std::mt19937 rng(m_options.seed);
  std::normal_distribution<double> normal(0., 1.);
  m_X = Eigen::MatrixXd::Zero(rows, m_pmax);
  for(std::size_t q = 0; q < m_blocks; ++q)
    for(Eigen::Index r = 0; r < m_ranges[q].size; ++r)
      for(int k = 0; k < m_p[q]; ++k)
        m_X(m_ranges[q].begin + r, k) = normal(rng);
  if(m_solver.is_direct()) {
    Eigen::MatrixXd Y;
    if(!m_solver.solve(m_mass.asDiagonal() * m_X, Y, 0., 0, 0.))
      return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail,
                            "the inverse iteration produced non-finite values");
    m_X = Y;
  }
  m_LX = Eigen::MatrixXd::Zero(rows, m_pmax);
  m_P = Eigen::MatrixXd::Zero(rows, m_pmax);
  m_LP = Eigen::MatrixXd::Zero(rows, m_pmax);
  m_p_columns.assign(m_blocks, 0);
  m_theta.assign(m_blocks, Eigen::VectorXd());
  m_lambdas.assign(m_blocks, 0.);
  m_residuals.assign(m_blocks, std::numeric_limits<double>::infinity());
  m_active.assign(m_blocks, 1);
  return Error_code::OK;
}

Eigen::MatrixXd Block_lobpcg::search_basis(std::size_t q, const Eigen::MatrixXd* W, int& x_columns) const
{
  const Block_range& r = m_ranges[q];
  const int p = m_p[q];
  const int pw = W ? p : 0, pp = W ? m_p_columns[q] : 0;
  Eigen::MatrixXd S(r.size, p + pw + pp);
  S.leftCols(p) = m_X.block(r.begin, 0, r.size, p);
  if(W) {
    S.middleCols(p, pw) = W->block(r.begin, 0, r.size, pw);
    S.rightCols(pp) = m_P.block(r.begin, 0, r.size, pp);
  }
  const Eigen::VectorXd m = m_mass.segment(r.begin, r.size);
  // X first, so that the columns after x_columns span what is new.
  Eigen::MatrixXd Xpart = S.leftCols(p);
  x_columns = m_orthonormalize(Xpart, m);
  S.leftCols(p) = Xpart;
  const int k = m_orthonormalize(S, m);
  S.conservativeResize(Eigen::NoChange, k);
  return S;
}

void Block_lobpcg::ritz_update(std::size_t q, const Eigen::MatrixXd& S, const Eigen::MatrixXd& LS, int x_columns,
                               bool with_w)
{
  const Block_range& r = m_ranges[q];
  const auto k = S.cols();
  Eigen::MatrixXd H = S.transpose() * LS;
  H = (0.5 * (H + H.transpose())).eval();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ritz_solver(H);
  const int keep = static_cast<int>(std::min<Eigen::Index>(k, m_p[q]));
  const Eigen::MatrixXd C = ritz_solver.eigenvectors().leftCols(keep);
  m_theta[q] = ritz_solver.eigenvalues().head(keep);
  if(with_w && k > x_columns) {
    const auto extra = k - x_columns;
    m_P.block(r.begin, 0, r.size, keep) = S.middleCols(x_columns, extra) * C.bottomRows(extra);
    m_LP.block(r.begin, 0, r.size, keep) = LS.middleCols(x_columns, extra) * C.bottomRows(extra);
    m_p_columns[q] = keep;
  } else
    m_p_columns[q] = 0;
  m_X.block(r.begin, 0, r.size, m_pmax).setZero();
  m_LX.block(r.begin, 0, r.size, m_pmax).setZero();
  m_X.block(r.begin, 0, r.size, keep) = S * C;
  m_LX.block(r.begin, 0, r.size, keep) = LS * C;
  m_p[q] = keep;
}

Error_code Block_lobpcg::rayleigh_ritz(const Eigen::MatrixXd* W, Error_detail* detail)
{
  std::vector<Eigen::MatrixXd> S(m_blocks);
  std::vector<int> x_columns(m_blocks, 0);
  Eigen::Index kmax = 1;
  for(std::size_t q = 0; q < m_blocks; ++q)
    if(m_active[q]) {
      S[q] = search_basis(q, W, x_columns[q]);
      kmax = std::max<Eigen::Index>(kmax, S[q].cols());
    }
  Eigen::MatrixXd Sg = Eigen::MatrixXd::Zero(m_mass.size(), kmax);
  for(std::size_t q = 0; q < m_blocks; ++q)
    if(m_active[q])
      Sg.block(m_ranges[q].begin, 0, m_ranges[q].size, S[q].cols()) = S[q];
  const Eigen::MatrixXd LSg = apply_l(Sg);
  if(!LSg.allFinite())
    return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail,
                          "the eigensolver produced non-finite values");
  for(std::size_t q = 0; q < m_blocks; ++q)
    if(m_active[q])
      ritz_update(q, S[q], LSg.block(m_ranges[q].begin, 0, m_ranges[q].size, S[q].cols()), x_columns[q], W != nullptr);
  return Error_code::OK;
}

bool Block_lobpcg::residuals(Eigen::MatrixXd& R)
{
  R = Eigen::MatrixXd::Zero(m_mass.size(), m_pmax);
  bool all_done = true;
  for(std::size_t q = 0; q < m_blocks; ++q) {
    if(!m_active[q])
      continue;
    const Block_range& r = m_ranges[q];
    const Eigen::VectorXd m = m_mass.segment(r.begin, r.size);
    R.block(r.begin, 0, r.size, m_p[q]) =
        m_LX.block(r.begin, 0, r.size, m_p[q]) -
        m.asDiagonal() * m_X.block(r.begin, 0, r.size, m_p[q]) * m_theta[q].asDiagonal();
    const double lambda = m_theta[q][0];
    const Eigen::VectorXd r0 = R.block(r.begin, 0, r.size, 1);
    m_lambdas[q] = lambda;
    m_residuals[q] = std::sqrt(r0.cwiseAbs2().cwiseQuotient(m).sum()) / (std::abs(lambda) + m_shift);
    if(m_residuals[q] < m_options.tolerance) {
      m_active[q] = 0;
      R.block(r.begin, 0, r.size, m_pmax).setZero();
    } else
      all_done = false;
  }
  return all_done;
}

Error_code Block_lobpcg::run(Eigensolver_result& result, Error_detail* detail)
{
  if(const Error_code code = start(detail); code != Error_code::OK)
    return code;
  // The iterative preconditioner's shift σ follows the smallest Ritz value (kept at least ε).
  double sigma = 0.;
  if(const Error_code code = rayleigh_ritz(nullptr, detail); code != Error_code::OK)
    return code;
  result.iterations = 0;
  for(int iteration = 0;; ++iteration) {
    Eigen::MatrixXd R;
    const bool all_done = residuals(R);
    if(m_options.on_iteration) {
      double worst = 0.;
      for(std::size_t q = 0; q < m_blocks; ++q)
        worst = std::max(worst, m_residuals[q]);
      m_options.on_iteration(iteration, worst);
    }
    if(all_done || iteration == m_options.max_iterations)
      break;
    result.iterations = iteration + 1;
    if(!m_solver.is_direct()) {
      double smallest = std::numeric_limits<double>::infinity();
      for(std::size_t q = 0; q < m_blocks; ++q)
        if(m_active[q])
          smallest = std::min(smallest, m_theta[q][0]);
      sigma = std::max(0., smallest);
    }
    Eigen::MatrixXd W;
    if(!m_solver.solve(R, W, preconditioner_tolerance, m_options.preconditioner_iterations, sigma))
      return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail,
                            "the preconditioned solve produced non-finite values");
    if(const Error_code code = rayleigh_ritz(&W, detail); code != Error_code::OK)
      return code;
  }
  result.first = Eigen::VectorXd::Zero(m_mass.size());
  for(std::size_t q = 0; q < m_blocks; ++q)
    result.first.segment(m_ranges[q].begin, m_ranges[q].size) = m_X.block(m_ranges[q].begin, 0, m_ranges[q].size, 1);
  result.lambdas = m_lambdas;
  result.residuals = m_residuals;
  return Error_code::OK;
}

} // namespace

Error_code smallest_eigenvectors(Linear_solver& solver, const Eigen::VectorXd& mass, double shift,
                                 const std::vector<Block_range>& ranges, const Eigensolver_options& options,
                                 Eigensolver_result& result, Error_detail* detail)
{
  result = Eigensolver_result();
  Block_lobpcg lobpcg(solver, mass, shift, ranges, options);
  return lobpcg.run(result, detail);
}

} // namespace internal
} // namespace ReSy
