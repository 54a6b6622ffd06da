// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// White-box tests of the sparse SPD solvers (src/field/linear_solver.h) against dense Eigen solves.
#include "field/connection_system.h"
#include "field/linear_solver.h"

#include "field_test_support.h"

#include <Eigen/Dense>

#include <catch2/catch.hpp>

#include <random>

using ReSy::internal::Cholesky_backend;
using ReSy::internal::Cholesky_ordering;
using ReSy::internal::Sparse_matrix;

namespace {

/// a random sparse SPD matrix with paired unknowns: B Bᵀ + δI on a random sparse B
Sparse_matrix random_spd(int vertices, std::uint32_t seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0., 1.);
  std::uniform_int_distribution<int> pick(0, 2 * vertices - 1);
  const int size = 2 * vertices;
  std::vector<Eigen::Triplet<double>> t;
  for(int c = 0; c < size; ++c) {
    t.emplace_back(c, c, 1. + std::abs(normal(rng)));
    for(int k = 0; k < 3; ++k)
      t.emplace_back(pick(rng), c, normal(rng));
  }
  Sparse_matrix B(size, size);
  B.setFromTriplets(t.begin(), t.end());
  Sparse_matrix A = B * Sparse_matrix(B.transpose());
  for(int c = 0; c < size; ++c)
    A.coeffRef(c, c) += 1e-3;
  Sparse_matrix lower = A.triangularView<Eigen::Lower>();
  lower.makeCompressed();
  return lower;
}

/// L + εM of a closed surface, the matrix of the smoothest-field solve
Sparse_matrix connection_matrix(const ReSy::Field_surface& surface, int n, double epsilon)
{
  ReSy::internal::Free_vertices free;
  std::vector<std::uint8_t> all(surface.number_of_vertices(), 1);
  free = ReSy::internal::number_free_vertices(all);
  std::vector<double> diagonal(surface.number_of_vertices());
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v)
    diagonal[v] = epsilon * surface.vertex_mass(v);
  ReSy::internal::Split_system system;
  ReSy::internal::assemble_connection_system(surface, n, ReSy::Laplacian_weights::COTAN, free, {}, diagonal, system);
  return system.lower;
}

double relative_error(const Eigen::MatrixXd& x, const Eigen::MatrixXd& reference)
{
  return (x - reference).norm() / reference.norm();
}

void check_against_dense(const Sparse_matrix& lower, double tolerance)
{
  const Eigen::MatrixXd dense = Eigen::MatrixXd(lower).selfadjointView<Eigen::Lower>();
  std::mt19937 rng(3);
  std::normal_distribution<double> normal(0., 1.);
  Eigen::MatrixXd B(lower.rows(), 3);
  for(Eigen::Index i = 0; i < B.size(); ++i)
    B.data()[i] = normal(rng);
  const Eigen::MatrixXd reference = dense.ldlt().solve(B);
  for(const auto backend : {Cholesky_backend::BEST, Cholesky_backend::SIMPLICIAL})
    for(const auto ordering : {Cholesky_ordering::VERTEX_BLOCKS, Cholesky_ordering::SCALAR}) {
      ReSy::internal::Sparse_cholesky cholesky(backend, ordering);
      INFO(cholesky.name() << (ordering == Cholesky_ordering::SCALAR ? ", scalar ordering" : ", vertex ordering"));
      REQUIRE(cholesky.factorize(lower));
      CHECK(cholesky.factor_entries() > 0.);
      Eigen::MatrixXd X;
      REQUIRE(cholesky.solve(B, X));
      CHECK(relative_error(X, reference) < tolerance);
    }
  // Conjugate gradients to a tight tolerance reach the same solution.
  ReSy::internal::Linear_solver iterative(lower, false);
  REQUIRE(iterative.prepare());
  Eigen::MatrixXd X;
  REQUIRE(iterative.solve(B, X, 1e-13, 20000, 0.));
  CHECK(relative_error(X, reference) < 1e3 * tolerance);
  CHECK(iterative.iterations() > 0);
  CHECK((iterative.apply(reference) - B).norm() < 1e-8 * B.norm());
}

} // namespace

TEST_CASE("Sparse_cholesky and conjugate gradients: the dense solution of random SPD systems", "[field][numerics]")
{
  for(std::uint32_t seed : {1u, 2u, 3u}) {
    INFO("seed " << seed);
    check_against_dense(random_spd(60, seed), 1e-9);
  }
}

TEST_CASE("Sparse_cholesky and conjugate gradients: the dense solution of connection Laplacians",
          "[field][numerics][nonorientable]")
{
  for(const auto& c : field_test::closed_surfaces()) {
    INFO(c.name);
    const auto surface = field_test::surface_of(ReSy_test::randomly_reversed(c.soup, 0.3, 4));
    // ε = 0.1 keeps the condition number moderate, so that the dense reference is exact enough.
    check_against_dense(connection_matrix(*surface, 4, 0.1), 1e-9);
  }
}

