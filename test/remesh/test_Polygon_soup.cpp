// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/remesh/Polygon_soup.h>

#include <ReSy/IO/read_triangle_soup.h>

#include "test_data.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace {

// an nx x ny grid of quads with the side identifications of `kind` ("torus", "klein", "mobius",
// "disk"), vertices identified by index; a fraction of the quads stored with the reversed cycle
ReSy::Polygon_soup quad_grid(const std::string& kind, int nx, int ny, double reversed, std::uint32_t seed)
{
  const bool wrap_x = kind != "disk", wrap_y = kind == "torus" || kind == "klein";
  const int cx = wrap_x ? nx : nx + 1, cy = wrap_y ? ny : ny + 1;
  auto id = [&](int i, int j) {
    // klein: (nx, j) ~ (0, ny - j); mobius: (nx, j) ~ (0, ny - j); torus: (nx, j) ~ (0, j)
    if(i == nx && wrap_x) {
      i = 0;
      if(kind != "torus")
        j = ny - j;
    }
    if(j == ny && wrap_y)
      j = 0;
    if(j < 0)
      j += ny;
    return static_cast<std::uint32_t>(j * cx + i);
  };
  ReSy::Polygon_soup soup;
  soup.points.resize(static_cast<std::size_t>(cx * cy));
  for(int j = 0; j < cy; ++j)
    for(int i = 0; i < cx; ++i)
      soup.points[static_cast<std::size_t>(j * cx + i)] = {double(i), double(j), double((i * 7 + j * 3) % 5) * 0.1};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coin(0., 1.);
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i) {
      std::vector<std::uint32_t> q = {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)};
      if(coin(rng) < reversed)
        std::reverse(q.begin(), q.end());
      soup.polygons.push_back(q);
    }
  return soup;
}

ReSy::Polygon_soup_report described(const ReSy::Polygon_soup& soup)
{
  ReSy::Polygon_soup_report r;
  ReSy::Error_detail detail;
  const ReSy::Error_code code = ReSy::describe_polygon_soup(soup, r, &detail);
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  return r;
}

} // namespace

TEST_CASE("describe_polygon_soup: quad grids have the topology of their identifications, whatever the stored cycles",
          "[unit][remesh][nonorientable]")
{
  struct Case
  {
    const char* kind;
    long chi;
    ReSy::Tristate orientable;
    std::size_t loops;
    const char* name;
  };
  for(const Case& c :
      {Case{"torus", 0, ReSy::Tristate::YES, 0, "torus"}, Case{"klein", 0, ReSy::Tristate::NO, 0, "Klein bottle"},
       Case{"mobius", 0, ReSy::Tristate::NO, 1, "Moebius band"}, Case{"disk", 1, ReSy::Tristate::YES, 1, "disk"}})
    for(double reversed : {0., 0.4}) {
      INFO(c.kind << ", reversed " << reversed);
      const ReSy::Polygon_soup soup = quad_grid(c.kind, 5, 4, reversed, 7);
      const ReSy::Polygon_soup_report r = described(soup);
      CHECK(r.faces == 20);
      CHECK(r.faces_by_degree.size() == 5);
      CHECK(r.faces_by_degree[4] == 20);
      CHECK(static_cast<long>(r.vertices) - static_cast<long>(r.edges) + static_cast<long>(r.faces) == c.chi);
      CHECK(r.topology.vertices == r.vertices);
      CHECK(r.topology.edges == r.edges);
      CHECK(r.topology.faces == r.faces);
      CHECK(r.topology.euler_characteristic == c.chi);
      CHECK(r.topology.orientable == c.orientable);
      CHECK(r.topology.boundary_loops == c.loops);
      CHECK(r.topology.classification == c.name);
      CHECK(r.topology.components == 1);
      REQUIRE(r.topology.component_reports.size() == 1);
      CHECK(r.topology.component_reports[0].faces == 20);
      CHECK(r.topology.component_reports[0].vertices == r.vertices);
      CHECK(r.topology.component_reports[0].edges == r.edges);
      CHECK(r.nonmanifold_edges == 0);
      CHECK(r.repeated_vertex_polygons == 0);
      CHECK(r.topology.degenerate_faces == 0);
      if(c.orientable == ReSy::Tristate::NO)
        CHECK(r.topology.seam_edges > 0);
      if(reversed == 0. && std::string(c.kind) == "torus")
        CHECK(r.topology.seam_edges == 0);
      if(c.loops == 0) {
        // closed quad mesh: V - F = chi and sum(4 - valence) = 4 chi
        CHECK(static_cast<long>(r.vertices) - static_cast<long>(r.faces) == c.chi);
        CHECK(r.boundary_edges == 0);
        CHECK(r.interior_valence.size() == 5);
        CHECK(r.interior_valence[4] == r.vertices);
      }
    }
}

