// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy generate SHAPE -o OUT [--resolution R] [--json]: canonical surfaces stitched by index.
#include "cli_support.h"

#include <ReSy/shapes/generate_shape.h>

#include <iostream>

namespace resy_cli {
namespace {

std::string joined_shape_names()
{
  std::string names;
  for(const auto& n : ReSy::shape_names())
    names += (names.empty() ? "" : ", ") + n;
  return names;
}

int run_generate(const std::vector<std::string>& args)
{
  const ReSy::Shape_options defaults;
  po::options_description options("resy generate SHAPE -o OUT [options]\nshapes: " + joined_shape_names());
  options.add_options()("help,h", "show this help")("shape", po::value<std::string>()->required(), "shape name")(
      "output,o", po::value<std::string>()->required(),
      "output mesh (.off, .obj, .ply, or - for standard output with --format)")(
      "format", po::value<std::string>(), "the format written to -: off, obj, ply or ply-binary")(
      "resolution,r", po::value<int>()->default_value(defaults.resolution), "grid subdivisions (4..4096)")(
      "genus", po::value<int>()->default_value(defaults.genus), "genus of the 'genus' shape")(
      "p", po::value<int>()->default_value(defaults.p), "knot parameter p (torus-knot, mobius-knot)")(
      "q", po::value<int>()->default_value(defaults.q), "knot parameter q")("json", "print one JSON object on stdout");
  po::positional_options_description positional;
  positional.add("shape", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "generate", code))
    return code;
  const std::string shape = vm["shape"].as<std::string>(), output = vm["output"].as<std::string>();
  if(!check_stream_output(output, code))
    return code;
  const auto format = ReSy::format_from_extension(output);
  if(output != standard_stream && (format == ReSy::Mesh_format::UNKNOWN || format == ReSy::Mesh_format::STL_ASCII))
    return fail(ReSy::Error_code::ERROR_UNKNOWN_FORMAT, output, "write .off, .obj or .ply");

  ReSy::Shape_options shape_options;
  shape_options.resolution = vm["resolution"].as<int>();
  shape_options.genus = vm["genus"].as<int>();
  shape_options.p = vm["p"].as<int>();
  shape_options.q = vm["q"].as<int>();
  ReSy::Triangle_soup soup;
  ReSy::Shape_info info;
  progress("generating " + shape);
  if(const auto error = ReSy::generate_shape(shape, soup, info, shape_options); error != ReSy::Error_code::OK)
    return fail(error, shape, "unknown shape or parameter out of range (shapes: " + joined_shape_names() + ")");
  progress("computing the topology of " + shape);
  const auto report = ReSy::compute_topology_report(soup);
  // The generator's textbook topology and the measured one must agree; say so loudly (and write
  // nothing) if not.
  const bool agrees = report.euler_characteristic == info.euler_characteristic &&
                      (report.orientable == ReSy::Tristate::YES) == info.orientable &&
                      report.boundary_loops == static_cast<std::size_t>(info.boundary_loops);
  if(!agrees) {
    std::cerr << "resy generate: " << shape << ": measured topology differs from the textbook value (a bug)\n";
    return internal_exit_code;
  }
  if(!write_mesh(output, soup, code))
    return code;

  if(vm.count("json")) {
    Json j;
    j["shape"] = info.name;
    j["output"] = output;
    j["resolution"] = shape_options.resolution;
    j["expected_euler_characteristic"] = info.euler_characteristic;
    j["expected_orientable"] = info.orientable;
    j["expected_boundary_loops"] = info.boundary_loops;
    j["immersion"] = info.immersion;
    j["pinch_points"] = info.pinch_points;
    j["max_identification_error"] = info.max_identification_error;
    merge_into(j, to_json(report));
    print_json(j);
  } else {
    human_out(output) << "wrote " << output << ": " << info.name << ", " << soup.triangles.size() << " triangles, "
                      << report.classification << " (chi " << report.euler_characteristic << ")"
                      << (info.pinch_points ? ", " + std::to_string(info.pinch_points) + " pinch points"
                                            : std::string())
                      << "\n";
  }
  return 0;
}

const Registration registration({"generate", "canonical surfaces: sphere, torus, mobius, klein-bottle, boy, ...",
                                 run_generate});

} // namespace
} // namespace resy_cli