TEST_CASE("Sparse_cholesky: an indefinite or singular matrix is refused", "[field][numerics][robustness]")
{
  // A negative pivot makes L + εM indefinite.
  const auto torus = field_test::surface_of(ReSy_test::grid_surface("torus", 12, 8));
  Sparse_matrix indefinite = connection_matrix(*torus, 4, 0.1);
  indefinite.coeffRef(6, 6) = -1.;
  for(const auto backend : {Cholesky_backend::BEST, Cholesky_backend::SIMPLICIAL}) {
    ReSy::internal::Sparse_cholesky cholesky(backend);
    INFO(cholesky.name());
    CHECK_FALSE(cholesky.factorize(indefinite));
    Eigen::MatrixXd X;
    CHECK_FALSE(cholesky.solve(Eigen::MatrixXd::Ones(indefinite.rows(), 1), X));
    CHECK_FALSE(cholesky.too_large());
  }
  // The iterative variant refuses a non-positive diagonal.
  Sparse_matrix bad = random_spd(10, 1);
  bad.coeffRef(3, 3) = -1.;
  ReSy::internal::Linear_solver iterative(bad, false);
  CHECK_FALSE(iterative.prepare());
}

TEST_CASE("Sparse_cholesky: without handedness flips the connection Laplacian is factored in complex form",
          "[field][numerics]")
{
  const auto torus = field_test::surface_of(ReSy_test::grid_surface("torus", 12, 8)); // stored consistently: no flip
  const auto klein = field_test::surface_of(ReSy_test::grid_surface("klein", 12, 8)); // flips on the seam
  ReSy::internal::Sparse_cholesky on_torus, on_klein;
  REQUIRE(on_torus.factorize(connection_matrix(*torus, 4, 0.1)));
  REQUIRE(on_klein.factorize(connection_matrix(*klein, 4, 0.1)));
  if(ReSy::internal::Sparse_cholesky::has_cholmod()) {
    CHECK(on_torus.name() == "CHOLMOD complex Hermitian");
    // the Klein bottle's flips are on one seam: the complex form with the seam's Schur complement
    CHECK(on_klein.name().rfind("CHOLMOD complex Hermitian + seam Schur complement (", 0) == 0);
  }
  // Either way the solution is the dense one (checked above on every closed test surface).
  check_against_dense(connection_matrix(*torus, 4, 0.1), 1e-9);
  check_against_dense(connection_matrix(*klein, 4, 0.1), 1e-9);
}

TEST_CASE("Sparse_cholesky: the seam's Schur complement solves exactly, for any seam and any N",
          "[field][numerics][nonorientable]")
{
  // A Klein bottle for N = 1, 2, 4, 6, and several components at once (torus +
  // Klein bottle): the flip-free component has no seam vertex, the other one has its seam.
  const auto klein = field_test::surface_of(ReSy_test::grid_surface("klein", 16, 10));
  for(int n : {1, 2, 4, 6}) {
    INFO("N = " << n);
    check_against_dense(connection_matrix(*klein, n, 0.1), 1e-9);
  }
  const auto torus = field_test::surface_of(ReSy_test::grid_surface("torus", 12, 8));
  const Sparse_matrix a = connection_matrix(*torus, 4, 0.1), b = connection_matrix(*klein, 4, 0.1);
  std::vector<Eigen::Triplet<double>> t;
  for(int k = 0; k < a.outerSize(); ++k)
    for(Sparse_matrix::InnerIterator it(a, k); it; ++it)
      t.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), it.value());
  for(int k = 0; k < b.outerSize(); ++k)
    for(Sparse_matrix::InnerIterator it(b, k); it; ++it)
      t.emplace_back(static_cast<int>(it.row() + a.rows()), static_cast<int>(it.col() + a.rows()), it.value());
  Sparse_matrix both(a.rows() + b.rows(), a.rows() + b.rows());
  both.setFromTriplets(t.begin(), t.end());
  both.makeCompressed();
  check_against_dense(both, 1e-9);

  // A general seam: random positive semidefinite terms v vᵀ on the four unknowns of a few vertex
  // pairs (blocks that are neither rotations nor reflections), added to a flip-free matrix.
  std::mt19937 rng(11);
  std::normal_distribution<double> normal(0., 1.);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(a.rows() / 2) - 1);
  Eigen::MatrixXd dense = Eigen::MatrixXd(a);
  for(int k = 0; k < 5; ++k) {
    const int i = pick(rng), j = pick(rng);
    Eigen::VectorXd v = Eigen::VectorXd::Zero(a.rows());
    for(int u : {2 * i, 2 * i + 1, 2 * j, 2 * j + 1})
      v[u] += normal(rng);
    dense += (v * v.transpose()).triangularView<Eigen::Lower>().toDenseMatrix();
  }
  Sparse_matrix general = dense.sparseView();
  general.makeCompressed();
  ReSy::internal::Sparse_cholesky cholesky;
  REQUIRE(cholesky.factorize(general));
  if(ReSy::internal::Sparse_cholesky::has_cholmod())
    CHECK(cholesky.name().rfind("CHOLMOD complex Hermitian + seam Schur complement (", 0) == 0);
  check_against_dense(general, 1e-9);
}
