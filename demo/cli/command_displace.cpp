// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy displace [MESH] [--param P.obj] --pattern NAME [--amplitude A] [--levels K] [--seam-band R]
//               [--section map|display] -o OUT.obj [--picture P.png] [--json]: geometry synthesis by
//               displacement along the section's normal (doc/synthesis.md).
#include "render_cli_support.h"
#include "synthesis_cli_support.h"

#include <ReSy/IO/write_triangle_soup.h>
#include <ReSy/render/render_surface.h>
#include <ReSy/synthesis/displacement.h>

#include <chrono>
#include <cmath>
#include <iostream>

namespace resy_cli {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// the displaced surface in one colour (both sides alike, so only the geometry shows), with the
/// seam of the map's section (refined with the surface) in green
bool draw_picture(const po::variables_map& vm, const ReSy::Triangle_soup& soup, const ReSy::Corner_uv_map& map,
                  int& exit_code)
{
  const std::string path = vm["picture"].as<std::string>();
  std::shared_ptr<const ReSy::Surface> surface;
  if(!make_cli_surface(soup, path, surface, exit_code))
    return false;
  ReSy::Render_options options;
  if(!read_picture_options(vm, options, exit_code))
    return false;
  options.front_color = options.back_color = {226, 214, 190, 255};
  options.draw_seams = true;
  options.line_width = 2.;
  ReSy::Image image;
  if(const auto e = ReSy::render_surface(*surface, map.section, options, image); e != ReSy::Error_code::OK) {
    exit_code = fail(e, path);
    return false;
  }
  if(const auto e = ReSy::write_png(path, image); e != ReSy::Error_code::OK) {
    exit_code = fail(e, path);
    return false;
  }
  return true;
}

int run_displace(const std::vector<std::string>& args)
{
  po::options_description options("resy displace [MESH] [options]; without MESH and --param the built-in Klein bottle");
  options.add_options()("help,h", "show this help");
  add_map_options(options);
  add_pattern_options(options, "pseudo");
  options.add_options()("amplitude", po::value<double>(),
                        "largest displacement in mesh units (default: 0.15 grid cells)")(
      "levels", po::value<int>()->default_value(2), "1-to-4 splits before displacing, in [0, 6]")(
      "seam-band", po::value<int>()->default_value(0),
      "fade the height to 0 over R rings of edges around the seam (ordinary patterns)")(
      "section", po::value<std::string>()->default_value("map"),
      "ordinary patterns: the section whose normals are used, 'map' (the seam where the map reflects) or 'display' (a "
      "short seam)")("output,o", po::value<std::string>(), "the displaced mesh (.obj, .off or .ply)")(
      "picture", po::value<std::string>(),
      "draw the displaced surface with the seam (.png)")("json", "print one JSON object on stdout");
  add_picture_options(options);
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "displace", code))
    return code;
  const auto start = Clock::now();
  if(!vm.count("output"))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "-o", "give the mesh to write (-o OUT.obj)");
  const std::string output = vm["output"].as<std::string>(),
                    picture = vm.count("picture") ? vm["picture"].as<std::string>() : "";
  if(!has_suffix(output, {".obj", ".OBJ", ".off", ".OFF", ".ply", ".PLY"}))
    return fail(ReSy::Error_code::ERROR_UNKNOWN_FORMAT, output, "the displaced mesh is written as .obj, .off or .ply");
  if(!picture.empty() && !has_suffix(picture, {".png", ".PNG"}))
    return fail(ReSy::Error_code::ERROR_UNKNOWN_FORMAT, picture, "the picture is written as .png");
  const std::string section_kind = vm["section"].as<std::string>();
  if(section_kind != "map" && section_kind != "display")
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--section " + section_kind, "use 'map' or 'display'");
  const std::string spec = vm["pattern"].as<std::string>();
  const std::size_t colon = spec.find(':');
  if(!outputs_are_new({output, picture},
                      {vm["mesh"].as<std::string>(), vm.count("param") ? vm["param"].as<std::string>() : "",
                       colon == std::string::npos ? "" : spec.substr(colon + 1)},
                      code))
    return code;
  Loaded_map loaded;
  if(!load_map(vm, "displace", loaded, code))
    return code;
  ReSy::Lattice_pattern pattern;
  ReSy::Tile_report tile;
  bool has_tile = false;
  if(!make_cli_pattern(vm, loaded.map.n, pattern, tile, has_tile, code))
    return code;
  ReSy::Displacement_options displacement;
  const auto& box = loaded.surface->bounding_box();
  const double diagonal = std::sqrt((box[3] - box[0]) * (box[3] - box[0]) + (box[4] - box[1]) * (box[4] - box[1]) +
                                    (box[5] - box[2]) * (box[5] - box[2]));
  displacement.amplitude = vm.count("amplitude") ? vm["amplitude"].as<double>()
                                                 : (loaded.scale > 0. ? 0.15 / loaded.scale : 0.01 * diagonal);
  displacement.levels = vm["levels"].as<int>();
  displacement.seam_band = vm["seam-band"].as<int>();
  ReSy::Section display;
  if(section_kind == "display") {
    display = ReSy::display_section(*loaded.surface);
    displacement.section = &display;
  }
  ReSy::Triangle_soup displaced;
  ReSy::Displacement_report report;
  ReSy::Corner_uv_map displaced_map;
  ReSy::Error_detail detail;
  if(const auto e = ReSy::displace_surface(*loaded.surface, loaded.map, pattern, displacement, displaced, report,
                                           &detail, &displaced_map);
     e != ReSy::Error_code::OK)
    return fail(e, "--pattern " + pattern.name(), detail.message);
  if(const auto e = ReSy::write_triangle_soup(output, displaced); e != ReSy::Error_code::OK)
    return fail(e, output);
  if(!picture.empty() && !draw_picture(vm, displaced, displaced_map, code))
    return code;
  if(vm.count("json")) {
    Json j = map_json(loaded);
    j["input_vertices"] = report.input_vertices;
    j["input_faces"] = report.input_faces;
    j["vertices"] = report.output_vertices;
    j["faces"] = report.output_faces;
    j["pattern"] = pattern.name();
    j["pseudo_scalar"] = report.pseudo_scalar;
    j["tile"] = tile_json(tile, has_tile);
    j["amplitude"] = report.amplitude;
    j["levels"] = report.levels;
    j["seam_band"] = report.seam_band;
    j["section"] = report.map_section ? "map" : section_kind;
    j["normal_seam_edges"] = report.seam_edges;
    j["faded_vertices"] = report.faded_vertices;
    j["max_corner_gap"] = report.max_corner_gap;
    j["max_displacement"] = report.max_displacement;
    j["same_topology"] = report.same_topology;
    j["input_topology"] = to_json(report.input_topology);
    j["topology"] = to_json(report.output_topology);
    j["output"] = output;
    j["picture"] = picture.empty() ? Json(nullptr) : Json(picture);
    j["seconds_map"] = loaded.seconds;
    j["seconds_refine"] = report.seconds_refine;
    j["seconds_displace"] = report.seconds_displace;
    j["seconds_topology"] = report.seconds_topology;
    j["seconds"] = seconds_since(start);
    print_json(j);
  } else {
    std::cout << "mesh:      " << loaded.mesh_name << " (" << report.input_faces << " faces) -> " << report.output_faces
              << " faces, " << report.levels << " levels\n"
              << "pattern:   " << pattern.name() << (report.pseudo_scalar ? " (pseudo-scalar)" : "") << ", amplitude "
              << report.amplitude << ", seam band " << report.seam_band << "\n"
              << "check:     corners of a vertex agree to " << report.max_corner_gap << "; topology "
              << (report.same_topology ? "kept" : "CHANGED") << " (" << report.output_topology.classification
              << ", chi " << report.output_topology.euler_characteristic << ")\n";
  }
  return 0;
}

const Registration registration({"displace",
                                 "geometry synthesis: displacement along the section's normal by a height pattern",
                                 run_displace});

} // namespace
} // namespace resy_cli
