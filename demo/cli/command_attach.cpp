// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy attach [MESH] --loop L [--loop L2] --part P [--keep a|b] [--collar R] [--twisted] -o OUT [--json]:
// replace one side of a separating loop by a canonical part, or join two holes by a tube.
#include "cli_support.h"
#include "design_cli_support.h"

#include <ReSy/design/attach_part.h>
#include <ReSy/design/canonical_parts.h>

#include <iostream>

namespace resy_cli {
namespace {

void add_design_options(po::options_description& options)
{
  options.add_options()("keep", po::value<std::string>()->default_value("b"),
                        "the side to keep: b (default: side a, the smaller, is replaced) or a")(
      "collar", po::value<int>()->default_value(ReSy::Design_options().collar_rings),
      "rings around each glued loop that are relaxed")(
      "iterations", po::value<int>()->default_value(ReSy::Design_options().relaxation_iterations), "relaxation steps")(
      "control", "self-intersection control: shorten or reject steps that make a pair outside the allowed set")(
      "allowed", po::value<std::string>(), "a file of input face ids that may intersect (besides the new part)")(
      "no-count", "do not count intersecting pairs before and after");
}

bool read_design_options(const po::variables_map& vm, ReSy::Design_options& options, int& code)
{
  const std::string keep = vm["keep"].as<std::string>();
  if(keep != "a" && keep != "b") {
    code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--keep", "a or b");
    return false;
  }
  options.keep_side_a = keep == "a";
  options.collar_rings = vm["collar"].as<int>();
  options.relaxation_iterations = vm["iterations"].as<int>();
  options.control = vm.count("control") > 0;
  options.count_self_intersections = vm.count("no-count") == 0;
  if(vm.count("allowed") && !design_cli::read_id_file(vm["allowed"].as<std::string>(), options.allowed_faces, code))
    return false;
  return true;
}

int run_attach(const std::vector<std::string>& args)
{
  po::options_description options("resy attach [MESH] --loop L [--loop L2] --part P -o OUT [options]");
  options.add_options()("help,h", "show this help")("mesh", po::value<std::string>()->default_value(""), "input mesh")(
      "loop", po::value<std::vector<std::string>>(),
      "a separating loop (loop file); twice for a tube between two holes")(
      "part", po::value<std::string>(),
      "disk, mobius, cross-cap, handle, cross-handle, klein-bottle (with two loops: handle or cross-handle, or tube)")(
      "twisted", "two loops: glue the tube so that it reverses the orientation (a cross-handle)")(
      "direction", po::value<std::string>()->default_value("best"),
      "one loop: best, forward or backward (the part's boundary along the loop)")(
      "output,o", po::value<std::string>(), "output mesh (.off, .obj, .ply)")("json",
                                                                              "print one JSON object on stdout");
  add_design_options(options);
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "attach", code))
    return code;
  if(!vm.count("loop") || !vm.count("part") || !vm.count("output")) {
    std::cerr << "resy attach: --loop, --part and --output are required\n" << options;
    return usage_exit_code;
  }
  const std::string path = vm["mesh"].as<std::string>(), output = vm["output"].as<std::string>();
  const auto loop_paths = vm["loop"].as<std::vector<std::string>>();
  const std::string part_name = vm["part"].as<std::string>();
  if(loop_paths.size() > 2)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--loop", "one loop (a part) or two (a tube)");
  ReSy::Part_kind kind = ReSy::Part_kind::DISK;
  const bool tube = loop_paths.size() == 2;
  if(tube ? (part_name != "handle" && part_name != "cross-handle" && part_name != "crosshandle" && part_name != "tube")
          : !ReSy::part_kind_from_name(part_name, kind))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--part",
                tube ? "with two loops the part is handle, cross-handle or tube"
                     : "one of disk, mobius, cross-cap, handle, cross-handle, klein-bottle");
  ReSy::Design_options design;
  if(!read_design_options(vm, design, code))
    return code;
  design.twisted = vm.count("twisted") > 0 || part_name == "cross-handle" || part_name == "crosshandle";
  const std::string direction = vm["direction"].as<std::string>();
  if(direction != "best" && direction != "forward" && direction != "backward")
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--direction", "best, forward or backward");
  design.direction = direction == "forward"    ? ReSy::Gluing_direction::FORWARD
                     : direction == "backward" ? ReSy::Gluing_direction::BACKWARD
                                               : ReSy::Gluing_direction::BEST;
  std::vector<std::string> inputs{path};
  inputs.insert(inputs.end(), loop_paths.begin(), loop_paths.end());
  if(vm.count("allowed"))
    inputs.push_back(vm["allowed"].as<std::string>());
  if(!design_cli::check_mesh_output(output, inputs, code))
    return code;

  std::shared_ptr<const ReSy::Surface> surface;
  if(!load_surface(path, surface, code))
    return code;
  std::vector<ReSy::Edge_loop> loops(loop_paths.size());
  for(std::size_t k = 0; k < loops.size(); ++k)
    if(!design_cli::read_loop(loop_paths[k], *surface, loops[k], code))
      return code;
  ReSy::Triangle_soup result;
  ReSy::Design_report report;
  ReSy::Error_detail detail;
  const ReSy::Error_code status = tube
                                      ? ReSy::attach_tube(*surface, loops[0], loops[1], design, result, report, &detail)
                                      : ReSy::attach_part(*surface, loops[0], kind, design, result, report, &detail);
  if(status != ReSy::Error_code::OK)
    return fail(status, path.empty() ? builtin_mesh_name : path, detail.message);
  if(!design_cli::write_mesh(output, result, code))
    return code;

  if(vm.count("json")) {
    Json j;
    j["mesh"] = path.empty() ? builtin_mesh_name : path;
    j["output"] = output;
    j["loops"] = loop_paths;
    j["twisted"] = tube ? Json(design.twisted) : Json(nullptr);
    const Json r = design_cli::to_json(report);
    merge_into(j, r);
    print_json(j);
  } else
    std::cout << report.part << " attached: " << design_cli::topology_change(report.before, report.after) << "\nwrote "
              << output << "\n";
  return 0;
}

const Registration registration(
    {"attach", "replace one side of a separating loop by a canonical part, or join two holes by a tube", run_attach});

} // namespace
} // namespace resy_cli
