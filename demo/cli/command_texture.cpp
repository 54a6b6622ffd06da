// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy texture [MESH] [--param P.obj] [--pattern grid|checker|hex|weave|pseudo|image:FILE] -o OUT.png
//              [--obj OUT.obj] [--size WxH] [--view A,E] [--json]: a p4m / p6m pattern read through a
//              seamless map, drawn on the surface (doc/synthesis.md).
#include "render_cli_support.h"
#include "synthesis_cli_support.h"

#include <ReSy/synthesis/texture.h>

#include <chrono>
#include <iostream>

namespace resy_cli {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// the colour jump above which the picture is refused (the built-in patterns stay near 1e-15)
constexpr double max_allowed_jump = 1e-9;

int run_texture(const std::vector<std::string>& args)
{
  po::options_description options("resy texture [MESH] [options]; without MESH and --param the built-in Klein bottle");
  options.add_options()("help,h", "show this help");
  add_map_options(options);
  add_pattern_options(options, "checker");
  options.add_options()("output,o", po::value<std::string>(), "the picture (.png)")(
      "obj", po::value<std::string>(),
      "also write an OBJ with one vt per corner, its .mtl and the tile PNG (other viewers)")(
      "export-tile-size", po::value<int>()->default_value(512),
      "pixels per side of the exported tile PNG")("no-seams", "do not draw the map's seam (green)")(
      "samples", po::value<int>()->default_value(16),
      "points per edge where the colour jump is measured")("json", "print one JSON object on stdout");
  add_picture_options(options);
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "texture", code))
    return code;
  const auto start = Clock::now();
  if(!vm.count("output"))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "-o", "give the picture to write (-o OUT.png)");
  const std::string output = vm["output"].as<std::string>(),
                    obj = vm.count("obj") ? vm["obj"].as<std::string>() : std::string();
  if(!has_suffix(output, {".png", ".PNG"}))
    return fail(ReSy::Error_code::ERROR_UNKNOWN_FORMAT, output, "the picture is written as .png");
  if(!obj.empty() && !has_suffix(obj, {".obj", ".OBJ"}))
    return fail(ReSy::Error_code::ERROR_UNKNOWN_FORMAT, obj, "the textured mesh is written as .obj");
  const std::string pattern_spec = vm["pattern"].as<std::string>();
  const std::size_t colon = pattern_spec.find(':');
  const std::string tile_input = colon == std::string::npos ? std::string() : pattern_spec.substr(colon + 1);
  std::vector<std::string> outputs{output, obj};
  if(!obj.empty())
    for(const char* suffix : {".mtl", "_texture.png"})
      outputs.push_back(obj.substr(0, obj.size() - 4) + suffix);
  if(!outputs_are_new(
         outputs, {vm["mesh"].as<std::string>(), vm.count("param") ? vm["param"].as<std::string>() : "", tile_input},
         code))
    return code;
  ReSy::Texture_options texture;
  if(!read_picture_options(vm, texture.render, code))
    return code;
  texture.render.draw_seams = vm.count("no-seams") == 0;
  const int samples = vm["samples"].as<int>();

  Loaded_map loaded;
  if(!load_map(vm, "texture", loaded, code))
    return code;
  ReSy::Lattice_pattern pattern;
  ReSy::Tile_report tile;
  bool has_tile = false;
  if(!make_cli_pattern(vm, loaded.map.n, pattern, tile, has_tile, code))
    return code;
  ReSy::Error_detail detail;
  ReSy::Pattern_jump_report jumps;
  if(const auto e = ReSy::measure_pattern_jumps(*loaded.surface, loaded.map, pattern, samples, jumps, &detail);
     e != ReSy::Error_code::OK)
    return fail(e, "--samples", detail.message);
  if(jumps.max_color_jump > max_allowed_jump)
    return fail(ReSy::Error_code::ERROR_NOT_CONVERGED, pattern.name(),
                "the pattern jumps by " + std::to_string(jumps.max_color_jump) + " across edge " +
                    std::to_string(jumps.worst_edge) + ": it would be drawn torn; nothing written");
  ReSy::Image image;
  ReSy::Texture_report report;
  if(const auto e = ReSy::render_texture(*loaded.surface, loaded.map, pattern, texture, image, &report, &detail);
     e != ReSy::Error_code::OK)
    return fail(e, loaded.mesh_name, detail.message);
  if(const auto e = ReSy::write_png(output, image); e != ReSy::Error_code::OK)
    return fail(e, output);
  ReSy::Textured_obj_files files;
  if(!obj.empty())
    if(const auto e = ReSy::write_textured_obj(obj, *loaded.surface, loaded.map, pattern,
                                               vm["export-tile-size"].as<int>(), &files, &detail);
       e != ReSy::Error_code::OK)
      return fail(e, obj, detail.message);
  if(vm.count("json")) {
    Json j = map_json(loaded);
    j["pattern"] = pattern.name();
    j["pseudo_scalar"] = pattern.is_pseudo_scalar();
    j["tile"] = tile_json(tile, has_tile);
    j["samples_per_edge"] = jumps.samples_per_edge;
    j["max_color_jump"] = jumps.max_color_jump;
    j["max_height_jump"] = jumps.max_height_jump;
    j["max_color_jump_uncut"] = jumps.max_color_jump_uncut;
    j["output"] = output;
    j["obj"] = obj.empty() ? Json(nullptr) : Json(files.obj);
    j["mtl"] = obj.empty() ? Json(nullptr) : Json(files.mtl);
    j["texture"] = obj.empty() ? Json(nullptr) : Json(files.texture);
    j["width"] = report.render.width;
    j["height"] = report.render.height;
    j["covered_fraction"] = report.render.covered_fraction;
    j["textured_samples"] = report.textured_samples;
    j["seconds_map"] = loaded.seconds;
    j["seconds_texture"] = report.seconds_texture;
    j["seconds_render"] = report.render.seconds;
    j["seconds"] = seconds_since(start);
    print_json(j);
  } else {
    std::cout << "mesh:     " << loaded.mesh_name << " (" << loaded.surface->number_of_faces()
              << " faces), N = " << loaded.map.n << ", map " << loaded.source << " (" << loaded.check.cut_edges
              << " cut edges, " << loaded.check.reflection_transitions << " reflecting)\n"
              << "pattern:  " << pattern.name() << (has_tile && tile.symmetrized ? " (symmetrized)" : "")
              << ", largest colour jump across a cut edge " << jumps.max_color_jump << "\n"
              << "picture:  " << output << (obj.empty() ? "" : ", textured mesh " + obj) << "\n";
  }
  return 0;
}

const Registration registration({"texture", "a p4m / p6m pattern through a seamless map (picture, textured OBJ)",
                                 run_texture});

} // namespace
} // namespace resy_cli
