// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "field/linear_solver.h"

#include <Eigen/SparseCholesky>
#if defined(RESY_HAS_CHOLMOD)
#include <cholmod.h>
#endif

#include <cmath>

namespace ReSy {
namespace internal {

namespace {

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

/// a symmetric CHOLMOD matrix (lower triangle stored) on the caller's arrays
cholmod_sparse cholmod_view(std::size_t n, int* column_begin, int* rows, double* values, std::size_t nonzeros)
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

/// METIS (else AMD, else the identity) on the vertex graph of `lower`, expanded to both unknowns of a vertex
std::vector<int> vertex_block_order(const Sparse_matrix& lower, cholmod_common& common)
{
  const std::size_t rows = static_cast<std::size_t>(lower.rows());
  std::vector<int> column_begin, vertex_rows;
  vertex_pattern(lower, column_begin, vertex_rows);
  const std::size_t n = rows / 2;
  std::vector<double> ones(vertex_rows.size(), 1.);
  cholmod_sparse graph = cholmod_view(n, column_begin.data(), vertex_rows.data(), ones.data(), vertex_rows.size());
  std::vector<int> vertex_order(n);
  bool ordered = n > 1 && cholmod_metis(&graph, nullptr, 0, 0, vertex_order.data(), &common) != 0;
  if(!ordered)
    ordered = cholmod_amd(&graph, nullptr, 0, vertex_order.data(), &common) != 0;
  if(!ordered)
    for(std::size_t v = 0; v < n; ++v)
      vertex_order[v] = static_cast<int>(v);
  std::vector<int> order(rows);
  for(std::size_t v = 0; v < n; ++v) {
    order[2 * v] = 2 * vertex_order[v];
    order[2 * v + 1] = 2 * vertex_order[v] + 1;
  }
  return order;
}
#endif

} // namespace

struct Sparse_cholesky::Impl
{
  Cholesky_backend backend;
  Cholesky_ordering ordering;
  Eigen::SimplicialLDLT<Sparse_matrix, Eigen::Lower, Block_amd_ordering> block_ldlt;
  Eigen::SimplicialLDLT<Sparse_matrix, Eigen::Lower, Eigen::AMDOrdering<int>> scalar_ldlt;
  bool factored = false;
#if defined(RESY_HAS_CHOLMOD)
  cholmod_common common;
  cholmod_factor* factor = nullptr;

