// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/shapes/Parametric_grid_builder.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <set>
#include <vector>

namespace {

ReSy::Point_3d flat(int i, int j) { return {static_cast<double>(i), static_cast<double>(j), 0.}; }

} // namespace

TEST_CASE("Parametric_grid_builder: one cell gives two counter-clockwise triangles", "[unit][shapes]")
{
  ReSy::Parametric_grid_builder b;
  b.add_patch(1, 1, flat);
  ReSy::Triangle_soup soup;
  double error = -1.;
  REQUIRE(b.build(soup, error) == ReSy::Error_code::OK);
  CHECK(error == 0.);
  REQUIRE(soup.points.size() == 4);
  REQUIRE(soup.triangles.size() == 2);
  for(const auto& t : soup.triangles) {
    const auto &p = soup.points[t[0]], &q = soup.points[t[1]], &r = soup.points[t[2]];
    // positive signed area in the (x, y) = (i, j) plane
    CHECK((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]) > 0.);
  }
}

TEST_CASE("Parametric_grid_builder: identification by index, not by position", "[unit][shapes]")
{
  // A 3 x 2 strip folded so that the columns i = 0 and i = 3 have the same positions: they must
  // stay distinct vertices unless identified.
  auto folded = [](int i, int j) {
    return ReSy::Point_3d{i == 3 ? 0. : static_cast<double>(i), static_cast<double>(j), i == 1 || i == 2 ? 1. : 0.};
  };
  ReSy::Parametric_grid_builder open;
  open.add_patch(3, 2, folded);
  ReSy::Triangle_soup soup;
  double error = 0.;
  REQUIRE(open.build(soup, error) == ReSy::Error_code::OK);
  CHECK(soup.points.size() == 12);

  ReSy::Parametric_grid_builder closed;
  const auto p = closed.add_patch(3, 2, folded);
  for(int j = 0; j <= 2; ++j)
    closed.identify(closed.node(p, 3, j), closed.node(p, 0, j));
  REQUIRE(closed.build(soup, error) == ReSy::Error_code::OK);
  CHECK(soup.points.size() == 9);
  CHECK(soup.triangles.size() == 12);
  CHECK(error == 0.);
}

TEST_CASE("Parametric_grid_builder: reports the identification error and drops collapsed triangles", "[unit][shapes]")
{
  ReSy::Parametric_grid_builder b;
  const auto p = b.add_patch(4, 2, flat);
  b.collapse_row(p, 0); // 5 nodes spread over x in [0, 4]
  ReSy::Triangle_soup soup;
  double error = 0.;
  REQUIRE(b.build(soup, error) == ReSy::Error_code::OK);
  CHECK(error == 4.);
  CHECK(soup.triangles.size() == 4 * 2 * 2 - 4);
  for(const auto& t : soup.triangles)
    CHECK(std::set<std::uint32_t>(t.begin(), t.end()).size() == 3);
  CHECK(soup.points.size() == 1 + 5 + 5);
}

TEST_CASE("Parametric_grid_builder: removed cells leave a hole and no unused vertex", "[unit][shapes]")
{
  ReSy::Parametric_grid_builder b;
  const auto p = b.add_patch(4, 4, flat);
  for(int i = 1; i < 3; ++i)
    for(int j = 1; j < 3; ++j)
      b.remove_cell(p, i, j);
  ReSy::Triangle_soup soup;
  double error = 0.;
  REQUIRE(b.build(soup, error) == ReSy::Error_code::OK);
  CHECK(soup.triangles.size() == 2 * (16 - 4));
  CHECK(soup.points.size() == 25 - 1); // the hole's centre node is used by no triangle
  std::vector<bool> used(soup.points.size(), false);
  for(const auto& t : soup.triangles)
    for(auto v : t)
      used[v] = true;
  CHECK(std::count(used.begin(), used.end(), false) == 0);
}
