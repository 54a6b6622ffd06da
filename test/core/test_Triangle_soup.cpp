// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/Triangle_soup.h>

#include <catch2/catch.hpp>

TEST_CASE("Triangle_soup: keeps points and stored vertex orders as given", "[unit][core]")
{
  ReSy::Triangle_soup soup;
  CHECK(soup.number_of_points() == 0);
  CHECK(soup.number_of_triangles() == 0);
  soup.points = {{0., 0., 0.}, {1., 0., 0.}, {0., 1., 0.}};
  soup.triangles = {{0, 2, 1}};
  CHECK(soup.number_of_points() == 3);
  CHECK(soup.number_of_triangles() == 1);
  CHECK(soup.triangles[0] == ReSy::Triangle_indices{0, 2, 1});
}
