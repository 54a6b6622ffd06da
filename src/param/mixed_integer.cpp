// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "param/mixed_integer.h"

#include <algorithm>
#include <cmath>

namespace ReSy {
namespace internal {

namespace {
/// conditional variance below this fraction of the initial one: the variable is determined
constexpr double determined_fraction = 1e-9;
/// a determined value this close to an integer is that integer
constexpr double integer_tolerance = 1e-6;
/// a row whose conditional variance is below this fraction of its initial one is implied
constexpr double dependent_fraction = 1e-10;

double fraction(double x) { return std::abs(x - std::round(x)); }
} // namespace

Greedy_rounding::Greedy_rounding(const Eigen::MatrixXd& q_matrix, const Eigen::VectorXd& q_vector)
{
  const Eigen::Index p = q_matrix.rows();
  if(p == 0) {
    m_z.resize(0);
    return;
  }
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(q_matrix);
  m_k = ldlt.solve(Eigen::MatrixXd::Identity(p, p));
  m_k = 0.5 * (m_k + m_k.transpose()).eval();
  m_z = m_k * q_vector;
  m_k0 = m_k.diagonal();
}

void Greedy_rounding::add_constraint(const Eigen::VectorXd& row, Rounding_result& result)
{
  if(m_z.size() == 0)
    return;
  const Eigen::VectorXd kc = m_k * row;
  const double d = row.dot(kc);
  const double scale = row.cwiseAbs2().dot(m_k0);
  const double value = row.dot(m_z);
  if(!(d > dependent_fraction * scale)) {
    ++result.dependent_rows;
    if(std::abs(value) > integer_tolerance * (row.cwiseAbs().sum() + 1.))
      ++result.inconsistent_rows;
    return;
  }
  m_z -= kc * (value / d);
  m_k.noalias() -= kc * (kc.transpose() / d);
}

bool Greedy_rounding::determined(Eigen::Index i) const { return !(m_k(i, i) > determined_fraction * m_k0(i)); }

bool Greedy_rounding::impose_fix(Eigen::Index i, double value, Eigen::VectorXd& kc, double& d, double& shift)
{
  kc = m_k.col(i);
  d = kc(i);
  shift = (value - m_z(i)) / d;
  m_z += kc * shift;
  m_k.noalias() -= kc * (kc.transpose() / d);
  return true;
}

void Greedy_rounding::undo_fix(const Eigen::VectorXd& kc, double d, double shift)
{
  m_z -= kc * shift;
  m_k.noalias() += kc * (kc.transpose() / d);
}

bool Greedy_rounding::feasible(const std::vector<std::uint8_t>& fixed) const
{
  for(Eigen::Index j = 0; j < m_z.size(); ++j)
    if(!fixed[j] && determined(j) && fraction(m_z(j)) > integer_tolerance)
      return false;
  return true;
}

void Greedy_rounding::mark_implied(std::vector<std::uint8_t>& fixed) const
{
  for(Eigen::Index j = 0; j < m_z.size(); ++j)
    if(!fixed[j] && determined(j))
      fixed[j] = 1;
}

void Greedy_rounding::round(const std::vector<std::uint8_t>& is_cone, const Rounding_options& options,
                            Rounding_result& result)
{
  const Eigen::Index p = m_z.size();
  std::vector<std::uint8_t> fixed(static_cast<std::size_t>(p), 0);
  for(Eigen::Index j = 0; j < p; ++j)
    result.max_fraction = std::max(result.max_fraction, fraction(m_z(j)));
  Eigen::VectorXd kc;
  std::vector<Eigen::Index> candidates;
  while(true) {
    mark_implied(fixed);
    candidates.clear();
    bool cones_left = false;
    for(Eigen::Index j = 0; j < p; ++j)
      if(!fixed[j] && is_cone[j])
        cones_left = true;
    for(Eigen::Index j = 0; j < p; ++j)
      if(!fixed[j] && (!options.cones_first || !cones_left || is_cone[j]))
        candidates.push_back(j);
    if(candidates.empty())
      break;
    std::sort(candidates.begin(), candidates.end(),
              [&](Eigen::Index a, Eigen::Index b) { return fraction(m_z(a)) < fraction(m_z(b)); });
    std::size_t count = 1;
    if(options.batch)
      while(count < candidates.size() && fraction(m_z(candidates[count])) < options.batch_threshold)
        ++count;
    for(std::size_t c = 0; c < count; ++c) {
      const Eigen::Index i = candidates[c];
      if(fixed[i])
        continue;
      fixed[i] = 1;
      if(determined(i)) {
        result.failures += fraction(m_z(i)) > integer_tolerance ? 1 : 0;
        continue;
      }
      const double x = m_z(i), first = std::round(x), second = first + (x > first ? 1. : -1.);
      double d = 0., shift = 0.;
      impose_fix(i, first, kc, d, shift);
      ++result.steps;
      if(feasible(fixed))
        continue;
      if(!options.retry) {
        ++result.failures;
        continue;
      }
      undo_fix(kc, d, shift);
      ++result.retries;
      impose_fix(i, second, kc, d, shift);
      if(feasible(fixed))
        continue;
      undo_fix(kc, d, shift);
      impose_fix(i, first, kc, d, shift);
      ++result.failures;
    }
  }
}

} // namespace internal
} // namespace ReSy

namespace ReSy {
namespace internal {

bool integer_kernel(const std::vector<std::vector<std::pair<Eigen::Index, int>>>& rows, Eigen::Index p,
                    std::vector<std::vector<long long>>& basis)
{
  constexpr long long limit = 1ll << 40;
  const std::size_t m = rows.size(), n = static_cast<std::size_t>(p);
  // columns of [C; U], U = identity at the start; C U stays the reduced matrix
  std::vector<std::vector<long long>> column(n, std::vector<long long>(m + n, 0));
  for(std::size_t i = 0; i < m; ++i)
    for(const auto& [j, c] : rows[i])
      column[static_cast<std::size_t>(j)][i] += c;
  for(std::size_t j = 0; j < n; ++j)
    column[j][m + j] = 1;
  std::size_t pivots = 0;
  for(std::size_t i = 0; i < m && pivots < n; ++i) {
    while(true) {
      // the column (from `pivots` on) with the smallest nonzero entry in row i goes to `pivots`
      std::size_t best = n;
      for(std::size_t j = pivots; j < n; ++j)
        if(column[j][i] != 0 && (best == n || std::llabs(column[j][i]) < std::llabs(column[best][i])))
          best = j;
      if(best == n)
        break; // row i depends on the rows before
      std::swap(column[pivots], column[best]);
      bool done = true;
      for(std::size_t j = pivots + 1; j < n; ++j) {
        if(column[j][i] == 0)
          continue;
        const long long q = column[j][i] / column[pivots][i];
        for(std::size_t k = 0; k < m + n; ++k) {
          column[j][k] -= q * column[pivots][k];
          if(std::llabs(column[j][k]) > limit)
            return false;
        }
        done = done && column[j][i] == 0;
      }
      if(done) {
        ++pivots;
        break;
      }
    }
  }
  basis.clear();
  for(std::size_t j = pivots; j < n; ++j)
    basis.emplace_back(column[j].begin() + static_cast<std::ptrdiff_t>(m), column[j].end());
  return true;
}

} // namespace internal
} // namespace ReSy
