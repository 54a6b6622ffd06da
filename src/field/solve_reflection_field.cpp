// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/solve_reflection_field.h>

#include "field/field_constraints.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>
#if defined(RESY_HAS_CHOLMOD)
#include <cholmod.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

namespace ReSy {
namespace internal {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }


struct Block_range
{
  Eigen::Index begin;
  Eigen::Index size;
};

using Sparse_matrix = Eigen::SparseMatrix<double>;

/// Fill-reducing ordering on the vertex graph (the 2×2 block pattern), expanded so that the two
/// unknowns of a vertex stay adjacent: as good a fill as AMD on the scalar pattern, and the
/// factor's 2×2 blocks are contiguous (about 1.5 times faster than AMD on the expanded pattern).
struct Block_amd_ordering
{
  template <typename MatrixType>
  void operator()(const MatrixType& A, Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, typename MatrixType::StorageIndex>& perm)
  {
    using Index = typename MatrixType::StorageIndex;
    const Index n = static_cast<Index>(A.rows() / 2);
    std::vector<Eigen::Triplet<double, Index>> t;
    t.reserve(static_cast<std::size_t>(A.nonZeros() / 2 + 1));
    for(Index c = 0; c < A.outerSize(); ++c)
      for(typename MatrixType::InnerIterator it(A, c); it; ++it)
        if(it.row() % 2 == 0 && c % 2 == 0)
          t.emplace_back(static_cast<Index>(it.row() / 2), static_cast<Index>(c / 2), 1.);
    Eigen::SparseMatrix<double, 0, Index> B(n, n);
    B.setFromTriplets(t.begin(), t.end());
    const Eigen::SparseMatrix<double, 0, Index> S = B.template selfadjointView<Eigen::Lower>();
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, Index> p;
    Eigen::AMDOrdering<Index> amd;
    amd(S, p);
    perm.resize(2 * n);
    for(Index i = 0; i < n; ++i) {
      perm.indices()[2 * i] = 2 * p.indices()[i];
      perm.indices()[2 * i + 1] = 2 * p.indices()[i] + 1;
    }
  }
};

#if defined(RESY_HAS_CHOLMOD)
/// Pattern of the vertex graph (one node per 2×2 block) of the lower triangle `A`, as CSC arrays.
void vertex_pattern(const Sparse_matrix& A, std::vector<int>& column_begin, std::vector<int>& rows)
{
  const Eigen::Index n = A.rows() / 2;
  column_begin.assign(static_cast<std::size_t>(n) + 1, 0);
  rows.clear();
  for(Eigen::Index c = 0; c < A.outerSize(); c += 2) {
    for(Sparse_matrix::InnerIterator it(A, c); it; ++it)
      if(it.row() % 2 == 0)
        rows.push_back(static_cast<int>(it.row() / 2));
    column_begin[static_cast<std::size_t>(c / 2) + 1] = static_cast<int>(rows.size());
  }
}

/*
 * Supernodal Cholesky factorization by CHOLMOD: the dense kernels on supernodes factor the
 * connection Laplacian a few times faster than Eigen's simplicial LDLT. The fill-reducing ordering
 * is METIS nested dissection (far less fill than AMD on these meshes: 4.0M vs 5.2M entries, 2.4
 * times fewer flops on the 50k-face torus) of the vertex graph, expanded to the two unknowns of a
 * vertex: the same fill as METIS on the scalar pattern, for a quarter of the ordering work.
 */
class Cholmod_cholesky
{
public:
  Cholmod_cholesky()
  {
    cholmod_start(&m_common);
    m_common.print = 0;
  }
  ~Cholmod_cholesky()
  {
    if(m_factor)
      cholmod_free_factor(&m_factor, &m_common);
    cholmod_finish(&m_common);
  }
  Cholmod_cholesky(const Cholmod_cholesky&) = delete;
  Cholmod_cholesky& operator=(const Cholmod_cholesky&) = delete;

