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

// the invariants of a valid integer-grid map of a closed surface (math-phase2.md §1.7, §2.1, §2.2)
void check_valid_map(const ReSy::Seamless_map& map, long euler)
{
  const ReSy::Param_report& r = map.report;
  CHECK(map.is_seamless());
  CHECK(r.constraint_residual == 0);
  CHECK(r.seamless_error == 0.);
  CHECK(r.rounding_failures == 0);
  CHECK(r.reflection_transitions == r.seam_edges);
  CHECK(r.flipped_triangles == 0);
  CHECK(r.degenerate_triangles == 0);
  CHECK(r.winding_vertices == 0);
  REQUIRE(r.grid_cells >= 0);
  // closed pure quad mesh: V - F = chi; closed pure triangle mesh: V - F/2 = chi
  if(map.n == 4)
    CHECK(static_cast<long>(r.grid_points) - r.grid_cells == euler);
  else
    CHECK(2 * static_cast<long>(r.grid_points) - r.grid_cells == 2 * euler);
}

} // namespace

TEST_CASE("compute_seamless_map: hemicube RP2 maps as a box modulo the antipodal map (phase2.md 1.4)", "[unit][param][nonorientable]")
{
  for(double per_side : {2.6, 3.4, 4.3}) {
    long quads = -1;
    for(std::uint32_t seed : {0u, 1u, 2u})
      for(double reversed : {0., 0.45}) {
        INFO("target " << per_side << " per side, seed " << seed << ", reversed " << reversed);
        const param_test::Quotient_surface q = param_test::hemicube_rp2(4, 0.35, reversed, seed);
        const ReSy::Seamless_map map = solve_quotient(q, per_side / 4);
        print("hemicube " + std::to_string(per_side), map.report);
        check_valid_map(map, 1);
        CHECK(map.report.cones == 4);
        CHECK(map.report.reflection_transitions > 0);
        // an integer-grid map of the hemicube is an a x b x c box modulo the antipodal map: ab + bc + ca quads
        bool box = false;
        for(long a = 1; a < 8; ++a)
          for(long b = a; b < 8; ++b)
            for(long c = b; c < 8; ++c)
              box = box || a * b + b * c + c * a == map.report.grid_cells;
        CHECK(box);
        // the reversed triangles and the jitter change no count
        if(quads < 0)
          quads = map.report.grid_cells;
        CHECK(map.report.grid_cells == quads);
      }
    // the energy-optimal box has every side at the nearest integer to the target (a cube here)
    const long side = std::lround(per_side);
    CHECK(quads == 3 * side * side);
  }
}

TEST_CASE("compute_seamless_map: flat Klein bottle 5.3 x 3.7 gives the 5 x 4 grid (phase2.md 1.4)", "[unit][param][nonorientable]")
{
  for(std::uint32_t seed : {10u, 11u, 12u}) {
    const param_test::Quotient_surface q = param_test::flat_klein(8, 6, 5.3, 3.7, 0.5, 0.45, seed);
    const ReSy::Seamless_map map = solve_quotient(q, 1.);
    print("klein " + std::to_string(seed), map.report);
    check_valid_map(map, 0);
    CHECK(map.report.grid_cells == 20);
    CHECK(map.report.grid_points == 20);
    CHECK(map.report.cones == 0);
    CHECK(map.report.reflection_transitions > 0);
    // the integer periods force u scaled by 5/5.3 and v by 4/3.7 everywhere: uniform area, ratio 1.146
    CHECK(map.report.max_conformal_distortion == Approx((4. / 3.7) / (5. / 5.3)).epsilon(1e-5));
    CHECK(map.report.min_area_ratio == Approx(1.).epsilon(1e-4));
    CHECK(map.report.max_area_ratio == Approx(1.).epsilon(1e-4));
  }
}
