// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy param [MESH] [--field F | -N 4|6 --method smooth|curvature] [--scale H | --faces N]
//            [--rounding greedy|batch] [--stiffening K] [-o OUT.obj] [--picture OUT.png] [--json]:
// a seamless integer-grid map with reflection transitions (doc/param.md).
#include "field_cli_support.h"

#include <ReSy/field/curvature_field.h>
#include <ReSy/param/face_matchings.h>
#include <ReSy/param/grid_lines.h>
#include <ReSy/param/seamless_map.h>
#include <ReSy/render/render_surface.h>

#include <chrono>
#include <cmath>
#include <iostream>

namespace resy_cli {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

bool ends_with(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// the surface shaded by its display section, the grid lines u (dark red), v (dark blue) and for
// N = 6 the third family (dark green) drawn over it, and the cones as dots
ReSy::Error_code draw_picture(const std::string& path, const ReSy::Surface& surface, const ReSy::Seamless_map& map,
                              const ReSy::Face_matchings& matchings, int size, ReSy::Error_detail& detail)
{
  std::vector<ReSy::Grid_line_segment> segments;
  if(const auto e = ReSy::compute_grid_lines(surface, ReSy::corner_geometry(surface), map, segments, &detail);
     e != ReSy::Error_code::OK)
    return e;
  const ReSy::Section section = ReSy::display_section(surface);
  ReSy::Render_options options;
  options.width = options.height = size;
  options.front_color = {235, 225, 205, 255};
  options.back_color = {200, 215, 235, 255};
  ReSy::Surface_renderer renderer(surface, section, options);
  if(const auto e = renderer.rasterize(); e != ReSy::Error_code::OK)
    return e;
  const ReSy::Color_rgba8 colors[3] = {{150, 20, 20, 255}, {20, 40, 160, 255}, {20, 120, 40, 255}};
  for(const auto& s : segments) {
    ReSy::Render_polyline line;
    line.points = {s.a, s.b};
    line.color = colors[s.family % 3];
    line.width = 1.5;
    renderer.add_polyline(std::move(line));
  }
  for(std::uint32_t v : matchings.cones) {
    ReSy::Render_marker marker;
    marker.position = surface.points()[v];
    marker.color =
        matchings.vertex_numerator[v] > 0 ? ReSy::Color_rgba8{220, 30, 30, 255} : ReSy::Color_rgba8{30, 60, 220, 255};
    marker.radius = 4.;
    renderer.add_marker(marker);
  }
  ReSy::Image image;
  if(const auto e = renderer.finish(image); e != ReSy::Error_code::OK)
    return e;
  return ReSy::write_png(path, image);
}

Json report_json(const std::string& mesh, const std::string& method, const ReSy::Field_surface& surface,
                 const ReSy::Face_matchings& matchings, const ReSy::Seamless_map& map)
{
  const ReSy::Param_report& r = map.report;
  Json j;
  j["mesh"] = mesh;
  j["method"] = method;
  j["n"] = matchings.n;
  j["vertices"] = surface.number_of_used_vertices();
  j["faces"] = surface.number_of_faces();
  j["euler_characteristic"] = matchings.euler_characteristic;
  Json cones = Json::array();
  for(std::uint32_t v : matchings.cones)
    cones.push_back({{"vertex", v}, {"index_numerator", matchings.vertex_numerator[v]}});
  j["cones"] = cones;
  j["index_sum_numerator"] = matchings.numerator_sum;
  j["scale"] = r.scale;
  j["cut_edges"] = r.cut_edges;
  j["seam_edges"] = r.seam_edges;
  j["reflection_transitions"] = r.reflection_transitions;
  j["branches"] = r.branches;
  j["integer_variables"] = r.integer_variables;
  j["constraint_rows"] = r.constraint_rows;
  j["rounding_steps"] = r.rounding_steps;
  j["rounding_retries"] = r.rounding_retries;
  j["rounding_failures"] = r.rounding_failures;
  j["lattice_rounding"] = r.lattice_rounding;
  j["constraint_residual"] = r.constraint_residual;
  j["seamless_error"] = r.seamless_error;
  j["seamless"] = map.is_seamless();
  j["max_translation_fraction"] = r.max_translation_fraction;
  j["flipped_triangles"] = r.flipped_triangles;
  j["degenerate_triangles"] = r.degenerate_triangles;
  j["winding_vertices"] = r.winding_vertices;
  j["uv_area"] = r.uv_area;
  j["uv_area_exact"] = r.uv_area_exact;
  j["grid_cells"] = r.grid_cells;
  j["grid_points"] = r.grid_points;
  j["max_conformal_distortion"] =
      std::isfinite(r.max_conformal_distortion) ? Json(r.max_conformal_distortion) : Json(nullptr);
  j["min_area_ratio"] = r.min_area_ratio;
  j["max_area_ratio"] = r.max_area_ratio;
  j["energy"] = r.energy;
  j["relaxed_energy"] = r.relaxed_energy;
  j["stiffening_iterations"] = r.stiffening_iterations;
  j["seconds_setup"] = r.seconds_setup;
  j["seconds_solve"] = r.seconds_solve;
  j["seconds_factorization"] = r.seconds_factorization;
  j["seconds_rounding"] = r.seconds_rounding;
  j["seconds_validity"] = r.seconds_validity;
  return j;
}

int run_param(const std::vector<std::string>& args)
{
  po::options_description options("resy param [MESH] [options]; without MESH the built-in Klein bottle");
  options.add_options()("help,h", "show this help")("mesh", po::value<std::string>()->default_value(""),
                                                    "input mesh (closed)")(
      "field", po::value<std::string>(), "a field file written by resy field (instead of computing one)")(
      "symmetry,N", po::value<int>(), "symmetry order: 4 (quads) or 6 (triangles); default 4")(
      "method", po::value<std::string>()->default_value("smooth"),
      "field to compute: smooth or curvature")("scale", po::value<double>(), "grid lines per unit length")(
      "faces", po::value<std::size_t>(), "wanted number of grid cells (default: one per 8 triangles)")(
      "rounding", po::value<std::string>()->default_value("greedy"),
      "greedy or batch")("batch-threshold", po::value<double>()->default_value(0.1),
                         "batch: round at once what is this close to an integer")(
      "stiffening", po::value<int>()->default_value(5),
      "at most K re-solves stiffening flipped triangles (integers kept)")(
      "output,o", po::value<std::string>(), "write the mesh with one vt per corner (.obj)")(
      "picture", po::value<std::string>(),
      "draw the grid lines on the surface (.png)")("size", po::value<int>()->default_value(800),
                                                   "picture size in pixels")("json", "print one JSON object on stdout");
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "param", code))
    return code;
  const auto start = Clock::now();
  const std::string path = vm["mesh"].as<std::string>();
  const std::string mesh_name = path.empty() ? builtin_mesh_name : path;
  const std::string method = vm["method"].as<std::string>(), rounding = vm["rounding"].as<std::string>();
  if(method != "smooth" && method != "curvature")
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--method",
                "must be 'smooth' or 'curvature', not '" + method + "'");
  if(rounding != "greedy" && rounding != "batch")
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--rounding",
                "must be 'greedy' or 'batch', not '" + rounding + "'");
  if(vm.count("symmetry") && vm["symmetry"].as<int>() != 4 && vm["symmetry"].as<int>() != 6)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "-N", "seamless maps are made for N = 4 or N = 6");
  if(vm.count("scale") && vm.count("faces"))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--scale", "give --scale or --faces, not both");
  if(vm.count("scale") && !(vm["scale"].as<double>() > 0. && std::isfinite(vm["scale"].as<double>())))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--scale", "must be a positive number");
  if(vm.count("faces") && vm["faces"].as<std::size_t>() == 0)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--faces", "must be positive");
  if(vm["size"].as<int>() < 16 || vm["size"].as<int>() > 8192)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--size", "must be in [16, 8192]");
  for(const char* key : {"output", "picture"})
    if(vm.count(key)) {
      const std::string out = vm[key].as<std::string>();
      if(out == path || (vm.count("field") && out == vm["field"].as<std::string>()))
        return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, out, "the output would overwrite an input");
      if(std::string(key) == "output" ? !ends_with(out, ".obj") && !ends_with(out, ".OBJ")
                                      : !ends_with(out, ".png") && !ends_with(out, ".PNG"))
        return fail(ReSy::Error_code::ERROR_UNKNOWN_FORMAT, out,
                    std::string(key) == "output" ? "the map is written as .obj" : "the picture is written as .png");
    }
  if(vm.count("output") && vm.count("picture") && vm["output"].as<std::string>() == vm["picture"].as<std::string>())
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, vm["output"].as<std::string>(),
                "--output and --picture are the same file");

  std::shared_ptr<const ReSy::Field_surface> surface;
  if(!load_field_surface(path, surface, code))
    return code;
  ReSy::Error_detail detail;
  auto clock = Clock::now();
  ReSy::Reflection_field field;
  std::string source = method;
  if(method == "curvature" && !vm.count("field")) {
    ReSy::Curvature_field_options curvature;
    curvature.field.n = vm.count("symmetry") ? vm["symmetry"].as<int>() : 4;
    ReSy::Curvature_field_report curvature_report;
    if(const auto e = ReSy::compute_curvature_aligned_field(surface, curvature, field, curvature_report, &detail);
       e != ReSy::Error_code::OK)
      return fail(e, mesh_name, detail.message);
  } else if(!load_or_compute_field(vm, surface, field, source, code)) {
    return code;
  }
  if(field.symmetry() != 4 && field.symmetry() != 6)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, source, "seamless maps are made for N = 4 or N = 6");
  const double seconds_field = seconds_since(clock);
  clock = Clock::now();
  ReSy::Face_matchings matchings;
  if(const auto e = ReSy::compute_face_matchings(*surface, field, matchings, &detail); e != ReSy::Error_code::OK)
    return fail(e, mesh_name, detail.message);
  const double seconds_matchings = seconds_since(clock);

  ReSy::Param_options param;
  if(vm.count("scale"))
    param.scale = vm["scale"].as<double>();
  if(vm.count("faces"))
    param.target_faces = vm["faces"].as<std::size_t>();
  param.rounding = rounding == "batch" ? ReSy::Param_rounding::GREEDY_BATCH : ReSy::Param_rounding::GREEDY;
  param.batch_threshold = vm["batch-threshold"].as<double>();
  param.stiffening_iterations = vm["stiffening"].as<int>();
  ReSy::Seamless_map map;
  const ReSy::Surface& base = surface->surface();
  if(const auto e = ReSy::compute_seamless_map(base, ReSy::corner_geometry(base), matchings, param, map, &detail);
     e != ReSy::Error_code::OK)
    return fail(e, mesh_name, detail.message);
  const bool seamless = map.is_seamless();
  if(seamless && vm.count("output"))
    if(const auto e = ReSy::write_param_obj(vm["output"].as<std::string>(), base, map, &detail);
       e != ReSy::Error_code::OK)
      return fail(e, vm["output"].as<std::string>(), detail.message);
  if(seamless && vm.count("picture"))
    if(const auto e = draw_picture(vm["picture"].as<std::string>(), base, map, matchings, vm["size"].as<int>(), detail);
       e != ReSy::Error_code::OK)
      return fail(e, vm["picture"].as<std::string>(), detail.message);
  const ReSy::Param_report& r = map.report;
  if(r.flipped_triangles > 0)
    std::cerr << "resy param: warning: " << r.flipped_triangles << " flipped and " << r.degenerate_triangles
              << " degenerate uv triangles\n";
  if(vm.count("json")) {
    Json j = report_json(mesh_name, source, *surface, matchings, map);
    j["output"] = seamless && vm.count("output") ? Json(vm["output"].as<std::string>()) : Json(nullptr);
    j["picture"] = seamless && vm.count("picture") ? Json(vm["picture"].as<std::string>()) : Json(nullptr);
    j["seconds_field"] = seconds_field;
    j["seconds_matchings"] = seconds_matchings;
    j["seconds_map"] = r.seconds;
    j["seconds"] = seconds_since(start);
    print_json(j);
  } else {
    std::cout << "mesh:        " << mesh_name << " (" << surface->number_of_faces() << " faces, chi "
              << matchings.euler_characteristic << "), N = " << matchings.n << ", field " << source << "\n"
              << "cones:       " << matchings.cones.size() << ", cut edges " << r.cut_edges << " ("
              << r.reflection_transitions << " with reflections)\n"
              << "rounding:    " << r.integer_variables << " integer variables, " << r.rounding_steps << " steps, "
              << r.rounding_retries << " retries\n"
              << "map:         " << (seamless ? "exactly seamless" : "NOT seamless") << ", uv area " << r.uv_area_exact
              << ", " << r.grid_points << " grid points, " << r.flipped_triangles << " flipped triangles\n";
  }
  if(!seamless)
    return fail(ReSy::Error_code::ERROR_NOT_CONVERGED, mesh_name,
                "the rounding did not reach an exactly seamless map (constraint residual " +
                    std::to_string(r.constraint_residual) + ", seamless error " + std::to_string(r.seamless_error) +
                    "); nothing written");
  return 0;
}

const Registration registration({"param", "seamless integer-grid map with reflection transitions (quads or triangles)",
                                 run_param});

} // namespace
} // namespace resy_cli
