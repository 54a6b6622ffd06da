// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// White-box tests of the aggregation hierarchy and the multilevel start of the eigensolver
// (src/field/multilevel_start.h).
#include "field/multilevel_start.h"

#include "eigenproblem_test_support.h"
#include "field_test_support.h"

#include <ReSy/field/singularities.h>
#include <ReSy/field/solve_reflection_field.h>

#include <Eigen/Dense>

#include <catch2/catch.hpp>

using ReSy::internal::Block_range;
using ReSy::internal::Sparse_matrix;

namespace {

/// A = L + εM (full symmetric) and diag M of the connection Laplacian of every vertex
struct Problem
{
  Sparse_matrix full;
  Eigen::VectorXd mass;
  double shift = 1e-6;
  std::vector<Block_range> ranges;
};

Problem connection_problem(const ReSy::Field_surface& surface, int n)
{
  Problem p;
  Sparse_matrix lower;
  field_test::connection_eigenproblem(surface, n, p.shift, lower, p.mass);
  p.full = lower.selfadjointView<Eigen::Lower>();
  p.ranges = {{0, p.mass.size()}};
  return p;
}

/// x L x / x M x with L = A − εM
double rayleigh_quotient(const Problem& p, const Eigen::VectorXd& x)
{
  return x.dot(p.full * x) / x.dot(p.mass.cwiseProduct(x)) - p.shift;
}

double smallest_dense(const Problem& p)
{
  const Eigen::MatrixXd L = Eigen::MatrixXd(p.full) - p.shift * Eigen::MatrixXd(p.mass.asDiagonal());
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(L, Eigen::MatrixXd(p.mass.asDiagonal()));
  return solver.eigenvalues()[0];
}

} // namespace

TEST_CASE("aggregate_vertices: every vertex in one aggregate, orthogonal transports, a diagonal coarse mass",
          "[field][numerics][nonorientable]")
{
  const auto klein =
      field_test::surface_of(ReSy_test::randomly_reversed(ReSy_test::grid_surface("klein", 16, 10), 0.4, 3));
  const auto sphere = field_test::surface_of(field_test::octahedral_sphere(3));
  for(const auto& surface : {klein, sphere}) {
    const Problem p = connection_problem(*surface, 4);
    const auto n = static_cast<std::size_t>(p.mass.size() / 2);
    const ReSy::internal::Vertex_aggregation g = ReSy::internal::aggregate_vertices(p.full, p.ranges);
    REQUIRE(g.aggregate.size() == n);
    CHECK(g.count > 0);
    CHECK(3 * g.count < n); // aggregates of 1-rings: at least three vertices each on average
    std::vector<int> members(g.count, 0);
    for(std::size_t v = 0; v < n; ++v) {
      REQUIRE(g.aggregate[v] < g.count);
      ++members[g.aggregate[v]];
      const auto& t = g.transport[v];
      const Eigen::Matrix2d T = (Eigen::Matrix2d() << t[0], t[1], t[2], t[3]).finished();
      CHECK((T.transpose() * T - Eigen::Matrix2d::Identity()).norm() < 1e-12);
    }
    for(const int m : members)
      CHECK(m >= 1);
    REQUIRE(g.ranges.size() == 1);
    CHECK(g.ranges[0].begin == 0);
    CHECK(g.ranges[0].size == 2 * static_cast<Eigen::Index>(g.count));
    // PᵀMP is diagonal: the aggregates' areas
    const Sparse_matrix P = ReSy::internal::prolongation(g, p.full.rows());
    const Eigen::MatrixXd PMP = Eigen::MatrixXd(Sparse_matrix(P.transpose()) * p.mass.asDiagonal() * P);
    const Eigen::VectorXd diagonal = PMP.diagonal();
    CHECK((PMP - Eigen::MatrixXd(diagonal.asDiagonal())).norm() < 1e-12 * diagonal.norm());
    CHECK(diagonal.sum() == Approx(p.mass.sum()).epsilon(1e-12));
    // the one-pass Galerkin operator is the product PᵀAP, with sorted compressed columns
    const Eigen::MatrixXd PAP = Eigen::MatrixXd(Sparse_matrix(P.transpose()) * p.full * P);
    const Sparse_matrix coarse = ReSy::internal::galerkin_operator(p.full, g);
    CHECK((Eigen::MatrixXd(coarse) - PAP).norm() < 1e-12 * PAP.norm());
    CHECK(coarse.isCompressed());
    for(Eigen::Index j = 0; j < coarse.outerSize(); ++j)
      for(Eigen::Index k = coarse.outerIndexPtr()[j] + 1; k < coarse.outerIndexPtr()[j + 1]; ++k)
        CHECK(coarse.innerIndexPtr()[k - 1] < coarse.innerIndexPtr()[k]);
  }
}

