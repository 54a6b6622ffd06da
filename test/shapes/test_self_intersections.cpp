// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/surface/self_intersections.h>

#include <ReSy/shapes/generate_shape.h>

#include <catch2/catch.hpp>

#include <string>

namespace {

ReSy::Triangle_soup shape(const std::string& name, int resolution)
{
  ReSy::Triangle_soup soup;
  ReSy::Shape_info info;
  ReSy::Shape_options options;
  options.resolution = resolution;
  REQUIRE(ReSy::generate_shape(name, soup, info, options) == ReSy::Error_code::OK);
  return soup;
}

} // namespace

TEST_CASE("count_self_intersections: two crossing triangles are one pair", "[unit][surface]")
{
  ReSy::Triangle_soup soup;
  // a triangle in z = 0 and one in x = 0.25 piercing it
  soup.points = {{0., 0., 0.}, {1., 0., 0.}, {0., 1., 0.}, {0.25, 0.25, -1.}, {0.25, 0.25, 1.}, {0.25, -1., 0.5}};
  soup.triangles = {{0, 1, 2}, {3, 4, 5}};
  auto r = ReSy::count_self_intersections(soup);
  CHECK(r.intersecting_pairs == 1);
  CHECK_FALSE(r.embedded);
  CHECK(r.seconds >= 0.);

  // moved away, the same triangles are disjoint
  for(int v = 3; v < 6; ++v)
    soup.points[static_cast<std::size_t>(v)][0] += 2.;
  r = ReSy::count_self_intersections(soup);
  CHECK(r.intersecting_pairs == 0);
  CHECK(r.embedded);
}

TEST_CASE("count_self_intersections: neighbours and touching triangles", "[unit][surface]")
{
  ReSy::Triangle_soup soup;
  // two triangles sharing a vertex index and folded through each other are not counted
  soup.points = {{0., 0., 0.}, {1., 0., 0.}, {0., 1., 0.}, {0.2, 0.2, -1.}, {0.2, 0.2, 1.}};
  soup.triangles = {{0, 1, 2}, {0, 3, 4}};
  CHECK(ReSy::count_self_intersections(soup).intersecting_pairs == 0);
  // a separate triangle whose corner touches the first one's interior counts (touching is intersecting)
  soup.points.push_back({0.3, 0.3, 0.});
  soup.points.push_back({0.3, 0.3, 1.});
  soup.points.push_back({0.3, 1.3, 1.});
  soup.triangles = {{0, 1, 2}, {5, 6, 7}};
  CHECK(ReSy::count_self_intersections(soup).intersecting_pairs == 1);
  // a degenerate (collinear) triangle piercing the first is tested as a segment
  soup.points.push_back({0.3, 0.3, 2.});
  soup.points[7] = {0.3, 0.3, -1.};
  soup.triangles = {{0, 1, 2}, {7, 6, 8}};
  CHECK(ReSy::count_self_intersections(soup).intersecting_pairs == 1);
  // duplicated positions under different indices touch
  soup.points.push_back({0., 0., 0.});
  soup.points.push_back({-1., 0., 0.});
  soup.points.push_back({0., -1., 0.});
  soup.triangles = {{0, 1, 2}, {9, 10, 11}};
  CHECK(ReSy::count_self_intersections(soup).intersecting_pairs == 1);
}

TEST_CASE("count_self_intersections: embedded shapes have none", "[unit][surface][shapes]")
{
  for(const char* name : {"sphere", "torus", "disk", "cylinder", "mobius", "genus", "torus-knot", "mobius-knot"})
    for(int n : {8, 16, 33}) {
      INFO(name << " resolution " << n);
      const auto r = ReSy::count_self_intersections(shape(name, n));
      CHECK(r.intersecting_pairs == 0);
      CHECK(r.embedded);
    }
}

TEST_CASE("count_self_intersections: closed non-orientable shapes meet themselves",
          "[unit][surface][shapes][nonorientable]")
{
  // A closed non-orientable surface cannot be embedded in R³, so every generator must self-intersect.
  for(const char* name : {"klein-figure8", "klein-bottle", "boy", "boy-bryant-kusner", "roman", "cross-cap"})
    for(int n : {8, 16, 33}) {
      INFO(name << " resolution " << n);
      const auto r = ReSy::count_self_intersections(shape(name, n));
      CHECK(r.intersecting_pairs > 0);
      CHECK_FALSE(r.embedded);
    }
}

TEST_CASE("count_self_intersections: agrees with Shape_info::immersion", "[unit][surface][shapes]")
{
  for(const auto& name : ReSy::shape_names())
    for(int n : {8, 21}) {
      ReSy::Triangle_soup soup;
      ReSy::Shape_info info;
      ReSy::Shape_options options;
      options.resolution = n;
      REQUIRE(ReSy::generate_shape(name, soup, info, options) == ReSy::Error_code::OK);
      INFO(name << " resolution " << n);
      CHECK(ReSy::count_self_intersections(soup).embedded == !info.immersion);
    }
}

TEST_CASE("count_self_intersections: more intersecting pairs at higher resolution", "[unit][surface][shapes]")
{
  // The double curve is crossed by about n triangles per unit length, so the count grows with n.
  for(const char* name : {"klein-figure8", "klein-bottle", "boy"}) {
    INFO(name);
    const auto coarse = ReSy::count_self_intersections(shape(name, 8)).intersecting_pairs;
    const auto fine = ReSy::count_self_intersections(shape(name, 32)).intersecting_pairs;
    CHECK(fine > 2 * coarse);
  }
}

TEST_CASE("count_self_intersections: a 50k-triangle Klein bottle", "[unit][surface][shapes]")
{
  const auto soup = shape("klein-bottle", 112);
  REQUIRE(soup.triangles.size() == 50176);
  const auto r = ReSy::count_self_intersections(soup);
  CHECK(r.intersecting_pairs > 0);
  CHECK(r.seconds < 30.); // about 0.12 s on the 2-core reference machine
}
