// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy info MESH [--json]: the topology report.
#include "cli_support.h"

#include <ReSy/surface/self_intersections.h>

#include <chrono>
#include <iostream>

namespace resy_cli {
namespace {

int run_info(const std::vector<std::string>& args)
{
  po::options_description options("resy info [MESH] [options]; without MESH the built-in Klein bottle");
  options.add_options()("help,h", "show this help")("mesh", po::value<std::string>()->default_value(""), "input mesh (OFF, OBJ, PLY, STL)")(
    "json", "print one JSON object on stdout")(
    "self-intersections", "count intersecting triangle pairs (exact predicates) and report whether the surface is embedded");
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "info", code))
    return code;
  const std::string path = vm["mesh"].as<std::string>();

  const auto start = std::chrono::steady_clock::now();
  std::shared_ptr<const ReSy::Surface> surface;
  ReSy::Read_report read;
  if(!load_surface(path, surface, code, ReSy::Surface_requirements(), &read))
    return code;
  const ReSy::Topology_report report = ReSy::compute_topology_report(*surface);
  // A closed non-orientable surface cannot be embedded in space, whatever the triangle test finds:
  // on a coarse mesh the intersections may lie only between triangles that share a vertex.
  bool closed_nonorientable = false;
  for(const auto& c : report.component_reports)
    closed_nonorientable = closed_nonorientable || (c.orientable == ReSy::Tristate::NO && c.boundary_loops == 0);
  ReSy::Self_intersection_report intersections;
  const bool check_intersections = vm.count("self-intersections") > 0;
  if(check_intersections)
    intersections = ReSy::count_self_intersections(surface->soup());
  const bool embedded = intersections.intersecting_pairs == 0 && !closed_nonorientable;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if(vm.count("json")) {
    Json j;
    j["mesh"] = path.empty() ? builtin_mesh_name : path;
    j["format"] = path.empty() ? "generated" : ReSy::format_name(read.format);
    j["triangulated_polygons"] = read.triangulated_polygons;
    merge_into(j, to_json(report));
    if(check_intersections) {
      j["self_intersecting_pairs"] = intersections.intersecting_pairs;
      j["embedded"] = embedded;
      j["self_intersection_seconds"] = intersections.seconds;
    }
    j["seconds"] = seconds;
    print_json(j);
  } else {
    std::cout << "mesh:                 " << (path.empty() ? builtin_mesh_name : path) << "\n" << to_text(report);
    if(check_intersections)
      std::cout << "self-intersections:   " << intersections.intersecting_pairs << " pairs of triangles sharing no vertex; "
                << (embedded ? "embedded" : "not embedded")
                << (closed_nonorientable && intersections.intersecting_pairs == 0 ? " (a closed non-orientable surface never is)" : "")
                << "\n";
  }
  return 0;
}

const Registration registration({"info", "topology report: chi, orientability, seams, non-manifold parts", run_info});

} // namespace
} // namespace resy_cli
