// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/remesh/extract_grid_mesh.h>

#include <ReSy/surface/Topology_report.h>

#include "param_test_support.h"
#include "remesh_test_support.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <iostream>

namespace {

void print(const std::string& name, const ReSy::Grid_mesh_report& r)
{
  std::cerr << name << ": pieces " << r.pieces << " glued " << r.glued_sides << " V " << r.vertices << " E " << r.edges
            << " F " << r.faces << " expected " << r.expected_faces_exact << " seams " << r.seam_edges << " chi "
            << r.output.topology.euler_characteristic << " " << r.output.topology.classification << " valences";
  for(std::size_t k = 0; k < r.output.interior_valence.size(); ++k)
    if(r.output.interior_valence[k] > 0)
      std::cerr << " " << k << ":" << r.output.interior_valence[k];
  std::cerr << " cones " << r.cones.size() << " s " << r.seconds << "\n";
}

bool is_box(long quads)
{
  for(long a = 1; a < 8; ++a)
    for(long b = a; b < 8; ++b)
      for(long c = b; c < 8; ++c)
        if(a * b + b * c + c * a == quads)
          return true;
  return false;
}

} // namespace

TEST_CASE("extract_grid_mesh: flat Klein bottle 5.3 x 3.7 at h = 1 gives 20 quads on 20 vertices, none irregular",
          "[unit][remesh][nonorientable]")
{
  for(std::uint32_t seed : {10u, 11u, 12u}) {
    INFO("seed " << seed);
    remesh_test::Counts first;
    for(double reversed : {0., 0.45}) {
      const remesh_test::Mapped m =
          remesh_test::map_quotient(param_test::flat_klein(8, 6, 5.3, 3.7, 0.5, reversed, seed), 1.);
      ReSy::Grid_mesh_report r;
      const ReSy::Polygon_soup out = remesh_test::extract(m, r);
      print("klein seed " + std::to_string(seed), r);
      remesh_test::check_closed_identities(r, 0);
      CHECK(r.faces == 20);
      CHECK(r.vertices == 20);
      CHECK(r.output.interior_valence.size() == 5);
      CHECK(r.output.interior_valence[4] == 20);
      CHECK(r.cones.empty());
      CHECK(r.output.topology.orientable == ReSy::Tristate::NO);
      CHECK(r.output.topology.classification == "Klein bottle");
      // a quad mesh of a Klein bottle cannot be consistently ordered: the soup has a seam as stored
      CHECK(r.seam_edges > 0);
      CHECK(out.polygon_origin.size() == out.polygons.size());
      // the stored orders of the input change no count
      if(reversed == 0.)
        first = remesh_test::counts_of(r);
      CHECK(remesh_test::counts_of(r) == first);
    }
  }
}

TEST_CASE("extract_grid_mesh: hemicube RP2 gives a box ab + bc + ca with one more vertex and 4 valence-3 cones",
          "[unit][remesh][nonorientable]")
{
  for(double per_side : {2.6, 3.4})
    for(std::uint32_t seed : {0u, 1u, 2u}) {
      remesh_test::Counts first;
      for(double reversed : {0., 0.45}) {
        INFO("target " << per_side << " per side, seed " << seed << ", reversed " << reversed);
        const remesh_test::Mapped m =
            remesh_test::map_quotient(param_test::hemicube_rp2(4, 0.35, reversed, seed), per_side / 4);
        ReSy::Grid_mesh_report r;
        remesh_test::extract(m, r);
        print("hemicube " + std::to_string(per_side), r);
        remesh_test::check_closed_identities(r, 1);
        CHECK(is_box(static_cast<long>(r.faces)));
        CHECK(r.vertices == r.faces + 1);
        CHECK(r.faces == static_cast<std::size_t>(m.map.report.grid_cells));
        CHECK(r.vertices == m.map.report.grid_points);
        REQUIRE(r.cones.size() == 4);
        for(const auto& cone : r.cones) {
          CHECK(cone.index_numerator == 1);
          CHECK(cone.valence == 3);
        }
        CHECK(r.output.interior_valence[3] == 4);
        CHECK(r.output.topology.classification == "projective plane");
        CHECK(r.seam_edges > 0);
        if(reversed == 0.)
          first = remesh_test::counts_of(r);
        CHECK(remesh_test::counts_of(r) == first);
      }
    }
}

