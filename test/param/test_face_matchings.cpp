// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/param/face_matchings.h>

#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/shapes/generate_shape.h>

#include "param_test_support.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>

namespace {

using param_test::pi;

std::shared_ptr<const ReSy::Field_surface> field_surface_of(const ReSy::Triangle_soup& soup)
{
  std::shared_ptr<const ReSy::Field_surface> surface;
  ReSy::Error_detail detail;
  const ReSy::Error_code code = ReSy::make_field_surface(soup, surface, &detail);
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  return surface;
}

ReSy::Reflection_field smoothest(const std::shared_ptr<const ReSy::Field_surface>& surface, int n)
{
  ReSy::Field_options options;
  options.n = n;
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  REQUIRE(ReSy::compute_smoothest_field(surface, options, field, report) == ReSy::Error_code::OK);
  return field;
}

// the field with the 3D directions `direction(p)` (angle in the xy plane) at every vertex
template <typename Direction>
ReSy::Reflection_field planar_field(const std::shared_ptr<const ReSy::Field_surface>& surface, int n,
                                    Direction direction)
{
  std::vector<std::complex<double>> values(surface->number_of_vertices());
  for(std::uint32_t v = 0; v < values.size(); ++v) {
    const auto& p = surface->soup().points[v];
    double angle = 0.;
    if(direction(p, angle)) {
      const ReSy::Vector_3d d{std::cos(angle), std::sin(angle), 0.};
      values[v] = ReSy::power_of_angle(surface->vertex_angle_of_direction(v, d), n);
    }
  }
  return ReSy::Reflection_field(surface, n, std::move(values));
}

// the matchings composed once around every interior vertex (oriented fan of its first lift, starting
// anywhere) must be the rotation by the vertex's numerator modulo N
// vertices with a triangle of (nearly) zero area in their star (the pinch points of the Roman
// surface have edges of length 1e-17): their frames, hence their indices, are not defined
std::vector<bool> degenerate_stars(const ReSy::Surface& surface)
{
  std::vector<bool> out(surface.number_of_vertices(), false);
  for(const auto& t : surface.triangles()) {
    const auto& a = surface.points()[t[0]];
    const auto& b = surface.points()[t[1]];
    const auto& c = surface.points()[t[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const double scale = u[0] * u[0] + u[1] * u[1] + u[2] * u[2] + w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
    if(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) <= 1e-12 * scale)
      for(std::uint32_t v : t)
        out[v] = true;
  }
  return out;
}

void check_monodromy(const ReSy::Surface& surface, const ReSy::Face_matchings& m)
{
  std::vector<ReSy::Surface::Oriented_corner> fan;
  const std::vector<bool> degenerate = degenerate_stars(surface);
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v) {
    if(surface.number_of_fans(v) != 1 || degenerate[v])
      continue;
    bool closed = false;
    surface.oriented_fan(*surface.lifts_begin(v), fan, closed);
    if(!closed)
      continue;
    ReSy::Dihedral_element total;
    for(std::size_t i = 0; i < fan.size(); ++i) {
      const std::uint32_t f = fan[i].corner / 3, g = fan[(i + 1) % fan.size()].corner / 3;
      // the edge at v shared by f and g
      std::uint32_t e = ReSy::Face_matchings::invalid;
      for(int k = 0; k < 3; ++k) {
        const std::uint32_t side = 3 * f + k;
        const auto& t = surface.triangles()[f];
        if((t[k] == v || t[(k + 1) % 3] == v) && surface.across(side).side / 3 == g)
          e = surface.connectivity().edge_of_side(side);
      }
      REQUIRE(e != ReSy::Face_matchings::invalid);
      total = ReSy::compose(m.matching_from(e, f), total, m.n);
    }
    // in the stored labels of the first face: the fan sees it reversed, the rotation is inverted
    INFO("vertex " << v << " numerator " << m.vertex_numerator[v]);
    const int k = fan[0].reversed ? -m.vertex_numerator[v] : m.vertex_numerator[v];
    CHECK(total.l == 0);
    CHECK(total.m == ((k % m.n) + m.n) % m.n);
  }
}

void check_matchings(const ReSy::Surface& surface, const ReSy::Face_matchings& m, long euler)
{
  CHECK(m.numerator_sum + m.boundary_turning_sum == m.n * euler);
  CHECK(m.euler_characteristic == euler);
  long sum = 0;
  std::size_t cones = 0;
  for(int k : m.vertex_numerator) {
    sum += k;
    cones += k != 0 ? 1 : 0;
  }
  CHECK(sum == m.numerator_sum);
  CHECK(cones == m.cones.size());
  const std::vector<bool> degenerate = degenerate_stars(surface);
  CHECK(m.inexact_vertices <= static_cast<std::size_t>(std::count(degenerate.begin(), degenerate.end(), true)));
  std::size_t seams = 0;
  for(std::uint32_t e = 0; e < surface.number_of_edges(); ++e) {
    if(surface.connectivity().edge_degree(e) != 2) {
      CHECK(m.edge_from[e] == ReSy::Face_matchings::invalid);
      continue;
    }
    const bool seam = surface.connectivity().is_seam_as_stored(e);
    seams += seam ? 1 : 0;
    CHECK(m.matching[e].l == (seam ? 1 : 0));
    CHECK(m.edge_from[e] < m.edge_to[e]);
    CHECK(std::abs(m.mismatch[e]) <= pi);
  }
  CHECK(m.reflection_edges == seams);
  check_monodromy(surface, m);
}

} // namespace