  /// factorizes the symmetric matrix whose lower triangle is `lower` (compressed); false unless definite
  bool factorize(const Sparse_matrix& lower)
  {
    if(m_factor)
      cholmod_free_factor(&m_factor, &m_common);
    const std::size_t rows = static_cast<std::size_t>(lower.rows());
    if(!lower.isCompressed() || rows % 2 != 0)
      return false;
    std::vector<int> column_begin, vertex_rows;
    vertex_pattern(lower, column_begin, vertex_rows);
    const std::size_t n = rows / 2;
    std::vector<double> ones(vertex_rows.size(), 1.);
    cholmod_sparse graph = view(n, column_begin.data(), vertex_rows.data(), ones.data(), vertex_rows.size());
    std::vector<int> vertex_order(n);
    bool ordered = n > 1 && cholmod_metis(&graph, nullptr, 0, 0, vertex_order.data(), &m_common) != 0;
    if(!ordered)
      ordered = cholmod_amd(&graph, nullptr, 0, vertex_order.data(), &m_common) != 0;
    if(!ordered)
      for(std::size_t v = 0; v < n; ++v)
        vertex_order[v] = static_cast<int>(v);
    std::vector<int> order(rows);
    for(std::size_t v = 0; v < n; ++v) {
      order[2 * v] = 2 * vertex_order[v];
      order[2 * v + 1] = 2 * vertex_order[v] + 1;
    }
    cholmod_sparse matrix = view(rows, const_cast<int*>(lower.outerIndexPtr()), const_cast<int*>(lower.innerIndexPtr()),
                                 const_cast<double*>(lower.valuePtr()), static_cast<std::size_t>(lower.nonZeros()));
    m_common.nmethods = 1;
    m_common.method[0].ordering = CHOLMOD_GIVEN;
    m_common.postorder = 1;
    m_common.supernodal = CHOLMOD_SUPERNODAL;
    m_factor = cholmod_analyze_p(&matrix, order.data(), nullptr, 0, &m_common);
    if(!m_factor)
      return false;
    return cholmod_factorize(&matrix, m_factor, &m_common) != 0 && m_common.status == CHOLMOD_OK &&
           m_factor->minor == m_factor->n;
  }

  bool too_large() const { return m_common.status == CHOLMOD_OUT_OF_MEMORY || m_common.status == CHOLMOD_TOO_LARGE; }

  bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X)
  {
    cholmod_dense b{};
    b.nrow = static_cast<std::size_t>(B.rows());
    b.ncol = static_cast<std::size_t>(B.cols());
    b.nzmax = b.nrow * b.ncol;
    b.d = b.nrow;
    b.x = const_cast<double*>(B.data());
    b.xtype = CHOLMOD_REAL;
    b.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* x = cholmod_solve(CHOLMOD_A, m_factor, &b, &m_common);
    if(!x)
      return false;
    X = Eigen::Map<const Eigen::MatrixXd>(static_cast<const double*>(x->x), B.rows(), B.cols());
    cholmod_free_dense(&x, &m_common);
    return true;
  }

private:
  /// a symmetric CHOLMOD matrix (lower triangle stored) on the caller's arrays
  static cholmod_sparse view(std::size_t n, int* column_begin, int* rows, double* values, std::size_t nonzeros)
  {
    cholmod_sparse A{};
    A.nrow = A.ncol = n;
    A.nzmax = nonzeros;
    A.p = column_begin;
    A.i = rows;
    A.x = values;
    A.stype = -1;
    A.itype = CHOLMOD_INT;
    A.xtype = CHOLMOD_REAL;
    A.dtype = CHOLMOD_DOUBLE;
    A.sorted = 1;
    A.packed = 1;
    return A;
  }

  cholmod_common m_common;
  cholmod_factor* m_factor = nullptr;
};
#endif

/*
 * Solves with A = L_FF + (μ + ε)M_FF: either one sparse Cholesky factorization (CHOLMOD if the
 * build found it, else Eigen's SimplicialLDLT; exact, solves are
 * cheap, but the factorization costs O(n^1.5) time and O(n log n) memory), or Jacobi-preconditioned
 * conjugate gradients (O(n) memory, no set-up). For the eigensolver the iterative variant solves
 * (A + σM) on the eigen rows to a loose tolerance: LOBPCG only needs an approximate inverse, and
 * σ ≈ the current Ritz value keeps the low modes well preconditioned.
 */
class Linear_solver
{
public:
  Linear_solver(const Sparse_matrix& lower, const Eigen::VectorXd& mass, const Eigen::VectorXd& eigen_rows, bool direct)
    : m_lower(lower), m_mass(mass), m_eigen_rows(eigen_rows), m_direct(direct)
  {}

