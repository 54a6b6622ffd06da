// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// White-box tests of the free/constrained split (src/field/connection_system.h): the blocks of the
// full connection Laplacian, and the Dirichlet extension as the minimizer of the energy.
#include <ReSy/field/connection_laplacian.h>

#include "field/connection_system.h"

#include "field_test_support.h"

#include <Eigen/Dense>

#include <catch2/catch.hpp>

#include <random>

namespace {

Eigen::MatrixXd dense_laplacian(const ReSy::Field_surface& surface, int n)
{
  std::vector<ReSy::Matrix_entry> entries;
  std::vector<double> mass;
  ReSy::assemble_connection_laplacian(surface, n, ReSy::Laplacian_weights::COTAN, entries, mass);
  const auto size = static_cast<Eigen::Index>(2 * surface.number_of_vertices());
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(size, size);
  for(const auto& e : entries)
    L(e.row, e.column) += e.value;
  return L;
}

} // namespace

TEST_CASE("assemble_connection_system: L_FF and -L_FC x_C are the blocks of the full Laplacian",
          "[field][numerics][nonorientable]")
{
  std::mt19937 rng(7);
  std::bernoulli_distribution coin(0.3);
  std::normal_distribution<double> normal(0., 1.);
  for(const auto& c : field_test::closed_surfaces()) {
    INFO(c.name);
    const auto surface = field_test::surface_of(ReSy_test::randomly_reversed(c.soup, 0.4, 9));
    const std::uint32_t V = static_cast<std::uint32_t>(surface->number_of_vertices());
    std::vector<std::uint8_t> is_free(V);
    std::vector<std::complex<double>> values(V);
    std::vector<double> extra(V);
    for(std::uint32_t v = 0; v < V; ++v) {
      is_free[v] = !coin(rng);
      values[v] = {normal(rng), normal(rng)};
      extra[v] = v % 2 ? 0. : 0.25 * (v + 1);
    }
    const auto free = ReSy::internal::number_free_vertices(is_free);
    ReSy::internal::Split_system system;
    ReSy::internal::assemble_connection_system(*surface, 4, ReSy::Laplacian_weights::COTAN, free, values, extra,
                                               system);
    const Eigen::MatrixXd L = dense_laplacian(*surface, 4);
    const Eigen::Index F = 2 * free.count;
    Eigen::MatrixXd expected_ff = Eigen::MatrixXd::Zero(F, F);
    Eigen::VectorXd expected_rhs = Eigen::VectorXd::Zero(F);
    for(std::uint32_t a = 0; a < 2 * V; ++a) {
      const std::uint32_t fa = free.id[a / 2];
      if(fa == ReSy::Field_surface::invalid)
        continue;
      for(std::uint32_t b = 0; b < 2 * V; ++b) {
        const std::uint32_t fb = free.id[b / 2];
        if(fb != ReSy::Field_surface::invalid)
          expected_ff(2 * fa + a % 2, 2 * fb + b % 2) = L(a, b);
        else
          expected_rhs[2 * fa + a % 2] -= L(a, b) * (b % 2 ? values[b / 2].imag() : values[b / 2].real());
      }
      expected_ff(2 * fa + a % 2, 2 * fa + a % 2) += extra[a / 2];
    }
    const Eigen::MatrixXd lower = Eigen::MatrixXd(system.lower);
    CHECK((Eigen::MatrixXd(lower.triangularView<Eigen::StrictlyUpper>())).norm() == 0.);
    const Eigen::MatrixXd full = lower.selfadjointView<Eigen::Lower>();
    CHECK((full - expected_ff).norm() < 1e-12 * (1. + expected_ff.norm()));
    CHECK((system.rhs - expected_rhs).norm() < 1e-12 * (1. + expected_rhs.norm()));
  }
}

