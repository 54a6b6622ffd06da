// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "render_cli_support.h"

#include "field_cli_support.h"

#include <ReSy/field/field_io.h>
#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/render/render_surface.h>
#include <ReSy/shapes/generate_shape.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace resy_cli {

void add_surface_options(po::options_description& options)
{
  options.add_options()("mesh", po::value<std::string>()->default_value(""),
                        "input mesh (OFF, OBJ, PLY, STL); without it the built-in Klein bottle")(
      "shape", po::value<std::string>()->default_value(""),
      "draw a generated shape instead (resy generate names: boy, mobius, ...)")(
      "resolution", po::value<int>()->default_value(48), "resolution of --shape")(
      "section", po::value<std::string>()->default_value("display"),
      "which copy of each triangle is shown: 'display' (short seam; closed orientable parts outside out) or 'stored'");
}

bool turn_up_to_z(const std::string& up, ReSy::Triangle_soup& soup)
{
  if(up != "x" && up != "y" && up != "z")
    return false;
  if(up == "z")
    return true;
  for(auto& p : soup.points)
    p = up == "y" ? ReSy::Point_3d{p[2], p[0], p[1]} : ReSy::Point_3d{p[1], p[2], p[0]};
  return true;
}

bool load_surface(const po::variables_map& vm, std::shared_ptr<const ReSy::Surface>& surface, std::string& name,
                  int& exit_code)
{
  const std::string shape = vm["shape"].as<std::string>();
  const std::string up = vm.count("up") ? vm["up"].as<std::string>() : "z";
  if(up != "x" && up != "y" && up != "z") {
    exit_code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--up " + up, "use x, y or z");
    return false;
  }
  if(!shape.empty()) {
    ReSy::Triangle_soup soup;
    ReSy::Shape_options options;
    options.resolution = vm["resolution"].as<int>();
    ReSy::Shape_info info;
    const ReSy::Error_code code = ReSy::generate_shape(shape, soup, info, options);
    if(code != ReSy::Error_code::OK) {
      std::string names;
      for(const auto& n : ReSy::shape_names())
        names += (names.empty() ? "" : ", ") + n;
      exit_code =
          fail(code, "--shape " + shape, "unknown shape or resolution outside [4, 4096] (shapes: " + names + ")");
      return false;
    }
    name = "shape:" + shape;
    turn_up_to_z(up, soup);
    return make_cli_surface(std::move(soup), name, surface, exit_code);
  }
  const std::string path = vm["mesh"].as<std::string>();
  name = path.empty() ? builtin_mesh_name : path;
  if(up == "z")
    return load_surface(path, surface, exit_code);
  ReSy::Triangle_soup soup;
  ReSy::Read_report read;
  if(const auto error = load_mesh(path, soup, read); error != ReSy::Error_code::OK) {
    exit_code = ReSy::exit_code(error);
    return false;
  }
  turn_up_to_z(up, soup); // a rotation: the field file of the mesh still fits (its fingerprint ignores coordinates)
  return make_cli_surface(std::move(soup), name, surface, exit_code);
}

bool choose_section(const po::variables_map& vm, const ReSy::Surface& surface, ReSy::Section& section, int& exit_code)
{
  const std::string kind = vm["section"].as<std::string>();
  if(kind == "display")
    section = ReSy::display_section(surface);
  else if(kind == "stored")
    section = ReSy::Section(surface.number_of_faces());
  else {
    exit_code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--section " + kind, "use 'display' or 'stored'");
    return false;
  }
  return true;
}

bool load_shown_surface(const po::variables_map& vm, Shown_surface& shown, int& exit_code)
{
  return load_surface(vm, shown.surface, shown.name, exit_code) &&
         choose_section(vm, *shown.surface, shown.section, exit_code);
}

void add_picture_options(po::options_description& options)
{
  options.add_options()("size", po::value<std::string>()->default_value("800x800"),
                        "WIDTHxHEIGHT in pixels, each in [1, 16384]")(
      "view", po::value<std::string>()->default_value("30,25"),
      "AZIMUTH,ELEVATION of the eye in degrees (about the --up axis)")(
      "up", po::value<std::string>()->default_value("z"),
      "the axis drawn upwards: x, y or z (scans are often y-up)")("orthographic", "parallel projection");
}

bool read_picture_options(const po::variables_map& vm, ReSy::Render_options& render, int& exit_code)
{
  double w = 0., h = 0., az = 0., el = 0.;
  if(!parse_pair(vm["size"].as<std::string>(), 'x', w, h) || w != std::floor(w) || h != std::floor(h) || w < 1 ||
     h < 1 || w > 16384 || h > 16384)
  {
    exit_code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--size " + vm["size"].as<std::string>(),
                     "expected WIDTHxHEIGHT, integers in [1, 16384]");
    return false;
  }
  if(!parse_pair(vm["view"].as<std::string>(), ',', az, el) || !std::isfinite(az) || !(el >= -90. && el <= 90.)) {
    exit_code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--view " + vm["view"].as<std::string>(),
                     "expected AZIMUTH,ELEVATION in degrees, elevation in [-90, 90]");
    return false;
  }
  render.width = static_cast<int>(w);
  render.height = static_cast<int>(h);
  render.view.azimuth_degrees = az;
  render.view.elevation_degrees = el;
  render.view.orthographic = vm.count("orthographic") > 0;
  return true;
}

bool has_suffix(const std::string& path, std::initializer_list<const char*> suffixes)
{
  for(const std::string suffix : suffixes)
    if(path.size() >= suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0)
      return true;
  return false;
}

void add_field_options(po::options_description& options)
{
  options.add_options()(
      "field", po::value<std::string>()->default_value(""),
      "direction field: a file written by 'resy field', or 'smooth' to compute the smoothest field here")(
      "symmetry,N", po::value<int>()->default_value(4), "N of --field smooth");
}

bool load_field(const po::variables_map& vm, const std::shared_ptr<const ReSy::Surface>& mesh, Loaded_field& loaded,
                int& exit_code)
{
  const std::string source = vm["field"].as<std::string>();
  std::shared_ptr<const ReSy::Field_surface> surface;
  ReSy::Error_detail detail;
  if(const auto error = ReSy::make_field_surface(mesh, surface, &detail); error != ReSy::Error_code::OK) {
    exit_code = fail(error, "--field", "the mesh cannot carry a field: " + detail.message);
    return false;
  }
  if(source == "smooth") {
    ReSy::Field_options options;
    options.n = vm["symmetry"].as<int>();
    ReSy::Field_report report;
    if(const auto error = ReSy::compute_smoothest_field(surface, options, loaded.field, report, &detail);
       error != ReSy::Error_code::OK)
    {
      exit_code =
          fail(error, "--field smooth", detail.message.empty() ? ReSy::get_error_message(error) : detail.message);
      return false;
    }
    loaded.source = "smooth (N = " + std::to_string(options.n) + ")";
  } else {
    if(!read_field_file(source, surface, loaded.field, exit_code))
      return false;
    loaded.source = source;
  }
  if(const auto error = ReSy::compute_singularities(loaded.field, loaded.singularities); error != ReSy::Error_code::OK)
  {
    exit_code = fail(error, "--field", "cannot compute the singularities");
    return false;
  }
  return true;
}

bool load_shown_surface_and_field(const po::variables_map& vm, Shown_surface& shown, Loaded_field& loaded,
                                  int& exit_code)
{
  return load_shown_surface(vm, shown, exit_code) &&
         (vm["field"].as<std::string>().empty() || load_field(vm, shown.surface, loaded, exit_code));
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