TEST_CASE("extract_grid_mesh: flip-free phase-1 maps give closed pure quad meshes with the Euler identities",
          "[unit][remesh][nonorientable]")
{
  for(const char* name : {"klein-figure8", "torus", "genus"}) {
    INFO(name);
    const remesh_test::Mapped m =
        remesh_test::map_shape(ReSy_test::randomly_reversed(param_test::shape(name, 20), 0.45, 5), 4);
    REQUIRE(m.map.report.flipped_triangles == 0);
    ReSy::Grid_mesh_report r;
    remesh_test::extract(m, r);
    print(name, r);
    const long chi = m.field_surface->euler_characteristic();
    remesh_test::check_closed_identities(r, chi);
    CHECK(r.vertices == m.map.report.grid_points);
    CHECK(r.cones.size() == m.matchings.cones.size());
    CHECK(r.inverted_faces == 0);
    const ReSy::Topology_report input = ReSy::compute_topology_report(*m.surface);
    CHECK(r.output.topology.orientable == input.orientable);
    CHECK(r.output.topology.classification == input.classification);
  }
}

TEST_CASE("extract_grid_mesh: 6-maps give closed pure triangle meshes with sum(6 - valence) = 6 chi",
          "[unit][remesh][nonorientable]")
{
  for(const char* name : {"klein-figure8", "torus"}) {
    INFO(name);
    // the 6-maps of these shapes have flips at resolution 20; from about 32 on they are flip-free
    const remesh_test::Mapped m = remesh_test::flip_free_map_of_shape(name, 6, 3, {32, 36, 40});
    REQUIRE(m.map.report.flipped_triangles == 0);
    ReSy::Grid_mesh_report r;
    remesh_test::extract(m, r);
    print(std::string(name) + " N=6", r);
    remesh_test::check_closed_identities(r, m.field_surface->euler_characteristic());
    CHECK(r.n == 6);
    CHECK(r.faces == static_cast<std::size_t>(m.map.report.grid_cells));
    CHECK(r.vertices == m.map.report.grid_points);
    CHECK(r.cones.size() == m.matchings.cones.size());
  }
  // the flat Klein bottle with the 6-field of the x direction: no cone, every vertex of valence 6
  const ReSy::Point_3d x{1., 0., 0.};
  const remesh_test::Mapped m =
      remesh_test::map_quotient(param_test::flat_klein(8, 6, 5.3, 3.7, 0.5, 0.45, 10), 1., 6, &x);
  REQUIRE(m.map.report.flipped_triangles == 0);
  ReSy::Grid_mesh_report r;
  remesh_test::extract(m, r);
  print("flat klein N=6", r);
  remesh_test::check_closed_identities(r, 0);
  CHECK(r.output.interior_valence.size() == 7);
  CHECK(r.output.interior_valence[6] == r.vertices);
  CHECK(r.output.topology.classification == "Klein bottle");
}

TEST_CASE("extract_grid_mesh: on the double cover every count is exactly twice - an independent lattice count agrees",
          "[unit][remesh][nonorientable]")
{
  std::vector<std::pair<std::string, remesh_test::Mapped>> cases;
  cases.emplace_back("hemicube", remesh_test::map_quotient(param_test::hemicube_rp2(4, 0.35, 0.45, 1), 3.4 / 4));
  cases.emplace_back("flat klein",
                     remesh_test::map_quotient(param_test::flat_klein(8, 6, 5.3, 3.7, 0.5, 0.45, 11), 1.));
  cases.emplace_back(
      "klein-figure8",
      remesh_test::map_shape(ReSy_test::randomly_reversed(param_test::shape("klein-figure8", 20), 0.45, 2), 4));
  cases.emplace_back("torus",
                     remesh_test::map_shape(ReSy_test::randomly_reversed(param_test::shape("torus", 20), 0.45, 2), 4));
  cases.emplace_back("klein-figure8 N=6", remesh_test::flip_free_map_of_shape("klein-figure8", 6, 2, {32, 36, 40}));
  for(const auto& [name, base] : cases) {
    INFO(name);
    ReSy::Grid_mesh_report r;
    remesh_test::extract(base, r);
    const remesh_test::Counts counts = remesh_test::counts_of(r);
    // the independent count (refined lattice points on the surface) gives the same V, E, F and valences
    CHECK(remesh_test::lattice_sample_counts(*base.surface, base.map) == counts);
    const remesh_test::Mapped cover = remesh_test::lift_to_cover(base);
    // the lifted map has rotations only: the cover is consistently ordered and has no reflection
    CHECK(cover.map.report.reflection_transitions == 0);
    ReSy::Grid_mesh_report rc;
    remesh_test::extract(cover, rc);
    print(name + " cover", rc);
    CHECK(remesh_test::counts_of(rc) == remesh_test::twice(counts));
    CHECK(remesh_test::lattice_sample_counts(*cover.surface, cover.map) == remesh_test::twice(counts));
    CHECK(rc.expected_faces == 2 * r.expected_faces);
    CHECK(rc.output.topology.euler_characteristic == 2 * r.output.topology.euler_characteristic);
    CHECK(rc.output.topology.orientable == ReSy::Tristate::YES);
    // the cover's quads all keep the cover's orientation: the extracted soup has no seam as stored
    CHECK(rc.seam_edges == 0);
    const bool orientable = r.output.topology.orientable == ReSy::Tristate::YES;
    CHECK(rc.output.topology.components == (orientable ? 2u : 1u) * r.output.topology.components);
    CHECK(rc.cones.size() == 2 * r.cones.size());
  }
}

