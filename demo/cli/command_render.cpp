// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy render [MESH] -o out.png: a two-sided shaded picture with seams and boundaries.
#include "render_cli_support.h"

#include <ReSy/render/field_drawing.h>
#include <ReSy/render/reflection_field_directions.h>
#include <ReSy/render/render_surface.h>

#include <chrono>
#include <cmath>
#include <iostream>

namespace resy_cli {
namespace {

po::options_description render_options()
{
  po::options_description options(
      "resy render [MESH] -o OUT.png [options]\n"
      "Two-sided shading of the chosen section: the side its vertex order points to is warm (orange),\n"
      "the other side cool (blue); a one-sided surface shows both, and the colour flips across the seam");
  options.add_options()("help,h", "show this help")("output,o", po::value<std::string>()->default_value(""),
                                                    "output picture (.png), required");
  add_surface_options(options);
  add_field_options(options);
  options.add_options()("singularities",
                        "mark the field's singularities (red: positive index, blue: negative; size by |index|)")(
      "streamlines", "draw evenly spaced streamlines of every line family of the field")(
      "lic", "line integral convolution texture of the field")("separation", po::value<double>()->default_value(12.),
                                                               "streamline spacing in pixels, in [2, 200]")(
      "lic-length", po::value<double>()->default_value(10.), "LIC kernel half-length in pixels, in [1, 200]");
  add_picture_options(options);
  options.add_options()("seams", "draw the seam edges (green)")("boundary", "draw the boundary edges (black)")(
      "nonmanifold", "draw edges with three or more triangles (red)")("flat", "one normal per triangle")(
      "transparent", "transparent background instead of white")("line-width", po::value<double>()->default_value(3.),
                                                                "seam/boundary width in pixels, in [0.5, 64]")(
      "supersampling", po::value<int>()->default_value(2), "samples per pixel along each axis, in [1, 8]")(
      "threads", po::value<int>()->default_value(0),
      "worker threads (0: all cores)")("json", "print one JSON object on stdout");
  return options;
}

/// adds the LIC texture, streamlines and singularity markers the options ask for; returns the
/// number of streamlines drawn, or false with `exit_code` set
bool draw_field(const po::variables_map& vm, const Loaded_field& loaded, ReSy::Surface_renderer& renderer,
                std::size_t& streamlines, int& exit_code)
{
  const ReSy::Reflection_field_directions directions(loaded.field);
  if(vm.count("lic")) {
    ReSy::Lic_options lic;
    lic.kernel_length = vm["lic-length"].as<double>();
    std::vector<float> intensity;
    if(const auto error = ReSy::compute_lic(renderer, directions, lic, intensity); error != ReSy::Error_code::OK) {
      exit_code = fail(error, "--lic");
      return false;
    }
    renderer.set_sample_intensity(std::move(intensity));
  }
  if(vm.count("streamlines")) {
    ReSy::Screen_streamline_options placement;
    placement.separation = vm["separation"].as<double>();
    for(auto& line : ReSy::place_streamlines(renderer, directions, placement)) {
      ReSy::Render_polyline polyline;
      polyline.points = std::move(line.points);
      polyline.color = {25, 25, 25, 255};
      polyline.width = 1.2;
      renderer.add_polyline(std::move(polyline));
      ++streamlines;
    }
  }
  if(vm.count("singularities"))
    for(const auto& marker : ReSy::singularity_markers(ReSy::marked_singularities(loaded.singularities)))
      renderer.add_marker(marker);
  return true;
}

void print_report(const po::variables_map& vm, const std::string& name, const ReSy::Render_options& render,
                  const ReSy::Render_report& report, const Loaded_field& loaded, std::size_t streamlines,
                  double seconds)
{
  const std::string output = vm["output"].as<std::string>();
  if(vm.count("json")) {
    Json j;
    j["mesh"] = name;
    j["output"] = output;
    j["width"] = report.width;
    j["height"] = report.height;
    j["supersampling"] = report.supersampling;
    j["section"] = vm["section"].as<std::string>();
    j["triangles"] = report.triangles;
    j["visible_triangles"] = report.visible_triangles;
    j["seam_edges"] = report.seam_edges;
    j["boundary_edges"] = report.boundary_edges;
    j["nonmanifold_edges"] = report.nonmanifold_edges;
    if(!loaded.field.is_empty()) {
      j["field"] = loaded.source;
      j["n"] = loaded.field.symmetry();
      j["singularities"] = loaded.singularities.singularities.size();
      j["index_numerator_sum"] = loaded.singularities.numerator_sum;
      j["streamlines"] = streamlines;
    }
    j["covered_fraction"] = report.covered_fraction;
    j["front_fraction"] = report.front_fraction;
    j["render_seconds"] = report.seconds;
    j["seconds"] = seconds;
    print_json(j);
  } else {
    std::cout << "wrote " << output << " (" << report.width << "x" << report.height << ", " << report.visible_triangles
              << " of " << report.triangles << " triangles visible, " << report.seam_edges << " seam edges"
              << (render.draw_seams ? " drawn" : "") << ", " << report.boundary_edges << " boundary edges"
              << (render.draw_boundary ? " drawn" : "") << ", surface on "
              << std::lround(100. * report.covered_fraction) << "% of the picture, "
              << std::lround(100. * report.front_fraction) << "% of it front side)\n";
  }
}

int run_render(const std::vector<std::string>& args)
{
  const po::options_description options = render_options();
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "render", code))
    return code;

