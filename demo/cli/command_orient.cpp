// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy orient MESH -o OUT [--json]: choose vertex orders with few seam edges.
#include "cli_support.h"

#include <ReSy/surface/Section.h>
#include <ReSy/surface/Soup_connectivity.h>

#include <iostream>

namespace resy_cli {
namespace {

int run_orient(const std::vector<std::string>& args)
{
  po::options_description options("resy orient [MESH] -o OUT [options]");
  options.add_options()("help,h", "show this help")("mesh", po::value<std::string>()->default_value(""),
                                                    "input mesh (- for standard input)")(
      "output,o", po::value<std::string>()->required(),
      "output mesh (.off, .obj, .ply, or - for standard output with --format)")(
      "format", po::value<std::string>(),
      "the format of a mesh read from or written to -: off, obj, ply (ply-binary for output)")(
      "passes", po::value<int>()->default_value(ReSy::Orientation_options().max_improvement_passes),
      "local improvement passes")("json", "print one JSON object on stdout");
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "orient", code))
    return code;
  const std::string path = vm["mesh"].as<std::string>(), output = vm["output"].as<std::string>();
  if(vm["passes"].as<int>() < 0)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--passes", "must be >= 0");
  if(!check_stream_output(output, code))
    return code;
  if(output != standard_stream && (ReSy::format_from_extension(output) == ReSy::Mesh_format::UNKNOWN ||
                                   ReSy::format_from_extension(output) == ReSy::Mesh_format::STL_ASCII))
    return fail(ReSy::Error_code::ERROR_UNKNOWN_FORMAT, output, "write .off, .obj or .ply");

  std::shared_ptr<const ReSy::Surface> surface;
  if(!load_surface(path, surface, code))
    return code;
  const ReSy::Soup_connectivity& connectivity = surface->connectivity();
  ReSy::Section section;
  ReSy::Orientation_options orientation_options;
  orientation_options.max_improvement_passes = vm["passes"].as<int>();
  progress("choosing vertex orders");
  const auto report = ReSy::orient_with_few_seams(connectivity, section, orientation_options);
  const auto oriented = section.applied_to(surface->soup());
  if(!write_mesh(output, oriented, code))
    return code;
  progress("computing the topology of the result");
  const auto topology = ReSy::compute_topology_report(oriented);

  if(vm.count("json")) {
    Json j;
    j["mesh"] = path.empty() ? builtin_mesh_name : path;
    j["output"] = output;
    j["seam_edges_before"] = report.seam_edges_before;
    j["seam_edges_after"] = report.seam_edges_after;
    j["seam_length_before"] = report.seam_length_before;
    j["seam_length_after"] = report.seam_length_after;
    j["reversed_faces"] = report.reversed_faces;
    j["improvement_passes"] = report.improvement_passes;
    j["orientable"] = topology.orientable == ReSy::Tristate::UNKNOWN ? Json(nullptr)
                                                                     : Json(topology.orientable == ReSy::Tristate::YES);
    j["classification"] = topology.classification;
    print_json(j);
  } else {
    human_out(output) << "seam edges: " << report.seam_edges_before << " as stored -> " << report.seam_edges_after
                      << " (length " << report.seam_length_before << " -> " << report.seam_length_after << "), "
                      << report.reversed_faces << " faces reversed\n"
                      << "wrote " << output << " (" << topology.classification << ")\n";
  }
  return 0;
}

const Registration registration({"orient", "choose vertex orders with a short seam (nothing is cut)", run_orient});

} // namespace
} // namespace resy_cli