  bool is_direct() const { return m_direct; }
  void use_iterative() { m_direct = false; }
  /// whether a failed factorization ran out of memory or of 32-bit indices (rather than meeting an indefinite pivot)
  bool factor_too_large() const
  {
#if defined(RESY_HAS_CHOLMOD)
    return m_cholmod.too_large();
#else
    return false;
#endif
  }

  bool prepare()
  {
    m_full = m_lower.selfadjointView<Eigen::Lower>();
    if(m_direct) {
#if defined(RESY_HAS_CHOLMOD)
      return m_cholmod.factorize(m_lower);
#else
      m_ldlt.compute(m_lower);
      return m_ldlt.info() == Eigen::Success;
#endif
    }
    m_diagonal = m_full.diagonal();
    return m_diagonal.allFinite() && (m_diagonal.array() > 0.).all();
  }

  /// X ≈ (A + σ·M·eigen_rows)⁻¹ B; `sigma` is used by the iterative variant only
  bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X, double tolerance, int max_iterations, double sigma)
  {
    if(m_direct) {
#if defined(RESY_HAS_CHOLMOD)
      return m_cholmod.solve(B, X) && X.allFinite();
#else
      X = m_ldlt.solve(B);
      return m_ldlt.info() == Eigen::Success && X.allFinite();
#endif
    }
    const Eigen::VectorXd extra = sigma * m_mass.cwiseProduct(m_eigen_rows);
    const Eigen::VectorXd inverse_diagonal = (m_diagonal + extra).cwiseInverse();
    X.setZero(B.rows(), B.cols());
    for(Eigen::Index c = 0; c < B.cols(); ++c) {
      const Eigen::VectorXd b = B.col(c);
      const double b_norm = b.norm();
      if(b_norm == 0.)
        continue;
      // Preconditioned conjugate gradients from x = 0.
      Eigen::VectorXd x = Eigen::VectorXd::Zero(b.size()), r = b, z = inverse_diagonal.cwiseProduct(r), p = z, q;
      double rz = r.dot(z);
      for(int it = 0; it < max_iterations; ++it) {
        q.noalias() = m_full * p;
        q += extra.cwiseProduct(p);
        const double alpha = rz / p.dot(q);
        x += alpha * p;
        r -= alpha * q;
        ++m_iterations;
        if(r.norm() <= tolerance * b_norm)
          break;
        z = inverse_diagonal.cwiseProduct(r);
        const double rz_next = r.dot(z);
        p = z + (rz_next / rz) * p;
        rz = rz_next;
      }
      X.col(c) = x;
    }
    return X.allFinite();
  }

  long iterations() const { return m_iterations; }
  /// A·Y with the full symmetric matrix (much faster than a product with the self-adjoint view)
  Eigen::MatrixXd apply(const Eigen::MatrixXd& Y) const { return m_full * Y; }

private:
  const Sparse_matrix& m_lower;
  const Eigen::VectorXd& m_mass;
  const Eigen::VectorXd& m_eigen_rows;
  bool m_direct;
#if defined(RESY_HAS_CHOLMOD)
  Cholmod_cholesky m_cholmod;
#else
  Eigen::SimplicialLDLT<Sparse_matrix, Eigen::Lower, Block_amd_ordering> m_ldlt;
#endif
  Sparse_matrix m_full;
  Eigen::VectorXd m_diagonal;
  long m_iterations = 0;
};

/// inner tolerance and cap of the iterative preconditioner of the eigensolver
constexpr double preconditioner_tolerance = 1e-2;

/// M-orthonormalizes the columns of S in place (modified Gram–Schmidt, twice) and drops columns
/// that become negligible; returns the number of columns kept (moved to the front).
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

/*
 * The smallest eigenpair of L x = λ M x on each block of rows, by the locally optimal block
 * preconditioned inverse iteration (LOBPCG) with the factorization of A = L + εM as the
 * preconditioner: each step solves A W = R for the residuals R = LX − MXΛ (one multi-column solve
 * serves every block, A being block diagonal) and takes the Rayleigh–Ritz optimum over
 * span[X, W, P], P the previous update. It converges like inverse iteration accelerated by the
 * square root of the gap ratio, and a block of vectors resolves (nearly) degenerate λ₁.
 * L·S is recomputed after every orthonormalization (tracking it through Gram–Schmidt loses
 * accuracy when W is nearly in span X, the classic LOBPCG breakdown).
 */
