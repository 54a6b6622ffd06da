// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "field/eigensolver.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace ReSy {
namespace internal {

namespace {

/// m_orthonormalize on column blocks, with `mv` as workspace
int orthonormalize_columns(Eigen::Ref<Eigen::MatrixXd> S, const Eigen::Ref<const Eigen::VectorXd>& m,
                           Eigen::MatrixXd* companion_matrix, Eigen::Index companion_begin, double drop,
                           Eigen::VectorXd& mv)
{
  // Classical Gram–Schmidt applied twice (as stable as the modified one, in matrix-vector products).
  const auto companion = [&](Eigen::Index j) { return companion_matrix->col(companion_begin + j); };
  const auto companion_left = [&](Eigen::Index k) { return companion_matrix->middleCols(companion_begin, k); };
  Eigen::VectorXd coefficients;
  int kept = 0;
  for(Eigen::Index j = 0; j < S.cols(); ++j) {
    auto v = S.col(j);
    const double original = std::sqrt(v.cwiseAbs2().dot(m));
    if(!(original > 0.) || !std::isfinite(original))
      continue;
    for(int pass = 0; pass < 2 && kept > 0; ++pass) {
      mv = m.cwiseProduct(v);
      coefficients.noalias() = S.leftCols(kept).transpose() * mv;
      v.noalias() -= S.leftCols(kept) * coefficients;
      if(companion_matrix)
        companion(j).noalias() -= companion_left(kept) * coefficients;
    }
    const double length = std::sqrt(v.cwiseAbs2().dot(m));
    if(!(length > drop * original))
      continue;
    S.col(kept) = v / length;
    if(companion_matrix)
      companion(kept) = companion(j) / length;
    ++kept;
  }
  return kept;
}

} // namespace

int m_orthonormalize(Eigen::MatrixXd& S, const Eigen::VectorXd& m, Eigen::MatrixXd* companion, double drop)
{
  Eigen::VectorXd mv;
  return orthonormalize_columns(S, m, companion, 0, drop, mv);
}

namespace {

/*
 * The state of the block LOBPCG: per block q the Ritz vectors X (p[q] columns), L·X, the previous
 * update P and L·P, the Ritz values θ. Each step multiplies only the new directions W by L: L·X
 * and L·P follow X and P through the Gram–Schmidt and Ritz combinations. Tracking loses accuracy
 * when a direction is nearly in the span of the others (the classic LOBPCG breakdown), so such
 * directions are dropped (`tracked_drop`), L·X is recomputed every `refresh_period` steps, and a
 * block stops only on the residual of a freshly multiplied L·X.
 */
constexpr double tracked_drop = 1e-6;
constexpr int refresh_period = 16;
/// a block whose exact residual has not halved for this many steps has reached the accuracy that
/// rounding allows: it stops with the best vector seen (and its residual, above the tolerance)
constexpr int stagnation_steps = 3 * refresh_period;

/// Ritz values closer than this (relative) form one eigenspace (e.g. the exact pairs u, i·u of an
/// orientable component's real form)
constexpr double cluster_gap = 1e-10;

/*
 * The Ritz vectors (columns of V, coefficients on the search basis whose first `x_columns` columns
 * span the previous X) of a dense symmetric solve are determined up to sign, and inside an
 * eigenspace of repeated Ritz values up to any rotation: both are the dense solver's choice, which
 * rounding (of a scaled or renumbered copy, say) can change. Each cluster of m repeated values
 * within the X rows is rotated so that its top m×m block B (its coefficients on the previous
 * vectors) becomes symmetric positive definite (B ← B·Q, Q the transposed polar factor of B): the
 * basis nearest the previous vectors, continuous in the data. For m = 1 this is the sign of B.
 */
void canonical_ritz_basis(const Eigen::VectorXd& values, int x_columns, double shift, Eigen::MatrixXd& V)
{
  const auto k = static_cast<int>(values.size());
  for(int c0 = 0; c0 < k && c0 < x_columns;) {
    int c1 = c0 + 1;
    while(c1 < k && values[c1] - values[c1 - 1] <= cluster_gap * (std::abs(values[c0]) + shift))
      ++c1;
    const int m = c1 - c0;
    if(c1 <= x_columns) {
      const Eigen::MatrixXd B = V.block(c0, c0, m, m);
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(B, Eigen::ComputeFullU | Eigen::ComputeFullV);
      V.middleCols(c0, m) = (V.middleCols(c0, m) * (svd.matrixV() * svd.matrixU().transpose())).eval();
    }
    c0 = c1;
  }
}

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
  /// LY = L·Y = A·Y − εM·Y
  void apply_l(const Eigen::MatrixXd& Y, Eigen::MatrixXd& LY) const
  {
    LY = m_solver.apply(Y);
    LY -= m_shift * (m_mass.asDiagonal() * Y);
  }
  Error_code start(Error_detail* detail);
  /// after the first Rayleigh–Ritz step: the work matrices for `m_target` columns per block
  void allocate_iteration();
  /// the orthonormal basis S of [X, W, P] of block q in m_S[q] and L·S in m_LS[q] (from L·X, L·W
  /// and L·P); returns its columns, `x_columns` receives how many of them span X
  Eigen::Index search_basis(std::size_t q, bool with_w, int& x_columns);
  /// L·X afresh for the active blocks
  void refresh_lx();
  /// one Rayleigh–Ritz step for the active blocks over S_q = [X, W, P] (W = m_W and P with `with_w`)
  Error_code rayleigh_ritz(bool with_w, Error_detail* detail);
  void ritz_update(std::size_t q, Eigen::Index k, int x_columns, bool with_w);
  /// residuals m_R of the Ritz pairs of every active block, checked on the first; true when all are done. `exact`: L·X
  /// was just multiplied, and blocks below the tolerance are retired; otherwise they are only
  /// counted in `m_candidates` (the caller multiplies L·X and asks again)
  bool residuals(bool exact);
  /// after residuals(true): per active block, P restarts where the tracked L·X drifted from the
  /// fresh one by a tenth of the residual, the best vector is kept, and a block that stagnated
  /// stops with it; true when no block is left
  bool watch_exact(int iteration);
  /// block q stops: its Ritz vectors are its result
  void retire(std::size_t q)
  {
    m_active[q] = 0;
    m_vectors.middleRows(m_ranges[q].begin, m_ranges[q].size) = m_X.middleRows(m_ranges[q].begin, m_ranges[q].size);
  }
  /// the relative residual below which block q counts as limited by rounding (10² times the estimate, which is
  /// pessimistic)
  double rounding_floor(std::size_t q) const
  {
    return 1e2 * std::numeric_limits<double>::epsilon() * m_spread[q] / (std::abs(m_lambdas[q]) + m_shift);
  }
  int m_candidates = 0;