namespace {

// the same map carried to a scrambled copy of the surface (faces and vertices renumbered, some
// triangles reversed): corner k of old face f is corner k (or its swap 1 <-> 2) of the new face, and
// the section bit flips with the stored order so that the section copies stay the same
remesh_test::Mapped carried(const remesh_test::Mapped& a, const param_test::Scrambled& s)
{
  remesh_test::Mapped b;
  REQUIRE(ReSy::make_surface(s.soup, b.surface, ReSy::Surface_requirements::manifold()) == ReSy::Error_code::OK);
  b.geometry = ReSy::corner_geometry(*b.surface);
  const std::size_t F = s.soup.triangles.size();
  ReSy::Section section(F);
  std::vector<std::array<double, 2>> uv(3 * F);
  for(std::uint32_t f = 0; f < F; ++f) {
    const std::uint32_t g = s.face_map[f];
    section.set_reversed(g, a.map.cut.section.is_reversed(f) != (s.reversed[f] != 0));
    for(std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t l = s.reversed[f] && k > 0 ? 3 - k : k;
      uv[3 * g + l] = a.map.corner_uv[3 * f + k];
    }
  }
  REQUIRE(ReSy::seamless_map_from_corners(*b.surface, a.map.n, a.map.scale, section, uv, b.map) ==
          ReSy::Error_code::OK);
  return b;
}

} // namespace

TEST_CASE("extract_grid_mesh: reversing and renumbering the stored triangles changes no count",
          "[unit][remesh][nonorientable]")
{
  const ReSy::Triangle_soup soup = param_test::shape("klein-figure8", 20);
  const remesh_test::Mapped a = remesh_test::map_shape(soup, 4);
  ReSy::Grid_mesh_report ra;
  remesh_test::extract(a, ra);
  for(std::uint32_t seed : {1u, 2u, 3u}) {
    INFO("seed " << seed);
    // the same map on a renumbered, partly reversed copy: the extraction sees the same grid
    const remesh_test::Mapped b = carried(a, param_test::scrambled(soup, 0.45, seed));
    ReSy::Grid_mesh_report rb;
    remesh_test::extract(b, rb);
    CHECK(remesh_test::counts_of(rb) == remesh_test::counts_of(ra));
    CHECK(rb.expected_faces_exact == ra.expected_faces_exact);
    CHECK(rb.pieces == ra.pieces);
    CHECK(rb.glued_sides == ra.glued_sides);
    CHECK(rb.grid_points_at_vertices == ra.grid_points_at_vertices);
    CHECK(rb.grid_points_on_edges == ra.grid_points_on_edges);
    CHECK(rb.grid_points_in_faces == ra.grid_points_in_faces);
    CHECK(rb.output.topology.classification == ra.output.topology.classification);
    // the whole pipeline on reversed triangles (field and map recomputed; the param layer's rounding
    // does not depend on the stored orders, so the grid is the same)
    const param_test::Scrambled r = param_test::reversed_only(soup, 0.45, seed);
    std::shared_ptr<const ReSy::Field_surface> surface;
    REQUIRE(ReSy::make_field_surface(r.soup, surface) == ReSy::Error_code::OK);
    const remesh_test::Mapped c = remesh_test::map_field(surface, param_test::transferred(a.field, surface, r));
    ReSy::Grid_mesh_report rc;
    remesh_test::extract(c, rc);
    CHECK(remesh_test::counts_of(rc) == remesh_test::counts_of(ra));
    CHECK(rc.expected_faces_exact == ra.expected_faces_exact);
  }
}

