// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/synthesis/stripes.h>

#include <ReSy/field/singularities.h>
#include <ReSy/field/solve_reflection_field.h>

#include "synthesis_test_support.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>

namespace {

using synthesis_test::shape;

constexpr double two_pi = 6.283185307179586;

std::shared_ptr<const ReSy::Field_surface> field_surface(const ReSy::Triangle_soup& soup)
{
  std::shared_ptr<const ReSy::Field_surface> s;
  REQUIRE(ReSy::make_field_surface(soup, s) == ReSy::Error_code::OK);
  return s;
}

ReSy::Reflection_field smoothest_line_field(const std::shared_ptr<const ReSy::Field_surface>& s)
{
  ReSy::Field_options options;
  options.n = 2;
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  REQUIRE(ReSy::compute_smoothest_field(s, options, field, report) == ReSy::Error_code::OK);
  return field;
}

/// the line field with the 3D direction `d[v]` at every vertex
ReSy::Reflection_field field_of_directions(const std::shared_ptr<const ReSy::Field_surface>& s,
                                           const std::vector<ReSy::Vector_3d>& d)
{
  ReSy::Reflection_field field(s, 2);
  for(std::uint32_t v = 0; v < s->number_of_vertices(); ++v)
    if(s->is_used_vertex(v))
      field.set_representative(v, std::polar(1., 2. * s->vertex_angle_of_direction(v, d[v])));
  return field;
}

ReSy::Stripe_pattern stripes(const ReSy::Reflection_field& field, double frequency, ReSy::Stripe_report& report)
{
  ReSy::Stripe_options options;
  options.frequency = frequency;
  ReSy::Stripe_pattern pattern;
  ReSy::Error_detail detail;
  const ReSy::Error_code code = ReSy::compute_stripe_pattern(field, options, pattern, report, &detail);
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  return pattern;
}

int local_corner(const ReSy::Surface& surface, std::uint32_t f, std::uint32_t v)
{
  for(int k = 0; k < 3; ++k)
    if(surface.triangles()[f][k] == v)
      return k;
  return -1;
}

/// the largest difference of the stripe value seen from the two triangles of every interior edge
double max_edge_disagreement(const ReSy::Surface& surface, const ReSy::Stripe_pattern& pattern)
{
  const auto& c = surface.connectivity();
  double worst = 0.;
  for(std::uint32_t e = 0; e < c.number_of_edges(); ++e) {
    if(c.edge_degree(e) != 2)
      continue;
    const std::uint32_t f = c.sides_begin(e)[0] / 3, g = c.sides_begin(e)[1] / 3;
    const auto [a, b] = c.edge_vertices(e);
    for(int i = 0; i <= 8; ++i) {
      const double t = i / 8.;
      std::array<double, 3> lf{0., 0., 0.}, lg{0., 0., 0.};
      lf[local_corner(surface, f, a)] = 1. - t;
      lf[local_corner(surface, f, b)] = t;
      lg[local_corner(surface, g, a)] = 1. - t;
      lg[local_corner(surface, g, b)] = t;
      worst = std::max(worst, std::fabs(pattern.value(surface, f, lf) - pattern.value(surface, g, lg)));
    }
  }
  return worst;
}

} // namespace