  Linear_solver& m_solver;
  const Eigen::VectorXd& m_mass;
  double m_shift;
  const std::vector<Block_range>& m_ranges;
  const Eigensolver_options& m_options;
  std::size_t m_blocks;
  std::vector<int> m_p;      // Ritz vectors per block
  std::vector<int> m_target; // Ritz vectors kept per block (the block size)
  int m_pmax = 1;
  Eigen::MatrixXd m_X, m_LX, m_P, m_LP, m_R, m_W, m_LW;
  std::vector<Eigen::MatrixXd> m_S, m_LS; // per block the search basis and L times it (3p columns)
  Eigen::VectorXd m_work;
  Eigen::MatrixXd m_vectors;    // the results of the retired blocks
  Eigen::MatrixXd m_LX_tracked; // L·X as tracked, before a refresh
  Eigen::VectorXd m_best;       // per block the first Ritz vector of the smallest exact residual
  std::vector<double> m_best_residual, m_best_lambda;
  std::vector<int> m_progress_iteration; // per block the last step that halved the best residual
  std::vector<double> m_spread;          // per block max_i Σ_j |A_ij| / m_i, a bound of the spectrum of M⁻¹A
  std::vector<int> m_p_columns;          // columns of P in use per block
  std::vector<Eigen::VectorXd> m_theta;
  std::vector<double> m_lambdas, m_residuals;
  std::vector<std::uint8_t> m_active;
};

Error_code Block_lobpcg::start(Error_detail* detail)
{
  const Eigen::Index rows = m_mass.size();
  const Eigen::MatrixXd* given = m_options.start && m_options.start->rows() == rows ? m_options.start : nullptr;
  const int given_columns = given ? static_cast<int>(given->cols()) : 0;
  m_target.assign(m_blocks, 1);
  m_p.assign(m_blocks, 1);
  m_pmax = 1;
  for(std::size_t q = 0; q < m_blocks; ++q) {
    const Eigen::Index most = std::max<Eigen::Index>(1, m_ranges[q].size / 3);
    m_target[q] = static_cast<int>(std::min<Eigen::Index>(std::max(1, m_options.block_size), most));
    // the first Rayleigh–Ritz step runs over every start column (then keeps m_target[q])
    m_p[q] = static_cast<int>(std::min<Eigen::Index>(std::max(m_target[q], given_columns), most));
    m_pmax = std::max(m_pmax, m_p[q]);
  }
  // Start: deterministic Gaussian vectors (or the given ones) after one inverse iteration.
  std::mt19937 rng(m_options.seed);
  std::normal_distribution<double> normal(0., 1.);
  m_X = Eigen::MatrixXd::Zero(rows, m_pmax);
  for(std::size_t q = 0; q < m_blocks; ++q)
    for(Eigen::Index r = 0; r < m_ranges[q].size; ++r)
      for(int k = 0; k < m_p[q]; ++k)
        m_X(m_ranges[q].begin + r, k) = normal(rng);
  for(std::size_t q = 0; q < m_blocks; ++q)
    for(int k = 0; k < std::min(given_columns, m_p[q]); ++k) {
      const auto column = given->block(m_ranges[q].begin, k, m_ranges[q].size, 1);
      if(column.allFinite() && column.squaredNorm() > 0.)
        m_X.block(m_ranges[q].begin, k, m_ranges[q].size, 1) = column;
    }
  if(m_solver.is_direct()) {
    Eigen::MatrixXd Y;
    if(!m_solver.solve(m_mass.asDiagonal() * m_X, Y, 0., 0, 0.))
      return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail,
                            "the inverse iteration produced non-finite values");
    m_X = Y;
  }
  m_LX = Eigen::MatrixXd::Zero(rows, m_pmax);
  m_p_columns.assign(m_blocks, 0);
  m_theta.assign(m_blocks, Eigen::VectorXd());
  m_lambdas.assign(m_blocks, 0.);
  m_residuals.assign(m_blocks, std::numeric_limits<double>::infinity());
  m_active.assign(m_blocks, 1);
  m_S.resize(m_blocks);
  m_LS.resize(m_blocks);
  for(std::size_t q = 0; q < m_blocks; ++q) {
    m_S[q].resize(m_ranges[q].size, std::max(3 * m_target[q], m_p[q]));
    m_LS[q].resize(m_ranges[q].size, std::max(3 * m_target[q], m_p[q]));
  }
  return Error_code::OK;
}

