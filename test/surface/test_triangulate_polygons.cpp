// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/surface/triangulate_polygons.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <catch2/catch.hpp>

#include <array>
#include <map>
#include <utility>
#include <vector>

namespace {

/// each directed boundary edge of the polygons must be an edge of exactly one triangle, in the same
/// direction, and no triangle may run any edge the other way (the split keeps the orientation)
template <typename Polygons>
void check_orientation(const Polygons& polygons, const std::vector<std::array<std::size_t, 3>>& triangles)
{
  std::map<std::pair<std::size_t, std::size_t>, int> directed;
  for(const auto& t : triangles)
    for(int k = 0; k < 3; ++k)
      ++directed[{t[k], t[(k + 1) % 3]}];
  for(const auto& p : polygons)
    for(std::size_t k = 0; k < p.size(); ++k) {
      const std::size_t a = p[k], b = p[(k + 1) % p.size()];
      CHECK(directed[{a, b}] == 1);
      CHECK(directed[{b, a}] == 0);
    }
}

} // namespace

TEMPLATE_TEST_CASE("triangulate_polygons: quads along the shorter diagonal, larger polygons as fans, orientation kept",
                   "[unit]", CGAL::Simple_cartesian<double>, CGAL::Exact_predicates_exact_constructions_kernel)
{
  using Point = typename TestType::Point_3;
  // a long quad (0,1,2,3) whose diagonal 1-3 is the shorter, a square (4..7), a pentagon, a triangle
  const std::vector<Point> points = {{0, 0, 0}, {3, 0, 0}, {4, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1},
                                     {0, 1, 1}, {0, 0, 2}, {1, 0, 2}, {2, 1, 2}, {1, 2, 2}, {0, 1, 2}};
  const std::vector<std::vector<int>> polygons = {{0, 1, 2, 3}, {4, 5, 6, 7}, {8, 9, 10, 11, 12}, {0, 4, 8}};
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<std::size_t> polygon_of;
  REQUIRE(ReSy::triangulate_polygons(points, polygons, triangles, polygon_of) == ReSy::Error_code::OK);
  const std::vector<std::array<std::size_t, 3>> expected = {{1, 2, 3},  {3, 0, 1},   {4, 5, 6},   {4, 6, 7},
                                                            {8, 9, 10}, {8, 10, 11}, {8, 11, 12}, {0, 4, 8}};
  CHECK(triangles == expected);
  CHECK(polygon_of == std::vector<std::size_t>{0, 0, 1, 1, 2, 2, 2, 3});
  check_orientation(polygons, triangles);

  ReSy::Error_detail detail;
  CHECK(ReSy::triangulate_polygons(points, std::vector<std::vector<int>>{{0, 1, 2}, {0, 1, 13}}, triangles, polygon_of,
                                   ReSy::parameters::error_detail(detail)) ==
        ReSy::Error_code::ERROR_INDEX_OUT_OF_RANGE);
  CHECK(detail.message == "polygon 1 refers to point 13 but there are 13 points");
  CHECK(ReSy::triangulate_polygons(points, std::vector<std::vector<int>>{{0, 1, 2, 0}}, triangles, polygon_of) ==
        ReSy::Error_code::ERROR_DEGENERATE_POLYGON);
}
