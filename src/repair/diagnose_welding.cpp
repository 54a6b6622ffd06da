// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/repair/diagnose_welding.h>

#include "repair/repair_steps.h"

#include <cmath>
#include <sstream>
#include <vector>

namespace ReSy {

namespace {

// the number of points that disappear when the points closer than `distance` are merged
std::size_t merges(const std::vector<Point_3d>& points, double distance)
{
  std::vector<std::uint32_t> point_class, representative;
  internal::weld_points(points, distance, point_class, representative);
  return points.size() - representative.size();
}

} // namespace

Weld_diagnosis diagnose_welding(const Surface& surface, double relative_tolerance)
{
  Weld_diagnosis d;
  d.used_vertices = surface.number_of_used_vertices();
  d.tolerance = relative_tolerance;
  const Soup_connectivity& connectivity = surface.connectivity();
  std::vector<char> on_boundary(surface.number_of_vertices(), 0);
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e)
    if(connectivity.is_boundary_edge(e)) {
      const auto ends = connectivity.edge_vertices(e);
      on_boundary[ends.first] = on_boundary[ends.second] = 1;
    }
  std::vector<Point_3d> points;
  for(std::uint32_t v = 0; v < on_boundary.size(); ++v)
    if(on_boundary[v])
      points.push_back(surface.points()[v]);
  d.boundary_vertices = points.size();
  if(points.size() < 2)
    return d;
  const auto& box = surface.bounding_box();
  const double diagonal = std::hypot(box[3] - box[0], box[4] - box[1], box[5] - box[2]);
  d.coincident_boundary_points = merges(points, 0.);
  const double distance = relative_tolerance * diagonal;
  d.close_boundary_points =
      std::isfinite(distance) && distance > 0. ? merges(points, distance) : d.coincident_boundary_points;
  const std::size_t found = d.close_boundary_points;
  d.looks_unwelded = found >= 2 && 10 * found >= d.boundary_vertices;
  if(d.looks_unwelded) {
    std::ostringstream s;
    if(d.coincident_boundary_points > 0)
      s << "resy repair"; // the default weld merges exactly equal points
    else
      s << "resy repair --weld-tolerance " << relative_tolerance;
    d.suggestion = s.str();
  }
  return d;
}

} // namespace ReSy
