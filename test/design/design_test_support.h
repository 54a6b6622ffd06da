// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TEST_DESIGN_DESIGN_TEST_SUPPORT_H
#define RESY_TEST_DESIGN_DESIGN_TEST_SUPPORT_H

#include <ReSy/design/Edge_loop.h>
#include <ReSy/shapes/generate_shape.h>
#include <ReSy/shapes/parametric_surfaces.h>
#include <ReSy/surface/Surface.h>
#include <ReSy/surface/Topology_report.h>

#include "surface_of.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace design_test {

constexpr double pi = 3.14159265358979323846;

inline ReSy::Triangle_soup shape_soup(const std::string& name, int resolution)
{
  ReSy::Triangle_soup soup;
  ReSy::Shape_info info;
  ReSy::Shape_options options;
  options.resolution = resolution;
  REQUIRE(ReSy::generate_shape(name, soup, info, options) == ReSy::Error_code::OK);
  return soup;
}

/// the loop through the grid points `point(i)`, i = 0..count-1 (each snaps exactly to a vertex)
inline ReSy::Edge_loop grid_loop(const ReSy::Surface& surface, int count,
                                 const std::function<ReSy::Point_3d(int)>& point)
{
  std::vector<ReSy::Point_3d> points;
  for(int i = 0; i < count; ++i)
    points.push_back(point(i));
  ReSy::Edge_loop loop;
  ReSy::Loop_build_report build;
  ReSy::Error_detail detail;
  const ReSy::Error_code code =
      ReSy::make_loop_from_points(surface, points, loop, ReSy::Loop_options(), &build, &detail);
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  for(double d : build.snap_distances)
    REQUIRE(d < 1e-12); // the grid points are vertices
  REQUIRE(build.joined_segments == 0);
  return loop;
}

/// the latitude row j of the sphere of `generate_shape("sphere", n)` (grid 2n x n, rows of colatitude pi j / n)
inline ReSy::Edge_loop sphere_latitude(const ReSy::Surface& surface, int n, int j)
{
  return grid_loop(surface, 2 * n, [&](int i) { return ReSy::sphere_point(2. * pi * i / (2 * n), pi * j / n); });
}

/// the same loop with renumbered vertices (after a soup's vertices were permuted by `map`)
inline ReSy::Edge_loop renumbered(const ReSy::Edge_loop& loop, const std::vector<std::uint32_t>& map)
{
  ReSy::Edge_loop out;
  for(auto v : loop.vertices)
    out.vertices.push_back(map[v]);
  return out;
}

inline bool is_orientable(const ReSy::Topology_report& r) { return r.orientable == ReSy::Tristate::YES; }

} // namespace design_test

#endif // RESY_TEST_DESIGN_DESIGN_TEST_SUPPORT_H
