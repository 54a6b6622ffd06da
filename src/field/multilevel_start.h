// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_MULTILEVEL_START_H
#define RESY_FIELD_MULTILEVEL_START_H

// Start vectors for the eigensolver from a hierarchy of aggregated (coarser) connection
// Laplacians: the smallest eigenvectors of the coarsest level, prolonged and refined level by
// level. Private to src/.

#include <ReSy/Error_code.h>

#include "field/eigensolver.h"
#include "field/linear_solver.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace ReSy {
namespace internal {

/*
 * One aggregation of the vertices (2×2 blocks of unknowns) of a connection Laplacian: every vertex
 * of the eigen blocks belongs to one aggregate, and its unknowns are the aggregate's transported
 * into its frame, `x_v = T_v x_a` with T_v orthogonal (the transports of the matrix's off-diagonal
 * blocks along a spanning tree of the aggregate). The prolongation P has the block T_v at
 * (v, a); since the T_v are orthogonal, PᵀMP is diagonal again.
 */
struct Vertex_aggregation
{
  static constexpr std::uint32_t invalid = 0xffffffffu;
  std::vector<std::uint32_t> aggregate;         ///< per vertex (row pair); `invalid` outside the blocks
  std::vector<std::array<double, 4>> transport; ///< per vertex T_v, row-major
  std::uint32_t count = 0;                      ///< aggregates
  std::vector<Block_range> ranges; ///< the blocks of the coarse rows (aggregates of a block are consecutive)
};

/// greedy aggregation of the vertex graph of `full` (the full symmetric 2n×2n matrix) on the rows of `ranges`:
/// a vertex whose strong neighbours (off-diagonal block at least a quarter of its strongest) are all free
/// starts an aggregate with them; the others join the aggregate of their strongest aggregated neighbour
Vertex_aggregation aggregate_vertices(const Sparse_matrix& full, const std::vector<Block_range>& ranges);

/// the prolongation P (2n × 2·count) of an aggregation
Sparse_matrix prolongation(const Vertex_aggregation& aggregation, Eigen::Index rows);

/// the vertices (row pairs) of `ranges`
Eigen::Index block_vertices(const std::vector<Block_range>& ranges);

/// the Galerkin operator PᵀAP of an aggregation (P its prolongation, A = `full`), summed block by
/// block in one pass over `full`
Sparse_matrix galerkin_operator(const Sparse_matrix& full, const Vertex_aggregation& aggregation);

struct Multilevel_options
{
  Eigen::Index coarsest_vertices = 2000; ///< no coarser level below this many vertices
  double tolerance = 1e-4;               ///< eigensolver tolerance on the coarsest level
  int max_iterations = 200;
  int smoothing_steps = 2; ///< Jacobi sweeps after each prolongation to a finer coarse level
  /// coarse eigenvectors prolonged (the smallest first): the fine level's first Rayleigh–Ritz step
  /// over all of them puts close eigenvalues back in order where the coarse levels swapped them
  int start_vectors = 4;
  std::uint32_t seed = 1;
};

struct Multilevel_report
{
  int levels = 0;                     ///< coarse levels built (0: no start)
  std::vector<Eigen::Index> vertices; ///< per coarse level, finest first
  int coarsest_iterations = 0;        ///< eigensolver iterations on the coarsest level
};

/*
 * Start vectors for the smallest eigenpairs of L x = λ M x on `ranges` (the solver's matrix is
 * A = L + εM, `shift` = ε, `mass` = diag M): the Galerkin operators PᵀAP and PᵀMP of repeated
 * aggregations down to `coarsest_vertices`, the `start_vectors` smallest eigenvectors of the
 * coarsest (block LOBPCG from a random start), prolonged level by level with a few Jacobi sweeps of
 * the eigen-equation on each coarse level, and `start` = their prolongation to the fine rows, a
 * column each (the eigensolver's first inverse iteration smooths them there). `start` is left empty
 * when the fine level is already small.
 */
Error_code multilevel_start(const Sparse_matrix& full, const Eigen::VectorXd& mass, double shift,
                            const std::vector<Block_range>& ranges, const Multilevel_options& options,
                            Eigen::MatrixXd& start, Multilevel_report& report, Error_detail* detail);

} // namespace internal
} // namespace ReSy

#endif // RESY_FIELD_MULTILEVEL_START_H