TEST_CASE("Dihedral_element: the group law is that of the matrices R^m D^l and z -> w^m conj^l(z)", "[unit][param]")
{
  for(int n : {4, 6}) {
    auto as_complex = [n](const ReSy::Dihedral_element& g, std::complex<double> z) {
      return std::polar(1., 2 * pi * g.m / n) * (g.l ? std::conj(z) : z);
    };
    for(int a = 0; a < 2 * n; ++a)
      for(int b = 0; b < 2 * n; ++b) {
        const ReSy::Dihedral_element x{a % n, a / n}, y{b % n, b / n};
        const ReSy::Dihedral_element xy = ReSy::compose(x, y, n);
        for(int j = 0; j < n; ++j) {
          CHECK(ReSy::apply(xy, j, n) == ReSy::apply(x, ReSy::apply(y, j, n), n));
          // label j is the unit vector e^{2πij/N}; the pair acts on it as the plane map
          const std::complex<double> image = as_complex(x, std::polar(1., 2 * pi * j / n));
          CHECK(std::abs(image - std::polar(1., 2 * pi * ReSy::apply(x, j, n) / n)) < 1e-12);
          const std::complex<double> z(0.3, -0.7);
          CHECK(std::abs(as_complex(xy, z) - as_complex(x, as_complex(y, z))) < 1e-12);
        }
        CHECK(ReSy::compose(x, ReSy::inverse(x, n), n) == ReSy::Dihedral_element());
      }
  }
  // N = 4 as integer matrices: R = [[0,-1],[1,0]], D = diag(1,-1), (R^a D)(R^b) = R^{a-b} D
  CHECK(ReSy::compose({1, 1}, {1, 0}, 4) == ReSy::Dihedral_element{0, 1});
  CHECK(ReSy::compose({1, 0}, {1, 1}, 4) == ReSy::Dihedral_element{2, 1});
}

TEST_CASE("compute_face_matchings: a planar field turning like arg(z)/N has one vertex of index +-1/N", "[unit][param]")
{
  // an 8 x 8 grid over [0,1]^2 has a vertex at the centre (0.5, 0.5)
  const auto surface = field_surface_of(ReSy_test::grid_surface("disk", 8, 8));
  std::uint32_t centre = 0;
  for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v)
    if(std::abs(surface->soup().points[v][0] - 0.5) < 1e-12 && std::abs(surface->soup().points[v][1] - 0.5) < 1e-12)
      centre = v;
  for(int n : {1, 4, 6})
    for(int sign : {1, -1}) {
      const auto field = planar_field(surface, n, [&](const ReSy::Point_3d& p, double& angle) {
        if(std::hypot(p[0] - 0.5, p[1] - 0.5) < 1e-12)
          return false;
        angle = sign * std::atan2(p[1] - 0.5, p[0] - 0.5) / n;
        return true;
      });
      ReSy::Face_matchings m;
      REQUIRE(ReSy::compute_face_matchings(*surface, field, m) == ReSy::Error_code::OK);
      INFO("N = " << n << ", sign " << sign);
      REQUIRE(m.cones.size() == 1);
      CHECK(m.cones[0] == centre);
      CHECK(m.vertex_numerator[centre] == sign);
      REQUIRE(m.boundary_turning.size() == 1);
      CHECK(m.boundary_turning[0] == n - sign);
      check_matchings(surface->surface(), m, 1);
    }
}

