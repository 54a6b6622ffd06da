// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy link A B ... [--transform I:rx,ry,rz,tx,ty,tz[,s]] [--core I:LOOP] -o OUT [--json]: several surfaces
// in one scene (knots and links), with the linking numbers of their core curves.
#include "cli_support.h"
#include "design_cli_support.h"

#include <ReSy/design/links.h>
#include <ReSy/shapes/generate_shape.h>

#include <iostream>
#include <sstream>

namespace resy_cli {
namespace {

// "I:rest" -> I and rest
bool split_index(const std::string& text, std::size_t count, std::size_t& index, std::string& rest)
{
  const auto colon = text.find(':');
  if(colon == std::string::npos || colon == 0 ||
     text.substr(0, colon).find_first_not_of("0123456789") != std::string::npos)
    return false;
  index = std::stoul(text.substr(0, colon));
  rest = text.substr(colon + 1);
  return index < count;
}

bool parse_numbers(std::string text, std::vector<double>& values)
{
  for(char& c : text)
    if(c == ',')
      c = ' ';
  std::istringstream in(text);
  std::string w;
  values.clear();
  while(in >> w) {
    char* end = nullptr;
    values.push_back(std::strtod(w.c_str(), &end));
    if(!end || *end != '\0')
      return false;
  }
  return true;
}

// "shape:NAME[:key=value,...]" (keys resolution, p, q, genus) or a mesh file
bool load_component(const std::string& item, ReSy::Link_component& component, int& code)
{
  component.name = item;
  if(item.rfind("shape:", 0) != 0) {
    ReSy::Read_report read;
    if(const auto e = load_mesh(item, component.soup, read); e != ReSy::Error_code::OK) {
      code = ReSy::exit_code(e);
      return false;
    }
    return true;
  }
  std::string rest = item.substr(6), name = rest.substr(0, rest.find(':'));
  ReSy::Shape_options options;
  options.resolution = 24;
  if(rest.find(':') != std::string::npos) {
    std::string keys = rest.substr(rest.find(':') + 1);
    for(char& c : keys)
      if(c == ',')
        c = ' ';
    std::istringstream in(keys);
    for(std::string kv; in >> kv;) {
      const auto eq = kv.find('=');
      const std::string key = kv.substr(0, eq);
      const int value = eq == std::string::npos ? 0 : std::atoi(kv.c_str() + eq + 1);
      if(eq == std::string::npos || (key != "resolution" && key != "p" && key != "q" && key != "genus")) {
        code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, item, "shape keys are resolution=, p=, q=, genus=");
        return false;
      }
      (key == "resolution" ? options.resolution
       : key == "p"        ? options.p
       : key == "q"        ? options.q
                           : options.genus) = value;
    }
  }
  ReSy::Shape_info info;
  if(const auto e = ReSy::generate_shape(name, component.soup, info, options); e != ReSy::Error_code::OK) {
    code = fail(e, item, "unknown shape or parameters out of range (resy generate --help)");
    return false;
  }
  if(ReSy::shape_core_curve(name, options, 256, component.core) != ReSy::Error_code::OK)
    component.core.clear(); // shapes without a core curve keep none
  return true;
}

int run_link(const std::vector<std::string>& args)
{
  po::options_description options(
      "resy link A B ... -o OUT [options]   (A: a mesh file or shape:NAME[:resolution=R,p=P,q=Q])");
  options.add_options()("help,h", "show this help")("items", po::value<std::vector<std::string>>(), "the components")(
      "transform", po::value<std::vector<std::string>>(),
      "I:rx,ry,rz,tx,ty,tz[,s]: rotate component I (degrees about x, y, z), scale, translate")(
      "core", po::value<std::vector<std::string>>(),
      "I:LOOP: the core curve of component I is this loop file on its mesh")("no-count",
                                                                             "do not count intersecting pairs")(
      "output,o", po::value<std::string>(), "output mesh (.off, .obj, .ply)")("json",
                                                                              "print one JSON object on stdout");
  po::positional_options_description positional;
  positional.add("items", -1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "link", code))
    return code;
  if(!vm.count("items") || !vm.count("output")) {
    std::cerr << "resy link: components and --output are required\n" << options;
    return usage_exit_code;
  }
  const auto items = vm["items"].as<std::vector<std::string>>();
  const std::string output = vm["output"].as<std::string>();
  std::vector<std::string> inputs = items;
  if(!design_cli::check_mesh_output(output, inputs, code))
    return code;
  std::vector<ReSy::Link_component> components(items.size());
  for(std::size_t k = 0; k < items.size(); ++k)
    if(!load_component(items[k], components[k], code))
      return code;
  if(vm.count("transform"))
    for(const auto& t : vm["transform"].as<std::vector<std::string>>()) {
      std::size_t index = 0;
      std::string rest;
      std::vector<double> v;
      if(!split_index(t, items.size(), index, rest) || !parse_numbers(rest, v) || (v.size() != 6 && v.size() != 7))
        return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--transform " + t,
                    "expected I:rx,ry,rz,tx,ty,tz[,s] with I a component index");
      auto& x = components[index].transform;
      x.rotation_degrees = {v[0], v[1], v[2]};
      x.translation = {v[3], v[4], v[5]};
      x.scale = v.size() == 7 ? v[6] : 1.;
    }
  if(vm.count("core"))
    for(const auto& c : vm["core"].as<std::vector<std::string>>()) {
      std::size_t index = 0;
      std::string loop_path;
      if(!split_index(c, items.size(), index, loop_path))
        return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--core " + c,
                    "expected I:LOOP with I a component index");
      std::shared_ptr<const ReSy::Surface> surface;
      if(!make_cli_surface(components[index].soup, items[index], surface, code))
        return code;
      ReSy::Edge_loop loop;
      if(!design_cli::read_loop(loop_path, *surface, loop, code))
        return code;
      components[index].core.clear();
      for(auto v : loop.vertices)
        components[index].core.push_back(surface->points()[v]);
    }
  ReSy::Triangle_soup scene;
  ReSy::Link_report report;
  ReSy::Error_detail detail;
  if(const auto e = ReSy::assemble_link(components, scene, report, vm.count("no-count") == 0, &detail);
     e != ReSy::Error_code::OK)
    return fail(e, output, detail.message);
  if(!design_cli::write_mesh(output, scene, code))
    return code;

  Json j;
  j["output"] = output;
  Json list = Json::array();
  for(std::size_t k = 0; k < components.size(); ++k)
    list.push_back({{"name", components[k].name},
                    {"vertices", components[k].soup.points.size()},
                    {"faces", components[k].soup.triangles.size()},
                    {"core_points", components[k].core.size()},
                    {"first_face", report.face_offset[k]}});
  j["parts"] = list;
  Json links = Json::array();
  for(const auto& e : report.linking_numbers)
    links.push_back({{"first", e.first},
                     {"second", e.second},
                     {"linking_number", e.linking_number},
                     {"gauss_integral", e.gauss_integral},
                     {"residual", e.residual}});
  j["linking_numbers"] = links;
  j["self_intersecting_pairs"] =
      report.self_intersecting_pairs >= 0 ? Json(report.self_intersecting_pairs) : Json(nullptr);
  j["pairs_between_components"] =
      report.pairs_between_components >= 0 ? Json(report.pairs_between_components) : Json(nullptr);
  const Json info = to_json(report.topology);
  merge_into(j, info);
  if(vm.count("json"))
    print_json(j);
  else {
    for(const auto& e : report.linking_numbers)
      std::cout << "linking number of " << components[e.first].name << " and " << components[e.second].name << ": "
                << e.linking_number << " (Gauss integral " << e.gauss_integral << ")\n";
    std::cout << "wrote " << output << " (" << report.topology.classification << ")\n";
  }
  return 0;
}

const Registration registration(
    {"link", "put several surfaces into one scene (knots and links) with the linking numbers of their core curves",
     run_link});

} // namespace
} // namespace resy_cli
