// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy hatch [MESH] --field FIELD -o out.svg: a pen-and-ink drawing along the field.
#include "render_cli_support.h"

#include <ReSy/render/hatching.h>
#include <ReSy/render/reflection_field_directions.h>

#include <chrono>
#include <cmath>
#include <iostream>

namespace resy_cli {
namespace {

int run_hatch(const std::vector<std::string>& args)
{
  po::options_description options(
      "resy hatch [MESH] --field FIELD|smooth -o OUT.svg [options]\n"
      "Pen-and-ink drawing (after Hertzmann & Zorin): hatches along every line family of the field,\n"
      "evenly spaced (Jobard-Lefer) and denser in shadow, none in highlights, with visible silhouettes\n"
      "and boundaries; hidden parts are removed against a depth buffer");
  options.add_options()("help,h", "show this help")("output,o", po::value<std::string>()->default_value(""),
                                                    "output drawing (.svg), required")(
      "preview", po::value<std::string>()->default_value(""), "also write the drawing rasterized to this .png");
  add_surface_options(options);
  add_field_options(options);
  add_picture_options(options);
  options.add_options()("separation", po::value<double>()->default_value(6.),
                        "hatch spacing in shadow, pixels, in [2, 200]")(
      "hatch-width", po::value<double>()->default_value(0.6),
      "hatch pen width in pixels")("seams", "draw the seam in green")("json", "print one JSON object on stdout");
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "hatch", code))
    return code;
  const std::string output = vm["output"].as<std::string>(), preview = vm["preview"].as<std::string>();
  if(output.empty()) {
    return usage_fail("give the output drawing with -o OUT.svg (see resy hatch --help)");
  }
  if(!has_suffix(output, {".svg"}))
    return fail(ReSy::Error_code::ERROR_UNKNOWN_FORMAT, output, "the drawing is written as SVG: name it *.svg");
  if(!preview.empty() && !has_suffix(preview, {".png"}))
    return fail(ReSy::Error_code::ERROR_UNKNOWN_FORMAT, preview, "the preview is a PNG: name it *.png");
  if(vm["field"].as<std::string>().empty())
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "hatch", "give the field with --field FILE|smooth");
  ReSy::Render_options render;
  if(!read_picture_options(vm, render, code))
    return code;
  render.supersampling = 2;
  ReSy::Hatching_options hatching;
  hatching.lines.separation = vm["separation"].as<double>();
  hatching.hatch_width = vm["hatch-width"].as<double>();
  hatching.draw_seams = vm.count("seams") > 0;
  if(!(hatching.lines.separation >= 2. && hatching.lines.separation <= 200.))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--separation", "must be in [2, 200]");
  if(!(hatching.hatch_width >= 0.05 && hatching.hatch_width <= 20.))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--hatch-width", "must be in [0.05, 20]");

  const auto start = std::chrono::steady_clock::now();
  Shown_surface shown;
  Loaded_field loaded;
  if(!load_shown_surface_and_field(vm, shown, loaded, code))
    return code;
  const std::string& name = shown.name;
  ReSy::Surface_renderer renderer(*shown.surface, shown.section, render);
  if(const auto error = renderer.rasterize(); error != ReSy::Error_code::OK)
    return fail(error, name);
  const ReSy::Reflection_field_directions directions(loaded.field);
  ReSy::Vector_drawing drawing;
  ReSy::Hatching_report report;
  if(const auto error = ReSy::hatch_surface(renderer, directions, hatching, drawing, &report);
     error != ReSy::Error_code::OK)
    return fail(error, "hatch");
  if(const auto error = ReSy::write_svg(output, drawing); error != ReSy::Error_code::OK)
    return fail(error, output, "cannot write the drawing (missing directory or no permission?)");
  if(!preview.empty())
    if(const auto error = ReSy::write_png(preview, ReSy::rasterize_drawing(drawing)); error != ReSy::Error_code::OK)
      return fail(error, preview, "cannot write the preview");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if(vm.count("json")) {
    Json j;
    j["mesh"] = name;
    j["field"] = loaded.source;
    j["n"] = loaded.field.symmetry();
    j["output"] = output;
    j["width"] = drawing.width;
    j["height"] = drawing.height;
    j["hatch_lines"] = report.hatch_lines;
    j["hatch_points"] = report.hatch_points;
    j["silhouette_curves"] = report.silhouette_curves;
    j["outline_strokes"] = report.outline_strokes;
    j["strokes"] = drawing.strokes.size();
    j["seconds"] = seconds;
    print_json(j);
  } else {
    std::cout << "wrote " << output << " (" << drawing.width << "x" << drawing.height << ", " << report.hatch_lines
              << " hatch lines, " << report.outline_strokes << " outline strokes, field " << loaded.source << ")\n";
  }
  return 0;
}

const Registration registration({"hatch", "pen-and-ink drawing (SVG) along a direction field", run_hatch});

} // namespace
} // namespace resy_cli