Error_code smallest_eigenvectors(Linear_solver& solver, const Eigen::VectorXd& mass,
                                 double shift, const std::vector<Block_range>& ranges, const Field_options& options,
                                 Eigen::VectorXd& first, std::vector<double>& lambdas, std::vector<double>& residuals,
                                 int& iterations, Error_detail* detail)
{
  const Eigen::Index rows = mass.size();
  const std::size_t B = ranges.size();
  std::vector<int> p(B);
  int pmax = 1;
  for(std::size_t q = 0; q < B; ++q) {
    p[q] = static_cast<int>(std::max<Eigen::Index>(1, std::min<Eigen::Index>(options.block_size, ranges[q].size / 3)));
    pmax = std::max(pmax, p[q]);
  }
  auto apply_l = [&](const Eigen::MatrixXd& Y) -> Eigen::MatrixXd {
    Eigen::MatrixXd AY = solver.apply(Y);
    return AY - shift * (mass.asDiagonal() * Y);
  };
  // Start: deterministic Gaussian vectors after one inverse iteration.
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> normal(0., 1.);
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(rows, pmax);
  for(std::size_t q = 0; q < B; ++q)
    for(Eigen::Index r = 0; r < ranges[q].size; ++r)
      for(int k = 0; k < p[q]; ++k)
        X(ranges[q].begin + r, k) = normal(rng);
  // The iterative preconditioner's shift σ follows the smallest Ritz value (kept at least ε).
  double sigma = 0.;
  if(solver.is_direct()) {
    Eigen::MatrixXd Y;
    if(!solver.solve(mass.asDiagonal() * X, Y, 0., 0, 0.))
      return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail, "the inverse iteration produced non-finite values");
    X = Y;
  }
  Eigen::MatrixXd LX = Eigen::MatrixXd::Zero(rows, pmax);
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(rows, pmax), LP = Eigen::MatrixXd::Zero(rows, pmax);
  std::vector<int> p_columns(B, 0); // columns of P in use per block
  std::vector<Eigen::VectorXd> theta(B);
  lambdas.assign(B, 0.);
  residuals.assign(B, std::numeric_limits<double>::infinity());
  std::vector<std::uint8_t> active(B, 1);

  // One Rayleigh–Ritz step for the active blocks over S_q = [X, W, P] (W, P optional).
  auto rayleigh_ritz = [&](const Eigen::MatrixXd* W) -> Error_code {
    std::vector<Eigen::MatrixXd> S(B);
    std::vector<int> x_columns(B, 0);
    Eigen::Index kmax = 1;
    for(std::size_t q = 0; q < B; ++q) {
      if(!active[q])
        continue;
      const Block_range& r = ranges[q];
      const int pw = W ? p[q] : 0, pp = W ? p_columns[q] : 0;
      S[q].resize(r.size, p[q] + pw + pp);
      S[q].leftCols(p[q]) = X.block(r.begin, 0, r.size, p[q]);
      if(W) {
        S[q].middleCols(p[q], pw) = W->block(r.begin, 0, r.size, pw);
        S[q].rightCols(pp) = P.block(r.begin, 0, r.size, pp);
      }
      const Eigen::VectorXd m = mass.segment(r.begin, r.size);
      // X first, so that the columns after x_columns span what is new.
      Eigen::MatrixXd Xpart = S[q].leftCols(p[q]);
      x_columns[q] = m_orthonormalize(Xpart, m);
      S[q].leftCols(p[q]) = Xpart;
      const int k = m_orthonormalize(S[q], m);
      S[q].conservativeResize(Eigen::NoChange, k);
      kmax = std::max<Eigen::Index>(kmax, k);
    }
    Eigen::MatrixXd Sg = Eigen::MatrixXd::Zero(rows, kmax);
    for(std::size_t q = 0; q < B; ++q)
      if(active[q])
        Sg.block(ranges[q].begin, 0, ranges[q].size, S[q].cols()) = S[q];
    const Eigen::MatrixXd LSg = apply_l(Sg);
    if(!LSg.allFinite())
      return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail, "the eigensolver produced non-finite values");
    for(std::size_t q = 0; q < B; ++q) {
      if(!active[q])
        continue;
      const Block_range& r = ranges[q];
      const auto k = S[q].cols();
      const Eigen::MatrixXd LS = LSg.block(r.begin, 0, r.size, k);
      Eigen::MatrixXd H = S[q].transpose() * LS;
      H = (0.5 * (H + H.transpose())).eval();
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ritz_solver(H);
      const int keep = static_cast<int>(std::min<Eigen::Index>(k, p[q]));
      const Eigen::MatrixXd C = ritz_solver.eigenvectors().leftCols(keep);
      theta[q] = ritz_solver.eigenvalues().head(keep);
      const int xc = x_columns[q];
      if(W && k > xc) {
        const auto extra = k - xc;
        P.block(r.begin, 0, r.size, keep) = S[q].middleCols(xc, extra) * C.bottomRows(extra);
        LP.block(r.begin, 0, r.size, keep) = LS.middleCols(xc, extra) * C.bottomRows(extra);
        p_columns[q] = keep;
      } else
        p_columns[q] = 0;
      X.block(r.begin, 0, r.size, pmax).setZero();
      LX.block(r.begin, 0, r.size, pmax).setZero();
      X.block(r.begin, 0, r.size, keep) = S[q] * C;
      LX.block(r.begin, 0, r.size, keep) = LS * C;
      p[q] = keep;
    }
    return Error_code::OK;
  };
  if(const Error_code code = rayleigh_ritz(nullptr); code != Error_code::OK)
    return code;

  iterations = 0;
  for(int iteration = 0;; ++iteration) {
    // Residuals and convergence of the first Ritz pair of every block.
    Eigen::MatrixXd R = Eigen::MatrixXd::Zero(rows, pmax);
    bool all_done = true;
    for(std::size_t q = 0; q < B; ++q) {
      if(!active[q])
        continue;
      const Block_range& r = ranges[q];
      const Eigen::VectorXd m = mass.segment(r.begin, r.size);
      R.block(r.begin, 0, r.size, p[q]) =
        LX.block(r.begin, 0, r.size, p[q]) - m.asDiagonal() * X.block(r.begin, 0, r.size, p[q]) * theta[q].asDiagonal();
      const double lambda = theta[q][0];
      const Eigen::VectorXd r0 = R.block(r.begin, 0, r.size, 1);
      lambdas[q] = lambda;
      residuals[q] = std::sqrt(r0.cwiseAbs2().cwiseQuotient(m).sum()) / (std::abs(lambda) + shift);
      if(residuals[q] < options.tolerance) {
        active[q] = 0;
        R.block(r.begin, 0, r.size, pmax).setZero();
      } else
        all_done = false;
    }
    if(all_done || iteration == options.max_iterations)
      break;
    iterations = iteration + 1;
    if(!solver.is_direct()) {
      double smallest = std::numeric_limits<double>::infinity();
      for(std::size_t q = 0; q < B; ++q)
        if(active[q])
          smallest = std::min(smallest, theta[q][0]);
      sigma = std::max(0., smallest);
    }
    Eigen::MatrixXd W;
    if(!solver.solve(R, W, preconditioner_tolerance, options.preconditioner_iterations, sigma))
      return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail, "the preconditioned solve produced non-finite values");
    if(const Error_code code = rayleigh_ritz(&W); code != Error_code::OK)
      return code;
  }
  for(std::size_t q = 0; q < B; ++q)
    first.segment(ranges[q].begin, ranges[q].size) = X.block(ranges[q].begin, 0, ranges[q].size, 1);
  return Error_code::OK;
}

} // namespace