namespace {

// [0,A] x [0,B] in nx x ny squares (two triangles each), flat corner geometry, uv = (x, y) + shift;
// `mobius` identifies (A, y) with (0, B − y) (a Möbius band, the glued side a seam as stored)
struct Flat_strip
{
  std::shared_ptr<const ReSy::Surface> surface;
  ReSy::Corner_geometry geometry;
  std::vector<std::array<double, 2>> uv;
};

Flat_strip flat_strip(int A, int B, int nx, int ny, bool mobius, double shift)
{
  auto id = [&](int i, int j) {
    if(mobius && i == nx) {
      i = 0;
      j = ny - j;
    }
    return static_cast<std::uint32_t>(j * (nx + 1) + i);
  };
  ReSy::Triangle_soup soup;
  soup.points.resize(static_cast<std::size_t>((nx + 1) * (ny + 1)));
  Flat_strip s;
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i) {
      const int corner[2][3][2] = {{{i, j}, {i + 1, j}, {i + 1, j + 1}}, {{i, j}, {i + 1, j + 1}, {i, j + 1}}};
      for(const auto& t : corner) {
        ReSy::Triangle_indices tri{};
        std::array<ReSy::Point_3d, 3> c{};
        for(int k = 0; k < 3; ++k) {
          const double x = static_cast<double>(A) * t[k][0] / nx, y = static_cast<double>(B) * t[k][1] / ny;
          tri[k] = id(t[k][0], t[k][1]);
          c[k] = {x, y, 0.};
          // a Moebius band in space for the points (only for display); the geometry is flat
          const double angle = 2 * param_test::pi * x / A, r = 2. + (y - B / 2.) * std::cos(angle / 2);
          soup.points[tri[k]] =
              mobius ? ReSy::Point_3d{r * std::cos(angle), r * std::sin(angle), (y - B / 2.) * std::sin(angle / 2)}
                     : ReSy::Point_3d{x, y, 0.};
          s.uv.push_back({x + shift, y + shift});
        }
        soup.triangles.push_back(tri);
        s.geometry.corners.push_back(c);
      }
    }
  REQUIRE(ReSy::make_surface(soup, s.surface, ReSy::Surface_requirements::manifold()) == ReSy::Error_code::OK);
  return s;
}

remesh_test::Mapped strip_map(const Flat_strip& s, ReSy::Error_code expected = ReSy::Error_code::OK)
{
  remesh_test::Mapped m;
  m.surface = s.surface;
  m.geometry = s.geometry;
  REQUIRE(ReSy::seamless_map_from_corners(*s.surface, 4, 1., ReSy::Section(s.surface->number_of_faces()), s.uv,
                                          m.map) == expected);
  return m;
}

// Σ_interior (4 − val) + Σ_boundary (3 − val) = 4χ for a pure quad mesh with boundary
long quad_defect(const ReSy::Polygon_soup_report& r)
{
  long defect = 0;
  for(std::size_t k = 0; k < r.interior_valence.size(); ++k)
    defect += (4 - static_cast<long>(k)) * static_cast<long>(r.interior_valence[k]);
  for(std::size_t k = 0; k < r.boundary_valence.size(); ++k)
    defect += (3 - static_cast<long>(k)) * static_cast<long>(r.boundary_valence[k]);
  return defect;
}

} // namespace

TEST_CASE("extract_grid_mesh: boundary-aligned maps keep the boundary loops (disk, Moebius band)",
          "[unit][remesh][nonorientable]")
{
  {
    const remesh_test::Mapped m = strip_map(flat_strip(3, 2, 8, 4, false, 0.));
    ReSy::Grid_mesh_report r;
    remesh_test::extract(m, r);
    print("rectangle", r);
    CHECK(r.faces == 6);
    CHECK(r.vertices == 12);
    CHECK(r.edges == 17);
    CHECK(r.output.boundary_edges == 10);
    CHECK(r.output.topology.boundary_loops == 1);
    CHECK(r.output.topology.classification == "disk");
    CHECK(r.topology_preserved);
    CHECK(quad_defect(r.output) == 4);
  }
  {
    const remesh_test::Mapped m = strip_map(flat_strip(3, 2, 8, 4, true, 0.));
    CHECK(m.map.report.reflection_transitions == 4);
    ReSy::Grid_mesh_report r;
    remesh_test::extract(m, r);
    print("moebius", r);
    CHECK(r.faces == 6);
    CHECK(r.vertices == 9);
    CHECK(r.edges == 15);
    CHECK(r.output.boundary_edges == 6);
    CHECK(r.output.topology.boundary_loops == 1);
    CHECK(r.output.topology.orientable == ReSy::Tristate::NO);
    CHECK(r.output.topology.classification == "Moebius band");
    CHECK(r.seam_edges > 0);
    CHECK(r.topology_preserved);
    CHECK(quad_defect(r.output) == 0);
  }
  // a boundary across the cells would cut quads: refused, not cut
  for(bool mobius : {false, true}) {
    const remesh_test::Mapped m = strip_map(flat_strip(3, 2, 8, 4, mobius, 0.5));
    ReSy::Polygon_soup out;
    ReSy::Grid_mesh_report r;
    ReSy::Error_detail detail;
    CHECK(ReSy::extract_grid_mesh(*m.surface, m.geometry, m.map, ReSy::Grid_mesh_options(), out, r, &detail) ==
          ReSy::Error_code::ERROR_INVALID_ARGUMENT);
    CHECK(detail.message.find("boundary") != std::string::npos);
    CHECK(out.polygons.empty());
  }
}

