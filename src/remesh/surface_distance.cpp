// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/remesh/surface_distance.h>

#include "internal/geometry.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace ReSy {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangles = std::vector<Kernel::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

bool is_proper(const Triangle_indices& t) { return t[0] != t[1] && t[1] != t[2] && t[2] != t[0]; }

Kernel::Point_3 point(const Point_3d& p) { return {p[0], p[1], p[2]}; }

} // namespace

Error_code one_sided_hausdorff_distance(const Triangle_soup& from, const Triangle_soup& to,
                                        const Surface_distance_options& options, Surface_distance_report& report,
                                        Error_detail* detail)
{
  const auto start = std::chrono::steady_clock::now();
  report = Surface_distance_report();
  if(!(options.spacing >= 0.) || !std::isfinite(options.spacing))
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the sample spacing must be a finite number >= 0");
  Triangles targets;
  for(const auto& t : to.triangles)
    if(is_proper(t)) {
      const Kernel::Triangle_3 triangle(point(to.points[t[0]]), point(to.points[t[1]]), point(to.points[t[2]]));
      if(!triangle.is_degenerate())
        targets.push_back(triangle);
    }
  double edge_sum = 0.;
  std::size_t edge_count = 0;
  for(const auto& t : from.triangles)
    if(is_proper(t))
      for(int k = 0; k < 3; ++k) {
        edge_sum += internal::distance(from.points[t[k]], from.points[t[(k + 1) % 3]]);
        ++edge_count;
      }
  if(targets.empty() || edge_count == 0)
    return internal::fail(Error_code::ERROR_EMPTY_MESH, detail, "a surface distance needs triangles on both sides");
  report.spacing = options.spacing > 0. ? options.spacing : edge_sum / static_cast<double>(edge_count) / 10.;
  Tree tree(targets.begin(), targets.end());
  tree.accelerate_distance_queries();
  double sum = 0.;
  for(const auto& t : from.triangles) {
    if(!is_proper(t))
      continue;
    const Point_3d &a = from.points[t[0]], &b = from.points[t[1]], &c = from.points[t[2]];
    const double longest = std::max({internal::distance(a, b), internal::distance(b, c), internal::distance(c, a)});
    // k subdivisions per side: neighbouring samples at most longest / k apart
    std::size_t k = static_cast<std::size_t>(std::ceil(longest / report.spacing));
    k = std::max<std::size_t>(
        1,
        std::min(k, static_cast<std::size_t>(std::sqrt(2. * static_cast<double>(options.max_samples_per_triangle)))));
    for(std::size_t i = 0; i <= k; ++i)
      for(std::size_t j = 0; i + j <= k; ++j) {
        const double u = static_cast<double>(i) / static_cast<double>(k),
                     v = static_cast<double>(j) / static_cast<double>(k);
        Point_3d p;
        for(int d = 0; d < 3; ++d)
          p[d] = (1. - u - v) * a[d] + u * b[d] + v * c[d];
        const double distance = std::sqrt(CGAL::to_double(tree.squared_distance(point(p))));
        report.max_distance = std::max(report.max_distance, distance);
        sum += distance;
        ++report.samples;
      }
  }
  report.mean_distance = sum / static_cast<double>(report.samples);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return Error_code::OK;
}

} // namespace ReSy
