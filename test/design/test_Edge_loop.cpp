// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Loops: building, checks, the kind decided on the double cover, cutting, loop files.
#include <ReSy/design/Edge_loop.h>

#include <ReSy/surface/Surface.h>
#include <ReSy/surface/Topology_report.h>

#include "design_test_support.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <numeric>
#include <random>

namespace {

using namespace design_test;
using ReSy::Loop_kind;

// figure-8 Klein bottle grid of generate_shape("klein-figure8", n): 2n x n cells, (2π, v) ~ (0, -v)
ReSy::Point_3d figure8(int n, int i, int j)
{
  return ReSy::klein_figure8_point(2. * pi * i / (2 * n), 2. * pi * j / n);
}

ReSy::Loop_report classify(const ReSy::Surface& surface, const ReSy::Edge_loop& loop)
{
  ReSy::Loop_report report;
  ReSy::Error_detail detail;
  const auto code = ReSy::classify_loop(surface, loop, report, &detail);
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  return report;
}

// The soup with its vertices renumbered by a random permutation; `map[old] = new`.
ReSy::Triangle_soup renumber(const ReSy::Triangle_soup& soup, std::uint32_t seed, std::vector<std::uint32_t>& map)
{
  map.resize(soup.points.size());
  std::iota(map.begin(), map.end(), 0u);
  std::mt19937 random(seed);
  std::shuffle(map.begin(), map.end(), random);
  ReSy::Triangle_soup out;
  out.points.resize(soup.points.size());
  for(std::size_t v = 0; v < map.size(); ++v)
    out.points[map[v]] = soup.points[v];
  for(const auto& t : soup.triangles)
    out.triangles.push_back({map[t[0]], map[t[1]], map[t[2]]});
  return out;
}

} // namespace

TEST_CASE("classify_loop: the kinds of loops on the sphere, torus, Klein bottle and Moebius band",
          "[design][unit][nonorientable]")
{
  const int n = 8;
  const auto sphere = ReSy_test::surface_of(shape_soup("sphere", n));
  const auto latitude = classify(*sphere, sphere_latitude(*sphere, n, 3));
  CHECK(latitude.kind == Loop_kind::SEPARATING);
  CHECK(latitude.side_a_euler_characteristic == 1); // two disks
  CHECK(latitude.side_b_euler_characteristic == 1);
  CHECK(latitude.side_a_faces < latitude.side_b_faces);
  CHECK(latitude.side_a_faces + latitude.side_b_faces == sphere->number_of_faces());

  const auto torus = ReSy_test::surface_of(shape_soup("torus", n));
  const auto meridian =
      classify(*torus, grid_loop(*torus, n, [&](int j) { return ReSy::torus_point(0., 2. * pi * j / n, 1., 0.4); }));
  CHECK(meridian.kind == Loop_kind::TWO_SIDED_NON_SEPARATING);

  // The figure-8 Klein bottle: a column (constant u) is two-sided and does not separate; the rows
  // v = 0 and v = π close after one turn and are one-sided; rows j and n - j together are one
  // two-sided loop cutting the bottle into two Moebius bands.
  const auto klein = ReSy_test::surface_of(shape_soup("klein-figure8", n));
  const auto column = classify(*klein, grid_loop(*klein, n, [&](int j) { return figure8(n, 3, j); }));
  CHECK(column.kind == Loop_kind::TWO_SIDED_NON_SEPARATING);
  for(int j : {0, n / 2}) {
    const auto row = classify(*klein, grid_loop(*klein, 2 * n, [&](int i) { return figure8(n, i, j); }));
    CHECK(row.kind == Loop_kind::ONE_SIDED);
    CHECK_FALSE(row.two_sided);
  }
  const auto two_rows = classify(*klein, grid_loop(*klein, 4 * n, [&](int i) {
    return i < 2 * n ? figure8(n, i, 2) : figure8(n, i - 2 * n, n - 2);
  }));
  CHECK(two_rows.kind == Loop_kind::SEPARATING);
  CHECK(two_rows.side_a_euler_characteristic == 0); // two Moebius bands
  CHECK(two_rows.side_b_euler_characteristic == 0);

  // the Moebius band's centre line (v = 0: row max(2, n/4)/2 of its 2n x max(2, n/4) grid) is one-sided
  const int nm = 16, rows = std::max(2, nm / 4);
  const auto band = ReSy_test::surface_of(shape_soup("mobius", nm));
  const auto centre = classify(*band, grid_loop(*band, 2 * nm, [&](int i) {
    return ReSy::mobius_point(2. * pi * i / (2 * nm), -1. + 2. * (rows / 2) / rows);
  }));
  CHECK(centre.kind == Loop_kind::ONE_SIDED);
}