TEST_CASE("assemble_connection_system: the Dirichlet extension minimizes the connection energy", "[field][numerics]")
{
  const auto surface = field_test::surface_of(ReSy_test::grid_surface("mobius", 16, 5));
  const std::uint32_t V = static_cast<std::uint32_t>(surface->number_of_vertices());
  std::vector<std::uint8_t> is_free(V);
  std::vector<std::complex<double>> values(V);
  for(std::uint32_t v = 0; v < V; ++v) {
    is_free[v] = !surface->is_boundary_vertex(v);
    values[v] = std::polar(1., 0.3 * v);
  }
  const auto free = ReSy::internal::number_free_vertices(is_free);
  ReSy::internal::Split_system system;
  ReSy::internal::assemble_connection_system(*surface, 4, ReSy::Laplacian_weights::COTAN, free, values, {}, system);
  Eigen::VectorXd x;
  REQUIRE(ReSy::internal::solve_split_system(system, ReSy::internal::Cholesky_ordering::VERTEX_BLOCKS, x));
  auto with = [&](const Eigen::VectorXd& y) {
    auto u = values;
    for(std::uint32_t v = 0; v < V; ++v)
      if(free.id[v] != ReSy::Field_surface::invalid)
        u[v] = {y[2 * free.id[v]], y[2 * free.id[v] + 1]};
    return ReSy::connection_energy(ReSy::Reflection_field(surface, 4, u), ReSy::Laplacian_weights::COTAN);
  };
  const double best = with(x);
  std::mt19937 rng(1);
  std::normal_distribution<double> normal(0., 1.);
  for(int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd d(x.size());
    for(Eigen::Index i = 0; i < d.size(); ++i)
      d[i] = normal(rng);
    d *= 1e-3 / d.norm();
    // A minimum: the energy grows quadratically in every direction (no first-order change).
    const double plus = with(x + d), minus = with(x - d);
    CHECK(plus > best);
    CHECK(minus > best);
    CHECK(std::abs(plus - minus) < 1e-6 * (plus - best + minus - best) + 1e-14);
  }
}

TEST_CASE("assemble_scalar_system: the scalar Laplacian with an edge offset, split", "[field][numerics]")
{
  const auto surface = field_test::surface_of(field_test::octahedral_sphere(2));
  const std::uint32_t V = static_cast<std::uint32_t>(surface->number_of_vertices());
  std::vector<std::uint32_t> edges;
  for(std::uint32_t e = 0; e < surface->number_of_edges(); e += 2) // half the edges
    edges.push_back(e);
  std::vector<double> offsets(edges.size()), values(V);
  std::vector<std::uint8_t> is_free(V);
  for(std::size_t k = 0; k < edges.size(); ++k)
    offsets[k] = std::sin(1. + k);
  for(std::uint32_t v = 0; v < V; ++v) {
    values[v] = std::cos(2. * v);
    is_free[v] = v % 3 != 0;
  }
  const auto free = ReSy::internal::number_free_vertices(is_free);
  ReSy::internal::Split_system system;
  ReSy::internal::assemble_scalar_system(*surface, ReSy::Laplacian_weights::COTAN, edges, offsets, free, values,
                                         system);
  // The gradient of E(x) = ½ Σ w (x_j − x_i − g)² at x_F = 0 is −rhs, and its Hessian is A.
  auto energy = [&](const Eigen::VectorXd& y) {
    double sum = 0.;
    for(std::size_t k = 0; k < edges.size(); ++k) {
      const auto [i, j] = surface->edge_vertices(edges[k]);
      const double xi = free.id[i] != ReSy::Field_surface::invalid ? y[free.id[i]] : values[i];
      const double xj = free.id[j] != ReSy::Field_surface::invalid ? y[free.id[j]] : values[j];
      sum += 0.5 * ReSy::edge_weight(*surface, edges[k], ReSy::Laplacian_weights::COTAN) *
             std::pow(xj - xi - offsets[k], 2);
    }
    return sum;
  };
  const Eigen::MatrixXd A = Eigen::MatrixXd(system.lower).selfadjointView<Eigen::Lower>();
  const Eigen::Index F = free.count;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(F);
  for(Eigen::Index a = 0; a < F; ++a) {
    Eigen::VectorXd e = zero;
    e[a] = 1.;
    // E is quadratic: central differences are exact up to rounding.
    CHECK((energy(e) - energy(-e)) / 2. == Approx(-system.rhs[a]).margin(1e-9));
    CHECK(energy(e) + energy(-e) - 2. * energy(zero) == Approx(A(a, a)).margin(1e-9));
  }
}