Error_code check_field_options(const Field_options& options, Error_detail* detail)
{
  if(options.n < 1 || options.n > Field_options::max_symmetry)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the symmetry order N must be between 1 and " + std::to_string(Field_options::max_symmetry) +
                  " (got " + std::to_string(options.n) + ")");
  if(!(options.tolerance > 0.) || !std::isfinite(options.tolerance))
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the tolerance must be positive");
  if(options.max_iterations < 1)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "max_iterations must be at least 1");
  if(options.preconditioner_iterations < 1)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "preconditioner_iterations must be at least 1");
  if(!(options.linear_tolerance > 0.) || !std::isfinite(options.linear_tolerance))
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the linear tolerance must be positive");
  if(options.block_size < 1 || options.block_size > 32)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "block_size must be between 1 and 32");
  return Error_code::OK;
}

Error_code solve_field(const std::shared_ptr<const Field_surface>& surface_pointer, const Field_options& options,
                       const Field_constraints& constraints, Reflection_field& field, Field_report& report,
                       Error_detail* detail)
{
  using Sparse = Eigen::SparseMatrix<double>;
  const auto start = Clock::now();
  const Field_surface& surface = *surface_pointer;
  const int n = options.n;
  const std::size_t V = surface.number_of_vertices();
  const std::size_t C = surface.number_of_components();
  const std::uint32_t invalid = Field_surface::invalid;

  // Components with any constraint are solved directly; the others as eigenproblems.
  std::vector<std::uint8_t> constrained(C, 0);
  for(std::uint32_t v = 0; v < V; ++v)
    if(surface.is_used_vertex(v) && (constraints.is_hard[v] || constraints.soft_weight[v] > 0.))
      constrained[surface.vertex_component(v)] = 1;

  // Free unknowns numbered component by component, so each component is one block of rows.
  std::vector<std::uint32_t> component_begin(C + 1, 0);
  for(std::uint32_t v = 0; v < V; ++v)
    if(surface.is_used_vertex(v) && !constraints.is_hard[v])
      ++component_begin[surface.vertex_component(v) + 1];
  for(std::size_t c = 0; c < C; ++c)
    component_begin[c + 1] += component_begin[c];
  std::vector<std::uint32_t> free_id(V, invalid);
  {
    std::vector<std::uint32_t> fill(component_begin.begin(), component_begin.end() - 1);
    for(std::uint32_t v = 0; v < V; ++v)
      if(surface.is_used_vertex(v) && !constraints.is_hard[v])
        free_id[v] = fill[surface.vertex_component(v)]++;
  }
  const std::size_t nf = component_begin[C];
  report.free_vertices = nf;
  report.constrained_vertices = 0;
  report.soft_vertices = 0;
  for(std::uint32_t v = 0; v < V; ++v) {
    report.constrained_vertices += surface.is_used_vertex(v) && constraints.is_hard[v];
    report.soft_vertices += surface.is_used_vertex(v) && !constraints.is_hard[v] && constraints.soft_weight[v] > 0.;
  }

  double trace_l = 0., trace_m = 0.;
  for(std::uint32_t e = 0; e < surface.number_of_edges(); ++e)
    trace_l += 4. * edge_weight(surface, e, options.weights);
  for(std::uint32_t v = 0; v < V; ++v)
    if(surface.is_used_vertex(v))
      trace_m += 2. * surface.vertex_mass(v);
  const double shift = trace_m > 0. ? field_shift_relative * trace_l / trace_m : field_shift_relative;
  report.shift = shift;

  // ---- assembly of A = L_FF + (μ + ε) M_FF (lower triangle) and b = −L_FC x_C + μ M x* ----
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(10 * surface.number_of_edges() + 2 * nf);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(2 * static_cast<Eigen::Index>(nf));
  for(std::uint32_t e = 0; e < surface.number_of_edges(); ++e) {
    const auto [i, j] = surface.edge_vertices(e);
    const double w = edge_weight(surface, e, options.weights);
    const auto Q = edge_transport_matrix(surface, e, n);
    const std::uint32_t fi = free_id[i], fj = free_id[j];
    for(const std::uint32_t f : {fi, fj})
      if(f != invalid) {
        triplets.emplace_back(2 * f, 2 * f, w);
        triplets.emplace_back(2 * f + 1, 2 * f + 1, w);
      }
    if(fi != invalid && fj != invalid) {
      for(int r = 0; r < 2; ++r)
        for(int s = 0; s < 2; ++s) {
          // L_ji = −wQ (rows of j, columns of i); keep whichever block lies below the diagonal.
          if(fj > fi)
            triplets.emplace_back(2 * fj + r, 2 * fi + s, -w * Q[2 * r + s]);
          else
            triplets.emplace_back(2 * fi + s, 2 * fj + r, -w * Q[2 * r + s]);
        }
    } else if(fi != invalid && constraints.is_hard[j]) {
      const std::complex<double> x = constraints.hard_value[j];
      for(int s = 0; s < 2; ++s)
        b[2 * fi + s] += w * (Q[s] * x.real() + Q[2 + s] * x.imag()); // + w Qᵀ x_j
    } else if(fj != invalid && constraints.is_hard[i]) {
      const std::complex<double> x = constraints.hard_value[i];
      for(int r = 0; r < 2; ++r)
        b[2 * fj + r] += w * (Q[2 * r] * x.real() + Q[2 * r + 1] * x.imag()); // + w Q x_i
    }
  }
  Eigen::VectorXd mass(2 * static_cast<Eigen::Index>(nf));
  for(std::uint32_t v = 0; v < V; ++v) {
    const std::uint32_t f = free_id[v];
    if(f == invalid)
      continue;
    const double m = surface.vertex_mass(v);
    mass[2 * f] = mass[2 * f + 1] = m;
    const double diagonal = m * (constraints.soft_weight[v] + (constrained[surface.vertex_component(v)] ? 0. : shift));
    if(diagonal != 0.) {
      triplets.emplace_back(2 * f, 2 * f, diagonal);
      triplets.emplace_back(2 * f + 1, 2 * f + 1, diagonal);
    }
    b[2 * f] += m * constraints.soft_target[v].real();
    b[2 * f + 1] += m * constraints.soft_target[v].imag();
  }
  Sparse A(2 * static_cast<Eigen::Index>(nf), 2 * static_cast<Eigen::Index>(nf));
  A.setFromTriplets(triplets.begin(), triplets.end());
  std::vector<Eigen::Triplet<double>>().swap(triplets);
  report.seconds_assembly = seconds_since(start);

  // ---- factorization ------------------------------------------------------------------------
  const auto factor_start = Clock::now();
  Eigen::VectorXd eigen_rows = Eigen::VectorXd::Zero(mass.size());
  for(std::uint32_t v = 0; v < V; ++v)
    if(free_id[v] != invalid && !constrained[surface.vertex_component(v)])
      eigen_rows[2 * free_id[v]] = eigen_rows[2 * free_id[v] + 1] = 1.;
  bool has_eigen_rows = false;
  for(std::size_t c = 0; c < C; ++c)
    has_eigen_rows |= !constrained[c] && component_begin[c + 1] > component_begin[c];
  // Measured: conjugate gradients win for a single Dirichlet solve at every size (also against
  // CHOLMOD: 50k faces 0.35 s vs 0.6 s CPU); a factorization pays off for the eigensolver's many
  // solves, with CHOLMOD at every size measured (up to 1M faces), with SimplicialLDLT on small meshes only.
#if defined(RESY_HAS_CHOLMOD)
  const bool automatic_direct = has_eigen_rows;
#else
  const bool automatic_direct = has_eigen_rows && 2 * nf <= direct_solver_limit;
#endif
  const bool direct = options.solver == Linear_solver_kind::DIRECT ||
                      (options.solver == Linear_solver_kind::AUTOMATIC && automatic_direct);
  Linear_solver solver(A, mass, eigen_rows, direct);
  bool prepared = nf == 0 || solver.prepare();
  // A factor too large for memory or 32-bit indices: AUTOMATIC falls back to linear memory.
  if(!prepared && direct && options.solver == Linear_solver_kind::AUTOMATIC && solver.factor_too_large()) {
    solver.use_iterative();
    prepared = solver.prepare();
  }
  report.direct_solver = solver.is_direct();
  if(!prepared)
    return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail, solver.is_direct() ? "the sparse factorization of the connection Laplacian failed"
                                   : "the connection Laplacian has a non-positive diagonal");
  report.seconds_factorization = seconds_since(factor_start);

  // ---- solves -------------------------------------------------------------------------------
  const auto solve_start = Clock::now();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * static_cast<Eigen::Index>(nf));
  bool any_direct = false;
  for(std::size_t c = 0; c < C; ++c)
    any_direct |= constrained[c] && component_begin[c + 1] > component_begin[c];
  if(any_direct) {
    Eigen::MatrixXd X;
    if(!solver.solve(b, X, options.linear_tolerance, std::max<int>(1000, static_cast<int>(20 * std::sqrt(double(nf)) + 1000)), 0.))
      return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail, "the constrained solve failed");
    x = X.col(0);
  }

  report.component_eigenvalues.assign(C, std::numeric_limits<double>::quiet_NaN());
  report.eigenvalue = std::numeric_limits<double>::quiet_NaN();
  report.iterations = 0;
  report.residual = 0.;
  report.converged = true;
  std::vector<std::uint32_t> eigen_components;
  for(std::uint32_t c = 0; c < C; ++c)
    if(!constrained[c] && component_begin[c + 1] > component_begin[c])
      eigen_components.push_back(c);
  if(!eigen_components.empty()) {
    std::vector<Block_range> ranges;
    for(std::uint32_t c : eigen_components)
      ranges.push_back({2 * static_cast<Eigen::Index>(component_begin[c]),
                        2 * static_cast<Eigen::Index>(component_begin[c + 1] - component_begin[c])});
    std::vector<double> lambdas, residuals;
    Eigen::VectorXd eigenvectors = Eigen::VectorXd::Zero(x.size());
    if(const Error_code code = smallest_eigenvectors(solver, mass, shift, ranges, options, eigenvectors, lambdas,
                                                     residuals, report.iterations, detail);
       code != Error_code::OK)
      return code;
    double largest = -std::numeric_limits<double>::infinity();
    for(std::size_t q = 0; q < eigen_components.size(); ++q) {
      const std::uint32_t c = eigen_components[q];
      report.residual = std::max(report.residual, residuals[q]);
      report.component_eigenvalues[c] = lambdas[q];
      largest = std::max(largest, lambdas[q]);
      // Scale so that the mass-weighted mean of |u|² is 1.
      const double area = 0.5 * mass.segment(ranges[q].begin, ranges[q].size).sum();
      x.segment(ranges[q].begin, ranges[q].size) = std::sqrt(area) * eigenvectors.segment(ranges[q].begin, ranges[q].size);
    }
    report.eigenvalue = largest;
    report.converged = report.residual < options.tolerance;
  }

  std::vector<std::complex<double>> values(V);
  for(std::uint32_t v = 0; v < V; ++v) {
    if(!surface.is_used_vertex(v))
      continue;
    if(constraints.is_hard[v])
      values[v] = constraints.hard_value[v];
    else
      values[v] = {x[2 * free_id[v]], x[2 * free_id[v] + 1]};
  }
  report.linear_iterations = solver.iterations();
  field = Reflection_field(surface_pointer, n, std::move(values));
  const double mass_norm = mass_norm_squared(field);
  report.energy = mass_norm > 0. ? connection_energy(field, options.weights) / mass_norm : 0.;
  report.seconds_solve = seconds_since(solve_start);
  return Error_code::OK;
}

} // namespace internal