TEST_CASE("classify_loop: kinds do not depend on stored orders or vertex numbering", "[design][unit][nonorientable]")
{
  const int n = 8;
  const ReSy::Triangle_soup soup = shape_soup("klein-figure8", n);
  const auto klein = ReSy_test::surface_of(soup);
  const std::vector<ReSy::Edge_loop> loops = {
      grid_loop(*klein, n, [&](int j) { return figure8(n, 5, j); }),
      grid_loop(*klein, 2 * n, [&](int i) { return figure8(n, i, 0); }),
      grid_loop(*klein, 4 * n, [&](int i) { return i < 2 * n ? figure8(n, i, 3) : figure8(n, i - 2 * n, n - 3); })};
  const Loop_kind expected[3] = {Loop_kind::TWO_SIDED_NON_SEPARATING, Loop_kind::ONE_SIDED, Loop_kind::SEPARATING};
  for(std::uint32_t seed = 1; seed <= 4; ++seed) {
    std::vector<std::uint32_t> map;
    const auto renumbered_soup = renumber(ReSy_test::randomly_reversed(soup, 0.5, seed), seed, map);
    const auto other = ReSy_test::surface_of(renumbered_soup);
    for(int k = 0; k < 3; ++k) {
      const auto a = classify(*klein, loops[k]);
      const auto b = classify(*other, renumbered(loops[k], map));
      CHECK(a.kind == expected[k]);
      CHECK(b.kind == expected[k]);
      CHECK(a.side_a_faces == b.side_a_faces);
      CHECK(a.side_b_faces == b.side_b_faces);
    }
  }
}

