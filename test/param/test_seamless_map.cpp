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
            << r.rounding_failures << " resid " << r.constraint_residual << " seam_err " << r.seamless_error
            << " flips " << r.flipped_triangles << " degen " << r.degenerate_triangles << " area " << r.uv_area_exact
            << " points " << r.grid_points << " conf " << r.max_conformal_distortion << " area ratio "
            << r.min_area_ratio << ".." << r.max_area_ratio << " E " << r.energy << " relaxed " << r.relaxed_energy
            << " frac " << r.max_translation_fraction << " s " << r.seconds << "\n";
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

TEST_CASE("compute_seamless_map: hemicube RP2 maps as a box modulo the antipodal map (phase2.md 1.4)",
          "[unit][param][nonorientable]")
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

TEST_CASE("compute_seamless_map: flat Klein bottle 5.3 x 3.7 gives the 5 x 4 grid (phase2.md 1.4)",
          "[unit][param][nonorientable]")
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

TEST_CASE("compute_seamless_map: on the hemicube translations-first rounding ends infeasible - cones first does not",
          "[unit][param][nonorientable]")
{
  for(std::uint32_t seed : {0u, 1u, 2u}) {
    const param_test::Quotient_surface q = param_test::hemicube_rp2(4, 0.35, 0.45, seed);
    ReSy::Param_options naive;
    naive.cones_first = false;
    naive.retry = false;
    naive.lattice_fallback = false;
    const ReSy::Seamless_map bad = solve_quotient(q, 3.4 / 4, naive);
    // a +-1/4 cone needs tau in (I - R) Z^2 = {a + b even}: translations rounded alone miss it
    CHECK(bad.report.constraint_residual > 0);
    CHECK(!bad.is_seamless());
    const ReSy::Seamless_map good = solve_quotient(q, 3.4 / 4);
    CHECK(good.is_seamless());
    CHECK(good.report.rounding_retries == 0);
    CHECK(!good.report.lattice_rounding);
  }
}

namespace {

struct Solved
{
  std::shared_ptr<const ReSy::Field_surface> surface;
  ReSy::Reflection_field field;
  ReSy::Face_matchings matchings;
  ReSy::Seamless_map map;
};

Solved solve_field(const std::shared_ptr<const ReSy::Field_surface>& surface, const ReSy::Reflection_field& field,
                   const ReSy::Param_options& options = ReSy::Param_options())
{
  Solved out;
  out.surface = surface;
  out.field = field;
  ReSy::Error_detail detail;
  REQUIRE(ReSy::compute_face_matchings(*surface, field, out.matchings, &detail) == ReSy::Error_code::OK);
  const ReSy::Error_code code = ReSy::compute_seamless_map(
      surface->surface(), ReSy::corner_geometry(surface->surface()), out.matchings, options, out.map, &detail);
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  return out;
}

Solved solve_shape(const ReSy::Triangle_soup& soup, int n, const ReSy::Param_options& options = ReSy::Param_options())
{
  std::shared_ptr<const ReSy::Field_surface> surface;
  REQUIRE(ReSy::make_field_surface(soup, surface) == ReSy::Error_code::OK);
  ReSy::Field_options field_options;
  field_options.n = n;
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  REQUIRE(ReSy::compute_smoothest_field(surface, field_options, field, report) == ReSy::Error_code::OK);
  return solve_field(surface, field, options);
}

} // namespace