void Block_lobpcg::allocate_iteration()
{
  const Eigen::Index rows = m_mass.size();
  m_pmax = *std::max_element(m_target.begin(), m_target.end());
  m_X.conservativeResize(Eigen::NoChange, m_pmax);
  m_LX.conservativeResize(Eigen::NoChange, m_pmax);
  m_P = Eigen::MatrixXd::Zero(rows, m_pmax);
  m_LP = Eigen::MatrixXd::Zero(rows, m_pmax);
  m_R = Eigen::MatrixXd::Zero(rows, m_pmax);
  m_vectors = Eigen::MatrixXd::Zero(rows, m_pmax);
  m_best = Eigen::VectorXd::Zero(rows);
  m_best_residual.assign(m_blocks, std::numeric_limits<double>::infinity());
  m_best_lambda.assign(m_blocks, 0.);
  m_progress_iteration.assign(m_blocks, 0);
  // Gershgorin's bound of M⁻¹A per block: rounding limits the relative residual to about
  // ε_mach · bound / λ (the sizes of the terms that cancel in L x − λ M x).
  const Sparse_matrix& A = m_solver.full(); // symmetric: its column sums are its row sums
  m_spread.assign(m_blocks, 0.);
  for(std::size_t q = 0; q < m_blocks; ++q)
    for(Eigen::Index i = m_ranges[q].begin; i < m_ranges[q].begin + m_ranges[q].size; ++i) {
      double sum = 0.;
      for(Sparse_matrix::InnerIterator it(A, i); it; ++it)
        sum += std::abs(it.value());
      if(m_mass[i] > 0.)
        m_spread[q] = std::max(m_spread[q], sum / m_mass[i]);
    }
}

