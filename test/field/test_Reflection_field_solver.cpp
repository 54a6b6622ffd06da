// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/Reflection_field_solver.h>
#include <ReSy/field/singularities.h>

#include "field/linear_solver.h"
#include "field_test_support.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace {

double largest_difference(const ReSy::Reflection_field& a, const ReSy::Reflection_field& b)
{
  double worst = 0.;
  for(std::uint32_t v = 0; v < a.number_of_vertices(); ++v)
    worst = std::max(worst, std::abs(a.representative(v) - b.representative(v)));
  return worst;
}

std::vector<ReSy::Design_element> elements_on(const ReSy::Triangle_soup& soup, double angle)
{
  const auto F = static_cast<std::uint32_t>(soup.triangles.size());
  const auto& t = soup.triangles[F / 2];
  const auto& p = soup.points;
  const ReSy::Vector_3d d{std::cos(angle) * (p[t[1]][0] - p[t[0]][0]) + std::sin(angle) * (p[t[2]][0] - p[t[0]][0]),
                          std::cos(angle) * (p[t[1]][1] - p[t[0]][1]) + std::sin(angle) * (p[t[2]][1] - p[t[0]][1]),
                          std::cos(angle) * (p[t[1]][2] - p[t[0]][2]) + std::sin(angle) * (p[t[2]][2] - p[t[0]][2])};
  return {ReSy::Design_element::singular(ReSy::Surface_location::in_face(F / 9, {0.3, 0.3, 0.4}), 1),
          ReSy::Design_element::regular(ReSy::Surface_location::in_face(F / 2, {0.2, 0.3, 0.5}), d)};
}

} // namespace

TEST_CASE("Reflection_field_solver: a changed direction reuses the factorization and gives the fresh solution",
          "[field][nonorientable]")
{
  const auto soup = ReSy_test::randomly_reversed(ReSy_test::grid_surface("klein", 24, 12), 0.3, 3);
  const auto surface = field_test::surface_of(soup);
  ReSy::Field_options options;
  options.solver = ReSy::Linear_solver_kind::DIRECT;
  ReSy::Reflection_field_solver solver;
  REQUIRE(solver.set_surface(surface, options) == ReSy::Error_code::OK);
  for(const auto& e : elements_on(soup, 0.2))
    solver.add_design_element(e);
  ReSy::Reflection_field first, second, fresh;
  ReSy::Field_report report, fresh_report;
  REQUIRE(solver.solve(first, report) == ReSy::Error_code::OK);
  CHECK(solver.number_of_factorizations() == 1);
  // Same vertices, another direction: one more right-hand side, no new factorization.
  REQUIRE(solver.set_design_element(1, elements_on(soup, 1.1)[1]) == ReSy::Error_code::OK);
  REQUIRE(solver.solve(second, report) == ReSy::Error_code::OK);
  CHECK(solver.number_of_factorizations() == 1);
  CHECK(report.seconds_factorization == 0.);
  REQUIRE(ReSy::compute_designed_field(surface, elements_on(soup, 1.1), options, fresh, fresh_report) ==
          ReSy::Error_code::OK);
  CHECK(largest_difference(second, fresh) < 1e-12);
  CHECK(largest_difference(first, second) > 1e-3); // the change did something
  CHECK(report.constrained_vertices == fresh_report.constrained_vertices);
  CHECK(report.element_vertices == fresh_report.element_vertices);
  CHECK(report.energy == Approx(fresh_report.energy).epsilon(1e-12));
  // Removing an element changes the constrained vertices: a new matrix and factorization.
  REQUIRE(solver.remove_design_element(0) == ReSy::Error_code::OK);
  REQUIRE(solver.solve(second, report) == ReSy::Error_code::OK);
  CHECK(solver.number_of_factorizations() == 2);
  REQUIRE(ReSy::compute_designed_field(surface, {elements_on(soup, 1.1)[1]}, options, fresh, fresh_report) ==
          ReSy::Error_code::OK);
  CHECK(largest_difference(second, fresh) < 1e-12);
  ReSy::Singularity_report singularities;
  REQUIRE(ReSy::compute_singularities(second, singularities) == ReSy::Error_code::OK);
  CHECK(singularities.numerator_sum == 4 * surface->euler_characteristic()); // Poincaré–Hopf, χ = 0
}