TEST_CASE("compute_face_matchings: Poincare-Hopf and reflections exactly on the seam on every phase-1 shape",
          "[unit][param][nonorientable]")
{
  for(const char* name :
      {"disk", "sphere", "torus", "genus", "cylinder", "mobius", "klein-figure8", "klein-bottle", "cross-cap", "roman",
       "boy", "boy-bryant-kusner", "cross-handle", "torus-knot", "mobius-knot"})
  {
    const auto surface = field_surface_of(ReSy_test::randomly_reversed(param_test::shape(name, 10), 0.4, 7));
    for(int n : {1, 2, 3, 4, 6}) {
      INFO(name << ", N = " << n);
      const auto field = smoothest(surface, n);
      ReSy::Face_matchings m;
      ReSy::Error_detail detail;
      const ReSy::Error_code code = ReSy::compute_face_matchings(*surface, field, m, &detail);
      INFO(detail.message);
      REQUIRE(code == ReSy::Error_code::OK);
      check_matchings(surface->surface(), m, surface->euler_characteristic());
      CHECK(m.boundary_turning.size() == surface->number_of_boundary_loops());
    }
  }
}

TEST_CASE("compute_face_matchings: reversing and renumbering the stored triangles changes only the labels",
          "[unit][param][nonorientable]")
{
  for(const char* name : {"klein-figure8", "boy", "torus", "mobius"})
    for(std::uint32_t seed : {1u, 2u, 3u}) {
      INFO(name << ", seed " << seed);
      const ReSy::Triangle_soup soup = param_test::shape(name, 12);
      const auto surface = field_surface_of(soup);
      const auto field = smoothest(surface, 4);
      ReSy::Face_matchings m;
      REQUIRE(ReSy::compute_face_matchings(*surface, field, m) == ReSy::Error_code::OK);

      const param_test::Scrambled s = param_test::scrambled(soup, 0.45, seed);
      const auto other = field_surface_of(s.soup);
      const auto other_field = param_test::transferred(field, other, s);
      ReSy::Face_matchings mo;
      REQUIRE(ReSy::compute_face_matchings(*other, other_field, mo) == ReSy::Error_code::OK);

      // vertex indices and cones are the same
      for(std::uint32_t v = 0; v < soup.points.size(); ++v)
        CHECK(mo.vertex_numerator[s.vertex_map[v]] == m.vertex_numerator[v]);
      CHECK(mo.cones.size() == m.cones.size());
      CHECK(mo.boundary_turning_sum == m.boundary_turning_sum);
      // every matching is the old one in the new labels: sigma' = g_to o sigma o g_from^-1
      const ReSy::Corner_geometry ga = ReSy::corner_geometry(surface->surface());
      const ReSy::Corner_geometry gb = ReSy::corner_geometry(other->surface());
      std::vector<ReSy::Dihedral_element> relabel(soup.triangles.size());
      for(std::uint32_t f = 0; f < soup.triangles.size(); ++f)
        relabel[f] = param_test::relabelling(ga, m, f, gb, mo, s.face_map[f]);
      for(std::uint32_t e = 0; e < surface->number_of_edges(); ++e) {
        if(m.edge_from[e] == ReSy::Face_matchings::invalid)
          continue;
        const std::uint32_t f = m.edge_from[e], g = m.edge_to[e];
        const auto [a, b] = surface->edge_vertices(e);
        // the same edge in the new numbering
        std::uint32_t eo = ReSy::Face_matchings::invalid;
        const std::uint32_t fo = s.face_map[f];
        for(int k = 0; k < 3; ++k) {
          const std::uint32_t side = 3 * fo + k;
          const auto ends = other->edge_vertices(other->edge_of_side(side));
          const auto want = std::minmax(s.vertex_map[a], s.vertex_map[b]);
          if(ends[0] == want.first && ends[1] == want.second)
            eo = other->edge_of_side(side);
        }
        REQUIRE(eo != ReSy::Face_matchings::invalid);
        const ReSy::Dihedral_element expected =
            ReSy::compose(relabel[g], ReSy::compose(m.matching[e], ReSy::inverse(relabel[f], 4), 4), 4);
        CHECK(mo.matching_from(eo, fo) == expected);
      }
    }
}