TEST_CASE("compute_seamless_map: phase-1 shapes give exactly seamless maps - flip-free ones are valid grids",
          "[unit][param][nonorientable]")
{
  struct Shape_case
  {
    const char* name;
    int n;
    bool flip_free; // at this resolution and the default cell size (measured; the others are reported)
  };
  for(const Shape_case& c :
      {Shape_case{"klein-figure8", 4, true}, Shape_case{"torus", 4, true}, Shape_case{"genus", 4, true},
       Shape_case{"klein-bottle", 4, false}, Shape_case{"boy", 4, false}, Shape_case{"cross-cap", 4, false},
       Shape_case{"klein-figure8", 6, false}, Shape_case{"torus", 6, false}})
  {
    INFO(c.name << ", N = " << c.n);
    const Solved s = solve_shape(ReSy_test::randomly_reversed(param_test::shape(c.name, 20), 0.45, 5), c.n);
    const ReSy::Param_report& r = s.map.report;
    print(std::string(c.name) + " N=" + std::to_string(c.n), r);
    CHECK(s.map.is_seamless());
    CHECK(r.reflection_transitions == r.seam_edges);
    CHECK(s.matchings.numerator_sum == c.n * s.surface->euler_characteristic());
    if(c.flip_free)
      check_valid_map(s.map, s.surface->euler_characteristic());
    else if(r.flipped_triangles > 0)
      WARN(c.name << " N = " << c.n << ": " << r.flipped_triangles << " flipped triangles, " << r.winding_vertices
                  << " winding vertices");
  }
}

TEST_CASE("compute_seamless_map: reversing stored triangles changes no count", "[unit][param][nonorientable]")
{
  const ReSy::Triangle_soup soup = param_test::shape("klein-figure8", 20);
  const Solved a = solve_shape(soup, 4);
  for(std::uint32_t seed : {1u, 2u, 3u}) {
    const param_test::Scrambled s = param_test::reversed_only(soup, 0.45, seed);
    std::shared_ptr<const ReSy::Field_surface> surface;
    REQUIRE(ReSy::make_field_surface(s.soup, surface) == ReSy::Error_code::OK);
    const Solved b = solve_field(surface, param_test::transferred(a.field, surface, s));
    CHECK(b.map.is_seamless());
    CHECK(b.map.report.cones == a.map.report.cones);
    CHECK(b.map.report.cut_edges == a.map.report.cut_edges);
    CHECK(b.map.report.reflection_transitions == a.map.report.reflection_transitions);
    CHECK(b.map.report.grid_cells == a.map.report.grid_cells);
    CHECK(b.map.report.grid_points == a.map.report.grid_points);
    CHECK(b.map.report.flipped_triangles == a.map.report.flipped_triangles);
    CHECK(b.map.report.uv_area_exact == a.map.report.uv_area_exact);
    CHECK(b.map.report.energy == Approx(a.map.report.energy).epsilon(1e-6));
  }
}