Eigen::Index Block_lobpcg::search_basis(std::size_t q, bool with_w, int& x_columns)
{
  const Block_range& r = m_ranges[q];
  const int p = m_p[q];
  const int pw = with_w ? p : 0, pp = with_w ? m_p_columns[q] : 0;
  Eigen::MatrixXd& S = m_S[q];
  Eigen::MatrixXd& LS = m_LS[q];
  S.leftCols(p) = m_X.block(r.begin, 0, r.size, p);
  LS.leftCols(p) = m_LX.block(r.begin, 0, r.size, p);
  if(with_w) {
    S.middleCols(p, pw) = m_W.block(r.begin, 0, r.size, pw);
    S.middleCols(p + pw, pp) = m_P.block(r.begin, 0, r.size, pp);
    LS.middleCols(p, pw) = m_LW.block(r.begin, 0, r.size, pw);
    LS.middleCols(p + pw, pp) = m_LP.block(r.begin, 0, r.size, pp);
  }
  const auto m = m_mass.segment(r.begin, r.size);
  // X first, so that the columns after x_columns span what is new.
  x_columns = orthonormalize_columns(S.leftCols(p), m, &LS, 0, tracked_drop, m_work);
  if(x_columns < p) { // keep the kept X columns in front of W and P
    S.middleCols(x_columns, pw + pp) = S.middleCols(p, pw + pp).eval();
    LS.middleCols(x_columns, pw + pp) = LS.middleCols(p, pw + pp).eval();
  }
  return orthonormalize_columns(S.leftCols(x_columns + pw + pp), m, &LS, 0, tracked_drop, m_work);
}

void Block_lobpcg::refresh_lx()
{
  for(std::size_t q = 0; q < m_blocks; ++q)
    if(!m_active[q])
      m_X.block(m_ranges[q].begin, 0, m_ranges[q].size, m_pmax).setZero(); // their result is in m_vectors
  apply_l(m_X, m_LX);
}

void Block_lobpcg::ritz_update(std::size_t q, Eigen::Index k, int x_columns, bool with_w)
{
  const Block_range& r = m_ranges[q];
  const auto S = m_S[q].leftCols(k);
  const auto LS = m_LS[q].leftCols(k);
  Eigen::MatrixXd H = S.transpose() * LS;
  H = (0.5 * (H + H.transpose())).eval();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ritz_solver(H);
  const int keep = static_cast<int>(std::min<Eigen::Index>(k, std::min(m_p[q], m_target[q])));
  Eigen::MatrixXd V = ritz_solver.eigenvectors();
  canonical_ritz_basis(ritz_solver.eigenvalues(), x_columns, m_shift, V);
  const Eigen::MatrixXd C = V.leftCols(keep);
  m_theta[q] = ritz_solver.eigenvalues().head(keep);
  if(with_w && k > x_columns) {
    const auto extra = k - x_columns;
    m_P.block(r.begin, 0, r.size, keep).noalias() = S.middleCols(x_columns, extra) * C.bottomRows(extra);
    m_LP.block(r.begin, 0, r.size, keep).noalias() = LS.middleCols(x_columns, extra) * C.bottomRows(extra);
    m_p_columns[q] = keep;
  } else
    m_p_columns[q] = 0;
  if(keep < m_pmax) {
    m_X.block(r.begin, keep, r.size, m_pmax - keep).setZero();
    m_LX.block(r.begin, keep, r.size, m_pmax - keep).setZero();
  }
  m_X.block(r.begin, 0, r.size, keep).noalias() = S * C;
  m_LX.block(r.begin, 0, r.size, keep).noalias() = LS * C;
  m_p[q] = keep;
}