  bool use_cholmod() const { return backend == Cholesky_backend::BEST; }
  void free_factor()
  {
    if(factor)
      cholmod_free_factor(&factor, &common);
  }
  bool factorize_cholmod(const Sparse_matrix& lower)
  {
    free_factor();
    const std::size_t rows = static_cast<std::size_t>(lower.rows());
    if(!lower.isCompressed())
      return false;
    cholmod_sparse matrix = cholmod_view(rows, const_cast<int*>(lower.outerIndexPtr()), const_cast<int*>(lower.innerIndexPtr()),
                                         const_cast<double*>(lower.valuePtr()), static_cast<std::size_t>(lower.nonZeros()));
    std::vector<int> order;
    if(ordering == Cholesky_ordering::VERTEX_BLOCKS) {
      if(rows % 2 != 0)
        return false;
      order = vertex_block_order(lower, common);
      common.nmethods = 1;
      common.method[0].ordering = CHOLMOD_GIVEN;
    }
    common.postorder = 1;
    common.supernodal = CHOLMOD_SUPERNODAL;
    factor = cholmod_analyze_p(&matrix, order.empty() ? nullptr : order.data(), nullptr, 0, &common);
    if(!factor)
      return false;
    return cholmod_factorize(&matrix, factor, &common) != 0 && common.status == CHOLMOD_OK && factor->minor == factor->n;
  }
  bool solve_cholmod(const Eigen::MatrixXd& B, Eigen::MatrixXd& X)
  {
    cholmod_dense b{};
    b.nrow = static_cast<std::size_t>(B.rows());
    b.ncol = static_cast<std::size_t>(B.cols());
    b.nzmax = b.nrow * b.ncol;
    b.d = b.nrow;
    b.x = const_cast<double*>(B.data());
    b.xtype = CHOLMOD_REAL;
    b.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* x = cholmod_solve(CHOLMOD_A, factor, &b, &common);
    if(!x)
      return false;
    X = Eigen::Map<const Eigen::MatrixXd>(static_cast<const double*>(x->x), B.rows(), B.cols());
    cholmod_free_dense(&x, &common);
    return true;
  }
#else
  bool use_cholmod() const { return false; }
#endif
};

Sparse_cholesky::Sparse_cholesky(Cholesky_backend backend, Cholesky_ordering ordering) : m_impl(new Impl)
{
  m_impl->backend = backend;
  m_impl->ordering = ordering;
#if defined(RESY_HAS_CHOLMOD)
  cholmod_start(&m_impl->common);
  m_impl->common.print = 0;
#endif
}

Sparse_cholesky::~Sparse_cholesky()
{
#if defined(RESY_HAS_CHOLMOD)
  m_impl->free_factor();
  cholmod_finish(&m_impl->common);
#endif
}

bool Sparse_cholesky::has_cholmod()
{
#if defined(RESY_HAS_CHOLMOD)
  return true;
#else
  return false;
#endif
}

std::string Sparse_cholesky::name() const
{
  return m_impl->use_cholmod() ? "CHOLMOD" : "Eigen SimplicialLDLT";
}

bool Sparse_cholesky::factorize(const Sparse_matrix& lower)
{
  Impl& d = *m_impl;
  d.factored = false;
#if defined(RESY_HAS_CHOLMOD)
  if(d.use_cholmod())
    return d.factored = d.factorize_cholmod(lower);
#endif
  // LDLᵀ also factors indefinite matrices: a non-positive pivot means A is not definite.
  if(d.ordering == Cholesky_ordering::VERTEX_BLOCKS) {
    d.block_ldlt.compute(lower);
    d.factored = d.block_ldlt.info() == Eigen::Success && (d.block_ldlt.vectorD().array() > 0.).all();
  } else {
    d.scalar_ldlt.compute(lower);
    d.factored = d.scalar_ldlt.info() == Eigen::Success && (d.scalar_ldlt.vectorD().array() > 0.).all();
  }
  return d.factored;
}

bool Sparse_cholesky::solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X)
{
  Impl& d = *m_impl;
  if(!d.factored)
    return false;
#if defined(RESY_HAS_CHOLMOD)
  if(d.use_cholmod())
    return d.solve_cholmod(B, X) && X.allFinite();
#endif
  if(d.ordering == Cholesky_ordering::VERTEX_BLOCKS) {
    X = d.block_ldlt.solve(B);
    return d.block_ldlt.info() == Eigen::Success && X.allFinite();
  }
  X = d.scalar_ldlt.solve(B);
  return d.scalar_ldlt.info() == Eigen::Success && X.allFinite();
}

bool Sparse_cholesky::too_large() const
{
#if defined(RESY_HAS_CHOLMOD)
  return m_impl->use_cholmod() &&
         (m_impl->common.status == CHOLMOD_OUT_OF_MEMORY || m_impl->common.status == CHOLMOD_TOO_LARGE);
#else
  return false;
#endif
}

double Sparse_cholesky::factor_entries() const
{
  const Impl& d = *m_impl;
  if(!d.factored)
    return 0.;
#if defined(RESY_HAS_CHOLMOD)
  if(d.use_cholmod())
    return d.common.lnz;
#endif
  return d.ordering == Cholesky_ordering::VERTEX_BLOCKS ? static_cast<double>(d.block_ldlt.matrixL().nestedExpression().nonZeros())
                                                        : static_cast<double>(d.scalar_ldlt.matrixL().nestedExpression().nonZeros());
}

Linear_solver::Linear_solver(const Sparse_matrix& lower, bool direct, Cholesky_backend backend, Cholesky_ordering ordering)
  : m_lower(lower), m_direct(direct), m_cholesky(backend, ordering)
{}

void Linear_solver::set_shift_diagonal(const Eigen::VectorXd& mass, const Eigen::VectorXd& rows)
{
  m_mass = mass;
  m_rows = rows;
}

bool Linear_solver::prepare()
{
  m_full = m_lower.selfadjointView<Eigen::Lower>();
  if(m_direct)
    return m_cholesky.factorize(m_lower);
  m_diagonal = m_full.diagonal();
  return m_diagonal.allFinite() && (m_diagonal.array() > 0.).all();
}

bool Linear_solver::solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X, double tolerance, int max_iterations, double sigma)
{
  if(m_direct)
    return m_cholesky.solve(B, X);
  if(m_mass.size() != m_lower.rows()) {
    m_mass = Eigen::VectorXd::Zero(m_lower.rows());
    m_rows = Eigen::VectorXd::Zero(m_lower.rows());
  }
  const Eigen::VectorXd extra = sigma * m_mass.cwiseProduct(m_rows);
  const Eigen::VectorXd inverse_diagonal = (m_diagonal + extra).cwiseInverse();
  X.setZero(B.rows(), B.cols());
  for(Eigen::Index c = 0; c < B.cols(); ++c) {
    const Eigen::VectorXd b = B.col(c);
    if(b.norm() == 0.)
      continue;
    Eigen::VectorXd x;
    conjugate_gradients(b, x, extra, inverse_diagonal, tolerance, max_iterations);
    X.col(c) = x;
  }
  return X.allFinite();
}

void Linear_solver::conjugate_gradients(const Eigen::VectorXd& b, Eigen::VectorXd& x, const Eigen::VectorXd& extra,
                                        const Eigen::VectorXd& inverse_diagonal, double tolerance, int max_iterations)
{
  // Preconditioned conjugate gradients from x = 0.
  const double b_norm = b.norm();
  x = Eigen::VectorXd::Zero(b.size());
  Eigen::VectorXd r = b, z = inverse_diagonal.cwiseProduct(r), p = z, q;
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
}

} // namespace internal
} // namespace ReSy