Error_code compute_smoothest_field(const std::shared_ptr<const Field_surface>& surface, const Field_options& options,
                                   Reflection_field& field, Field_report& report, Error_detail* detail)
{
  report = Field_report();
  if(!surface)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "no surface");
  if(const Error_code code = internal::check_field_options(options, detail); code != Error_code::OK)
    return code;
  internal::Field_constraints constraints(surface->number_of_vertices());
  if(options.boundary == Boundary_condition::ALIGNED)
    internal::add_aligned_boundary(*surface, options.n, constraints);
  return internal::solve_field(surface, options, constraints, field, report, detail);
}

Error_code compute_designed_field(const std::shared_ptr<const Field_surface>& surface,
                                  const std::vector<Design_element>& elements, const Field_options& options,
                                  Reflection_field& field, Field_report& report, Error_detail* detail)
{
  report = Field_report();
  if(!surface)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "no surface");
  if(const Error_code code = internal::check_field_options(options, detail); code != Error_code::OK)
    return code;
  const auto start = std::chrono::steady_clock::now();
  internal::Field_constraints constraints(surface->number_of_vertices());
  if(const Error_code code =
       internal::add_design_elements(*surface, options.n, elements, constraints, report.element_vertices, detail);
     code != Error_code::OK)
    return code;
  if(options.boundary == Boundary_condition::ALIGNED)
    internal::add_aligned_boundary(*surface, options.n, constraints);
  const double seconds_constraints = internal::seconds_since(start);
  auto element_vertices = std::move(report.element_vertices);
  const Error_code code = internal::solve_field(surface, options, constraints, field, report, detail);
  report.element_vertices = std::move(element_vertices);
  report.seconds_assembly += seconds_constraints;
  return code;
}

} // namespace ReSy
