// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/surface/self_intersections.h>

#include "internal/triangle_intersection.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <chrono>
#include <vector>

namespace ReSy {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_3 = K::Point_3;
using Segment_3 = K::Segment_3;
using Triangle_3 = K::Triangle_3;

using internal::intersect;
using internal::make_simplex;
using internal::Simplex;

} // namespace

Self_intersection_report count_self_intersections(const Triangle_soup& soup)
{
  const auto start = std::chrono::steady_clock::now();
  std::vector<Point_3> points;
  points.reserve(soup.points.size());
  for(const auto& p : soup.points)
    points.emplace_back(p[0], p[1], p[2]);

  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
  std::vector<Simplex> simplices;
  std::vector<Box> boxes;
  simplices.reserve(soup.triangles.size());
  boxes.reserve(soup.triangles.size());
  for(std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const auto& t = soup.triangles[f];
    const Point_3 &a = points[t[0]], &b = points[t[1]], &c = points[t[2]];
    simplices.push_back(make_simplex(a, b, c));
    boxes.emplace_back(a.bbox() + b.bbox() + c.bbox(), f);
  }

  Self_intersection_report report;
  auto callback = [&](const Box& bx, const Box& by) {
    const auto& s = soup.triangles[bx.info()];
    const auto& t = soup.triangles[by.info()];
    for(auto i : s)
      for(auto j : t)
        if(i == j)
          return;
    if(intersect(simplices[bx.info()], simplices[by.info()]))
      ++report.intersecting_pairs;
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), callback);

  report.embedded = report.intersecting_pairs == 0;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

} // namespace ReSy
