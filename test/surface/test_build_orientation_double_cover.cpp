// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/surface/build_orientation_double_cover.h>

#include <ReSy/surface/triangulate_polygons.h>

#include "hand_made.h"
#include "test_data.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <map>

namespace {

template <typename Kernel>
void check_generic_cover()
{
  using Point = typename Kernel::Point_3;
  using Mesh = CGAL::Surface_mesh<Point>;
  struct Case
  {
    ReSy::Triangle_soup soup;
    long chi;
    std::size_t cover_components;
  };
  const std::vector<Case> cases = {{ReSy_test::grid_surface("klein", 9, 6), 0, 1},
                                   {ReSy_test::moebius_strip(8), 0, 1},
                                   {ReSy_test::projective_plane_6(), 1, 1},
                                   {ReSy_test::grid_surface("torus", 6, 5), 0, 2}};
  for(const auto& c : cases) {
    const auto soup = ReSy_test::randomly_reversed(c.soup, 0.4, 3);
    std::vector<Point> points;
    for(const auto& p : soup.points)
      points.emplace_back(p[0], p[1], p[2]);
    Mesh cover;
    // Results go to caller-supplied maps: plain std::maps here, to show any writable map works.
    std::map<typename Mesh::Face_index, std::size_t> base_face;
    std::map<typename Mesh::Face_index, bool> reversed;
    std::map<typename Mesh::Vertex_index, std::size_t> base_vertex;
    const auto code = ReSy::build_orientation_double_cover(
        points, soup.triangles, cover, boost::make_assoc_property_map(base_face),
        boost::make_assoc_property_map(reversed), boost::make_assoc_property_map(base_vertex));
    REQUIRE(code == ReSy::Error_code::OK);
    CHECK(cover.is_valid(false));
    CHECK(static_cast<long>(cover.number_of_vertices()) - static_cast<long>(cover.number_of_edges()) +
              static_cast<long>(cover.number_of_faces()) ==
          2 * c.chi);
    CHECK(base_face.size() == 2 * soup.triangles.size());
    std::vector<int> copies(soup.triangles.size(), 0);
    for(auto f : cover.faces()) {
      ++copies[base_face[f]];
      // The first cover vertex of the face sits on a vertex of its base triangle.
      const auto& t = soup.triangles[base_face[f]];
      const std::size_t v = base_vertex[cover.target(cover.halfedge(f))];
      CHECK((v == t[0] || v == t[1] || v == t[2]));
    }
    for(int n : copies)
      CHECK(n == 2);
    // Orientable iff the cover falls apart into two copies: count components by a flood fill.
    std::map<typename Mesh::Face_index, int> component;
    int count = 0;
    for(auto f : cover.faces()) {
      if(component.count(f))
        continue;
      std::vector<typename Mesh::Face_index> stack{f};
      component[f] = count;
      while(!stack.empty()) {
        const auto g = stack.back();
        stack.pop_back();
        for(auto h : CGAL::halfedges_around_face(cover.halfedge(g), cover)) {
          const auto n = cover.face(cover.opposite(h));
          if(n != Mesh::null_face() && !component.count(n)) {
            component[n] = count;
            stack.push_back(n);
          }
        }
      }
      ++count;
    }
    CHECK(static_cast<std::size_t>(count) == c.cover_components);
  }
}

} // namespace

TEST_CASE("build_orientation_double_cover: generic facade on Surface_mesh with two kernels", "[unit][nonorientable]")
{
  check_generic_cover<CGAL::Simple_cartesian<double>>();
  check_generic_cover<CGAL::Exact_predicates_inexact_constructions_kernel>();
}