TEST_CASE("compute_stripe_pattern: a parallel field on a flat cylinder gives straight stripes without branch points",
          "[unit][synthesis]")
{
  // The prism over a regular 24-gon is flat (every interior vertex has angle 2π, every boundary
  // vertex π), and the axis direction is parallel: the phase ν z is exact and has no energy.
  const auto soup = ReSy_test::randomly_reversed(ReSy_test::grid_surface("cylinder", 24, 10), 0.5, 3);
  const auto s = field_surface(soup);
  const ReSy::Vector_3d X{0., 0., 1.};
  const ReSy::Reflection_field field = field_of_directions(s, std::vector<ReSy::Vector_3d>(soup.points.size(), X));
  const double frequency = 3.5; // stripes per unit length along the axis (height 1)
  ReSy::Stripe_report report;
  const auto pattern = stripes(field, frequency, report);
  CHECK(report.converged);
  CHECK(report.eigenvalue < 1e-9);
  CHECK(report.branch_faces == 0);
  CHECK(report.field_singular_faces == 0);
  CHECK(report.regular_faces == soup.triangles.size());
  std::vector<ReSy::Stripe_polyline> lines;
  ReSy::compute_stripe_lines(s->surface(), pattern, lines);
  REQUIRE(lines.size() >= 3);
  std::vector<double> offsets;
  for(const auto& line : lines) {
    REQUIRE(line.points.size() >= 2);
    CHECK(line.closed); // circles around the cylinder
    const double z = line.points[0][2];
    for(const auto& p : line.points)
      REQUIRE(std::fabs(p[2] - z) < 1e-9); // level circles z = const, perpendicular to X
    offsets.push_back(z);
  }
  for(double z : offsets) {
    const double periods = (z - offsets[0]) * frequency;
    CHECK(std::fabs(periods - std::round(periods)) < 1e-9); // whole periods apart
  }
  CHECK(max_edge_disagreement(s->surface(), pattern) < 1e-9);
}

TEST_CASE("compute_stripe_pattern: stripes are continuous across every edge - the phases agree up to sign and 2 pi",
          "[unit][synthesis][nonorientable]")
{
  for(const char* name : {"klein-figure8", "sphere", "boy"}) {
    INFO(name);
    const auto s = field_surface(ReSy_test::randomly_reversed(shape(name, 16), 0.4, 1));
    const ReSy::Reflection_field field = smoothest_line_field(s);
    ReSy::Stripe_report report;
    const auto pattern = stripes(field, 0., report);
    CHECK(report.converged);
    CHECK(report.regular_faces + report.branch_faces + report.field_singular_faces == report.faces);
    CHECK(max_edge_disagreement(s->surface(), pattern) < 1e-9);
    // corner phases of regular faces: on every edge both triangles' linear phases are ±(edge phase) + 2πk
    const auto& c = s->surface().connectivity();
    double worst = 0.;
    for(std::uint32_t f = 0; f < s->number_of_faces(); ++f) {
      if(pattern.face_kind[f] != ReSy::Stripe_face_kind::REGULAR)
        continue;
      for(std::uint32_t k = 0; k < 3; ++k) {
        const std::uint32_t e = c.edge_of_side(3 * f + k);
        const auto [a, b] = c.edge_vertices(e);
        const int ca = local_corner(s->surface(), f, a), cb = local_corner(s->surface(), f, b);
        const int sigma = pattern.corner_sign[3 * f + ca];
        const double da = pattern.corner_phase[3 * f + ca] - sigma * pattern.edge_phase[e][0];
        const double db = pattern.corner_phase[3 * f + cb] - sigma * pattern.edge_phase[e][1];
        worst = std::max(worst, std::fabs(da / two_pi - std::round(da / two_pi)));
        worst = std::max(worst, std::fabs(db - da)); // the same multiple of 2π at both ends
      }
    }
    CHECK(worst < 1e-9);
    WARN(name << ": " << report.branch_faces << " branch faces, " << report.field_singular_faces
              << " field-singular faces, " << report.iterations << " iterations, eigenvalue " << report.eigenvalue);
  }
}

TEST_CASE("compute_stripe_pattern: field-singular triangles are exactly those of half-integer index",
          "[unit][synthesis][nonorientable]")
{
  for(const char* name : {"sphere", "boy", "cross-cap", "klein-bottle"}) {
    INFO(name);
    const auto s = field_surface(ReSy_test::randomly_reversed(shape(name, 14), 0.3, 4));
    const ReSy::Reflection_field field = smoothest_line_field(s);
    ReSy::Singularity_report singular;
    REQUIRE(ReSy::compute_singularities(field, singular) == ReSy::Error_code::OK);
    ReSy::Stripe_report report;
    const auto pattern = stripes(field, 0., report);
    std::size_t odd = 0;
    for(std::uint32_t f = 0; f < s->number_of_faces(); ++f) {
      const bool half = singular.face_numerators[f] % 2 != 0;
      odd += half ? 1 : 0;
      REQUIRE(half == (pattern.face_kind[f] == ReSy::Stripe_face_kind::FIELD_SINGULAR));
    }
    CHECK(odd == report.field_singular_faces);
    // Poincaré–Hopf for the line field: the numerators sum to 2χ
    CHECK(singular.numerator_sum == 2 * singular.euler_characteristic);
  }
}

