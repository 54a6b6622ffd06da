// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "field/linear_solver.h"

#include <ReSy/field/solve_reflection_field.h>

#include <Eigen/SparseCholesky>
#if defined(RESY_HAS_CHOLMOD)
#include "field/cholmod_support.h"
#include "field/seam_cholesky.h"

#include <cholmod.h>
#endif

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdlib>
#include <link.h>
#include <cmath>

namespace ReSy {
namespace internal {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// the largest seam (vertices touching a flipped block) solved through its dense Schur complement:
/// Σ is 2m×2m (32 MB and ~1 s of dense work at m = 1000); a longer seam uses the real 2V×2V factor.
/// The seam of `orient_with_few_seams` has O(√V) vertices (448 at V = 100k, 1,000 at 500k), and
/// the O(m³) dense work stays below the sparse factorization's O(V^1.5) while m ≤ 4√V.
constexpr std::size_t max_seam_vertices = 2000;
std::size_t seam_limit(std::size_t vertices)
{
  return std::min(max_seam_vertices, static_cast<std::size_t>(4. * std::sqrt(static_cast<double>(vertices))));
}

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

/// METIS (else AMD, else the identity) on the vertex graph of `lower`
std::vector<int> vertex_order(const Sparse_matrix& lower, cholmod_common& common)
{
  std::vector<int> column_begin, vertex_rows;
  vertex_pattern(lower, column_begin, vertex_rows);
  return graph_order(static_cast<std::size_t>(lower.rows()) / 2, column_begin, vertex_rows, false, common);
}

/// the vertex order expanded to both unknowns of a vertex
std::vector<int> expanded_order(const std::vector<int>& vertex_order)
{
  std::vector<int> order(2 * vertex_order.size());
  for(std::size_t v = 0; v < vertex_order.size(); ++v) {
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
  double seconds_ordering = 0.;
#if defined(RESY_HAS_CHOLMOD)
  cholmod_common common;
  cholmod_factor* factor = nullptr;
  bool complex = false; // the factor is of the complex Hermitian V×V form
  std::vector<int> complex_column_begin, complex_rows;
  std::vector<double> complex_values;
  std::unique_ptr<Seam_cholesky> seam; // the complex form with a seam of flips (instead of `factor`)

  bool use_cholmod() const { return backend == Cholesky_backend::BEST; }
  void free_factor()
  {
    if(factor)
      cholmod_free_factor(&factor, &common);
    seam.reset();
  }
  bool factorize_cholmod(const Sparse_matrix& lower)
  {
    free_factor();
    const std::size_t rows = static_cast<std::size_t>(lower.rows());
    if(!lower.isCompressed())
      return false;
    cholmod_sparse matrix =
        cholmod_view(rows, const_cast<int*>(lower.outerIndexPtr()), const_cast<int*>(lower.innerIndexPtr()),
                     const_cast<double*>(lower.valuePtr()), static_cast<std::size_t>(lower.nonZeros()));
    const auto start = Clock::now();
    std::vector<int> order;
    complex = false;
    if(ordering == Cholesky_ordering::VERTEX_BLOCKS) {
      if(rows % 2 != 0)
        return false;
      // The complex form when every 2×2 block is a rotation-scaling; with a short seam of flips the
      // complex form and a Schur complement on the seam; else the real 2V×2V factor.
      Seam_split split;
      const std::size_t vertices = rows / 2;
      if(split_seam(lower, seam_limit(vertices), split)) {
        if(!split.seam.empty()) {
          seam = std::make_unique<Seam_cholesky>(common);
          if(seam->factorize(split, seconds_ordering))
            return true;
          seam.reset();
        } else {
          complex_column_begin = std::move(split.column_begin);
          complex_rows = std::move(split.rows);
          complex_values = std::move(split.values);
        }
      }
      order = vertex_order(lower, common);
      common.nmethods = 1;
      common.method[0].ordering = CHOLMOD_GIVEN;
      if(split.seam.empty() && !complex_rows.empty())
        return factorize_complex(order, start);
      order = expanded_order(order);
    }
    common.postorder = 1;
    common.supernodal = CHOLMOD_SUPERNODAL;
    factor = cholmod_analyze_p(&matrix, order.empty() ? nullptr : order.data(), nullptr, 0, &common);
    seconds_ordering = seconds_since(start);
    if(!factor)
      return false;
    return cholmod_factorize(&matrix, factor, &common) != 0 && common.status == CHOLMOD_OK &&
           factor->minor == factor->n;
  }
  /// the factorization of the complex form (arrays filled by split_seam()) in the vertex order
  bool factorize_complex(std::vector<int>& order, Clock::time_point start)
  {
    const std::size_t n = complex_column_begin.size() - 1;
    cholmod_sparse matrix = cholmod_view(n, complex_column_begin.data(), complex_rows.data(), complex_values.data(),
                                         complex_rows.size(), CHOLMOD_COMPLEX);
    common.postorder = 1;
    common.supernodal = CHOLMOD_SUPERNODAL;
    factor = cholmod_analyze_p(&matrix, order.data(), nullptr, 0, &common);
    seconds_ordering = seconds_since(start);
    if(!factor)
      return false;
    complex = true;
    const bool ok =
        cholmod_factorize(&matrix, factor, &common) != 0 && common.status == CHOLMOD_OK && factor->minor == factor->n;
    std::vector<int>().swap(complex_column_begin);
    std::vector<int>().swap(complex_rows);
    std::vector<double>().swap(complex_values);
    return ok;
  }
  bool solve_cholmod(const Eigen::MatrixXd& B, Eigen::MatrixXd& X)
  {
    if(seam)
      return seam->solve(B, X);
    // With the complex form, the real unknowns (2v, 2v+1) are the interleaved real and imaginary
    // parts of z_v: the same memory layout, half the rows.
    cholmod_dense b{};
    b.nrow = static_cast<std::size_t>(complex ? B.rows() / 2 : B.rows());
    b.ncol = static_cast<std::size_t>(B.cols());
    b.nzmax = b.nrow * b.ncol;
    b.d = b.nrow;
    b.x = const_cast<double*>(B.data());
    b.xtype = complex ? CHOLMOD_COMPLEX : CHOLMOD_REAL;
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

Sparse_cholesky::Sparse_cholesky(Cholesky_backend backend, Cholesky_ordering ordering)
  : m_impl(new Impl)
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
#if defined(RESY_HAS_CHOLMOD)
  if(m_impl->use_cholmod() && m_impl->factored && m_impl->seam)
    return "CHOLMOD complex Hermitian + seam Schur complement (" + std::to_string(m_impl->seam->seam_size()) +
           " vertices)";
  if(m_impl->use_cholmod() && m_impl->factored && m_impl->complex)
    return "CHOLMOD complex Hermitian";
#endif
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
  const auto start = Clock::now();
  if(d.ordering == Cholesky_ordering::VERTEX_BLOCKS) {
    d.block_ldlt.analyzePattern(lower);
    d.seconds_ordering = seconds_since(start);
    d.block_ldlt.factorize(lower);
    d.factored = d.block_ldlt.info() == Eigen::Success && (d.block_ldlt.vectorD().array() > 0.).all();
  } else {
    d.scalar_ldlt.analyzePattern(lower);
    d.seconds_ordering = seconds_since(start);
    d.scalar_ldlt.factorize(lower);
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

double Sparse_cholesky::seconds_ordering() const { return m_impl->seconds_ordering; }

double Sparse_cholesky::factor_entries() const
{
  const Impl& d = *m_impl;
  if(!d.factored)
    return 0.;
#if defined(RESY_HAS_CHOLMOD)
  if(d.use_cholmod())
    return d.seam ? d.seam->factor_entries() : d.complex ? 2. * d.common.lnz : d.common.lnz;
#endif
  return d.ordering == Cholesky_ordering::VERTEX_BLOCKS
             ? static_cast<double>(d.block_ldlt.matrixL().nestedExpression().nonZeros())
             : static_cast<double>(d.scalar_ldlt.matrixL().nestedExpression().nonZeros());
}

Linear_solver::Linear_solver(const Sparse_matrix& lower, bool direct, Cholesky_backend backend,
                             Cholesky_ordering ordering)
  : m_lower(lower)
  , m_direct(direct)
  , m_cholesky(backend, ordering)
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

Eigen::MatrixXd Linear_solver::apply(const Eigen::MatrixXd& Y) const
{
  // The compressed columns of the symmetric A are also its compressed rows: a product by rows
  // gathers (one dot product per row) instead of scattering, about 1.3 times faster.
  using Row_major = Eigen::SparseMatrix<double, Eigen::RowMajor>;
  const Eigen::Map<const Row_major> rows(m_full.rows(), m_full.cols(), m_full.nonZeros(), m_full.outerIndexPtr(),
                                         m_full.innerIndexPtr(), m_full.valuePtr());
  Eigen::MatrixXd Z(Y.rows(), Y.cols());
  for(Eigen::Index c = 0; c < Y.cols(); ++c)
    Z.col(c).noalias() = rows * Y.col(c);
  return Z;
}

bool Linear_solver::solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X, double tolerance, int max_iterations,
                          double sigma)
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

std::string field_blas_library()
{
#if defined(RESY_HAS_CHOLMOD)
  std::vector<std::string> found;
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* data) {
        if(info->dlpi_name && *info->dlpi_name) {
          char resolved[PATH_MAX];
          const std::string path = realpath(info->dlpi_name, resolved) ? resolved : info->dlpi_name;
          if(path.find("blas") != std::string::npos || path.find("mkl") != std::string::npos ||
             path.find("blis") != std::string::npos)
            static_cast<std::vector<std::string>*>(data)->push_back(path);
        }
        return 0;
      },
      &found);
  for(const bool blas_only : {true, false})
    for(const std::string& path : found)
      if(path.find("openblas") != std::string::npos && (!blas_only || path.find("lapack") == std::string::npos))
        return "OpenBLAS (" + path + ")";
  for(const std::string& path : found)
    if(path.find("mkl") != std::string::npos || path.find("blis") != std::string::npos)
      return path;
  for(const std::string& path : found)
    if(path.find("/blas/") != std::string::npos || path.find("libblas") != std::string::npos)
      return "reference BLAS (" + path + ")";
  return found.empty() ? "unknown" : found.front();
#else
  return "none";
#endif
}

} // namespace ReSy
