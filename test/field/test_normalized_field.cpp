// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// The normalized field (Field_options::normalization_iterations, issue 20 item 7): where the
// smoothest field is localized it has directions everywhere, keeps Poincaré–Hopf, and does not
// depend on how the surface is stored or on its scale.
#include <ReSy/field/Reflection_field_solver.h>
#include <ReSy/field/singularities.h>
#include <ReSy/field/solve_reflection_field.h>

#include "field_test_support.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace {

/// the generated Klein bottle: its smoothest 4-field is nearly zero on an eighth of the vertices
/// (near_zero_fraction 0.125 at resolution 16, above `localized_field_threshold`)
ReSy::Triangle_soup localized_surface() { return field_test::shape("klein-bottle", 16); }

ReSy::Field_options normalized_options(int n)
{
  ReSy::Field_options options;
  options.n = n;
  options.tolerance = 1e-11; // the eigenvector to ~1e-9, far below the comparisons below
  options.max_iterations = 5000;
  options.normalization_iterations = ReSy::default_normalization_iterations;
  return options;
}

/// singular triangles by their sorted vertices (through `old_of_new`, the identity when empty) -> numerator
std::map<std::array<std::uint32_t, 3>, long> singular_set(const ReSy::Reflection_field& field,
                                                          const ReSy::Triangle_soup& soup,
                                                          const std::vector<std::uint32_t>& old_of_new = {})
{
  ReSy::Singularity_report report;
  REQUIRE(ReSy::compute_singularities(field, report) == ReSy::Error_code::OK);
  std::map<std::array<std::uint32_t, 3>, long> out;
  for(const auto& s : report.singularities) {
    std::array<std::uint32_t, 3> t{};
    for(int k = 0; k < 3; ++k)
      t[k] = old_of_new.empty() ? soup.triangles[s.face][k] : old_of_new[soup.triangles[s.face][k]];
    std::sort(t.begin(), t.end());
    out[t] = s.index_numerator;
  }
  return out;
}

/// the largest angle (radians) between the first member direction of `a` at v and the nearest member of `b` at
/// `v_of[v]`
double direction_gap(const ReSy::Reflection_field& a, const ReSy::Reflection_field& b,
                     const std::vector<std::uint32_t>& v_of)
{
  double worst = 0.;
  for(std::uint32_t v = 0; v < a.surface().number_of_vertices(); ++v) {
    const auto da = a.member_directions(v), db = b.member_directions(v_of.empty() ? v : v_of[v]);
    REQUIRE(!da.empty());
    REQUIRE(!db.empty());
    double best = field_test::pi;
    for(const auto& y : db) {
      const double c = da[0][0] * y[0] + da[0][1] * y[1] + da[0][2] * y[2];
      const ReSy::Vector_3d x{da[0][1] * y[2] - da[0][2] * y[1], da[0][2] * y[0] - da[0][0] * y[2],
                              da[0][0] * y[1] - da[0][1] * y[0]};
      best = std::min(best, std::atan2(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]), c));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

} // namespace

TEST_CASE("normalized field: a localized smoothest field gets a unit value at every vertex",
          "[field][nonorientable][normalized]")
{
  const auto soup = localized_surface();
  const auto surface = field_test::surface_of(soup);
  for(int n : {2, 4}) {
    INFO("N = " << n);
    ReSy::Field_options options = normalized_options(n);
    options.normalization_iterations = 0;
    ReSy::Reflection_field eigenvector, field;
    ReSy::Field_report before, after;
    REQUIRE(ReSy::compute_smoothest_field(surface, options, eigenvector, before) == ReSy::Error_code::OK);
    REQUIRE(before.converged);
    CHECK(before.normalization_iterations == 0);
    CHECK(std::isnan(before.eigenvector_energy));
    CHECK(std::isnan(before.eigenvector_near_zero_fraction));
    if(n == 4)
      CHECK(before.near_zero_fraction > ReSy::localized_field_threshold); // the case the normalization is for (0.125)

    options.normalization_iterations = ReSy::default_normalization_iterations;
    REQUIRE(ReSy::compute_smoothest_field(surface, options, field, after) == ReSy::Error_code::OK);
    CHECK(after.normalization_iterations == ReSy::default_normalization_iterations);
    CHECK(after.eigenvector_near_zero_fraction == before.near_zero_fraction);
    CHECK(after.eigenvector_energy == Approx(before.energy).epsilon(1e-9));
    CHECK(after.eigenvalue == before.eigenvalue);
    CHECK(after.near_zero_fraction == 0.);
    double worst = 0.;
    for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v)
      worst = std::max(worst, std::abs(std::abs(field.representative(v)) - 1.));
    CHECK(worst < 1e-14);
    // the eigenvector minimizes the Rayleigh quotient: any other field has at least its energy
    CHECK(std::isfinite(after.energy));
    CHECK(after.energy >= before.eigenvalue);
    CHECK(after.energy > after.eigenvector_energy);
    CHECK(after.seconds_normalization >= 0.);
    CHECK(after.seconds_normalization <= after.seconds_solve);

    // Poincaré–Hopf: the index numerators add up to N χ (χ = 0)
    ReSy::Singularity_report singularities;
    REQUIRE(ReSy::compute_singularities(field, singularities) == ReSy::Error_code::OK);
    CHECK(singularities.euler_characteristic == 0);
    CHECK(singularities.numerator_sum == n * singularities.euler_characteristic);
    CHECK(singularities.inexact_faces == 0);
    CHECK(!singularities.singularities.empty());
  }
}