TEST_CASE("build_orientation_double_cover: bad input gives an error and an empty mesh", "[unit]")
{
  using Mesh = CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3>;
  const std::vector<CGAL::Simple_cartesian<double>::Point_3> points = {
      {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  Mesh cover;
  auto base_face = cover.add_property_map<Mesh::Face_index, std::size_t>("f:b").first;
  auto reversed = cover.add_property_map<Mesh::Face_index, bool>("f:r").first;
  auto base_vertex = cover.add_property_map<Mesh::Vertex_index, std::size_t>("v:b").first;
  const std::vector<std::vector<int>> book = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  CHECK(ReSy::build_orientation_double_cover(points, book, cover, base_face, reversed, base_vertex) ==
        ReSy::Error_code::ERROR_NON_MANIFOLD_EDGE);
  CHECK(cover.number_of_faces() == 0);
  const std::vector<std::vector<int>> out_of_range = {{0, 1, 9}};
  CHECK(ReSy::build_orientation_double_cover(points, out_of_range, cover, base_face, reversed, base_vertex) ==
        ReSy::Error_code::ERROR_INDEX_OUT_OF_RANGE);
  ReSy::Error_detail detail;
  const std::vector<std::vector<int>> segment = {{0, 1}};
  CHECK(ReSy::build_orientation_double_cover(points, segment, cover, base_face, reversed, base_vertex,
                                             ReSy::parameters::error_detail(detail)) ==
        ReSy::Error_code::ERROR_DEGENERATE_POLYGON);
  CHECK(detail.message == "polygon 0 has 2 vertices");
  const std::vector<std::vector<int>> repeated = {{0, 1, 2, 1}};
  CHECK(ReSy::build_orientation_double_cover(points, repeated, cover, base_face, reversed, base_vertex) ==
        ReSy::Error_code::ERROR_DEGENERATE_POLYGON);
  CHECK(cover.number_of_faces() == 0);
}

TEST_CASE(
    "build_orientation_double_cover: polygons are split as ReSy's readers split them, points come through a point map",
    "[unit][nonorientable]")
{
  using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<Epeck::Point_3>;
  // A Möbius band of 12 quads, its points stored with a label beside them (read through point_map).
  const int nu = 12;
  std::vector<std::pair<Epick::Point_3, int>> points;
  std::vector<std::vector<std::size_t>> quads;
  const double pi = std::acos(-1.);
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < 2; ++j) {
      const double u = 2 * pi * i / nu, s = j == 0 ? -1. : 1., r = 1 + 0.4 * s * std::cos(u / 2);
      points.emplace_back(Epick::Point_3(r * std::cos(u), r * std::sin(u), 0.4 * s * std::sin(u / 2)), i);
    }
  for(std::size_t i = 0; i < static_cast<std::size_t>(nu); ++i) {
    const bool last = i + 1 == static_cast<std::size_t>(nu);
    quads.push_back({2 * i, last ? 1 : 2 * i + 2, last ? 0 : 2 * i + 3, 2 * i + 1});
  }
  Mesh cover;
  std::map<Mesh::Face_index, std::size_t> base_face;
  std::map<Mesh::Face_index, bool> reversed;
  std::map<Mesh::Vertex_index, std::size_t> base_vertex;
  REQUIRE(ReSy::build_orientation_double_cover(
              points, quads, cover, boost::make_assoc_property_map(base_face), boost::make_assoc_property_map(reversed),
              boost::make_assoc_property_map(base_vertex),
              ReSy::parameters::point_map(CGAL::First_of_pair_property_map<std::pair<Epick::Point_3, int>>())) ==
          ReSy::Error_code::OK);
  // an annulus: the double cover of the band, two faces per triangle, two triangles per quad
  CHECK(cover.number_of_faces() == 4 * quads.size());
  CHECK(static_cast<long>(cover.number_of_vertices()) - static_cast<long>(cover.number_of_edges()) +
            static_cast<long>(cover.number_of_faces()) ==
        0);
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<std::size_t> polygon_of;
  REQUIRE(ReSy::triangulate_polygons(
              points, quads, triangles, polygon_of,
              ReSy::parameters::point_map(CGAL::First_of_pair_property_map<std::pair<Epick::Point_3, int>>())) ==
          ReSy::Error_code::OK);
  for(const auto f : cover.faces()) {
    // every cover vertex of the face sits on a vertex of its base triangle, at its point
    const auto& t = triangles[base_face[f]];
    for(const auto v : CGAL::vertices_around_face(cover.halfedge(f), cover)) {
      const std::size_t b = base_vertex[v];
      CHECK((b == t[0] || b == t[1] || b == t[2]));
      CHECK(CGAL::to_double(cover.point(v).x()) == points[b].first.x());
    }
  }
}
