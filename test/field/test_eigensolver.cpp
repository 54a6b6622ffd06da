// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// White-box tests of the block LOBPCG eigensolver (src/field/eigensolver.h) against dense
// generalized eigendecompositions.
#include "field/eigensolver.h"

#include "eigenproblem_test_support.h"
#include "field_test_support.h"

#include <Eigen/Dense>

#include <catch2/catch.hpp>

#include <random>

using ReSy::internal::Block_range;
using ReSy::internal::Sparse_matrix;

namespace {

/// one block: A = L + εM (lower triangle) and the diagonal of M
struct Problem
{
  Sparse_matrix lower;
  Eigen::VectorXd mass;
  double shift;
};

Problem connection_problem(const ReSy::Field_surface& surface, int n)
{
  Problem p;
  p.shift = 1e-6;
  field_test::connection_eigenproblem(surface, n, p.shift, p.lower, p.mass);
  return p;
}

/// a random SPD "Laplacian plus shift" with a random positive diagonal mass
Problem random_problem(int size, std::uint32_t seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0., 1.);
  std::uniform_real_distribution<double> uniform(0.5, 2.);
  std::uniform_int_distribution<int> pick(0, size - 1);
  std::vector<Eigen::Triplet<double>> t;
  for(int k = 0; k < 4 * size; ++k) {
    const int i = pick(rng), j = pick(rng);
    if(i == j)
      continue;
    const double w = std::abs(normal(rng));
    t.emplace_back(i, i, w);
    t.emplace_back(j, j, w);
    t.emplace_back(std::max(i, j), std::min(i, j), -w);
  }
  Problem p;
  p.shift = 1e-3;
  p.mass.resize(size);
  for(int i = 0; i < size; ++i) {
    p.mass[i] = uniform(rng);
    // a potential on every third vertex, so that λ₁ > 0 and its eigenvector is not constant
    t.emplace_back(i, i, p.shift * p.mass[i] + (i % 3 == 0 ? uniform(rng) : 0.));
  }
  p.lower.resize(size, size);
  p.lower.setFromTriplets(t.begin(), t.end());
  return p;
}

/// block-diagonal stacking of problems with the same shift
Problem stack(const std::vector<Problem>& blocks, std::vector<Block_range>& ranges)
{
  Problem all;
  all.shift = blocks.front().shift;
  Eigen::Index size = 0;
  for(const Problem& b : blocks)
    size += b.mass.size();
  all.mass.resize(size);
  std::vector<Eigen::Triplet<double>> t;
  ranges.clear();
  Eigen::Index begin = 0;
  for(const Problem& b : blocks) {
    ranges.push_back({begin, b.mass.size()});
    all.mass.segment(begin, b.mass.size()) = b.mass;
    for(int c = 0; c < b.lower.outerSize(); ++c)
      for(Sparse_matrix::InnerIterator it(b.lower, c); it; ++it)
        t.emplace_back(begin + it.row(), begin + c, it.value());
    begin += b.mass.size();
  }
  all.lower.resize(size, size);
  all.lower.setFromTriplets(t.begin(), t.end());
  return all;
}

/// the smallest eigenvalue of L x = λ M x (L = A − εM) and its eigenvector, densely
double dense_smallest(const Problem& p, Eigen::VectorXd& vector, double& gap)
{
  const Eigen::MatrixXd A = Eigen::MatrixXd(p.lower).selfadjointView<Eigen::Lower>();
  const Eigen::MatrixXd L = A - p.shift * Eigen::MatrixXd(p.mass.asDiagonal());
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(L, Eigen::MatrixXd(p.mass.asDiagonal()));
  vector = solver.eigenvectors().col(0);
  gap = solver.eigenvalues()[1] - solver.eigenvalues()[0];
  return solver.eigenvalues()[0];
}

/// |cos| of the M-angle between x and y
double m_alignment(const Eigen::VectorXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& m)
{
  return std::abs(x.dot(m.cwiseProduct(y))) / std::sqrt(x.dot(m.cwiseProduct(x)) * y.dot(m.cwiseProduct(y)));
}