Error_code Block_lobpcg::rayleigh_ritz(bool with_w, Error_detail* detail)
{
  if(with_w)
    apply_l(m_W, m_LW);
  else
    refresh_lx();
  if(!(with_w ? m_LW.allFinite() : m_LX.allFinite()))
    return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail,
                          "the eigensolver produced non-finite values");
  for(std::size_t q = 0; q < m_blocks; ++q)
    if(m_active[q]) {
      int x_columns = 0;
      const Eigen::Index k = search_basis(q, with_w, x_columns);
      ritz_update(q, k, x_columns, with_w);
    }
  return Error_code::OK;
}

bool Block_lobpcg::residuals(bool exact)
{
  Eigen::MatrixXd& R = m_R;
  bool all_done = true;
  m_candidates = 0;
  for(std::size_t q = 0; q < m_blocks; ++q) {
    if(!m_active[q])
      continue;
    const Block_range& r = m_ranges[q];
    const auto m = m_mass.segment(r.begin, r.size);
    R.block(r.begin, 0, r.size, m_pmax).setZero();
    R.block(r.begin, 0, r.size, m_p[q]) =
        m_LX.block(r.begin, 0, r.size, m_p[q]) -
        m.asDiagonal() * m_X.block(r.begin, 0, r.size, m_p[q]) * m_theta[q].asDiagonal();
    const double lambda = m_theta[q][0];
    m_lambdas[q] = lambda;
    m_residuals[q] =
        std::sqrt(R.block(r.begin, 0, r.size, 1).cwiseAbs2().cwiseQuotient(m).sum()) / (std::abs(lambda) + m_shift);
    if(m_residuals[q] < m_options.tolerance && !exact) {
      ++m_candidates;
      all_done = false;
    } else if(m_residuals[q] < m_options.tolerance) {
      retire(q);
      R.block(r.begin, 0, r.size, m_pmax).setZero();
    } else
      all_done = false;
  }
  return all_done;
}

bool Block_lobpcg::watch_exact(int iteration)
{
  bool all_done = true;
  for(std::size_t q = 0; q < m_blocks; ++q) {
    if(!m_active[q])
      continue;
    const Block_range& r = m_ranges[q];
    const auto fresh = m_LX.block(r.begin, 0, r.size, m_p[q]);
    const double drift = (fresh - m_LX_tracked.block(r.begin, 0, r.size, m_p[q])).norm() / fresh.norm();
    if(!(drift <= 0.1 * m_residuals[q]))
      m_p_columns[q] = 0;
    if(m_residuals[q] < m_best_residual[q]) {
      if(m_residuals[q] < 0.5 * m_best_residual[q])
        m_progress_iteration[q] = iteration;
      m_best_residual[q] = m_residuals[q];
      m_best_lambda[q] = m_lambdas[q];
      m_best.segment(r.begin, r.size) = m_X.block(r.begin, 0, r.size, 1);
    } else if(iteration - m_progress_iteration[q] >= stagnation_steps && m_best_residual[q] < rounding_floor(q)) {
      retire(q); // with the best first vector (here m_residuals[q] ≥ m_best_residual[q])
      m_vectors.block(r.begin, 0, r.size, 1) = m_best.segment(r.begin, r.size);
      m_residuals[q] = m_best_residual[q];
      m_lambdas[q] = m_best_lambda[q];
      continue;
    }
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
  if(const Error_code code = rayleigh_ritz(false, detail); code != Error_code::OK)
    return code;
  allocate_iteration();
  result.iterations = 0;
  for(int iteration = 0;; ++iteration) {
    bool all_done = residuals(false);
    if(m_candidates > 0 || (iteration > 0 && iteration % refresh_period == 0)) {
      m_LX_tracked = m_LX;
      refresh_lx();
      all_done = residuals(true) || watch_exact(iteration);
    }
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
    if(!m_solver.solve(m_R, m_W, preconditioner_tolerance, m_options.preconditioner_iterations, sigma))
      return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail,
                            "the preconditioned solve produced non-finite values");
    if(const Error_code code = rayleigh_ritz(true, detail); code != Error_code::OK)
      return code;
  }
  for(std::size_t q = 0; q < m_blocks; ++q)
    if(m_active[q])
      retire(q);
  result.first = m_vectors.col(0);
  result.vectors = std::move(m_vectors);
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