TEST_CASE("compute_stripe_pattern: reversing stored triangles changes no count", "[unit][synthesis][nonorientable]")
{
  const auto soup = shape("klein-figure8", 14);
  const auto s = field_surface(soup);
  const ReSy::Reflection_field field = smoothest_line_field(s);
  std::vector<ReSy::Vector_3d> directions(soup.points.size(), ReSy::Vector_3d{0., 0., 0.});
  for(std::uint32_t v = 0; v < soup.points.size(); ++v)
    if(s->is_used_vertex(v))
      directions[v] = field.member_directions(v)[0];
  ReSy::Stripe_report base;
  stripes(field, 0., base);
  for(std::uint32_t seed : {1u, 2u}) {
    const auto r = field_surface(ReSy_test::randomly_reversed(soup, 0.5, seed));
    ReSy::Stripe_report report;
    stripes(field_of_directions(r, directions), 0., report);
    CHECK(report.branch_faces == base.branch_faces);
    CHECK(report.field_singular_faces == base.field_singular_faces);
    CHECK(report.absolute_winding_sum == base.absolute_winding_sum);
    CHECK(report.eigenvalue == Approx(base.eigenvalue).epsilon(1e-8));
  }
}

TEST_CASE("compute_stripe_pattern: too high a frequency and fields that are not line fields are refused",
          "[unit][synthesis][robustness]")
{
  const auto s = field_surface(shape("torus", 10));
  ReSy::Stripe_options options;
  options.frequency = 100.;
  ReSy::Stripe_pattern pattern;
  ReSy::Stripe_report report;
  ReSy::Error_detail detail;
  CHECK(ReSy::compute_stripe_pattern(smoothest_line_field(s), options, pattern, report, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("alias") != std::string::npos);
  ReSy::Field_options four;
  ReSy::Reflection_field cross;
  ReSy::Field_report field_report;
  REQUIRE(ReSy::compute_smoothest_field(s, four, cross, field_report) == ReSy::Error_code::OK);
  CHECK(ReSy::compute_stripe_pattern(cross, ReSy::Stripe_options(), pattern, report) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(ReSy::compute_stripe_pattern(ReSy::Reflection_field(), ReSy::Stripe_options(), pattern, report) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
}

TEST_CASE("write_stripe_phases_obj: one vt per corner - the stripe curves as polylines", "[unit][synthesis]")
{
  const auto s = field_surface(shape("klein-figure8", 10));
  ReSy::Stripe_report report;
  const auto pattern = stripes(smoothest_line_field(s), 0., report);
  const std::string phases = ReSy_test::temporary_path(".obj"), lines_path = ReSy_test::temporary_path(".obj");
  REQUIRE(ReSy::write_stripe_phases_obj(phases, s->surface(), pattern) == ReSy::Error_code::OK);
  std::vector<ReSy::Stripe_polyline> lines;
  ReSy::compute_stripe_lines(s->surface(), pattern, lines);
  REQUIRE(ReSy::write_stripe_lines_obj(lines_path, lines) == ReSy::Error_code::OK);
  std::ifstream in(phases);
  std::string line;
  std::size_t vt = 0;
  while(std::getline(in, line))
    vt += line.rfind("vt ", 0) == 0;
  CHECK(vt == 3 * s->number_of_faces());
  std::ifstream lin(lines_path);
  std::size_t l = 0;
  while(std::getline(lin, line))
    l += line.rfind("l ", 0) == 0;
  CHECK(l == lines.size());
  const std::string stem = phases.substr(0, phases.size() - 4);
  for(const std::string& f : {phases, lines_path, stem + ".mtl", stem + "_texture.png"})
    std::remove(f.c_str());
}