TEST_CASE("make_loop_from_vertices: shortest paths join, refusals name the reason", "[design][unit]")
{
  const int n = 8;
  const auto sphere = ReSy_test::surface_of(shape_soup("sphere", n));
  const ReSy::Edge_loop latitude = sphere_latitude(*sphere, n, 4);
  // every third vertex of the equator: joined back into the equator itself (its shortest paths)
  std::vector<std::uint32_t> some;
  for(std::size_t i = 0; i < latitude.vertices.size(); i += 4)
    some.push_back(latitude.vertices[i]);
  ReSy::Edge_loop joined;
  ReSy::Loop_build_report build;
  REQUIRE(ReSy::make_loop_from_vertices(*sphere, some, joined, ReSy::Loop_options(), &build) == ReSy::Error_code::OK);
  CHECK(build.joined_segments == some.size());
  CHECK(ReSy::check_loop(*sphere, joined) == ReSy::Error_code::OK);
  CHECK(classify(*sphere, joined).kind == Loop_kind::SEPARATING);

  ReSy::Error_detail detail;
  ReSy::Loop_options exact;
  exact.join_with_shortest_paths = false;
  CHECK(ReSy::make_loop_from_vertices(*sphere, some, joined, exact, nullptr, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("share no interior edge") != std::string::npos);
  CHECK(ReSy::make_loop_from_vertices(*sphere, {0, 1000000}, joined, ReSy::Loop_options(), nullptr, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("out of range") != std::string::npos);

  ReSy::Edge_loop twice = latitude;
  twice.vertices.push_back(latitude.vertices[3]);
  CHECK(ReSy::check_loop(*sphere, twice, &detail) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("twice") != std::string::npos);
  ReSy::Edge_loop two;
  two.vertices = {latitude.vertices[0], latitude.vertices[1]};
  CHECK(ReSy::check_loop(*sphere, two, &detail) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);

  // a loop through boundary vertices is refused
  const auto disk = ReSy_test::surface_of(shape_soup("disk", n));
  ReSy::Edge_loop rim;
  for(int i = 0; i < 2 * n; ++i) {
    const ReSy::Point_3d q = ReSy::disk_point(1., 2. * pi * i / (2 * n));
    std::uint32_t best = 0;
    for(std::uint32_t v = 1; v < disk->number_of_vertices(); ++v)
      if(std::hypot(disk->points()[v][0] - q[0], disk->points()[v][1] - q[1]) <
         std::hypot(disk->points()[best][0] - q[0], disk->points()[best][1] - q[1]))
        best = v;
    rim.vertices.push_back(best);
  }
  CHECK(ReSy::check_loop(*disk, rim, &detail) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("boundary") != std::string::npos);
}

TEST_CASE("cut_along_loop: boundary loops and chi after the cut", "[design][unit][nonorientable]")
{
  const int n = 8;
  const auto torus = ReSy_test::surface_of(shape_soup("torus", n));
  ReSy::Loop_cut cut;
  REQUIRE(ReSy::cut_along_loop(
              *torus, grid_loop(*torus, n, [&](int j) { return ReSy::torus_point(0., 2. * pi * j / n, 1., 0.4); }),
              cut) == ReSy::Error_code::OK);
  auto t = ReSy::compute_topology_report(cut.soup);
  CHECK(t.classification == "annulus");
  CHECK(cut.boundaries.size() == 2);

  // A one-sided loop of the Klein bottle: one boundary loop of twice the length, a Moebius band.
  const auto klein = ReSy_test::surface_of(shape_soup("klein-figure8", n));
  REQUIRE(ReSy::cut_along_loop(*klein, grid_loop(*klein, 2 * n, [&](int i) { return figure8(n, i, 0); }), cut) ==
          ReSy::Error_code::OK);
  t = ReSy::compute_topology_report(cut.soup);
  CHECK(t.classification == "Moebius band");
  REQUIRE(cut.boundaries.size() == 1);
  CHECK(cut.boundaries[0].size() == 4u * n);
  // ... and the column: an annulus (the Klein bottle is an annulus with its ends glued reversed)
  REQUIRE(ReSy::cut_along_loop(*klein, grid_loop(*klein, n, [&](int j) { return figure8(n, 2, j); }), cut) ==
          ReSy::Error_code::OK);
  CHECK(ReSy::compute_topology_report(cut.soup).classification == "annulus");

  // RP² (the cross-cap shape: a hemisphere whose equator is glued antipodally) cut along the
  // equator, a one-sided loop of n vertices, is a disk
  const auto rp2 = ReSy_test::surface_of(shape_soup("cross-cap", n));
  const ReSy::Edge_loop equator = grid_loop(
      *rp2, n, [&](int i) { return ReSy::cross_cap_point(ReSy::sphere_point(2. * pi * i / (2 * n), 0.5 * pi)); });
  CHECK(classify(*rp2, equator).kind == Loop_kind::ONE_SIDED);
  REQUIRE(ReSy::cut_along_loop(*rp2, equator, cut) == ReSy::Error_code::OK);
  t = ReSy::compute_topology_report(cut.soup);
  CHECK(t.classification == "disk");
  CHECK(t.euler_characteristic == 1);
}

TEST_CASE("read_loop_file: the viewer's format round trip and refusals", "[design][unit]")
{
  const int n = 8;
  const auto sphere = ReSy_test::surface_of(shape_soup("sphere", n));
  const ReSy::Edge_loop loop = sphere_latitude(*sphere, n, 2);
  const std::string path = ReSy_test::temporary_path(".loop");
  REQUIRE(ReSy::write_loop_file(path, *sphere, loop, "a test\ntwo lines") == ReSy::Error_code::OK);
  ReSy::Edge_loop back;
  REQUIRE(ReSy::read_loop_file(path, *sphere, back) == ReSy::Error_code::OK);
  CHECK(back.vertices == loop.vertices);

  auto write = [&](const std::string& text) {
    std::ofstream(path) << text;
    ReSy::Edge_loop l;
    ReSy::Error_detail d;
    return std::make_pair(ReSy::read_loop_file(path, *sphere, l, nullptr, &d), d);
  };
  const std::string counts = "vertices " + std::to_string(sphere->number_of_vertices()) + "\nfaces " +
                             std::to_string(sphere->number_of_faces()) + "\n";
  std::string ids;
  for(auto v : loop.vertices)
    ids += std::to_string(v) + "\n";
  // the viewer's own layout: comments, keys in another order, count last
  CHECK(write("RESY_LOOP 1\n# drawn in the ReSy viewer\nclosed 1\n" + counts + "count " +
              std::to_string(loop.vertices.size()) + "\n" + ids)
            .first == ReSy::Error_code::OK);
  CHECK(write("RESY_LOOP 2\n").first == ReSy::Error_code::ERROR_MALFORMED_FILE);
  CHECK(write("RESY_LOOP 1\nvertices 1\nfaces 1\nclosed 1\ncount 3\n1\n2\n3\n").first ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(
      write("RESY_LOOP 1\n" + counts + "closed 0\ncount " + std::to_string(loop.vertices.size()) + "\n" + ids).first ==
      ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(write("RESY_LOOP 1\n" + counts + "closed 1\ncount 99\n" + ids).first == ReSy::Error_code::ERROR_TRUNCATED_FILE);
  CHECK(write("RESY_LOOP 1\n" + counts + "closed 1\ncount 2\n" + ids).first == ReSy::Error_code::ERROR_MALFORMED_FILE);
  CHECK(write("RESY_LOOP 1\n" + counts + "closed 1\ncount 3\n1\nx\n2\n").first ==
        ReSy::Error_code::ERROR_MALFORMED_FILE);
  CHECK(write("RESY_LOOP 1\n" + counts + "closed 1\n").first == ReSy::Error_code::ERROR_TRUNCATED_FILE);
  CHECK(write("").first == ReSy::Error_code::ERROR_TRUNCATED_FILE);
  std::remove(path.c_str());
}
