// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_FIELD_SOLVE_CACHE_H
#define RESY_FIELD_FIELD_SOLVE_CACHE_H

// What one field solve keeps for the next on the same matrix (Reflection_field_solver): the
// numbering, the assembled matrix, its factorization and the eigen-solved components. Private.

#include <ReSy/field/solve_reflection_field.h>

#include "field/connection_system.h"
#include "field/field_constraints.h"
#include "field/linear_solver.h"

#include <memory>
#include <vector>

namespace ReSy {
namespace internal {

/// The unknowns of one solve: free vertices numbered component by component (each component is
/// one block of rows), and which components carry a constraint (they are solved directly, the
/// others as eigenproblems).
struct Field_unknowns
{
  Free_vertices free;
  std::vector<std::uint32_t> component_begin;
  std::vector<std::uint8_t> constrained;

  bool has_rows(std::size_t c) const { return component_begin[c + 1] > component_begin[c]; }
};

struct Field_solve_cache
{
  // What the matrix depends on.
  bool valid = false;
  int n = 0;
  Laplacian_weights weights = Laplacian_weights::COTAN;
  Linear_solver_kind kind = Linear_solver_kind::AUTOMATIC;
  std::vector<std::uint8_t> is_hard;
  std::vector<double> soft_weight;

  Field_unknowns unknowns;
  Split_system system;
  Eigen::VectorXd mass, eigen_rows;
  std::unique_ptr<Linear_solver> solver;
  bool has_eigen_rows = false, any_direct = false;
  Field_report counts;                ///< free / constrained / soft vertices and ε of the numbering
  bool eigen_done = false;            ///< the eigen-solved components below are valid
  Eigen::VectorXd eigen_x;            ///< the solution on the eigen rows (zero elsewhere)
  Field_report eigen_report;          ///< their eigenvalues, iterations, residual
  std::size_t factorizations = 0;     ///< sparse factorizations so far
  std::size_t solves_with_matrix = 0; ///< solves since the matrix was assembled

  bool matches(const Field_options& options, const Field_constraints& constraints) const
  {
    return valid && n == options.n && weights == options.weights && kind == options.solver &&
           is_hard == constraints.is_hard && soft_weight == constraints.soft_weight;
  }
};

} // namespace internal
} // namespace ReSy

#endif // RESY_FIELD_FIELD_SOLVE_CACHE_H
