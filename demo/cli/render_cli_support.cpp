// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "render_cli_support.h"

#include <ReSy/render/render_surface.h>
#include <ReSy/shapes/generate_shape.h>

#include <cstdlib>
#include <iostream>

namespace resy_cli {

void add_surface_options(po::options_description& options)
{
  options.add_options()("mesh", po::value<std::string>()->default_value(""),
                        "input mesh (OFF, OBJ, PLY, STL); without it the built-in Klein bottle")(
    "shape", po::value<std::string>()->default_value(""), "draw a generated shape instead (resy generate names: boy, mobius, ...)")(
    "resolution", po::value<int>()->default_value(48), "resolution of --shape")(
    "section", po::value<std::string>()->default_value("display"),
    "which copy of each triangle is shown: 'display' (short seam; closed orientable parts outside out) or 'stored'");
}

bool load_surface(const po::variables_map& vm, ReSy::Triangle_soup& soup, std::string& name, int& exit_code)
{
  const std::string shape = vm["shape"].as<std::string>();
  if(!shape.empty()) {
    ReSy::Shape_options options;
    options.resolution = vm["resolution"].as<int>();
    ReSy::Shape_info info;
    const ReSy::Error_code code = ReSy::generate_shape(shape, soup, info, options);
    if(code != ReSy::Error_code::OK) {
      std::string names;
      for(const auto& n : ReSy::shape_names())
        names += (names.empty() ? "" : ", ") + n;
      exit_code = fail(code, "--shape " + shape, "unknown shape or resolution outside [4, 4096] (shapes: " + names + ")");
      return false;
    }
    name = "shape:" + shape;
    return true;
  }
  const std::string path = vm["mesh"].as<std::string>();
  ReSy::Read_report read;
  if(const auto error = load_mesh(path, soup, read); error != ReSy::Error_code::OK) {
    exit_code = ReSy::exit_code(error);
    return false;
  }
  name = path.empty() ? builtin_mesh_name : path;
  return true;
}

bool choose_section(const po::variables_map& vm, const ReSy::Soup_connectivity& connectivity, ReSy::Section& section,
                    int& exit_code)
{
  const std::string kind = vm["section"].as<std::string>();
  if(kind == "display")
    section = ReSy::display_section(connectivity);
  else if(kind == "stored")
    section = ReSy::Section(connectivity.number_of_faces());
  else {
    exit_code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--section " + kind, "use 'display' or 'stored'");
    return false;
  }
  return true;
}

bool parse_pair(const std::string& text, char separator, double& a, double& b)
{
  const auto at = text.find(separator);
  if(at == std::string::npos || at == 0 || at + 1 >= text.size())
    return false;
  const std::string first = text.substr(0, at), second = text.substr(at + 1);
  char* end = nullptr;
  a = std::strtod(first.c_str(), &end);
  if(end == first.c_str() || *end != '\0')
    return false;
  b = std::strtod(second.c_str(), &end);
  return end != second.c_str() && *end == '\0';
}

} // namespace resy_cli