namespace {

std::string refusal(const remesh_test::Mapped& m, const ReSy::Seamless_map& map)
{
  ReSy::Polygon_soup out;
  ReSy::Grid_mesh_report r;
  ReSy::Error_detail detail;
  CHECK(ReSy::extract_grid_mesh(*m.surface, m.geometry, map, ReSy::Grid_mesh_options(), out, r, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(out.polygons.empty());
  CHECK(out.points.empty());
  return detail.message;
}

} // namespace

TEST_CASE("extract_grid_mesh: refusals - never holes or non-manifold output", "[unit][remesh]")
{
  const remesh_test::Mapped m = remesh_test::map_quotient(param_test::flat_klein(8, 6, 5.3, 3.7, 0.5, 0.45, 10), 1.);
  {
    ReSy::Seamless_map map = m.map;
    map.n = 5;
    CHECK(refusal(m, map).find("N = 4") != std::string::npos);
  }
  {
    ReSy::Seamless_map map = m.map;
    map.corner_numerator.pop_back();
    CHECK(refusal(m, map).find("does not fit") != std::string::npos);
  }
  {
    // a translation off by one grid unit on one cut edge
    ReSy::Seamless_map map = m.map;
    REQUIRE(!map.cut.cut_edges.empty());
    map.transition[map.cut.cut_edges[0]].translation[0] += 1;
    CHECK(refusal(m, map).find("not seamless") != std::string::npos);
  }
  {
    // one corner moved across the opposite side: a flipped triangle (and inexact edges)
    ReSy::Seamless_map map = m.map;
    const auto c = map.cut.section.is_reversed(0) ? std::array<int, 3>{0, 2, 1} : std::array<int, 3>{0, 1, 2};
    auto& x = map.corner_numerator[static_cast<std::size_t>(c[0])];
    const auto& a = map.corner_numerator[static_cast<std::size_t>(c[1])];
    const auto& b = map.corner_numerator[static_cast<std::size_t>(c[2])];
    x = {a[0] + b[0] - x[0], a[1] + b[1] - x[1]};
    const std::string message = refusal(m, map);
    CHECK(message.find("1 flipped") != std::string::npos);
  }
  {
    // a grid too coarse for the surface: cells that meet themselves are refused
    const remesh_test::Mapped coarse =
        remesh_test::map_quotient(param_test::flat_klein(8, 6, 5.3, 3.7, 0.5, 0.45, 10), 0.3);
    CHECK(refusal(coarse, coarse.map).find("too coarse") != std::string::npos);
  }
  // maps with flipped triangles from the param layer: refused with the count
  for(const char* name : {"klein-bottle", "boy"}) {
    INFO(name);
    const remesh_test::Mapped f = remesh_test::map_shape(param_test::shape(name, 20), 4);
    if(f.map.report.flipped_triangles == 0) {
      WARN(name << ": the map has no flipped triangle now; the refusal is not exercised on it");
      continue;
    }
    CHECK(refusal(f, f.map).find(std::to_string(f.map.report.flipped_triangles) + " flipped") != std::string::npos);
  }
}

TEST_CASE("extract_grid_mesh: a grid beyond the size limit is refused before any work", "[unit][remesh]")
{
  const remesh_test::Mapped m = remesh_test::map_quotient(param_test::flat_klein(8, 6, 5.3, 3.7, 0.5, 0.45, 10), 1.);
  ReSy::Grid_mesh_options options;
  options.max_faces = 19;
  ReSy::Polygon_soup out;
  ReSy::Grid_mesh_report r;
  ReSy::Error_detail detail;
  CHECK(ReSy::extract_grid_mesh(*m.surface, m.geometry, m.map, options, out, r, &detail) ==
        ReSy::Error_code::ERROR_SIZE_LIMIT);
  CHECK(detail.message.find("20 cells") != std::string::npos);
  options.max_faces = 20;
  CHECK(ReSy::extract_grid_mesh(*m.surface, m.geometry, m.map, options, out, r, &detail) == ReSy::Error_code::OK);
}