TEST_CASE("describe_polygon_soup: mixed degrees, non-manifold edges, two components", "[unit][remesh]")
{
  ReSy::Polygon_soup soup;
  soup.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0},   {0, 1, 0}, {0, 0, 1}, {1, 0, 1},
                 {2, 0, 0}, {2, 1, 0}, {3, 0.5, 0}, {5, 5, 5}, {6, 5, 5}, {5, 6, 5}};
  soup.polygons = {{0, 1, 2, 3}, {0, 1, 5, 4}, {1, 6, 7, 8, 2}, {9, 10, 11}};
  ReSy::Polygon_soup_report r = described(soup);
  CHECK(r.faces_by_degree == std::vector<std::size_t>{0, 0, 0, 1, 2, 1});
  CHECK(r.topology.components == 2);
  CHECK(r.nonmanifold_edges == 0);
  soup.points.push_back({0.5, -1., 0.});
  soup.polygons.push_back({0, 1, 12}); // a third polygon on the edge 0-1
  r = described(soup);
  CHECK(r.nonmanifold_edges == 1);
  CHECK(r.topology.nonmanifold_edges == 1);
  CHECK(r.topology.orientable == ReSy::Tristate::UNKNOWN);
  soup.polygons.push_back({0, 1});
  CHECK(ReSy::describe_polygon_soup(soup, r) == ReSy::Error_code::ERROR_DEGENERATE_POLYGON);
  soup.polygons.back() = {0, 1, 99};
  CHECK(ReSy::describe_polygon_soup(soup, r) == ReSy::Error_code::ERROR_INDEX_OUT_OF_RANGE);
}

TEST_CASE("star_subdivision: one centre per polygon, one triangle per side, sides keep their direction",
          "[unit][remesh]")
{
  const ReSy::Polygon_soup soup = quad_grid("klein", 4, 3, 0.5, 3);
  ReSy::Triangle_soup star;
  std::vector<std::uint32_t> polygon_of;
  ReSy::star_subdivision(soup, star, &polygon_of);
  CHECK(star.points.size() == soup.points.size() + soup.polygons.size());
  CHECK(star.triangles.size() == 4 * soup.polygons.size());
  REQUIRE(polygon_of.size() == star.triangles.size());
  for(std::size_t t = 0; t < star.triangles.size(); ++t) {
    const auto& q = soup.polygons[polygon_of[t]];
    const std::size_t k = t % 4;
    CHECK(star.triangles[t][0] == q[k]);
    CHECK(star.triangles[t][1] == q[(k + 1) % 4]);
    CHECK(star.triangles[t][2] == soup.points.size() + polygon_of[t]);
  }
}

TEST_CASE("write_polygon_soup: quads stay quads, cycles as stored, atomic, refusals", "[unit][remesh][nonorientable]")
{
  const ReSy::Polygon_soup soup = quad_grid("klein", 5, 4, 0.4, 11);
  const ReSy::Polygon_soup_report expected = described(soup);
  for(const std::string suffix : {".obj", ".off", ".ply"})
    for(bool binary : {false, true}) {
      if(binary && suffix != ".ply")
        continue;
      INFO(suffix << (binary ? " binary" : ""));
      const std::string path = ReSy_test::temporary_path(suffix);
      ReSy::Write_options options;
      options.binary = binary;
      REQUIRE(ReSy::write_polygon_soup(path, soup, options) == ReSy::Error_code::OK);
      CHECK(!std::filesystem::exists(path + ".resy-tmp"));
      // the readers see 20 polygons of 4 vertices, the same points, and the same topology
      ReSy::Triangle_soup read;
      ReSy::Read_report report;
      REQUIRE(ReSy::read_triangle_soup(path, read, report) == ReSy::Error_code::OK);
      CHECK(report.polygons == 20);
      CHECK(report.triangulated_polygons == 20);
      CHECK(read.triangles.size() == 40);
      CHECK(read.points == soup.points);
      const ReSy::Topology_report t = ReSy::compute_topology_report(read);
      CHECK(t.euler_characteristic == expected.topology.euler_characteristic);
      CHECK(t.orientable == ReSy::Tristate::NO);
      CHECK(t.seam_edges == expected.topology.seam_edges); // the diagonals are no seam: the cycles were kept
      if(suffix == ".obj") {
        std::ifstream in(path);
        std::string line;
        std::size_t quads = 0, f = 0;
        while(std::getline(in, line))
          if(line.rfind("f ", 0) == 0) {
            std::istringstream s(line.substr(2));
            std::vector<std::uint32_t> v;
            std::uint32_t x;
            while(s >> x)
              v.push_back(x - 1);
            quads += v == soup.polygons[f++];
          }
        CHECK(quads == 20);
      }
      std::filesystem::remove(path);
    }
  ReSy::Error_detail detail;
  CHECK(ReSy::write_polygon_soup(ReSy_test::temporary_path(".stl"), soup, ReSy::Write_options(), &detail) ==
        ReSy::Error_code::ERROR_UNKNOWN_FORMAT);
  CHECK(ReSy::write_polygon_soup("/nonexistent-dir/x.obj", soup) == ReSy::Error_code::ERROR_CANNOT_WRITE_FILE);
  ReSy::Polygon_soup bad = soup;
  bad.polygons[3] = {1, 2};
  CHECK(ReSy::write_polygon_soup(ReSy_test::temporary_path(".obj"), bad) == ReSy::Error_code::ERROR_DEGENERATE_POLYGON);
  bad = soup;
  bad.polygons[3][1] = 1000;
  CHECK(ReSy::write_polygon_soup(ReSy_test::temporary_path(".obj"), bad) == ReSy::Error_code::ERROR_INDEX_OUT_OF_RANGE);
  bad = soup;
  bad.points[0][1] = std::nan("");
  CHECK(ReSy::write_polygon_soup(ReSy_test::temporary_path(".off"), bad) ==
        ReSy::Error_code::ERROR_NON_FINITE_COORDINATE);
}
