// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy loop [MESH] --points FILE | --vertices a,b,c | --loop L [-o LOOP] [--json]: make a loop and report its kind.
#include "cli_support.h"
#include "design_cli_support.h"

#include <ReSy/design/Edge_loop.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

namespace resy_cli {
namespace {

bool read_points(const std::string& path, std::vector<ReSy::Point_3d>& points, int& exit_code)
{
  std::ifstream in(path);
  if(!in) {
    exit_code = fail(ReSy::Error_code::ERROR_CANNOT_OPEN_FILE, path);
    return false;
  }
  std::string line;
  for(std::size_t number = 1; std::getline(in, line); ++number) {
    std::string s = line.substr(0, line.find('#'));
    for(char& c : s)
      if(c == ',')
        c = ' ';
    std::istringstream words(s);
    std::vector<double> x;
    std::string w;
    while(words >> w) {
      char* end = nullptr;
      const double v = std::strtod(w.c_str(), &end);
      if(!end || *end != '\0') {
        exit_code = fail(ReSy::Error_code::ERROR_MALFORMED_FILE, path,
                         "line " + std::to_string(number) + ": '" + w + "' is not a number");
        return false;
      }
      x.push_back(v);
    }
    if(x.empty())
      continue;
    if(x.size() != 3) {
      exit_code = fail(ReSy::Error_code::ERROR_MALFORMED_FILE, path,
                       "line " + std::to_string(number) + ": a point needs x y z");
      return false;
    }
    points.push_back({x[0], x[1], x[2]});
  }
  return true;
}

int run_loop(const std::vector<std::string>& args)
{
  po::options_description options(
      "resy loop [MESH] --points FILE | --vertices a,b,c,... | --loop L [-o LOOP] [options]");
  options.add_options()("help,h", "show this help")("mesh", po::value<std::string>()->default_value(""), "input mesh")(
      "points", po::value<std::string>(), "a file of points x y z, one per line: each snaps to the nearest vertex")(
      "vertices", po::value<std::string>(),
      "vertex ids in loop order (ids that are not adjacent are joined by shortest paths)")(
      "loop", po::value<std::string>(),
      "classify an existing loop file")("exact", "refuse consecutive ids that share no edge instead of joining them")(
      "output,o", po::value<std::string>(),
      "write the loop file (the viewer's RESY_LOOP 1 format)")("json", "print one JSON object on stdout");
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "loop", code))
    return code;
  const int sources = static_cast<int>(vm.count("points") + vm.count("vertices") + vm.count("loop"));
  if(sources != 1) {
    std::cerr << "resy loop: give exactly one of --points, --vertices, --loop\n" << options;
    return usage_exit_code;
  }
  const std::string path = vm["mesh"].as<std::string>();
  const std::string output = vm.count("output") ? vm["output"].as<std::string>() : std::string();
  ReSy::Error_detail detail;
  if(!output.empty()) {
    std::vector<std::string> inputs{path};
    for(const char* key : {"points", "loop"})
      if(vm.count(key))
        inputs.push_back(vm[key].as<std::string>());
    if(ReSy::check_output_path(output, inputs, &detail) != ReSy::Error_code::OK)
      return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, output, detail.message);
  }
  std::shared_ptr<const ReSy::Surface> surface;
  if(!load_surface(path, surface, code))
    return code;

  ReSy::Edge_loop loop;
  ReSy::Loop_build_report build;
  ReSy::Loop_options loop_options;
  loop_options.join_with_shortest_paths = vm.count("exact") == 0;
  ReSy::Error_code status = ReSy::Error_code::OK;
  std::vector<ReSy::Point_3d> points;
  if(vm.count("points")) {
    if(!read_points(vm["points"].as<std::string>(), points, code))
      return code;
    status = ReSy::make_loop_from_points(*surface, points, loop, loop_options, &build, &detail);
  } else if(vm.count("vertices")) {
    std::vector<std::uint32_t> ids;
    if(!design_cli::parse_ids(vm["vertices"].as<std::string>(), ids))
      return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--vertices", "expected comma-separated vertex ids");
    status = ReSy::make_loop_from_vertices(*surface, ids, loop, loop_options, &build, &detail);
  } else if(!design_cli::read_loop(vm["loop"].as<std::string>(), *surface, loop, code))
    return code;
  if(status != ReSy::Error_code::OK)
    return fail(status, path.empty() ? builtin_mesh_name : path, "refused loop: " + detail.message);
  ReSy::Loop_report report;
  if(const auto e = ReSy::classify_loop(*surface, loop, report, &detail); e != ReSy::Error_code::OK)
    return fail(e, path.empty() ? builtin_mesh_name : path, "refused loop: " + detail.message);
  if(!output.empty()) {
    const std::string comment = std::string("made by resy loop: ") + ReSy::loop_kind_name(report.kind) + " loop of " +
                                std::to_string(loop.vertices.size()) +
                                " vertices; consecutive vertices share an edge, and the last joins the first";
    if(const auto e = ReSy::write_loop_file(output, *surface, loop, comment, &detail); e != ReSy::Error_code::OK)
      return fail(e, output, detail.message);
  }

  if(vm.count("json")) {
    Json j;
    j["mesh"] = path.empty() ? builtin_mesh_name : path;
    j["output"] = output.empty() ? Json(nullptr) : Json(output);
    j["loop_vertices"] = report.vertices;
    j["length"] = report.length;
    j["kind"] = ReSy::loop_kind_name(report.kind);
    j["two_sided"] = report.two_sided;
    j["separating"] = report.separating;
    j["side_a_faces"] = report.side_a_faces;
    j["side_b_faces"] = report.side_b_faces;
    j["side_a_euler_characteristic"] = report.separating ? Json(report.side_a_euler_characteristic) : Json(nullptr);
    j["side_b_euler_characteristic"] = report.separating ? Json(report.side_b_euler_characteristic) : Json(nullptr);
    j["joined_segments"] = build.joined_segments;
    Json snapped = Json::array();
    for(std::size_t k = 0; k < build.snapped_vertices.size(); ++k)
      snapped.push_back({{"point", {points[k][0], points[k][1], points[k][2]}},
                         {"vertex", build.snapped_vertices[k]},
                         {"distance", build.snap_distances[k]}});
    j["snapped"] = snapped;
    j["loop"] = loop.vertices;
    print_json(j);
  } else {
    std::cout << ReSy::loop_kind_name(report.kind) << " loop of " << report.vertices << " vertices, length "
              << report.length;
    if(report.separating)
      std::cout << "; side a: " << report.side_a_faces << " triangles (chi " << report.side_a_euler_characteristic
                << "), side b: " << report.side_b_faces << " (chi " << report.side_b_euler_characteristic << ")";
    std::cout << "\n";
    if(!output.empty())
      std::cout << "wrote " << output << "\n";
  }
  return 0;
}

const Registration registration(
    {"loop", "make a closed edge loop (from vertices or points) and report whether it is two-sided and separating",
     run_loop});

} // namespace
} // namespace resy_cli
