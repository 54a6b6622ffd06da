// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_LINEAR_SOLVER_H
#define RESY_FIELD_LINEAR_SOLVER_H

// The sparse symmetric positive definite solvers of the field layer and of singularity editing:
// one Cholesky factorization (CHOLMOD when the library was built with it, else Eigen's
// SimplicialLDLT) or Jacobi-preconditioned conjugate gradients. Private to src/.

#include <Eigen/Core>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>

#include <memory>
#include <string>
#include <vector>

namespace ReSy {
namespace internal {

using Sparse_matrix = Eigen::SparseMatrix<double>;

/// Fill-reducing ordering on the vertex graph (the 2×2 block pattern), expanded so that the two
/// unknowns of a vertex stay adjacent: as good a fill as AMD on the scalar pattern, and the
/// factor's 2×2 blocks are contiguous (about 1.5 times faster than AMD on the expanded pattern).
struct Block_amd_ordering
{
  template <typename MatrixType>
  void operator()(const MatrixType& A,
                  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, typename MatrixType::StorageIndex>& perm)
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

/// Which factorization code runs.
enum class Cholesky_backend
{
  BEST = 0,      ///< CHOLMOD supernodal when the library was built with it, else Eigen SimplicialLDLT
  SIMPLICIAL = 1 ///< Eigen SimplicialLDLT always (cheapest set-up for small systems)
};

/// Which fill-reducing ordering the factorization uses.
enum class Cholesky_ordering
{
  VERTEX_BLOCKS =
      0,     ///< the unknowns come in pairs (2v, 2v+1): order the vertex graph (METIS with CHOLMOD, AMD otherwise)
  SCALAR = 1 ///< order the scalar pattern (AMD)
};

/*
 * One sparse Cholesky factorization of a symmetric positive definite matrix given by its lower
 * triangle (compressed column storage). With CHOLMOD it is supernodal: the dense kernels on
 * supernodes factor the connection Laplacian a few times faster than Eigen's simplicial LDLᵀ.
 * With VERTEX_BLOCKS, CHOLMOD orders by METIS nested dissection (far less fill than AMD on these
 * meshes: 4.0M vs 5.2M entries, 2.4 times fewer flops on the 50k-face torus) of the vertex graph,
 * expanded to the two unknowns of a vertex: the same fill as METIS on the scalar pattern, for a
 * quarter of the ordering work. When every 2×2 block is a rotation-scaling (the connection
 * Laplacian of a component without handedness flips), CHOLMOD factors the equivalent complex
 * Hermitian V×V matrix instead: the same solutions, half the factor memory, about a third of the time.
 * When a few vertices (a seam, at most 2000 and 4√V) touch blocks that are not, the
 * complex-linear part is factored with the seam last and the seam's dense real Schur complement
 * makes the solves exact (seam_cholesky.h).
 */
class Sparse_cholesky
{
public:
  explicit Sparse_cholesky(Cholesky_backend backend = Cholesky_backend::BEST,
                           Cholesky_ordering ordering = Cholesky_ordering::VERTEX_BLOCKS);
  ~Sparse_cholesky();
  Sparse_cholesky(const Sparse_cholesky&) = delete;
  Sparse_cholesky& operator=(const Sparse_cholesky&) = delete;

  /// factorizes; false unless the matrix is (numerically) definite and the factor fits
  bool factorize(const Sparse_matrix& lower);
  /// X = A⁻¹ B; false if the solve fails or gives non-finite values
  bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X);
  /// whether the last failed factorization ran out of memory or of 32-bit indices (rather than meeting an indefinite
  /// pivot)
  bool too_large() const;
  /// real numbers stored in the factor (0 before a factorization)
  double factor_entries() const;
  /// seconds of the last `factorize()` spent on the fill-reducing ordering and symbolic analysis
  double seconds_ordering() const;
  /// "CHOLMOD", "CHOLMOD complex Hermitian" (after a factorization of a matrix whose 2×2 blocks are
  /// all rotation-scalings, which VERTEX_BLOCKS factors as the V×V complex matrix) or "Eigen SimplicialLDLT"
  std::string name() const;
  /// whether the library was built with CHOLMOD
  static bool has_cholmod();

private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/*
 * Solves with a symmetric positive definite A (lower triangle given): either one sparse Cholesky
 * factorization (exact, solves are cheap, but the factorization costs O(n^1.5) time and
 * O(n log n) memory), or Jacobi-preconditioned conjugate gradients (O(n) memory, no set-up). For
 * an eigensolver the iterative variant solves (A + σ D) with D = diag(`shift_diagonal`) to a
 * loose tolerance: LOBPCG only needs an approximate inverse, and σ ≈ the current Ritz value keeps
 * the low modes well preconditioned.
 */
class Linear_solver
{
public:
  /// `lower` must outlive the solver
  Linear_solver(const Sparse_matrix& lower, bool direct, Cholesky_backend backend = Cholesky_backend::BEST,
                Cholesky_ordering ordering = Cholesky_ordering::VERTEX_BLOCKS);

  /// the diagonal D of the shift σD that `solve()` adds in the iterative variant (mass times the eigen rows)
  void set_shift_diagonal(const Eigen::VectorXd& mass, const Eigen::VectorXd& rows);
  bool is_direct() const { return m_direct; }
  void use_iterative() { m_direct = false; }
  bool factor_too_large() const { return m_cholesky.too_large(); }
  const Sparse_cholesky& cholesky() const { return m_cholesky; }

  /// factorizes (direct) or checks the diagonal (iterative); false on failure
  bool prepare();
  /// X ≈ (A + σD)⁻¹ B; `tolerance`, `max_iterations` and `sigma` are used by the iterative variant only
  bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X, double tolerance, int max_iterations, double sigma);
  /// seconds of `prepare()` spent on the ordering (direct only)
  double seconds_ordering() const { return m_direct ? m_cholesky.seconds_ordering() : 0.; }
  /// conjugate-gradient iterations so far
  long iterations() const { return m_iterations; }
  /// A·Y with the full symmetric matrix (much faster than a product with the self-adjoint view)
  Eigen::MatrixXd apply(const Eigen::MatrixXd& Y) const;
  /// the full symmetric matrix (after `prepare()`)
  const Sparse_matrix& full() const { return m_full; }

private:
  void conjugate_gradients(const Eigen::VectorXd& b, Eigen::VectorXd& x, const Eigen::VectorXd& extra,
                           const Eigen::VectorXd& inverse_diagonal, double tolerance, int max_iterations);

  const Sparse_matrix& m_lower;
  bool m_direct;
  Sparse_cholesky m_cholesky;
  Eigen::VectorXd m_mass, m_rows;
  Sparse_matrix m_full;
  Eigen::VectorXd m_diagonal;
  long m_iterations = 0;
};

} // namespace internal
} // namespace ReSy

#endif // RESY_FIELD_LINEAR_SOLVER_H
