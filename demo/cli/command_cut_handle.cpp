// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy cut-handle [MESH] --loop L [--collar R] -o OUT [--json]: cut a two-sided non-separating loop and cap both sides.
#include "cli_support.h"
#include "design_cli_support.h"

#include <ReSy/design/attach_part.h>

#include <iostream>

namespace resy_cli {
namespace {

int run_cut_handle(const std::vector<std::string>& args)
{
  po::options_description options("resy cut-handle [MESH] --loop L -o OUT [options]");
  options.add_options()("help,h", "show this help")("mesh", po::value<std::string>()->default_value(""), "input mesh")(
      "loop", po::value<std::string>(), "a two-sided non-separating loop (loop file)")(
      "collar", po::value<int>()->default_value(ReSy::Design_options().collar_rings),
      "rings around each cap that are relaxed")(
      "iterations", po::value<int>()->default_value(ReSy::Design_options().relaxation_iterations), "relaxation steps")(
      "control", "self-intersection control on the relaxation")("no-count", "do not count intersecting pairs")(
      "output,o", po::value<std::string>(), "output mesh (.off, .obj, .ply)")("json",
                                                                              "print one JSON object on stdout");
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "cut-handle", code))
    return code;
  if(!vm.count("loop") || !vm.count("output")) {
    std::cerr << "resy cut-handle: --loop and --output are required\n" << options;
    return usage_exit_code;
  }
  const std::string path = vm["mesh"].as<std::string>(), output = vm["output"].as<std::string>(),
                    loop_path = vm["loop"].as<std::string>();
  if(!design_cli::check_mesh_output(output, {path, loop_path}, code))
    return code;
  ReSy::Design_options design;
  design.collar_rings = vm["collar"].as<int>();
  design.relaxation_iterations = vm["iterations"].as<int>();
  design.control = vm.count("control") > 0;
  design.count_self_intersections = vm.count("no-count") == 0;

  std::shared_ptr<const ReSy::Surface> surface;
  if(!load_surface(path, surface, code))
    return code;
  ReSy::Edge_loop loop;
  if(!design_cli::read_loop(loop_path, *surface, loop, code))
    return code;
  ReSy::Triangle_soup result;
  ReSy::Design_report report;
  ReSy::Error_detail detail;
  if(const auto status = ReSy::cut_handle(*surface, loop, design, result, report, &detail);
     status != ReSy::Error_code::OK)
    return fail(status, path.empty() ? builtin_mesh_name : path, detail.message);
  if(!design_cli::write_mesh(output, result, code))
    return code;
  if(vm.count("json")) {
    Json j;
    j["mesh"] = path.empty() ? builtin_mesh_name : path;
    j["output"] = output;
    j["loop"] = loop_path;
    const Json r = design_cli::to_json(report);
    merge_into(j, r);
    print_json(j);
  } else
    std::cout << "handle cut: " << design_cli::topology_change(report.before, report.after) << "\nwrote " << output
              << "\n";
  return 0;
}

const Registration registration({"cut-handle",
                                 "cut a two-sided non-separating loop and cap both sides (handle removal)",
                                 run_cut_handle});

} // namespace
} // namespace resy_cli