void check_problems(const std::vector<Problem>& blocks, bool direct, int block_size,
                    ReSy::internal::Cholesky_ordering ordering = ReSy::internal::Cholesky_ordering::VERTEX_BLOCKS)
{
  std::vector<Block_range> ranges;
  const Problem all = stack(blocks, ranges);
  ReSy::internal::Linear_solver solver(all.lower, direct, ReSy::internal::Cholesky_backend::BEST, ordering);
  solver.set_shift_diagonal(all.mass, Eigen::VectorXd::Ones(all.mass.size()));
  REQUIRE(solver.prepare());
  ReSy::internal::Eigensolver_options options;
  options.tolerance = 1e-10;
  options.max_iterations = 2000;
  options.block_size = block_size;
  options.preconditioner_iterations = 50;
  int calls = 0;
  options.on_iteration = [&](int, double) { ++calls; };
  ReSy::internal::Eigensolver_result result;
  REQUIRE(ReSy::internal::smallest_eigenvectors(solver, all.mass, all.shift, ranges, options, result, nullptr) ==
          ReSy::Error_code::OK);
  CHECK(calls == result.iterations + 1);
  for(std::size_t q = 0; q < blocks.size(); ++q) {
    INFO("block " << q);
    Eigen::VectorXd expected;
    double gap = 0.;
    const double lambda = dense_smallest(blocks[q], expected, gap);
    CHECK(result.residuals[q] < options.tolerance);
    CHECK(result.lambdas[q] == Approx(lambda).epsilon(1e-8).margin(1e-10));
    const Eigen::VectorXd x = result.first.segment(ranges[q].begin, ranges[q].size);
    const Eigen::VectorXd m = all.mass.segment(ranges[q].begin, ranges[q].size);
    CHECK(x.dot(m.cwiseProduct(x)) == Approx(1.).epsilon(1e-10));
    if(gap > 1e-3 * std::abs(lambda) + 1e-8) // a simple eigenvalue: the eigenvector is determined up to sign
      CHECK(m_alignment(x, expected, m) == Approx(1.).epsilon(1e-6));
  }
}

} // namespace

TEST_CASE("smallest_eigenvectors: the smallest dense eigenpair of random Laplacian blocks", "[field][numerics]")
{
  const std::vector<Problem> blocks{random_problem(40, 1), random_problem(25, 2), random_problem(60, 3)};
  for(const bool direct : {true, false})
    for(const int block_size : {1, 2, 4}) {
      INFO((direct ? "direct" : "iterative") << ", block size " << block_size);
      check_problems(blocks, direct, block_size, ReSy::internal::Cholesky_ordering::SCALAR);
    }
}

TEST_CASE("smallest_eigenvectors: the smallest dense eigenpair of connection Laplacians",
          "[field][numerics][nonorientable]")
{
  // The real O(2) operator has every eigenvalue twice (u and i·u), so only λ is compared there.
  const auto klein =
      field_test::surface_of(ReSy_test::randomly_reversed(ReSy_test::grid_surface("klein", 12, 8), 0.4, 2));
  const auto sphere = field_test::surface_of(field_test::octahedral_sphere(2));
  const std::vector<Problem> blocks{connection_problem(*klein, 4), connection_problem(*sphere, 1)};
  for(const bool direct : {true, false}) {
    INFO((direct ? "direct" : "iterative"));
    check_problems(blocks, direct, 1);
  }
}

TEST_CASE("smallest_eigenvectors: start columns beyond the block size reach λ₁ from a start on λ₂", "[field][numerics]")
{
  const Problem p = random_problem(60, 3);
  const std::vector<Block_range> ranges{Block_range{0, 60}};
  const Eigen::MatrixXd A = Eigen::MatrixXd(p.lower).selfadjointView<Eigen::Lower>();
  const Eigen::MatrixXd M = p.mass.asDiagonal();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(A - p.shift * M, M);
  REQUIRE(dense.eigenvalues()[1] - dense.eigenvalues()[0] > 1e-3 * dense.eigenvalues()[0]);
  ReSy::internal::Linear_solver solver(p.lower, true, ReSy::internal::Cholesky_backend::BEST,
                                       ReSy::internal::Cholesky_ordering::SCALAR);
  REQUIRE(solver.prepare());
  ReSy::internal::Eigensolver_options options;
  options.tolerance = 1e-10;
  ReSy::internal::Eigensolver_result result;

  // One column, the second eigenvector: an eigenpair at once, but not the smallest.
  Eigen::MatrixXd start = dense.eigenvectors().col(1);
  options.start = &start;
  REQUIRE(ReSy::internal::smallest_eigenvectors(solver, p.mass, p.shift, ranges, options, result, nullptr) ==
          ReSy::Error_code::OK);
  CHECK(result.lambdas[0] == Approx(dense.eigenvalues()[1]).epsilon(1e-8));

  // A second column with a part along the first eigenvector: the first Rayleigh–Ritz step over both
  // finds λ₁, and one column is kept (the block size).
  start.conservativeResize(Eigen::NoChange, 2);
  start.col(1) = dense.eigenvectors().col(0) + 0.3 * dense.eigenvectors().col(2);
  REQUIRE(ReSy::internal::smallest_eigenvectors(solver, p.mass, p.shift, ranges, options, result, nullptr) ==
          ReSy::Error_code::OK);
  CHECK(result.residuals[0] < options.tolerance);
  CHECK(result.lambdas[0] == Approx(dense.eigenvalues()[0]).epsilon(1e-8));
  CHECK(m_alignment(result.first, dense.eigenvectors().col(0), p.mass) == Approx(1.).epsilon(1e-6));
  CHECK(result.vectors.cols() == 1);
  CHECK(result.iterations <= 2);

  // Block size 2 from three columns: both kept columns are M-orthonormal, the first is `first`.
  start.conservativeResize(Eigen::NoChange, 3);
  start.col(2) = dense.eigenvectors().col(3);
  options.block_size = 2;
  REQUIRE(ReSy::internal::smallest_eigenvectors(solver, p.mass, p.shift, ranges, options, result, nullptr) ==
          ReSy::Error_code::OK);
  CHECK(result.lambdas[0] == Approx(dense.eigenvalues()[0]).epsilon(1e-8));
  REQUIRE(result.vectors.cols() == 2);
  CHECK((result.vectors.col(0) - result.first).norm() == 0.);
  const Eigen::MatrixXd gram = result.vectors.transpose() * M * result.vectors;
  CHECK((gram - Eigen::Matrix2d::Identity()).norm() < 1e-8);
}