TEST_CASE("Reflection_field_solver: without elements the smoothest field, kept for the next solve", "[field]")
{
  const auto surface = field_test::surface_of(field_test::octahedral_sphere(3));
  ReSy::Field_options options;
  std::vector<std::string> stages;
  int last_iteration = -1;
  bool increasing = true;
  double last_residual = 1.;
  options.progress = [&](const ReSy::Field_progress& p) {
    if(stages.empty() || stages.back() != p.stage)
      stages.push_back(p.stage);
    if(std::string(p.stage) == "iterations") {
      increasing &= p.iteration == last_iteration + 1;
      last_iteration = p.iteration;
      last_residual = p.residual;
    }
  };
  ReSy::Reflection_field_solver solver;
  REQUIRE(solver.set_surface(surface, options) == ReSy::Error_code::OK);
  ReSy::Reflection_field first, second, fresh;
  ReSy::Field_report report, again, fresh_report;
  REQUIRE(solver.solve(first, report) == ReSy::Error_code::OK);
  CHECK(report.iterations > 0);
  CHECK(stages == std::vector<std::string>{"assembly", "factorization", "iterations"});
  CHECK(increasing);
  CHECK(last_iteration == report.iterations);
  CHECK(last_residual < options.tolerance);
  REQUIRE(solver.solve(second, again) == ReSy::Error_code::OK);
  CHECK(again.iterations == 0); // nothing changed: the eigenvector is kept
  CHECK(again.eigenvalue == report.eigenvalue);
  CHECK(largest_difference(first, second) == 0.);
  CHECK(solver.number_of_factorizations() == 1);
  options.progress = nullptr;
  REQUIRE(ReSy::compute_smoothest_field(surface, options, fresh, fresh_report) == ReSy::Error_code::OK);
  CHECK(largest_difference(first, fresh) == 0.);
  // Another eigensolver tolerance invalidates the kept eigenvector, not the factorization.
  options.tolerance = 1e-10;
  REQUIRE(solver.set_options(options) == ReSy::Error_code::OK);
  REQUIRE(solver.solve(second, again) == ReSy::Error_code::OK);
  CHECK(again.iterations > 0);
  CHECK(again.residual < 1e-10);
  CHECK(solver.number_of_factorizations() == 1);
}

TEST_CASE("Reflection_field_solver: AUTOMATIC factorizes a designed system at its second right-hand side", "[field]")
{
  const auto soup = ReSy_test::grid_surface("torus", 24, 12);
  const auto surface = field_test::surface_of(soup);
  ReSy::Reflection_field_solver solver;
  REQUIRE(solver.set_surface(surface, ReSy::Field_options()) == ReSy::Error_code::OK);
  for(const auto& e : elements_on(soup, 0.4))
    solver.add_design_element(e);
  ReSy::Reflection_field first, second;
  ReSy::Field_report report;
  REQUIRE(solver.solve(first, report) == ReSy::Error_code::OK);
  CHECK_FALSE(report.direct_solver); // one right-hand side: conjugate gradients
  REQUIRE(solver.solve(second, report) == ReSy::Error_code::OK);
  if(ReSy::internal::Sparse_cholesky::has_cholmod()) {
    CHECK(report.direct_solver);
    CHECK(solver.number_of_factorizations() == 1);
    CHECK(report.factorization == "CHOLMOD complex Hermitian"); // a consistently stored torus has no flip
  }
  // Conjugate gradients stop at a relative residual of 1e-8: the two solutions agree to about that.
  CHECK(largest_difference(first, second) < 1e-5);
}

TEST_CASE("Reflection_field_solver: refuses what it cannot do", "[field][robustness]")
{
  ReSy::Reflection_field_solver solver;
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  ReSy::Error_detail detail;
  CHECK(solver.solve(field, report, &detail) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(solver.set_surface(nullptr, ReSy::Field_options()) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  const auto surface = field_test::surface_of(ReSy_test::octahedron());
  ReSy::Field_options bad;
  bad.n = 0;
  CHECK(solver.set_surface(surface, bad, &detail) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  REQUIRE(solver.set_surface(surface, ReSy::Field_options()) == ReSy::Error_code::OK);
  CHECK(solver.set_design_element(0, ReSy::Design_element()) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(solver.remove_design_element(3) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  solver.add_design_element(ReSy::Design_element::regular(ReSy::Surface_location::at_vertex(100), {1., 0., 0.}));
  CHECK(solver.solve(field, report, &detail) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK_FALSE(detail.message.empty());
  solver.clear_design_elements();
  CHECK(solver.solve(field, report) == ReSy::Error_code::OK);
}

TEST_CASE("Field_report::near_zero_fraction: counts the vertices where the field nearly vanishes", "[field]")
{
  for(const auto& c : field_test::closed_surfaces()) {
    INFO(c.name);
    const auto surface = field_test::surface_of(c.soup);
    ReSy::Reflection_field field;
    ReSy::Field_report report;
    REQUIRE(ReSy::compute_smoothest_field(surface, ReSy::Field_options(), field, report) == ReSy::Error_code::OK);
    double largest = 0.;
    for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v)
      largest = std::max(largest, std::abs(field.representative(v)));
    std::size_t small = 0;
    for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v)
      small += std::abs(field.representative(v)) < ReSy::near_zero_threshold * largest;
    CHECK(report.near_zero_fraction == Approx(double(small) / surface->number_of_used_vertices()));
    CHECK(report.near_zero_fraction < 0.5);
  }
  const auto soup = ReSy_test::grid_surface("torus", 24, 12);
  const auto surface = field_test::surface_of(soup);
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  REQUIRE(ReSy::compute_smoothest_field(surface, ReSy::Field_options(), field, report) == ReSy::Error_code::OK);
  CHECK(report.near_zero_fraction == 0.); // the smoothest field of a torus of revolution lives everywhere
}
