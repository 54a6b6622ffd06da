// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/singularities.h>
#include <ReSy/field/solve_reflection_field.h>

#include "field_test_support.h"

#include <catch2/catch.hpp>

#include <random>

namespace {

ReSy::Reflection_field random_field(const std::shared_ptr<const ReSy::Field_surface>& surface, int n,
                                    std::uint32_t seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0., 1.);
  ReSy::Reflection_field field(surface, n);
  for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v)
    field.set_representative(v, {normal(rng), normal(rng)});
  return field;
}

ReSy::Reflection_field smoothest(const std::shared_ptr<const ReSy::Field_surface>& surface, int n,
                                 ReSy::Boundary_condition boundary = ReSy::Boundary_condition::FREE)
{
  ReSy::Field_options options;
  options.n = n;
  options.boundary = boundary;
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  REQUIRE(ReSy::compute_smoothest_field(surface, options, field, report) == ReSy::Error_code::OK);
  return field;
}

} // namespace

TEST_CASE("compute_singularities: integer numerators sum to N chi on closed surfaces (Poincare-Hopf)",
          "[field][nonorientable]")
{
  double worst_residual = 0.;
  for(const auto& c : field_test::closed_surfaces())
    for(double fraction : {0., 0.3, 0.5}) {
      const auto surface = field_test::surface_of(ReSy_test::randomly_reversed(c.soup, fraction, 17));
      for(int n : {1, 2, 3, 4, 6}) {
        INFO(c.name << ", reversed " << fraction << ", N = " << n);
        for(int kind = 0; kind < 2; ++kind) {
          const ReSy::Reflection_field field = kind == 0 ? smoothest(surface, n) : random_field(surface, n, 5 + n);
          ReSy::Singularity_report report;
          REQUIRE(ReSy::compute_singularities(field, report) == ReSy::Error_code::OK);
          CHECK(report.numerator_sum == n * c.euler_characteristic);
          CHECK(report.inexact_faces == 0);
          CHECK(report.max_rounding_residual < ReSy::index_rounding_tolerance);
          CHECK(report.boundary_turning.empty());
          worst_residual = std::max(worst_residual, report.max_rounding_residual);
          long listed = 0;
          for(const auto& s : report.singularities) {
            CHECK(s.index_numerator != 0);
            CHECK(report.face_numerators[s.face] == s.index_numerator);
            listed += s.index_numerator;
          }
          CHECK(listed == report.numerator_sum);
        }
      }
    }
  WARN("largest rounding residual of a triangle index: " << worst_residual);
}

TEST_CASE(
    "compute_singularities: aligned boundaries give interior index sum N chi = 0 on the Moebius band and the cylinder",
    "[field][nonorientable][boundary]")
{
  const std::vector<field_test::Named_soup> cases = {{"moebius grid", ReSy_test::grid_surface("mobius", 24, 6), 0},
                                                     {"moebius strip", ReSy_test::moebius_strip(15), 0},
                                                     {"cylinder grid", ReSy_test::grid_surface("cylinder", 20, 6), 0},
                                                     {"mobius shape", field_test::shape("mobius", 24), 0},
                                                     {"disk grid", ReSy_test::grid_surface("disk", 8, 8), 1}};
  for(const auto& c : cases)
    for(double fraction : {0., 0.4})
      for(int n : {1, 2, 3, 4, 6}) {
        INFO(c.name << ", reversed " << fraction << ", N = " << n);
        const auto surface = field_test::surface_of(ReSy_test::randomly_reversed(c.soup, fraction, 23));
        REQUIRE(surface->euler_characteristic() == c.euler_characteristic);
        const auto field = smoothest(surface, n, ReSy::Boundary_condition::ALIGNED);
        ReSy::Singularity_report report;
        REQUIRE(ReSy::compute_singularities(field, report) == ReSy::Error_code::OK);
        CHECK(report.numerator_sum == n * c.euler_characteristic);
        CHECK(report.boundary_turning_sum == 0);
        for(long b : report.boundary_turning)
          CHECK(b == 0);
        CHECK(report.max_rounding_residual < ReSy::index_rounding_tolerance);
        // One member direction is tangent to the boundary at every boundary vertex.
        for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v) {
          if(!surface->is_used_vertex(v) || !surface->is_boundary_vertex(v))
            continue;
          const ReSy::Vector_3d t = surface->vertex_direction(v, surface->boundary_tangent_angle(v));
          double best = -2.;
          for(const auto& d : field.member_directions(v))
            best = std::max(best, d[0] * t[0] + d[1] * t[1] + d[2] * t[2]);
          CHECK(best == Approx(1.).epsilon(1e-9));
        }
      }
}

TEST_CASE("compute_singularities: with free boundaries the numerators sum to N chi plus the boundary turning",
          "[field][nonorientable][boundary]")
{
  for(const auto& soup : {ReSy_test::grid_surface("mobius", 20, 5), ReSy_test::grid_surface("cylinder", 20, 5),
                          ReSy_test::grid_surface("disk", 7, 7)})
    for(int n : {1, 2, 4}) {
      const auto surface = field_test::surface_of(ReSy_test::randomly_reversed(soup, 0.5, 3));
      for(int kind = 0; kind < 2; ++kind) {
        const auto field = kind == 0 ? smoothest(surface, n) : random_field(surface, n, 77);
        ReSy::Singularity_report report;
        REQUIRE(ReSy::compute_singularities(field, report) == ReSy::Error_code::OK);
        CHECK(report.boundary_turning.size() == surface->number_of_boundary_loops());
        CHECK(report.numerator_sum == n * surface->euler_characteristic() + report.boundary_turning_sum);
        CHECK(report.max_rounding_residual < ReSy::index_rounding_tolerance);
      }
    }
}

TEST_CASE("compute_singularities: a zero representative is read as a direction, keeping the sum exact",
          "[field][robustness]")
{
  const auto surface = field_test::surface_of(field_test::octahedral_sphere(2));
  ReSy::Reflection_field field(surface, 4); // all zero
  ReSy::Singularity_report report;
  REQUIRE(ReSy::compute_singularities(field, report) == ReSy::Error_code::OK);
  CHECK(report.substituted_zero_vertices == surface->number_of_used_vertices());
  CHECK(report.numerator_sum == 8);
  CHECK(report.max_rounding_residual < ReSy::index_rounding_tolerance);
  CHECK(ReSy::compute_singularities(ReSy::Reflection_field(), report) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
}
