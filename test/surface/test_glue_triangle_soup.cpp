// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/surface/glue_triangle_soup.h>

#include <ReSy/surface/Surface.h>
#include <ReSy/surface/Topology_report.h>

#include "surface_of.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

namespace {

/// the gluing of two grid edges `((i0, j0), (i0 + di, j0 + dj))` and the same for the second edge
ReSy::Edge_gluing gluing(std::uint32_t a0, std::uint32_t a1, std::uint32_t b0, std::uint32_t b1)
{
  ReSy::Edge_gluing g;
  g.first = {a0, a1};
  g.second = {b0, b1};
  return g;
}

ReSy::Topology_report glued_topology(const ReSy::Triangle_soup& cut, const std::vector<ReSy::Edge_gluing>& gluings,
                                     std::size_t expected_points)
{
  ReSy::Triangle_soup glued;
  std::vector<std::uint32_t> point_of;
  ReSy::Error_detail detail;
  const auto code = ReSy::glue_triangle_soup(cut, gluings, glued, point_of, &detail);
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  CHECK(glued.points.size() == expected_points);
  CHECK(glued.triangles.size() == cut.triangles.size());
  for(std::size_t i = 0; i < cut.points.size(); ++i)
    CHECK(glued.points[point_of[i]] ==
          cut.points[std::find(point_of.begin(), point_of.end(), point_of[i]) - point_of.begin()]);
  return ReSy::compute_topology_report(*ReSy_test::surface_of(glued));
}

} // namespace

TEST_CASE("glue_triangle_soup: the two ends of a cylinder glued straight or with a flip give a torus or a Klein bottle",
          "[unit][nonorientable]")
{
  const int nu = 8, nv = 4;
  const ReSy::Triangle_soup cylinder = ReSy_test::grid_surface("cylinder", nu, nv); // periodic in i, open in j
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(((i % nu + nu) % nu) * (nv + 1) + j); };
  std::vector<ReSy::Edge_gluing> straight, flipped;
  for(int i = 0; i < nu; ++i) {
    straight.push_back(gluing(id(i, nv), id(i + 1, nv), id(i, 0), id(i + 1, 0)));
    flipped.push_back(gluing(id(i, nv), id(i + 1, nv), id(-i, 0), id(-i - 1, 0)));
  }
  const auto torus = glued_topology(cylinder, straight, static_cast<std::size_t>(nu * nv));
  CHECK(torus.classification == "torus");
  CHECK(torus.orientable == ReSy::Tristate::YES);
  const auto klein = glued_topology(cylinder, flipped, static_cast<std::size_t>(nu * nv));
  CHECK(klein.classification == "Klein bottle");
  CHECK(klein.orientable == ReSy::Tristate::NO);
  CHECK(klein.euler_characteristic == 0);
  CHECK(klein.boundary_loops == 0);
  // Listing a gluing twice, either way round, changes nothing.
  std::vector<ReSy::Edge_gluing> twice = flipped;
  for(const auto& g : flipped)
    twice.push_back(gluing(g.second[1], g.second[0], g.first[1], g.first[0]));
  CHECK(glued_topology(cylinder, twice, static_cast<std::size_t>(nu * nv)).classification == "Klein bottle");
}

TEST_CASE("glue_triangle_soup: the two ends of a strip glued straight or with a flip give an annulus or a Moebius band",
          "[unit][nonorientable]")
{
  const int nu = 6, nv = 2;
  const ReSy::Triangle_soup strip = ReSy_test::grid_surface("disk", nu, nv);
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(i * (nv + 1) + j); };
  std::vector<ReSy::Edge_gluing> straight, flipped;
  for(int j = 0; j < nv; ++j) {
    straight.push_back(gluing(id(nu, j), id(nu, j + 1), id(0, j), id(0, j + 1)));
    flipped.push_back(gluing(id(nu, j), id(nu, j + 1), id(0, nv - j), id(0, nv - j - 1)));
  }
  const auto annulus = glued_topology(strip, straight, static_cast<std::size_t>(nu * (nv + 1)));
  CHECK(annulus.orientable == ReSy::Tristate::YES);
  CHECK(annulus.boundary_loops == 2);
  const auto band = glued_topology(strip, flipped, static_cast<std::size_t>(nu * (nv + 1)));
  CHECK(band.classification == "Moebius band");
  CHECK(band.boundary_loops == 1);
}

TEST_CASE("glue_triangle_soup: gluings that are not pairs of boundary edges are refused", "[unit]")
{
  const int nu = 2, nv = 1;
  const ReSy::Triangle_soup strip = ReSy_test::grid_surface("disk", nu, nv); // points (i, j) = 2i + j
  ReSy::Triangle_soup glued;
  std::vector<std::uint32_t> point_of;
  ReSy::Error_detail detail;
  auto glue = [&](std::vector<ReSy::Edge_gluing> gluings) {
    detail.message.clear();
    return ReSy::glue_triangle_soup(strip, gluings, glued, point_of, &detail);
  };
  // the interior diagonal (0, 3) of the first square
  CHECK(glue({gluing(0, 3, 4, 5)}) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("not a boundary edge") != std::string::npos);
  CHECK(glue({gluing(0, 1, 1, 0)}) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("itself") != std::string::npos);
  CHECK(glue({gluing(0, 1, 4, 5), gluing(0, 1, 5, 4)}) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("two different ways") != std::string::npos);
  CHECK(glue({gluing(0, 1, 4, 99)}) == ReSy::Error_code::ERROR_INDEX_OUT_OF_RANGE);
  // Closing two columns into a cylinder makes the bottom edges (0,2) and (2,4) one edge: refused.
  CHECK(glue({gluing(0, 1, 4, 5)}) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("merges edges it does not name") != std::string::npos);
  // One square closed into a cylinder collapses its diagonal onto its side: refused too (merging
  // two vertices of a triangle always merges two of its edges).
  const ReSy::Triangle_soup square = ReSy_test::grid_surface("disk", 1, 1);
  CHECK(ReSy::glue_triangle_soup(square, {gluing(0, 1, 2, 3)}, glued, point_of, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("merges edges it does not name") != std::string::npos);
}