TEST_CASE("aggregate_vertices: the Galerkin operator of a flat disk keeps its nearly parallel field",
          "[field][numerics]")
{
  // On a flat disk the smoothest field is nearly parallel (λ₁ small, not 0: the boundary's angle
  // normalization). The transports along the aggregates' trees are the connection's, so the
  // prolongation spans nearly parallel fields and the Galerkin λ₁ (an upper bound) stays within 1 %;
  // the same aggregates without the transports are far from it.
  const auto disk = field_test::surface_of(ReSy_test::grid_surface("disk", 14, 11));
  const Problem p = connection_problem(*disk, 4);
  const double fine = smallest_dense(p);
  REQUIRE(fine < 0.1);
  const ReSy::internal::Vertex_aggregation g = ReSy::internal::aggregate_vertices(p.full, p.ranges);
  const Sparse_matrix P = ReSy::internal::prolongation(g, p.full.rows());
  const Sparse_matrix Pt = P.transpose();
  Problem coarse;
  coarse.full = Pt * p.full * P;
  coarse.mass = Sparse_matrix(Pt * p.mass.asDiagonal() * P).diagonal();
  coarse.shift = p.shift;
  const double galerkin = smallest_dense(coarse);
  CHECK(galerkin >= fine * (1. - 1e-10));
  CHECK(galerkin <= 1.01 * fine);
  // the same prolongation without the transports (identity blocks) does not keep it
  ReSy::internal::Vertex_aggregation untransported = g;
  for(auto& t : untransported.transport)
    t = {1., 0., 0., 1.};
  const Sparse_matrix Q = ReSy::internal::prolongation(untransported, p.full.rows());
  const Sparse_matrix Qt = Q.transpose();
  coarse.full = Qt * p.full * Q;
  coarse.mass = Sparse_matrix(Qt * p.mass.asDiagonal() * Q).diagonal();
  CHECK(smallest_dense(coarse) > 100. * fine);
}

TEST_CASE("multilevel_start: a start vector whose eigensolve reaches the dense λ₁", "[field][numerics][nonorientable]")
{
  const auto klein =
      field_test::surface_of(ReSy_test::randomly_reversed(ReSy_test::grid_surface("klein", 24, 16), 0.3, 7));
  const Problem p = connection_problem(*klein, 4);
  ReSy::internal::Multilevel_options options;
  options.coarsest_vertices = 20;
  Eigen::MatrixXd start;
  ReSy::internal::Multilevel_report report;
  REQUIRE(ReSy::internal::multilevel_start(p.full, p.mass, p.shift, p.ranges, options, start, report, nullptr) ==
          ReSy::Error_code::OK);
  CHECK(report.levels >= 2);
  REQUIRE(report.vertices.size() == static_cast<std::size_t>(report.levels));
  for(std::size_t k = 0; k + 1 < report.vertices.size(); ++k)
    CHECK(report.vertices[k] > report.vertices[k + 1]);
  CHECK(report.vertices.back() <= 3 * options.coarsest_vertices);
  REQUIRE(start.rows() == p.mass.size());
  REQUIRE(start.cols() == options.start_vectors);
  const double lambda = smallest_dense(p);
  // A Rayleigh quotient is an upper bound of λ₁.
  for(Eigen::Index c = 0; c < start.cols(); ++c)
    CHECK(rayleigh_quotient(p, start.col(c)) >= lambda * (1. - 1e-12));

  const Sparse_matrix lower = p.full.triangularView<Eigen::Lower>();
  ReSy::internal::Linear_solver solver(lower, true);
  REQUIRE(solver.prepare());
  ReSy::internal::Eigensolver_options eigen;
  eigen.tolerance = 1e-10;
  eigen.start = &start;
  ReSy::internal::Eigensolver_result result;
  REQUIRE(ReSy::internal::smallest_eigenvectors(solver, p.mass, p.shift, p.ranges, eigen, result, nullptr) ==
          ReSy::Error_code::OK);
  CHECK(result.residuals[0] < eigen.tolerance);
  CHECK(result.lambdas[0] == Approx(lambda).epsilon(1e-8));

  // Too small for a level: no start.
  options.coarsest_vertices = p.mass.size();
  REQUIRE(ReSy::internal::multilevel_start(p.full, p.mass, p.shift, p.ranges, options, start, report, nullptr) ==
          ReSy::Error_code::OK);
  CHECK(start.size() == 0);
  CHECK(report.levels == 0);
}

TEST_CASE("multilevel start: the same λ₁ as a random start, Poincaré–Hopf", "[field][numerics][nonorientable]")
{
  // Random renumbering and reversal too: the hierarchy follows the stored numbering.
  for(const field_test::Named_soup& c : field_test::closed_surfaces())
    for(const bool renumbered : {false, true}) {
      if(c.soup.points.size() < 100)
        continue; // no coarse level
      INFO(c.name << (renumbered ? ", renumbered and partly reversed" : ""));
      std::vector<std::uint32_t> old_of_new;
      const auto surface = field_test::surface_of(renumbered ? field_test::restored(c.soup, 11, old_of_new) : c.soup);
      ReSy::Field_options options;
      options.tolerance = 1e-10;
      ReSy::Reflection_field plain, multilevel;
      ReSy::Field_report plain_report, multilevel_report;
      options.multilevel_vertices = 0;
      REQUIRE(ReSy::compute_smoothest_field(surface, options, plain, plain_report) == ReSy::Error_code::OK);
      options.multilevel_vertices = 1;
      REQUIRE(ReSy::compute_smoothest_field(surface, options, multilevel, multilevel_report) == ReSy::Error_code::OK);
      CHECK(plain_report.coarse_levels == 0);
      CHECK(multilevel_report.coarse_levels >= 1);
      INFO("residual " << multilevel_report.residual << " plain " << plain_report.residual << " it "
                       << multilevel_report.iterations << " / " << plain_report.iterations);
      CHECK(plain_report.converged);
      CHECK(multilevel_report.converged);
      CHECK(multilevel_report.eigenvalue == Approx(plain_report.eigenvalue).epsilon(1e-8));
      ReSy::Singularity_report singularities;
      REQUIRE(ReSy::compute_singularities(multilevel, singularities) == ReSy::Error_code::OK);
      CHECK(singularities.numerator_sum == options.n * c.euler_characteristic);
    }
}
