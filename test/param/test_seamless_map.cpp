// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/param/seamless_map.h>

#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/shapes/generate_shape.h>

#include "param_test_support.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <iostream>

namespace {

ReSy::Seamless_map solve_quotient(const param_test::Quotient_surface& q, double scale,
                                  const ReSy::Param_options& base = ReSy::Param_options())
{
  const auto surface = param_test::surface_of(q);
  ReSy::Face_matchings m;
  ReSy::Error_detail detail;
  REQUIRE(ReSy::compute_face_matchings(*surface, q.geometry, 4, q.face_values, m, &detail) == ReSy::Error_code::OK);
  ReSy::Param_options options = base;
  options.scale = scale;
  ReSy::Seamless_map map;
  const ReSy::Error_code code = ReSy::compute_seamless_map(*surface, q.geometry, m, options, map, &detail);
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  return map;
}

void print(const std::string& name, const ReSy::Param_report& r)
{
  std::cerr << name << ": cones " << r.cones << " cut " << r.cut_edges << " seam " << r.seam_edges << " refl "
            << r.reflection_transitions << " branches " << r.branches << " ints " << r.integer_variables << " rows "
            << r.constraint_rows << " steps " << r.rounding_steps << " retries " << r.rounding_retries << " fail "
            << r.rounding_failures << " resid " << r.constraint_residual << " seam_err " << r.seamless_error << " flips "
            << r.flipped_triangles << " degen " << r.degenerate_triangles << " area " << r.uv_area_exact << " points "
            << r.grid_points << " conf " << r.max_conformal_distortion << " area ratio " << r.min_area_ratio << ".."
            << r.max_area_ratio << " E " << r.energy << " relaxed " << r.relaxed_energy << " frac " << r.max_translation_fraction
            << " s " << r.seconds << "\n";
}

} // namespace

TEST_CASE("compute_seamless_map: hemicube RP2, the exact case of phase2.md 1.4", "[unit][param][nonorientable]")
{
  for(std::uint32_t seed : {0u, 1u, 2u})
    for(double per_side : {3.4, 2.6}) {
      const param_test::Quotient_surface q = param_test::hemicube_rp2(4, 0.35, 0.45, seed);
      const ReSy::Seamless_map map = solve_quotient(q, per_side / 4);
      print("hemicube " + std::to_string(seed) + " " + std::to_string(per_side), map.report);
      CHECK(map.is_seamless());
    }
}

TEST_CASE("compute_seamless_map: flat Klein bottle, the exact case of phase2.md 1.4", "[unit][param][nonorientable]")
{
  for(std::uint32_t seed : {10u, 11u, 12u}) {
    const param_test::Quotient_surface q = param_test::flat_klein(8, 6, 5.3, 3.7, 0.5, 0.45, seed);
    const ReSy::Seamless_map map = solve_quotient(q, 1.);
    print("klein " + std::to_string(seed), map.report);
    CHECK(map.is_seamless());
  }
}
