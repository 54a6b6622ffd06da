// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Parameterization benchmark (issue 13): seamless integer-grid maps of klein-figure8 (smoothest
// 4-field) and of a torus (curvature-aligned 4-field) at about 10k and 50k triangles; time per
// stage, rounding steps, retries, flipped triangles, distortion. Standalone (RESY_BUILD_BENCHMARKS).
// Usage: bench_param [--small] [--faces-per-cell K] (--small: only the 10k meshes).
#include <ReSy/field/curvature_field.h>
#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/param/face_matchings.h>
#include <ReSy/param/seamless_map.h>
#include <ReSy/shapes/generate_shape.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

bool run(const char* shape, int resolution, bool curvature, ReSy::Param_rounding rounding, int stiffening,
         double faces_per_cell)
{
  ReSy::Triangle_soup soup;
  ReSy::Shape_info info;
  ReSy::Shape_options shape_options;
  shape_options.resolution = resolution;
  if(ReSy::generate_shape(shape, soup, info, shape_options) != ReSy::Error_code::OK)
    return false;
  std::shared_ptr<const ReSy::Field_surface> surface;
  if(ReSy::make_field_surface(soup, surface) != ReSy::Error_code::OK)
    return false;
  auto t = Clock::now();
  ReSy::Reflection_field field;
  if(curvature) {
    ReSy::Curvature_field_options options;
    ReSy::Curvature_field_report report;
    if(ReSy::compute_curvature_aligned_field(surface, options, field, report) != ReSy::Error_code::OK)
      return false;
  } else {
    ReSy::Field_options options;
    ReSy::Field_report report;
    if(ReSy::compute_smoothest_field(surface, options, field, report) != ReSy::Error_code::OK)
      return false;
  }
  const double field_seconds = since(t);
  t = Clock::now();
  ReSy::Face_matchings matchings;
  if(ReSy::compute_face_matchings(*surface, field, matchings) != ReSy::Error_code::OK)
    return false;
  const double matching_seconds = since(t);
  ReSy::Param_options options;
  options.rounding = rounding;
  options.stiffening_iterations = stiffening;
  options.target_faces = static_cast<std::size_t>(static_cast<double>(surface->number_of_faces()) / faces_per_cell);
  ReSy::Seamless_map map;
  ReSy::Error_detail detail;
  if(ReSy::compute_seamless_map(surface->surface(), ReSy::corner_geometry(surface->surface()), matchings, options, map,
                                &detail) != ReSy::Error_code::OK)
  {
    std::printf("%s: %s\n", shape, detail.message.c_str());
    return false;
  }
  const ReSy::Param_report& r = map.report;
  std::printf("| %s %s | %zu | %s%s | %zu | %zu | %.2f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.2f | %zu | "
              "%zu/%zu | %zu | %zu | %zu | %ld | %.2f | %.2f..%.2f | %s |\n",
              shape, curvature ? "curvature" : "smooth", surface->number_of_faces(),
              rounding == ReSy::Param_rounding::GREEDY ? "greedy" : "batch", stiffening > 0 ? "+stiff" : "",
              matchings.cones.size(), r.cut_edges, field_seconds, matching_seconds, r.seconds_setup,
              r.seconds_factorization, r.seconds_solve, r.seconds_rounding, r.seconds_validity,
              r.seconds + matching_seconds, r.integer_variables, r.rounding_steps, r.rounding_retries,
              r.flipped_triangles, r.winding_vertices, r.grid_points, r.grid_cells, r.max_conformal_distortion,
              r.min_area_ratio, r.max_area_ratio, map.is_seamless() ? "yes" : "NO");
  std::fflush(stdout);
  return true;
}

} // namespace

int main(int argc, char** argv)
{
  bool small = false;
  double faces_per_cell = 8.;
  for(int i = 1; i < argc; ++i) {
    if(std::strcmp(argv[i], "--small") == 0)
      small = true;
    else if(std::strcmp(argv[i], "--faces-per-cell") == 0 && i + 1 < argc)
      faces_per_cell = std::atof(argv[++i]);
  }
  std::printf(
      "| mesh | faces | rounding | cones | cut edges | field s | matchings s | setup s | factor s | solve s | rounding "
      "s | "
      "validity s | map total s | integers | steps/retries | flips | winding | grid points | cells | max conformal | "
      "area ratio | seamless "
      "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  bool ok = true;
  for(int resolution : {50, 112}) {
    if(small && resolution > 50)
      break;
    ok = run("klein-figure8", resolution, false, ReSy::Param_rounding::GREEDY, 0, faces_per_cell) && ok;
    ok = run("klein-figure8", resolution, false, ReSy::Param_rounding::GREEDY_BATCH, 0, faces_per_cell) && ok;
    ok = run("klein-figure8", resolution, false, ReSy::Param_rounding::GREEDY, 5, faces_per_cell) && ok;
    ok = run("torus", resolution, true, ReSy::Param_rounding::GREEDY, 0, faces_per_cell) && ok;
  }
  return ok ? 0 : 1;
}
