// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy view [MESH] [--field F|smooth|none] [-N n] [--cover C.obj] [--remesh Q.obj] [--frames DIR2]
//           -o DIR [--json]: the interactive viewer page (doc/viewer.md).
#include "cli_support.h"
#include "view_support.h"

#include <ReSy/field/Field_surface.h>
#include <ReSy/field/field_io.h>
#include <ReSy/field/solve_reflection_field.h>

#include <filesystem>
#include <iostream>
#include <memory>

namespace resy_cli {
namespace {

/// the field the page shows: read from a file, the smoothest one, or none; `auto` is `smooth` where
/// the surface has a tangent plane everywhere and `none` (with a note) elsewhere
bool view_field(const po::variables_map& vm, const std::shared_ptr<const ReSy::Surface>& surface,
                const std::string& mesh_name, ReSy::Reflection_field& field, std::string& source, int& code)
{
  const std::string mode = vm["field"].as<std::string>();
  source = mode;
  if(mode == "none")
    return true;
  std::shared_ptr<const ReSy::Field_surface> field_surface;
  ReSy::Error_detail detail;
  if(const auto e = ReSy::make_field_surface(surface, field_surface, &detail); e != ReSy::Error_code::OK) {
    if(mode == "auto") {
      std::cerr << "resy view: note: no field is drawn: " << detail.message << " (fields need a manifold surface)\n";
      source = "none";
      return true;
    }
    code = fail(e, mesh_name, detail.message);
    return false;
  }
  if(mode == "auto" || mode == "smooth") {
    source = "smooth";
    ReSy::Field_options options;
    options.n = vm.count("symmetry") ? vm["symmetry"].as<int>() : 4;
    ReSy::Field_report report;
    if(const auto e = ReSy::compute_smoothest_field(field_surface, options, field, report, &detail);
       e != ReSy::Error_code::OK)
    {
      code = fail(e, "smoothest field", detail.message);
      return false;
    }
    return true;
  }
  ReSy::Error_detail text;
  if(const auto e = ReSy::read_reflection_field(mode, field_surface, field, text); e != ReSy::Error_code::OK) {
    code = fail(e, mode, (text.line > 0 ? "line " + std::to_string(text.line) + ": " : std::string()) + text.message);
    return false;
  }
  if(vm.count("symmetry") && vm["symmetry"].as<int>() != field.symmetry()) {
    code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, mode,
                "the field has N = " + std::to_string(field.symmetry()) + " but -N is " +
                    std::to_string(vm["symmetry"].as<int>()));
    return false;
  }
  return true;
}

int run_view(const std::vector<std::string>& args)
{
  po::options_description options("resy view [MESH] -o DIR [options]; without MESH the built-in Klein bottle");
  options.add_options()("help,h", "show this help")("mesh", po::value<std::string>()->default_value(""), "input mesh")(
      "field", po::value<std::string>()->default_value("auto"),
      "FILE written by 'resy field', 'smooth' (the smoothest field), 'none', or 'auto' (smooth where the surface "
      "allows a field)")("symmetry,N", po::value<int>(), "symmetry order of the smoothest field (default 4)")(
      "cover", po::value<std::string>(), "an OBJ soup shown as an extra layer 'cover' (branched cover)")(
      "remesh", po::value<std::string>(), "an OBJ soup shown as an extra layer 'remesh' (its polygon edges as lines)")(
      "frames", po::value<std::string>(),
      "folder with frame_NNNN.obj / layout_NNNN.obj sequences (default: the output folder)")(
      "lines", po::value<std::size_t>()->default_value(Viewer_field_options().streamlines), "streamlines to trace")(
      "line-length", po::value<double>()->default_value(Viewer_field_options().streamline_length),
      "streamline length limit per direction, as a fraction of sqrt(area)")(
      "glyph-vertices", po::value<std::size_t>()->default_value(Viewer_field_options().max_glyph_vertices),
      "at most this many vertices carry glyphs (every k-th vertex)")(
      "glyph-length", po::value<double>()->default_value(Viewer_field_options().glyph_length),
      "glyph length / mean edge length")("title", po::value<std::string>(), "page title (default: the mesh name)")(
      "output,o", po::value<std::string>(),
      "the folder to write (created if needed)")("json", "print one JSON object on stdout");
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "view", code))
    return code;
  if(!vm.count("output"))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "view", "needs -o DIR");
  if(vm.count("symmetry") &&
     (vm["symmetry"].as<int>() < 1 || vm["symmetry"].as<int>() > ReSy::Field_options::max_symmetry))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "-N",
                "the symmetry order must be between 1 and " + std::to_string(ReSy::Field_options::max_symmetry));
  if(!(vm["glyph-length"].as<double>() > 0.) || !(vm["line-length"].as<double>() > 0.))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--glyph-length/--line-length", "must be positive");
  const std::string path = vm["mesh"].as<std::string>(), dir = vm["output"].as<std::string>();
  const std::string mesh_name = path.empty() ? builtin_mesh_name : path;

  std::error_code ec; // fail before the field is computed, not after
  std::filesystem::create_directories(dir, ec);
  if(ec || !std::filesystem::is_directory(dir))
    return fail(ReSy::Error_code::ERROR_CANNOT_WRITE_FILE, dir,
                "cannot create the folder" + (ec ? ": " + ec.message() : std::string()));

  std::shared_ptr<const ReSy::Surface> surface;
  if(!load_surface(path, surface, code))
    return code;
  ReSy::Reflection_field field;
  std::string source;
  if(!view_field(vm, surface, mesh_name, field, source, code))
    return code;

  Viewer_options viewer;
  viewer.mesh_name = mesh_name;
  viewer.title = vm.count("title") ? vm["title"].as<std::string>() : mesh_name;
  viewer.field.streamlines = vm["lines"].as<std::size_t>();
  viewer.field.streamline_length = vm["line-length"].as<double>();
  viewer.field.max_glyph_vertices = vm["glyph-vertices"].as<std::size_t>();
  viewer.field.glyph_length = vm["glyph-length"].as<double>();
  viewer.inputs = {path};
  if(source != "smooth" && source != "none")
    viewer.inputs.push_back(source);
  for(const auto& [key, label] : {std::pair<std::string, std::string>{"cover", "branched cover (double-sided)"},
                                  {"remesh", "remeshed surface (double-sided)"}})
  {
    if(!vm.count(key))
      continue;
    Viewer_soup_layer layer;
    if(!read_viewer_soup(vm[key].as<std::string>(), key, label, layer, code))
      return code;
    viewer.inputs.push_back(layer.source);
    viewer.soups.push_back(std::move(layer));
  }
  if(vm.count("frames"))
    viewer.frames_folder = vm["frames"].as<std::string>();

  Json report;
  ReSy::Error_detail detail;
  if(const auto e = write_viewer(dir, surface, field.is_empty() ? nullptr : &field, viewer, report, &detail);
     e != ReSy::Error_code::OK)
    return fail(e, dir, detail.message);
  if(vm.count("json")) {
    Json j;
    j["mesh"] = mesh_name;
    j["field_source"] = source;
    for(auto it = report.begin(); it != report.end(); ++it)
      j[it.key()] = it.value();
    print_json(j);
  } else {
    std::cout << "mesh:      " << mesh_name << " (" << report["vertices"] << " vertices, " << report["faces"]
              << " faces, " << report["seam_edges"] << " seam edges)\n"
              << "field:     " << source;
    if(!report["field"].is_null())
      std::cout << ", N = " << report["n"] << ", " << report["field"]["singularities"] << " singular triangles, "
                << report["field"]["streamlines"] << " streamlines";
    std::cout << "\nwrote      " << report["index"].get<std::string>() << " (" << report["bytes"]
              << " bytes); open it in a browser\n";
  }
  return 0;
}

const Registration registration({"view",
                                 "interactive viewer page (three.js): surface, seam, field; design elements and loops",
                                 run_view});

} // namespace
} // namespace resy_cli