  const std::string output = vm["output"].as<std::string>();
  if(output.empty()) {
    return usage_fail("give the output picture with -o OUT.png (see resy render --help)");
  }
  if(!has_suffix(output, {".png", ".PNG"}))
    return fail(ReSy::Error_code::ERROR_UNKNOWN_FORMAT, output, "the picture is written as PNG: name it *.png");
  ReSy::Render_options render;
  if(!read_picture_options(vm, render, code))
    return code;
  render.draw_seams = vm.count("seams") > 0;
  render.draw_boundary = vm.count("boundary") > 0;
  render.draw_nonmanifold = vm.count("nonmanifold") > 0;
  render.smooth_shading = vm.count("flat") == 0;
  render.transparent_background = vm.count("transparent") > 0;
  render.line_width = vm["line-width"].as<double>();
  render.supersampling = vm["supersampling"].as<int>();
  render.threads = vm["threads"].as<int>();
  if(!(render.line_width >= 0.5 && render.line_width <= 64.))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--line-width", "must be in [0.5, 64]");
  if(render.supersampling < 1 || render.supersampling > 8)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--supersampling", "must be in [1, 8]");
  if(render.threads < 0)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--threads", "must be >= 0");

  const bool wants_field = vm.count("singularities") || vm.count("streamlines") || vm.count("lic");
  if(wants_field && vm["field"].as<std::string>().empty())
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "render",
                "--singularities, --streamlines and --lic need --field FILE|smooth");
  const double separation = vm["separation"].as<double>(), lic_length = vm["lic-length"].as<double>();
  if(!(separation >= 2. && separation <= 200.))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--separation", "must be in [2, 200]");
  if(!(lic_length >= 1. && lic_length <= 200.))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--lic-length", "must be in [1, 200]");

  const auto start = std::chrono::steady_clock::now();
  Shown_surface shown;
  Loaded_field loaded;
  if(!load_shown_surface_and_field(vm, shown, loaded, code))
    return code;
  const std::string& name = shown.name;
  ReSy::Surface_renderer renderer(*shown.surface, shown.section, render);
  if(const auto error = renderer.rasterize(); error != ReSy::Error_code::OK)
    return fail(error, name);
  std::size_t streamlines = 0;
  if(!loaded.field.is_empty() && !draw_field(vm, loaded, renderer, streamlines, code))
    return code;
  ReSy::Image image;
  ReSy::Render_report report;
  if(const auto error = renderer.finish(image, &report); error != ReSy::Error_code::OK)
    return fail(error, name);
  if(const auto error = ReSy::write_png(output, image); error != ReSy::Error_code::OK)
    return fail(error, output, "cannot write the picture (missing directory or no permission?)");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  print_report(vm, name, render, report, loaded, streamlines, seconds);
  return 0;
}

const Registration registration({"render", "picture (PNG): two-sided shading, seams, boundaries", run_render});

} // namespace
} // namespace resy_cli