TEST_CASE("normalized field: Poincaré–Hopf on the closed test surfaces and a localized genus-5 surface",
          "[field][normalized]")
{
  std::vector<field_test::Named_soup> cases = field_test::closed_surfaces();
  ReSy::Triangle_soup genus5;
  ReSy::Shape_info info;
  ReSy::Shape_options shape_options;
  shape_options.resolution = 24;
  shape_options.genus = 5;
  REQUIRE(ReSy::generate_shape("genus", genus5, info, shape_options) == ReSy::Error_code::OK);
  cases.push_back({"genus 5", genus5, -8});
  for(const auto& c : cases) {
    INFO(c.name);
    const auto surface = field_test::surface_of(c.soup);
    ReSy::Reflection_field field;
    ReSy::Field_report report;
    ReSy::Field_options options;
    options.normalization_iterations = ReSy::default_normalization_iterations;
    REQUIRE(ReSy::compute_smoothest_field(surface, options, field, report) == ReSy::Error_code::OK);
    if(c.name == "genus 5")
      CHECK(report.eigenvector_near_zero_fraction > ReSy::localized_field_threshold); // 0.22: localized on a handle
    CHECK(report.near_zero_fraction == 0.);
    // λ₁ is known to rounding of the spectral scale tr L / tr M = shift / field_shift_relative; on the
    // octahedron it is 0 (a parallel 4-field: every cone angle is a multiple of π/2), computed as 2.5e-18
    INFO("energy " << report.energy << ", eigenvalue " << report.eigenvalue);
    CHECK(report.energy >= report.eigenvalue - 1e-12 * report.shift / ReSy::field_shift_relative);
    ReSy::Singularity_report singularities;
    REQUIRE(ReSy::compute_singularities(field, singularities) == ReSy::Error_code::OK);
    CHECK(singularities.euler_characteristic == c.euler_characteristic);
    CHECK(singularities.numerator_sum == options.n * c.euler_characteristic);
  }
}

TEST_CASE(
    "normalized field: the same singularities and directions however the surface is numbered and its triangles ordered",
    "[field][nonorientable][normalized]")
{
  const auto soup = localized_surface();
  for(std::uint32_t seed : {17u, 4u}) {
    INFO("seed " << seed);
    std::vector<std::uint32_t> old_of_new;
    const auto stored = field_test::restored(soup, seed, old_of_new);
    ReSy::Reflection_field fa, fb;
    ReSy::Field_report ra, rb;
    REQUIRE(ReSy::compute_smoothest_field(field_test::surface_of(soup), normalized_options(4), fa, ra) ==
            ReSy::Error_code::OK);
    REQUIRE(ReSy::compute_smoothest_field(field_test::surface_of(stored), normalized_options(4), fb, rb) ==
            ReSy::Error_code::OK);
    REQUIRE(ra.converged);
    REQUIRE(rb.converged);
    CHECK(rb.eigenvector_near_zero_fraction == Approx(ra.eigenvector_near_zero_fraction));
    // The normalization divides by |u|, down to 1e-4 of the largest |u| on this surface: the two
    // eigenvectors' agreement (~1e-9 at tolerance 1e-11) becomes ~1e-5 there (6e-8 measured in the energy).
    CHECK(rb.energy == Approx(ra.energy).epsilon(1e-6));
    const auto sa = singular_set(fa, soup), sb = singular_set(fb, stored, old_of_new);
    CHECK(!sa.empty());
    CHECK(sa == sb);
    CHECK(direction_gap(fb, fa, old_of_new) < 1e-5);
  }
}

