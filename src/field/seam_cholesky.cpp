// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "field/seam_cholesky.h"

#include "field/cholmod_support.h"

#include <chrono>
#include <complex>
#include <cstdint>
#include <utility>

namespace ReSy {
namespace internal {

namespace {

using Clock = std::chrono::steady_clock;

/// B (real, 2n×k) seen as the complex n×k matrix of its interleaved rows
cholmod_dense complex_dense_view(const Eigen::MatrixXd& B)
{
  cholmod_dense b{};
  b.nrow = static_cast<std::size_t>(B.rows() / 2);
  b.ncol = static_cast<std::size_t>(B.cols());
  b.nzmax = b.nrow * b.ncol;
  b.d = b.nrow;
  b.x = const_cast<double*>(B.data());
  b.xtype = CHOLMOD_COMPLEX;
  b.dtype = CHOLMOD_DOUBLE;
  return b;
}

/// a fill-reducing order of the vertices off the seam (METIS, else AMD, else as numbered), then the seam
std::vector<int> seam_last_order(const Seam_split& split, const std::vector<int>& seam_position, cholmod_common& common)
{
  const int n = static_cast<int>(split.column_begin.size()) - 1;
  std::vector<int> interior_id(static_cast<std::size_t>(n), -1), interior_vertex;
  for(int v = 0; v < n; ++v)
    if(seam_position[static_cast<std::size_t>(v)] < 0) {
      interior_id[static_cast<std::size_t>(v)] = static_cast<int>(interior_vertex.size());
      interior_vertex.push_back(v);
    }
  const std::size_t interior = interior_vertex.size();
  std::vector<int> begin(interior + 1, 0), rows;
  rows.reserve(split.rows.size());
  for(int c = 0; c < n; ++c) {
    const int id = interior_id[static_cast<std::size_t>(c)];
    if(id < 0)
      continue;
    for(int p = split.column_begin[static_cast<std::size_t>(c)];
        p < split.column_begin[static_cast<std::size_t>(c) + 1]; ++p)
      if(interior_id[static_cast<std::size_t>(split.rows[static_cast<std::size_t>(p)])] >= 0)
        rows.push_back(interior_id[static_cast<std::size_t>(split.rows[static_cast<std::size_t>(p)])]);
    begin[static_cast<std::size_t>(id) + 1] = static_cast<int>(rows.size());
  }
  const std::vector<int> interior_order = graph_order(interior, begin, rows, true, common);
  std::vector<int> order;
  order.reserve(static_cast<std::size_t>(n));
  for(int k : interior_order)
    order.push_back(interior_vertex[static_cast<std::size_t>(k)]);
  order.insert(order.end(), split.seam.begin(), split.seam.end());
  return order;
}

} // namespace

bool split_seam(const Sparse_matrix& lower, std::size_t max_seam, Seam_split& split)
{
  const Eigen::Index n = lower.rows() / 2;
  split.column_begin.assign(static_cast<std::size_t>(n) + 1, 0);
  split.rows.clear();
  split.values.clear();
  split.seam.clear();
  split.rest.clear();
  split.rows.reserve(static_cast<std::size_t>(lower.nonZeros() / 4 + n));
  split.values.reserve(2 * split.rows.capacity());
  std::vector<std::uint8_t> on_seam(static_cast<std::size_t>(n), 0);
  std::size_t seam_count = 0;
  const auto mark = [&](Eigen::Index v) {
    if(!on_seam[static_cast<std::size_t>(v)]) {
      on_seam[static_cast<std::size_t>(v)] = 1;
      ++seam_count;
    }
  };
  std::vector<std::pair<Eigen::Index, double>> first, second;
  for(Eigen::Index c = 0; c < n; ++c) {
    // Column 2c holds B₀₀ (even rows) and B₁₀ (odd rows) of each block (r, c), column 2c+1 holds B₀₁ and B₁₁.
    first.clear();
    second.clear();
    for(Sparse_matrix::InnerIterator it(lower, 2 * c); it; ++it)
      first.emplace_back(it.row(), it.value());
    for(Sparse_matrix::InnerIterator it(lower, 2 * c + 1); it; ++it)
      second.emplace_back(it.row(), it.value());
    std::size_t k = 0, m = 0;
    while(k < first.size() || m < second.size()) {
      const Eigen::Index r = k < first.size() && (m == second.size() || first[k].first / 2 <= second[m].first / 2)
                                 ? first[k].first / 2
                                 : second[m].first / 2;
      double b00 = 0., b10 = 0., b01 = 0., b11 = 0.;
      for(; k < first.size() && first[k].first / 2 == r; ++k)
        (first[k].first % 2 == 0 ? b00 : b10) = first[k].second;
      for(; m < second.size() && second[m].first / 2 == r; ++m)
        (second[m].first % 2 == 0 ? b01 : b11) = second[m].second;
      if(r == c)
        b01 = b10; // the diagonal block is symmetric; its upper entry is not stored
      double a = b00, b = b10;
      if(b00 != b11 || b01 != -b10) {
        a = 0.5 * (b00 + b11);
        b = 0.5 * (b10 - b01);
        split.rest.push_back({static_cast<int>(r), static_cast<int>(c), 0.5 * (b00 - b11), 0.5 * (b01 + b10)});
        mark(r);
        mark(c);
        if(seam_count > max_seam)
          return false;
      }
      split.rows.push_back(static_cast<int>(r));
      split.values.push_back(a);
      split.values.push_back(b);
    }
    split.column_begin[static_cast<std::size_t>(c) + 1] = static_cast<int>(split.rows.size());
  }
  for(Eigen::Index v = 0; v < n; ++v)
    if(on_seam[static_cast<std::size_t>(v)])
      split.seam.push_back(static_cast<int>(v));
  return true;
}

Seam_cholesky::~Seam_cholesky()
{
  if(m_factor)
    cholmod_free_factor(&m_factor, &m_common);
}

bool Seam_cholesky::factorize(Seam_split& split, double& seconds_ordering)
{
  const auto start = Clock::now();
  const int n = static_cast<int>(split.column_begin.size()) - 1;
  const int m = static_cast<int>(split.seam.size());
  m_interior = n - m;
  m_seam_position.assign(static_cast<std::size_t>(n), -1);
  for(int k = 0; k < m; ++k)
    m_seam_position[static_cast<std::size_t>(split.seam[static_cast<std::size_t>(k)])] = k;
  std::vector<int> order = seam_last_order(split, m_seam_position, m_common);
  cholmod_sparse H = cholmod_view(static_cast<std::size_t>(n), split.column_begin.data(), split.rows.data(),
                                  split.values.data(), split.rows.size(), CHOLMOD_COMPLEX);
  m_common.nmethods = 1;
  m_common.method[0].ordering = CHOLMOD_GIVEN;
  m_common.postorder = 0; // keep the seam last (the order off the seam is postordered by METIS already)
  m_common.supernodal = CHOLMOD_SUPERNODAL;
  m_factor = cholmod_analyze_p(&H, order.data(), nullptr, 0, &m_common);
  m_common.postorder = 1;
  seconds_ordering = std::chrono::duration<double>(Clock::now() - start).count();
  if(!m_factor || !m_factor->is_super || m_factor->n != static_cast<std::size_t>(n))
    return false;
  // The Schur complement below reads the seam as the factor's last m columns.
  const int* perm = static_cast<const int*>(m_factor->Perm);
  for(int k = 0; k < n; ++k)
    if(perm[k] != order[static_cast<std::size_t>(k)])
      return false;
  const bool ok = cholmod_factorize(&H, m_factor, &m_common) != 0 && m_common.status == CHOLMOD_OK &&
                  m_factor->minor == m_factor->n && m_factor->xtype == CHOLMOD_COMPLEX;
  std::vector<int>().swap(split.column_begin);
  std::vector<int>().swap(split.rows);
  std::vector<double>().swap(split.values);
  return ok && form_schur_complement(split);
}

bool Seam_cholesky::form_schur_complement(const Seam_split& split)
{
  // L_SS: the columns m_interior… of the supernodal factor (each supernode a dense column-major
  // nsrow × ncols block of complex entries; rows below a seam column are seam rows).
  const Eigen::Index m = static_cast<Eigen::Index>(split.seam.size());
  m_trailing.setZero(m, m);
  const int* super = static_cast<const int*>(m_factor->super);
  const int* pi = static_cast<const int*>(m_factor->pi);
  const int* px = static_cast<const int*>(m_factor->px);
  const int* s = static_cast<const int*>(m_factor->s);
  const double* x = static_cast<const double*>(m_factor->x);
  for(std::size_t k = 0; k < m_factor->nsuper; ++k) {
    const int k1 = super[k], k2 = super[k + 1];
    if(k2 <= m_interior)
      continue;
    const int nsrow = pi[k + 1] - pi[k];
    for(int j = std::max(k1, m_interior); j < k2; ++j)
      for(int i = j - k1; i < nsrow; ++i) {
        const double* entry =
            x + 2 * (static_cast<std::ptrdiff_t>(px[k]) + (j - k1) * static_cast<std::ptrdiff_t>(nsrow) + i);
        m_trailing(s[pi[k] + i] - m_interior, j - m_interior) = {entry[0], entry[1]};
      }
  }
  // Σ = realform(L_SS L_SSᴴ) + R_SS
  const Eigen::MatrixXcd G = m_trailing.triangularView<Eigen::Lower>() * m_trailing.adjoint();
  Eigen::MatrixXd sigma(2 * m, 2 * m);
  for(Eigen::Index j = 0; j < m; ++j)
    for(Eigen::Index i = 0; i < m; ++i) {
      const std::complex<double> g = G(i, j);
      sigma.block<2, 2>(2 * i, 2 * j) << g.real(), -g.imag(), g.imag(), g.real();
    }
  for(const Seam_split::Rest& r : split.rest) {
    const Eigen::Index i = m_seam_position[static_cast<std::size_t>(r.row)];
    const Eigen::Index j = m_seam_position[static_cast<std::size_t>(r.column)];
    Eigen::Matrix2d block;
    block << r.p, r.q, r.q, -r.p;
    sigma.block<2, 2>(2 * i, 2 * j) += block;
    if(i != j)
      sigma.block<2, 2>(2 * j, 2 * i) += block;
  }
  m_schur.compute(sigma);
  return m_schur.info() == Eigen::Success;
}

bool Seam_cholesky::solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X)
{
  // P A Pᵀ = [[L_II, 0], [L_SI, L_SS]] [[L_IIᴴ, L_SIᴴ], [0, L_SSᴴ]] + R: with w = L⁻¹ P b, the seam
  // unknowns solve Σ x_S = L_SS w_S; then Lᴴ z = [w_I; L_SSᴴ x_S] gives the rest.
  const Eigen::Index m = m_trailing.rows();
  const Eigen::Index n = static_cast<Eigen::Index>(m_factor->n);
  cholmod_dense b = complex_dense_view(B);
  cholmod_dense* permuted = cholmod_solve(CHOLMOD_P, m_factor, &b, &m_common);
  cholmod_dense* w = permuted ? cholmod_solve(CHOLMOD_L, m_factor, permuted, &m_common) : nullptr;
  cholmod_free_dense(&permuted, &m_common);
  if(!w)
    return false;
  Eigen::Map<Eigen::MatrixXcd> W(static_cast<std::complex<double>*>(w->x), n, B.cols());
  Eigen::MatrixXcd reduced = m_trailing.triangularView<Eigen::Lower>() * W.bottomRows(m);
  const Eigen::MatrixXd seam_x = m_schur.solve(
      Eigen::Map<const Eigen::MatrixXd>(reinterpret_cast<const double*>(reduced.data()), 2 * m, B.cols()));
  W.bottomRows(m) =
      m_trailing.triangularView<Eigen::Lower>().adjoint() *
      Eigen::Map<const Eigen::MatrixXcd>(reinterpret_cast<const std::complex<double>*>(seam_x.data()), m, B.cols());
  cholmod_dense* z = cholmod_solve(CHOLMOD_Lt, m_factor, w, &m_common);
  cholmod_free_dense(&w, &m_common);
  cholmod_dense* result = z ? cholmod_solve(CHOLMOD_Pt, m_factor, z, &m_common) : nullptr;
  cholmod_free_dense(&z, &m_common);
  if(!result)
    return false;
  X = Eigen::Map<const Eigen::MatrixXd>(static_cast<const double*>(result->x), B.rows(), B.cols());
  cholmod_free_dense(&result, &m_common);
  return true;
}

double Seam_cholesky::factor_entries() const
{
  const double m = static_cast<double>(m_trailing.rows());
  return 2. * m_common.lnz + 2. * m * (2. * m + 1.);
}

} // namespace internal
} // namespace ReSy
