// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/remesh/remesh_surface.h>

#include <ReSy/param/face_matchings.h>

#include <chrono>
#include <string>

namespace ReSy {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

} // namespace

Error_code remesh_surface(const Field_surface& surface, const Reflection_field& field, const Remesh_options& options,
                          Polygon_soup& output, Seamless_map& map, Remesh_report& report, Error_detail* detail)
{
  const auto start = Clock::now();
  report = Remesh_report();
  output = Polygon_soup();
  auto clock = Clock::now();
  Face_matchings matchings;
  if(const Error_code e = compute_face_matchings(surface, field, matchings, detail); e != Error_code::OK)
    return e;
  report.seconds_matchings = seconds_since(clock);
  clock = Clock::now();
  const Surface& base = surface.surface();
  const Corner_geometry geometry = corner_geometry(base);
  if(const Error_code e = compute_seamless_map(base, geometry, matchings, options.param, map, detail);
     e != Error_code::OK)
    return e;
  report.seconds_map = seconds_since(clock);
  if(!map.is_seamless())
    return internal::fail(Error_code::ERROR_NOT_CONVERGED, detail,
                          "the rounding did not reach an exactly seamless map (constraint residual " +
                              std::to_string(map.report.constraint_residual) + ")");
  report.target_edge_length = map.scale > 0. ? 1. / map.scale : 0.;
  clock = Clock::now();
  if(const Error_code e = extract_grid_mesh(base, geometry, map, options.extraction, output, report.mesh, detail);
     e != Error_code::OK)
    return e;
  report.seconds_extraction = seconds_since(clock);
  if(options.measure_distance) {
    clock = Clock::now();
    Surface_distance_options distance = options.distance;
    if(distance.spacing == 0.)
      distance.spacing = report.target_edge_length / 8.;
    Triangle_soup star;
    star_subdivision(output, star);
    if(const Error_code e = one_sided_hausdorff_distance(star, base.soup(), distance, report.distance, detail);
       e != Error_code::OK)
      return e;
    report.seconds_distance = seconds_since(clock);
  }
  report.seconds = seconds_since(start);
  return Error_code::OK;
}

} // namespace ReSy
