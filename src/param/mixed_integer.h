// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SRC_PARAM_MIXED_INTEGER_H
#define RESY_SRC_PARAM_MIXED_INTEGER_H

#include <Eigen/Dense>

#include <cstdint>
#include <vector>

namespace ReSy {
namespace internal {

/// Knobs of the greedy rounding (a subset of `Param_options`).
struct Rounding_options
{
  bool batch = false;
  double batch_threshold = 0.1;
  bool cones_first = true;
  bool retry = true;
};

/// What the rounding did.
struct Rounding_result
{
  std::size_t steps = 0, retries = 0, failures = 0;
  std::size_t dependent_rows = 0;    ///< constraint rows implied by the others
  std::size_t inconsistent_rows = 0; ///< rows implied by the others but violated
  double max_fraction = 0.;          ///< of the relaxed constrained solution
};

/*!
 * Greedy mixed-integer rounding of a dense quadratic problem: minimize `½ zᵀQz − qᵀz` subject to
 * `C z = 0`, all `z` integer. The state is the conditional covariance `K = Q⁻¹` restricted to the
 * constraints already imposed and the conditional minimizer `z`: imposing `cᵀz = a` is the rank-one
 * update `z += Kc (a − cᵀz)/(cᵀKc)`, `K −= (Kc)(Kc)ᵀ/(cᵀKc)`, so every fix costs O(p²) and needs no
 * factorization. A variable whose conditional variance vanishes is determined by the fixed ones;
 * if its value is not an integer the last fix was infeasible.
 */
class Greedy_rounding
{
public:
  /// `q_matrix` must be symmetric positive definite
  Greedy_rounding(const Eigen::MatrixXd& q_matrix, const Eigen::VectorXd& q_vector);
  /// imposes `row · z = 0` (a dependent row is checked instead)
  void add_constraint(const Eigen::VectorXd& row, Rounding_result& result);
  /// rounds every variable; `is_cone[i]` marks the first class when `cones_first`
  void round(const std::vector<std::uint8_t>& is_cone, const Rounding_options& options, Rounding_result& result);
  const Eigen::VectorXd& solution() const { return m_z; }

private:
  bool impose_fix(Eigen::Index i, double value, Eigen::VectorXd& kc, double& d, double& shift);
  void undo_fix(const Eigen::VectorXd& kc, double d, double shift);
  bool determined(Eigen::Index i) const;
  bool feasible(const std::vector<std::uint8_t>& fixed) const;
  void mark_implied(std::vector<std::uint8_t>& fixed) const;

  Eigen::MatrixXd m_k;
  Eigen::VectorXd m_z;
  Eigen::VectorXd m_k0; // initial conditional variances (the scale of "determined")
};

} // namespace internal
} // namespace ReSy

#endif // RESY_SRC_PARAM_MIXED_INTEGER_H

namespace ReSy {
namespace internal {

/*!
 * An integer basis of the lattice `{s ∈ Z^p : C s = 0}`: the columns of the returned p × d matrix
 * (column-style Hermite reduction of C with the unimodular transform kept). `rows` are sparse
 * integer rows (index, coefficient) over the p unknowns. Returns false when an entry grows beyond
 * 2^40 (then the basis is not used).
 */
bool integer_kernel(const std::vector<std::vector<std::pair<Eigen::Index, int>>>& rows, Eigen::Index p,
                    std::vector<std::vector<long long>>& basis);

} // namespace internal
} // namespace ReSy
