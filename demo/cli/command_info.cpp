// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy info [MESH...|FOLDER] [--json]: the topology report (one JSON line per mesh for several).
#include "cli_support.h"

#include <ReSy/repair/diagnose_welding.h>
#include <ReSy/surface/self_intersections.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

namespace resy_cli {
namespace {

// the meshes named on the command line, each folder replaced by its mesh files (sorted)
bool expand_folders(const std::vector<std::string>& names, std::vector<std::string>& meshes, int& exit_code)
{
  namespace fs = std::filesystem;
  for(const std::string& name : names) {
    std::error_code ec;
    if(name.empty() || name == standard_stream || !fs::is_directory(name, ec)) {
      meshes.push_back(name);
      continue;
    }
    std::vector<std::string> found;
    for(const auto& entry : fs::directory_iterator(name, ec))
      if(entry.is_regular_file(ec) && ReSy::format_from_extension(entry.path().string()) != ReSy::Mesh_format::UNKNOWN)
        found.push_back(entry.path().string());
    if(ec) {
      exit_code = fail(ReSy::Error_code::ERROR_CANNOT_OPEN_FILE, name, "cannot list the folder: " + ec.message());
      return false;
    }
    if(found.empty()) {
      exit_code =
          fail(ReSy::Error_code::ERROR_CANNOT_OPEN_FILE, name, "the folder holds no .off, .obj, .ply or .stl file");
      return false;
    }
    std::sort(found.begin(), found.end());
    meshes.insert(meshes.end(), found.begin(), found.end());
  }
  return true;
}

std::string display_name(const std::string& path)
{
  return path.empty() ? builtin_mesh_name : path == standard_stream ? "<stdin>" : path;
}

// one mesh: prints its report (or its error) and returns the exit code
int report_one(const std::string& path, bool json, bool check_intersections)
{
  const auto start = std::chrono::steady_clock::now();
  std::shared_ptr<const ReSy::Surface> surface;
  ReSy::Read_report read;
  Load_options load;
  // a triangle with a repeated vertex is reported as degenerate (doc/manual.md), not refused
  load.read.keep_repeated_vertex_triangles = true;
  int code = 0;
  if(!load_surface(path, surface, code, ReSy::Surface_requirements(), load, &read, nullptr))
    return code;
  progress("computing the topology of " + display_name(path));
  const ReSy::Topology_report report = ReSy::compute_topology_report(*surface);
  const ReSy::Weld_diagnosis welding = ReSy::diagnose_welding(*surface);
  // A closed non-orientable surface cannot be embedded in space, whatever the triangle test finds:
  // on a coarse mesh the intersections may lie only between triangles that share a vertex.
  bool closed_nonorientable = false;
  for(const auto& c : report.component_reports)
    closed_nonorientable = closed_nonorientable || (c.orientable == ReSy::Tristate::NO && c.boundary_loops == 0);
  ReSy::Self_intersection_report intersections;
  if(check_intersections) {
    progress("testing " + display_name(path) + " for self-intersections");
    intersections = ReSy::count_self_intersections(surface->soup());
  }
  progress_end();
  const bool embedded = intersections.intersecting_pairs == 0 && !closed_nonorientable;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string diagnosis = diagnose(report);
  if(welding.looks_unwelded)
    diagnosis += "; looks unwelded: " + std::to_string(welding.close_boundary_points) + " of its " +
                 std::to_string(welding.boundary_vertices) + " boundary vertices lie on top of others (run '" +
                 welding.suggestion + "')";

  if(json) {
    Json j;
    j["mesh"] = display_name(path);
    j["format"] = path.empty() ? "generated" : ReSy::format_name(read.format);
    j["triangulated_polygons"] = read.triangulated_polygons;
    merge_into(j, to_json(report));
    j["diagnosis"] = diagnosis;
    const auto& box = surface->bounding_box();
    j["bounding_box"] = {box[0], box[1], box[2], box[3], box[4], box[5]};
    j["byte_order_mark"] = read.byte_order_mark;
    j["ignored_trailing_records"] = read.ignored_trailing_records;
    j["ignored_trailing_bytes"] = read.ignored_trailing_bytes;
    j["repeated_vertex_triangles"] = read.repeated_vertex_triangles;
    j["boundary_vertices"] = welding.boundary_vertices;
    j["coincident_boundary_points"] = welding.coincident_boundary_points;
    j["close_boundary_points"] = welding.close_boundary_points;
    j["looks_unwelded"] = welding.looks_unwelded;
    j["weld_suggestion"] = welding.looks_unwelded ? Json(welding.suggestion) : Json(nullptr);
    if(check_intersections) {
      j["self_intersecting_pairs"] = intersections.intersecting_pairs;
      j["embedded"] = embedded;
      j["self_intersection_seconds"] = intersections.seconds;
    }
    j["seconds"] = seconds;
    print_json(j);
  } else {
    std::string text = to_text(report);
    const std::string old_line = "diagnosis:            " + diagnose(report) + "\n";
    if(const auto at = text.find(old_line); at != std::string::npos)
      text.replace(at, old_line.size(), "diagnosis:            " + diagnosis + "\n");
    std::cout << "mesh:                 " << display_name(path) << "\n" << text;
    if(read.ignored_trailing_records > 0 || read.ignored_trailing_bytes > 0)
      std::cout << "ignored after the data: " << read.ignored_trailing_records << " records, "
                << read.ignored_trailing_bytes << " bytes\n";
    if(check_intersections)
      std::cout << "self-intersections:   " << intersections.intersecting_pairs
                << " pairs of triangles sharing no vertex; " << (embedded ? "embedded" : "not embedded")
                << (closed_nonorientable && intersections.intersecting_pairs == 0
                        ? " (a closed non-orientable surface never is)"
                        : "")
                << "\n";
  }
  return 0;
}

int run_info(const std::vector<std::string>& args)
{
  po::options_description options("resy info [MESH...|FOLDER] [options]; without MESH the built-in Klein bottle");
  options.add_options()("help,h", "show this help")(
      "mesh", po::value<std::vector<std::string>>(),
      "input meshes (OFF, OBJ, PLY, STL), folders of them, or - (standard input, with --format)")(
      "format", po::value<std::string>(), "the format of a mesh read from -: off, obj, ply or stl")(
      "json", "print one JSON object on stdout (one line per mesh when there are several)")(
      "self-intersections",
      "count intersecting triangle pairs (exact predicates) and report whether the surface is embedded");
  po::positional_options_description positional;
  positional.add("mesh", -1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "info", code))
    return code;
  std::vector<std::string> meshes;
  if(!expand_folders(vm.count("mesh") ? vm["mesh"].as<std::vector<std::string>>() : std::vector<std::string>{""},
                     meshes, code))
    return code;
  const bool json = vm.count("json") > 0;
  const bool several = meshes.size() > 1;
  state().json_lines = json && several;
  int first_failure = 0;
  for(std::size_t i = 0; i < meshes.size(); ++i) {
    if(several && !json && i > 0)
      std::cout << "\n";
    const int result = report_one(meshes[i], json, vm.count("self-intersections") > 0);
    if(result != 0 && first_failure == 0)
      first_failure = result;
  }
  return first_failure;
}

const Registration registration({"info", "topology report: chi, orientability, seams, non-manifold parts", run_info});

} // namespace
} // namespace resy_cli