TEST_CASE("smallest_eigenvectors: below the rounding floor it stops with the dense eigenpair, not converged",
          "[field][numerics][nonorientable]")
{
  // No residual reaches 1e-18 in double precision: the blocks stagnate at the accuracy rounding
  // allows, long before the cap, and keep the eigenpair instead of drifting away from it.
  const auto klein =
      field_test::surface_of(ReSy_test::randomly_reversed(ReSy_test::grid_surface("klein", 24, 16), 0.3, 5));
  const auto sphere = field_test::surface_of(field_test::octahedral_sphere(3));
  const std::vector<Problem> blocks{connection_problem(*klein, 4), connection_problem(*sphere, 2)};
  std::vector<Block_range> ranges;
  const Problem all = stack(blocks, ranges);
  ReSy::internal::Linear_solver solver(all.lower, true);
  REQUIRE(solver.prepare());
  ReSy::internal::Eigensolver_options options;
  options.tolerance = 1e-18;
  options.max_iterations = 3000;
  ReSy::internal::Eigensolver_result result;
  REQUIRE(ReSy::internal::smallest_eigenvectors(solver, all.mass, all.shift, ranges, options, result, nullptr) ==
          ReSy::Error_code::OK);
  CHECK(result.iterations < options.max_iterations / 4);
  for(std::size_t q = 0; q < blocks.size(); ++q) {
    INFO("block " << q);
    Eigen::VectorXd expected;
    double gap = 0.;
    const double lambda = dense_smallest(blocks[q], expected, gap);
    CHECK(result.residuals[q] > options.tolerance);
    CHECK(result.residuals[q] < 1e-9);
    CHECK(result.lambdas[q] == Approx(lambda).epsilon(1e-10));
  }
}

TEST_CASE("m_orthonormalize: M-orthonormal columns spanning the same space, dependent ones dropped",
          "[field][numerics]")
{
  std::mt19937 rng(5);
  std::normal_distribution<double> normal(0., 1.);
  Eigen::MatrixXd S(30, 4);
  for(Eigen::Index i = 0; i < S.size(); ++i)
    S.data()[i] = normal(rng);
  S.col(3) = 2. * S.col(0) - S.col(1); // dependent
  const Eigen::MatrixXd original = S;
  Eigen::VectorXd m(30);
  for(Eigen::Index i = 0; i < 30; ++i)
    m[i] = 0.5 + std::abs(normal(rng));
  const int kept = ReSy::internal::m_orthonormalize(S, m);
  REQUIRE(kept == 3);
  const Eigen::MatrixXd Q = S.leftCols(3);
  CHECK((Q.transpose() * m.asDiagonal() * Q - Eigen::MatrixXd::Identity(3, 3)).norm() < 1e-12);
  // Every original column lies in the span: its M-projection residual vanishes.
  for(int j = 0; j < 4; ++j) {
    const Eigen::VectorXd c = original.col(j);
    const Eigen::VectorXd r = c - Q * (Q.transpose() * m.asDiagonal() * c);
    CHECK(r.norm() < 1e-10 * c.norm());
  }
}
