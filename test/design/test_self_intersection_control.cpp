// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/design/self_intersection_control.h>

#include <ReSy/surface/Section.h>
#include <ReSy/surface/Surface.h>
#include <ReSy/surface/self_intersections.h>

#include "design_test_support.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <algorithm>

TEST_CASE("find_intersecting_pairs: the pairs phase 1 counts, and the subset pass finds the same ones",
          "[design][unit][nonorientable]")
{
  for(const char* shape : {"klein-figure8", "boy", "cross-cap", "torus", "sphere"}) {
    const ReSy::Triangle_soup soup = design_test::shape_soup(shape, 12);
    std::vector<ReSy::Face_pair> pairs;
    ReSy::find_intersecting_pairs(soup.points, soup.triangles, pairs);
    INFO(shape);
    CHECK(pairs.size() == ReSy::count_self_intersections(soup).intersecting_pairs);
    CHECK(std::is_sorted(pairs.begin(), pairs.end()));
    // flag every other triangle: the subset pass lists exactly the pairs touching a flagged one
    std::vector<std::uint8_t> subset(soup.triangles.size(), 0);
    for(std::size_t f = 0; f < subset.size(); f += 2)
      subset[f] = 1;
    std::vector<ReSy::Face_pair> some, expected;
    ReSy::find_intersecting_pairs(soup.points, soup.triangles, some, &subset);
    for(const auto& q : pairs)
      if(subset[q.first] || subset[q.second])
        expected.push_back(q);
    CHECK(some == expected);
    std::vector<std::uint8_t> all(soup.triangles.size(), 1), none(soup.triangles.size(), 0);
    CHECK(ReSy::count_pairs_outside(pairs, all) == 0);
    CHECK(ReSy::count_pairs_outside(pairs, none) == pairs.size());
  }
}

TEST_CASE("double_curve_segments: each segment lies on both of its triangles", "[design][unit][nonorientable]")
{
  const ReSy::Triangle_soup soup = design_test::shape_soup("klein-figure8", 12);
  std::vector<ReSy::Double_curve_segment> segments;
  ReSy::double_curve_segments(soup, segments);
  REQUIRE(!segments.empty());
  auto distance_to_plane = [&](const ReSy::Point_3d& p, std::uint32_t f) {
    const auto& t = soup.triangles[f];
    const auto &a = soup.points[t[0]], &b = soup.points[t[1]], &c = soup.points[t[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    return std::abs((p[0] - a[0]) * n[0] + (p[1] - a[1]) * n[1] + (p[2] - a[2]) * n[2]) / l;
  };
  for(const auto& s : segments)
    for(const auto& e : s.ends) {
      CHECK(distance_to_plane(e, s.faces.first) < 1e-9);
      CHECK(distance_to_plane(e, s.faces.second) < 1e-9);
    }
  ReSy::double_curve_segments(design_test::shape_soup("torus", 12), segments);
  CHECK(segments.empty());
}

TEST_CASE("faces_near_seam, faces_near_double_curve and the curve-seam distance", "[design][unit][nonorientable]")
{
  const auto klein = ReSy_test::surface_of(design_test::shape_soup("klein-figure8", 12));
  const ReSy::Section stored(klein->number_of_faces());
  const auto near0 = ReSy::faces_near_seam(*klein, stored, 0), near2 = ReSy::faces_near_seam(*klein, stored, 2);
  const auto count = [](const std::vector<std::uint8_t>& v) { return std::count(v.begin(), v.end(), 1); };
  CHECK(count(near0) == 2 * static_cast<long>(stored.number_of_seam_edges(
                                klein->connectivity()))); // a seam edge has two triangles (here no two share one)
  CHECK(count(near2) > count(near0));
  for(std::size_t f = 0; f < near0.size(); ++f)
    if(near0[f])
      CHECK(near2[f]);
  const auto curve = ReSy::faces_near_double_curve(*klein, 0);
  CHECK(count(curve) > 0);
  const ReSy::Curve_seam_distance d = ReSy::double_curve_seam_distance(*klein, stored);
  CHECK(d.curve_segments > 0);
  CHECK(d.seam_edges == stored.number_of_seam_edges(klein->connectivity()));
  CHECK(d.hausdorff >= d.curve_to_seam_max);
  CHECK(d.curve_to_seam_mean <= d.curve_to_seam_max);
  CHECK(d.hausdorff < d.bounding_diagonal);
  // an embedded torus has no double curve: distances to nothing are infinite from the seam side only
  const auto torus = ReSy_test::surface_of(design_test::shape_soup("torus", 8));
  const auto e = ReSy::double_curve_seam_distance(*torus, ReSy::Section(torus->number_of_faces()));
  CHECK(e.curve_segments == 0);
  CHECK(e.seam_edges == 0);
  CHECK(e.hausdorff == 0.);
}