TEST_CASE(
    "compute_face_matchings: the cube-axis cross field of the hemicube RP2 has its 4 cones of +1/4 at the cube corners",
    "[unit][param][nonorientable]")
{
  for(std::uint32_t seed : {0u, 1u, 2u}) {
    const param_test::Quotient_surface q = param_test::hemicube_rp2(4, 0.35, 0.45, seed);
    const auto surface = param_test::surface_of(q);
    ReSy::Face_matchings m;
    ReSy::Error_detail detail;
    REQUIRE(ReSy::compute_face_matchings(*surface, q.geometry, 4, q.face_values, m, &detail) == ReSy::Error_code::OK);
    CHECK(m.euler_characteristic == 1);
    CHECK(m.cones == q.cones);
    for(std::uint32_t v : q.cones)
      CHECK(m.vertex_numerator[v] == 1);
    check_matchings(*surface, m, 1);
    // the cube-axis field is parallel inside every cube face: no mismatch at all
    for(double delta : m.mismatch)
      CHECK(std::abs(delta) < 1e-9);
  }
  const param_test::Quotient_surface klein = param_test::flat_klein(8, 6, 5.3, 3.7, 0.5, 0.45, 10);
  const auto surface = param_test::surface_of(klein);
  ReSy::Face_matchings m;
  REQUIRE(ReSy::compute_face_matchings(*surface, klein.geometry, 4, klein.face_values, m) == ReSy::Error_code::OK);
  CHECK(m.cones.empty());
  check_matchings(*surface, m, 0);
}

TEST_CASE("compute_face_matchings: failures are reported", "[unit][param]")
{
  const auto surface = field_surface_of(ReSy_test::grid_surface("torus", 4, 4));
  const auto other = field_surface_of(ReSy_test::grid_surface("torus", 4, 4));
  ReSy::Face_matchings m;
  ReSy::Error_detail detail;
  CHECK(ReSy::compute_face_matchings(*surface, ReSy::Reflection_field(), m, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(ReSy::compute_face_matchings(*surface, ReSy::Reflection_field(other, 4), m, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  const ReSy::Corner_geometry geometry = ReSy::corner_geometry(surface->surface());
  std::vector<std::complex<double>> values(surface->number_of_faces(), 1.);
  CHECK(ReSy::compute_face_matchings(surface->surface(), geometry, 0, values, m, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  values.pop_back();
  CHECK(ReSy::compute_face_matchings(surface->surface(), geometry, 4, values, m, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  values.push_back(std::complex<double>(std::nan(""), 0.));
  CHECK(ReSy::compute_face_matchings(surface->surface(), geometry, 4, values, m, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  // a non-manifold soup: three triangles on one edge
  ReSy::Triangle_soup fin;
  fin.points = {{0., 0., 0.}, {1., 0., 0.}, {0., 1., 0.}, {0., -1., 0.}, {0., 0., 1.}};
  fin.triangles = {{0, 1, 2}, {0, 1, 3}, {0, 1, 4}};
  std::shared_ptr<const ReSy::Surface> bad;
  REQUIRE(ReSy::make_surface(fin, bad) == ReSy::Error_code::OK);
  CHECK(ReSy::compute_face_matchings(*bad, ReSy::corner_geometry(*bad), 4, std::vector<std::complex<double>>(3, 1.), m,
                                     &detail) == ReSy::Error_code::ERROR_NON_MANIFOLD_EDGE);
  // corners whose edge lengths disagree are no surface
  ReSy::Corner_geometry stretched = geometry;
  stretched.corners[0][1][0] += 0.25;
  CHECK(ReSy::compute_face_matchings(surface->surface(), stretched, 4,
                                     std::vector<std::complex<double>>(surface->number_of_faces(), 1.), m,
                                     &detail) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
}