TEST_CASE("normalized field: the same field at 1e-100 and 1e100 times the size",
          "[field][robustness][scale][normalized]")
{
  const auto soup = ReSy_test::randomly_reversed(localized_surface(), 0.4, 2);
  ReSy::Reflection_field reference;
  ReSy::Field_report reference_report;
  REQUIRE(ReSy::compute_smoothest_field(field_test::surface_of(soup), normalized_options(4), reference,
                                        reference_report) == ReSy::Error_code::OK);
  const auto reference_set = singular_set(reference, soup);
  // 2^±332 ≈ 1e±100 scale the coordinates exactly: the solver works in the normalized frame, so the
  // field is the same bit for bit. 1e±100 round every coordinate: the eigenvector agrees to ~1e-10
  // (the smoothest-field scale test), and the normalization divides by |u| down to 1e-4 of the largest.
  for(double factor : {std::ldexp(1., -332), std::ldexp(1., 332), 1e-100, 1e100}) {
    INFO("scaled by " << factor);
    const bool exact = factor == std::ldexp(1., -332) || factor == std::ldexp(1., 332);
    ReSy::Reflection_field field;
    ReSy::Field_report report;
    REQUIRE(ReSy::compute_smoothest_field(field_test::surface_of(field_test::scaled(soup, factor)),
                                          normalized_options(4), field, report) == ReSy::Error_code::OK);
    CHECK(report.near_zero_fraction == 0.);
    CHECK(report.eigenvector_near_zero_fraction == reference_report.eigenvector_near_zero_fraction);
    // energies are in 1/length²
    CHECK(report.energy * factor * factor == Approx(reference_report.energy).epsilon(exact ? 1e-15 : 1e-9));
    CHECK(std::isfinite(report.energy));
    CHECK(report.energy >= report.eigenvalue);
    CHECK(singular_set(field, soup) == reference_set);
    if(exact) {
      std::size_t differ = 0;
      for(std::uint32_t v = 0; v < field.number_of_vertices(); ++v)
        differ += field.representative(v) != reference.representative(v);
      CHECK(differ == 0);
    } else
      CHECK(direction_gap(field, reference, {}) < 1e-8); // 1.3e-9 measured
  }
}

TEST_CASE("normalized field: the solver reuses its factorization, and bad counts are refused", "[field][normalized]")
{
  const auto surface = field_test::surface_of(localized_surface());
  ReSy::Reflection_field_solver solver;
  ReSy::Field_options options;
  REQUIRE(solver.set_surface(surface, options) == ReSy::Error_code::OK);
  ReSy::Reflection_field eigenvector, field, direct;
  ReSy::Field_report report;
  REQUIRE(solver.solve(eigenvector, report) == ReSy::Error_code::OK);
  options.normalization_iterations = 5;
  REQUIRE(solver.set_options(options) == ReSy::Error_code::OK);
  REQUIRE(solver.solve(field, report) == ReSy::Error_code::OK);
  CHECK(solver.number_of_factorizations() == 1); // the normalization solves with the eigensolver's factor
  CHECK(report.normalization_iterations == 5);
  CHECK(report.near_zero_fraction == 0.);
  ReSy::Field_report direct_report;
  REQUIRE(ReSy::compute_smoothest_field(surface, options, direct, direct_report) == ReSy::Error_code::OK);
  double worst = 0.;
  for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v)
    worst = std::max(worst, std::abs(field.representative(v) - direct.representative(v)));
  CHECK(worst < 1e-12);

  for(int bad : {-1, ReSy::max_normalization_iterations + 1}) {
    options.normalization_iterations = bad;
    ReSy::Error_detail detail;
    CHECK(ReSy::compute_smoothest_field(surface, options, field, report, &detail) ==
          ReSy::Error_code::ERROR_INVALID_ARGUMENT);
    CHECK(detail.message.find("normalization_iterations") != std::string::npos);
  }
}

TEST_CASE("normalized field: components with constraints are left to the constrained solve",
          "[field][boundary][normalized]")
{
  // an aligned boundary makes every component of the disk a Dirichlet problem: nothing to normalize
  const auto surface = field_test::surface_of(field_test::shape("disk", 12));
  ReSy::Field_options options;
  options.boundary = ReSy::Boundary_condition::ALIGNED;
  ReSy::Reflection_field plain, field;
  ReSy::Field_report plain_report, report;
  REQUIRE(ReSy::compute_smoothest_field(surface, options, plain, plain_report) == ReSy::Error_code::OK);
  options.normalization_iterations = 3;
  REQUIRE(ReSy::compute_smoothest_field(surface, options, field, report) == ReSy::Error_code::OK);
  CHECK(report.normalization_iterations == 0);
  CHECK(std::isnan(report.eigenvector_energy));
  for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v)
    CHECK(field.representative(v) == plain.representative(v));
}
