// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "cli_support.h"

#include <ReSy/shapes/generate_shape.h>

#include <iostream>
#include <sstream>

namespace resy_cli {

std::vector<Command>& registry()
{
  static std::vector<Command> commands;
  return commands;
}

ReSy::Error_code load_mesh(const std::string& path, ReSy::Triangle_soup& soup, ReSy::Read_report& report,
                           const ReSy::Read_options& options)
{
  if(path.empty()) {
    ReSy::Shape_info info;
    ReSy::Shape_options shape_options;
    shape_options.resolution = 48;
    const ReSy::Error_code code = ReSy::generate_shape("klein-figure8", soup, info, shape_options);
    if(code != ReSy::Error_code::OK)
      fail(code, builtin_mesh_name, "cannot build the default surface");
    return code;
  }
  const ReSy::Error_code code = ReSy::read_triangle_soup(path, soup, report, options);
  if(code != ReSy::Error_code::OK) {
    std::string message = report.error.message.empty() ? ReSy::get_error_message(code) : report.error.message;
    if(report.error.line > 0)
      message = "line " + std::to_string(report.error.line) + ": " + message;
    fail(code, path, message);
  }
  return code;
}

bool make_cli_surface(ReSy::Triangle_soup soup, const std::string& name, std::shared_ptr<const ReSy::Surface>& surface,
                      int& exit_code, const ReSy::Surface_requirements& requirements)
{
  ReSy::Error_detail detail;
  if(const auto error = ReSy::make_surface(std::move(soup), surface, requirements, &detail); error != ReSy::Error_code::OK) {
    exit_code = fail(error, name, detail.message);
    return false;
  }
  return true;
}

bool load_surface(const std::string& path, std::shared_ptr<const ReSy::Surface>& surface, int& exit_code,
                  const ReSy::Surface_requirements& requirements, ReSy::Read_report* read)
{
  ReSy::Triangle_soup soup;
  ReSy::Read_report local;
  if(const auto error = load_mesh(path, soup, read ? *read : local); error != ReSy::Error_code::OK) {
    exit_code = ReSy::exit_code(error);
    return false;
  }
  return make_cli_surface(std::move(soup), path.empty() ? builtin_mesh_name : path, surface, exit_code, requirements);
}

int fail(ReSy::Error_code code, const std::string& what, const std::string& message)
{
  std::cerr << "resy: " << what << ": " << (message.empty() ? ReSy::get_error_message(code) : message)
            << " [" << ReSy::get_error_name(code) << "]\n";
  return ReSy::exit_code(code);
}

bool parse(const std::vector<std::string>& args, const po::options_description& options,
           const po::positional_options_description& positional, po::variables_map& vm,
           const std::string& command, int& exit_code)
{
  try {
    po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
    po::notify(vm);
  } catch(const po::error& e) {
    std::cerr << "resy " << command << ": " << e.what() << "\n" << options;
    exit_code = usage_exit_code;
    return false;
  }
  if(vm.count("help")) {
    std::cout << "usage: resy " << command << " [options]\n" << options;
    exit_code = 0;
    return false;
  }
  return true;
}

namespace {

Json tristate(ReSy::Tristate t)
{
  if(t == ReSy::Tristate::UNKNOWN)
    return nullptr;
  return t == ReSy::Tristate::YES;
}

} // namespace

Json to_json(const ReSy::Topology_report& r)
{
  Json j;
  j["vertices"] = r.vertices;
  j["unreferenced_vertices"] = r.unreferenced_vertices;
  j["faces"] = r.faces;
  j["edges"] = r.edges;
  j["components"] = r.components;
  j["boundary_loops"] = r.boundary_loops;
  j["euler_characteristic"] = r.euler_characteristic;
  j["orientable"] = tristate(r.orientable);
  j["seam_edges"] = r.seam_edges;
  j["seam_length"] = r.seam_length;
  j["nonmanifold_edges"] = r.nonmanifold_edges;
  j["nonmanifold_vertices"] = r.nonmanifold_vertices;
  j["degenerate_faces"] = r.degenerate_faces;
  j["classification"] = r.classification;
  j["diagnosis"] = diagnose(r);
  Json components = Json::array();
  for(const auto& c : r.component_reports) {
    Json k;
    k["vertices"] = c.vertices;
    k["faces"] = c.faces;
    k["edges"] = c.edges;
    k["boundary_loops"] = c.boundary_loops;
    k["euler_characteristic"] = c.euler_characteristic;
    k["orientable"] = tristate(c.orientable);
    k["genus"] = c.genus >= 0 ? Json(c.genus) : Json(nullptr);
    k["seam_edges"] = c.seam_edges;
    k["nonmanifold_edges"] = c.nonmanifold_edges;
    k["nonmanifold_vertices"] = c.nonmanifold_vertices;
    k["degenerate_faces"] = c.degenerate_faces;
    k["classification"] = c.classification;
    components.push_back(k);
  }
  j["component_reports"] = components;
  return j;
}

std::string diagnose(const ReSy::Topology_report& r)
{
  std::ostringstream s;
  if(r.faces == 0)
    return "empty mesh";
  if(r.nonmanifold_edges > 0) {
    s << "non-manifold: " << r.nonmanifold_edges << " edges have 3 or more faces, so no orientation double cover exists; "
      << "run 'resy repair' to split them";
    return s.str();
  }
  if(r.orientable == ReSy::Tristate::NO)
    s << "non-orientable: no choice of vertex orders removes every seam; ReSy processes it as it is"
      << " ('resy orient' chooses vertex orders with a short seam)";
  else if(r.seam_edges > 0)
    s << "misoriented but orientable: " << r.seam_edges << " edges are stored with inconsistent vertex orders;"
      << " 'resy orient' removes every seam";
  else
    s << "orientable and consistently oriented";
  if(r.nonmanifold_vertices > 0)
    s << "; " << r.nonmanifold_vertices << " non-manifold vertices (each fan is handled on its own; 'resy repair' splits them)";
  if(r.degenerate_faces > 0)
    s << "; " << r.degenerate_faces << " degenerate faces ('resy repair' drops them)";
  return s.str();
}

std::string to_text(const ReSy::Topology_report& r)
{
  auto yes_no = [](ReSy::Tristate t) { return t == ReSy::Tristate::YES ? "yes" : t == ReSy::Tristate::NO ? "no" : "unknown"; };
  std::ostringstream s;
  s << "classification:       " << r.classification << "\n"
    << "vertices/edges/faces: " << r.vertices << " / " << r.edges << " / " << r.faces << "\n"
    << "Euler characteristic: " << r.euler_characteristic << "\n"
    << "orientable:           " << yes_no(r.orientable) << "\n"
    << "components:           " << r.components << "\n"
    << "boundary loops:       " << r.boundary_loops << "\n"
    << "seam edges (stored):  " << r.seam_edges << "\n"
    << "non-manifold:         " << r.nonmanifold_edges << " edges, " << r.nonmanifold_vertices << " vertices\n"
    << "degenerate faces:     " << r.degenerate_faces << "\n"
    << "diagnosis:            " << diagnose(r) << "\n";
  if(r.component_reports.size() > 1)
    for(std::size_t i = 0; i < r.component_reports.size(); ++i) {
      const auto& c = r.component_reports[i];
      s << "  component " << i << ": " << c.classification << " (chi " << c.euler_characteristic << ", "
        << c.faces << " faces, " << c.boundary_loops << " boundary loops)\n";
    }
  return s.str();
}

void merge_into(Json& target, const Json& source)
{
  for(const auto& [key, value] : source.items())
    target[key] = value;
}

void print_json(const Json& json) { std::cout << json.dump(2) << std::endl; }

} // namespace resy_cli