TEST_CASE("compute_seamless_map: refusals", "[unit][param]")
{
  const Solved torus = solve_shape(param_test::shape("torus", 8), 4);
  ReSy::Seamless_map map;
  ReSy::Error_detail detail;
  const ReSy::Surface& surface = torus.surface->surface();
  const ReSy::Corner_geometry geometry = ReSy::corner_geometry(surface);
  ReSy::Param_options options;
  options.scale = -1.;
  CHECK(ReSy::compute_seamless_map(surface, geometry, torus.matchings, options, map, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  options = ReSy::Param_options();
  options.batch_threshold = 0.7;
  CHECK(ReSy::compute_seamless_map(surface, geometry, torus.matchings, options, map, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  ReSy::Face_matchings three = torus.matchings;
  three.n = 3;
  CHECK(ReSy::compute_seamless_map(surface, geometry, three, ReSy::Param_options(), map, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("N = 4") != std::string::npos);
  // a Moebius band: refused with a message, not cut open silently
  std::shared_ptr<const ReSy::Field_surface> band;
  REQUIRE(ReSy::make_field_surface(param_test::shape("mobius", 8), band) == ReSy::Error_code::OK);
  ReSy::Field_options field_options;
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  REQUIRE(ReSy::compute_smoothest_field(band, field_options, field, report) == ReSy::Error_code::OK);
  CHECK(ReSy::compute_seamless_map(*band, field, ReSy::Param_options(), map, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("boundary") != std::string::npos);
  CHECK(map.corner_uv.empty());
}

namespace {

struct Cover_case
{
  ReSy::Triangle_soup soup;
  ReSy::Corner_geometry geometry;
  std::vector<std::complex<double>> face_values;
};

// the orientation double cover as a consistently ordered soup: face 2f is f as stored, face 2f+1 is
// f reversed (corners 0, 2, 1); the face field is the lift (the same 3D directions)
Cover_case cover_of(const ReSy::Surface& base, const ReSy::Corner_geometry& geometry, const ReSy::Face_matchings& m)
{
  Cover_case c;
  const auto& cover = base.cover_connectivity();
  c.soup.points.resize(cover.number_of_vertices());
  for(std::uint32_t v = 0; v < cover.number_of_vertices(); ++v)
    c.soup.points[v] = base.points()[cover.base_vertex(v)];
  const int order[2][3] = {{0, 1, 2}, {0, 2, 1}};
  for(std::uint32_t f = 0; f < base.number_of_faces(); ++f)
    for(int s = 0; s < 2; ++s) {
      ReSy::Triangle_indices t{};
      std::array<ReSy::Point_3d, 3> corners{};
      for(int k = 0; k < 3; ++k) {
        t[k] = base.corner_lift(3 * f + order[s][k], s == 1);
        corners[k] = geometry.corners[f][order[s][k]];
      }
      c.soup.triangles.push_back(t);
      c.geometry.corners.push_back(corners);
    }
  for(std::uint32_t cf = 0; cf < c.soup.triangles.size(); ++cf) {
    const auto d = ReSy::face_frame_direction(geometry, cf / 2, m.face_angle[cf / 2]);
    const auto e1 = ReSy::face_frame_direction(c.geometry, cf, 0.),
               e2 = ReSy::face_frame_direction(c.geometry, cf, param_test::pi / 2);
    const double angle =
        std::atan2(d[0] * e2[0] + d[1] * e2[1] + d[2] * e2[2], d[0] * e1[0] + d[1] * e1[1] + d[2] * e1[2]);
    c.face_values.push_back(std::polar(1., m.n * angle));
  }
  return c;
}

// the base map lifted to the cover (copy of the section as is, the other copy reflected by D) must be
// an ordinary seamless map: across every cover edge a rotation and an integer translation, exactly
void check_lifted_map(const ReSy::Surface& cover, const ReSy::Seamless_map& map)
{
  const int order[2][3] = {{0, 1, 2}, {0, 2, 1}};
  const auto D = ReSy::transition_matrix({0, 1}, map.n);
  auto lifted = [&](std::uint32_t cover_corner) {
    const std::uint32_t cf = cover_corner / 3, f = cf / 2, s = cf % 2;
    std::array<std::int64_t, 2> x = map.corner_numerator[3 * f + order[s][cover_corner % 3]];
    if((s == 1) != map.cut.section.is_reversed(f))
      x = {D[0] * x[0] + D[1] * x[1], D[2] * x[0] + D[3] * x[1]};
    return x;
  };
  const std::int64_t unit = std::int64_t(1) << ReSy::Seamless_map::quantization_bits;
  const auto& connectivity = cover.connectivity();
  std::size_t checked = 0;
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
    REQUIRE(connectivity.edge_degree(e) == 2);
    CHECK(!connectivity.is_seam_as_stored(e));
    const std::uint32_t a = connectivity.sides_begin(e)[0], b = connectivity.sides_begin(e)[1];
    const std::uint32_t v1 = connectivity.side_tail(a), v2 = connectivity.side_head(a);
    auto corner_of = [&](std::uint32_t side, std::uint32_t v) {
      const auto& t = cover.triangles()[side / 3];
      return 3 * (side / 3) + static_cast<std::uint32_t>(t[0] == v ? 0 : (t[1] == v ? 1 : 2));
    };
    const auto pa1 = lifted(corner_of(a, v1)), pa2 = lifted(corner_of(a, v2));
    const auto pb1 = lifted(corner_of(b, v1)), pb2 = lifted(corner_of(b, v2));
    bool found = false;
    for(int m = 0; m < map.n && !found; ++m) {
      const auto R = ReSy::transition_matrix({m, 0}, map.n);
      auto rot = [&](const std::array<std::int64_t, 2>& x) {
        return std::array<std::int64_t, 2>{R[0] * x[0] + R[1] * x[1], R[2] * x[0] + R[3] * x[1]};
      };
      const auto r1 = rot(pa1), r2 = rot(pa2);
      const std::int64_t t0 = pb1[0] - r1[0], t1 = pb1[1] - r1[1];
      found = t0 % unit == 0 && t1 % unit == 0 && pb2[0] - r2[0] == t0 && pb2[1] - r2[1] == t1;
    }
    CHECK(found);
    ++checked;
  }
  CHECK(checked == connectivity.number_of_edges());
}

} // namespace

TEST_CASE("compute_seamless_map: the double cover is an ordinary rotation-only seamless map (oracle)",
          "[unit][param][nonorientable]")
{
  struct Base
  {
    std::string name;
    std::shared_ptr<const ReSy::Surface> surface;
    ReSy::Corner_geometry geometry;
    ReSy::Face_matchings matchings;
    double scale;
  };
  std::vector<Base> bases;
  {
    const param_test::Quotient_surface q = param_test::hemicube_rp2(4, 0.35, 0.45, 1);
    Base b{"hemicube", param_test::surface_of(q), q.geometry, {}, 3.4 / 4};
    REQUIRE(ReSy::compute_face_matchings(*b.surface, q.geometry, 4, q.face_values, b.matchings) ==
            ReSy::Error_code::OK);
    bases.push_back(b);
  }
  for(const char* name : {"klein-figure8", "boy"}) {
    const Solved s = solve_shape(ReSy_test::randomly_reversed(param_test::shape(name, 14), 0.45, 2), 4);
    bases.push_back(
        {name, s.surface->surface_pointer(), ReSy::corner_geometry(s.surface->surface()), s.matchings, s.map.scale});
  }
  for(const Base& base : bases) {
    INFO(base.name);
    ReSy::Param_options options;
    options.scale = base.scale;
    ReSy::Seamless_map map;
    REQUIRE(ReSy::compute_seamless_map(*base.surface, base.geometry, base.matchings, options, map) ==
            ReSy::Error_code::OK);
    REQUIRE(map.is_seamless());
    const Cover_case c = cover_of(*base.surface, base.geometry, base.matchings);
    std::shared_ptr<const ReSy::Surface> cover;
    REQUIRE(ReSy::make_surface(c.soup, cover, ReSy::Surface_requirements::manifold()) == ReSy::Error_code::OK);
    check_lifted_map(*cover, map);
    // the cover's own field: rotations only, every cone twice, index sum 2 N chi
    ReSy::Face_matchings cm;
    REQUIRE(ReSy::compute_face_matchings(*cover, c.geometry, 4, c.face_values, cm) == ReSy::Error_code::OK);
    CHECK(cm.reflection_edges == 0);
    CHECK(cm.cones.size() == 2 * base.matchings.cones.size());
    CHECK(cm.numerator_sum == 2 * base.matchings.numerator_sum);
    // an independent solve on the cover (its own cut graph, no reflections): seamless, and its relaxed
    // minimum is twice the base's (the deck-invariant maps are exactly the lifts)
    ReSy::Seamless_map cover_map;
    REQUIRE(ReSy::compute_seamless_map(*cover, c.geometry, cm, options, cover_map) == ReSy::Error_code::OK);
    CHECK(cover_map.is_seamless());
    CHECK(cover_map.report.reflection_transitions == 0);
    CHECK(cover_map.report.relaxed_energy == Approx(2 * map.report.relaxed_energy).epsilon(1e-5).margin(1e-9));
    print(base.name + " base ", map.report);
    print(base.name + " cover", cover_map.report);
  }
}
