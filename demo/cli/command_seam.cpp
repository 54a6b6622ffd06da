// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy seam [MESH] --flip-faces LIST | --flip-region FILE | --flip-side LOOP:a|b | --flip-ball X,Y,Z,R -o OUT [--json]:
// seam editing, the stored vertex orders of a region reversed.
#include "cli_support.h"
#include "design_cli_support.h"

#include <ReSy/design/seam_editing.h>
#include <ReSy/design/self_intersection_control.h>
#include <ReSy/surface/Section.h>

#include <iostream>
#include <sstream>

namespace resy_cli {
namespace {

int run_seam(const std::vector<std::string>& args)
{
  po::options_description options(
      "resy seam [MESH] --flip-faces a,b,... | --flip-region FILE | --flip-side LOOP:a|b | --flip-ball X,Y,Z,R -o OUT");
  options.add_options()("help,h", "show this help")("mesh", po::value<std::string>()->default_value(""), "input mesh")(
      "flip-faces", po::value<std::string>(), "face ids whose vertex orders are reversed")(
      "flip-region", po::value<std::string>(), "a file of face ids (one or more per line, # comments)")(
      "flip-side", po::value<std::string>(), "LOOP:a or LOOP:b: the faces on that side of a separating loop")(
      "flip-ball", po::value<std::string>(), "X,Y,Z,R: the faces whose centroid is within R of (X,Y,Z)")(
      "avoid", po::value<std::string>(),
      "double-curve:R or a face file: choose vertex orders whose seam avoids that region")(
      "output,o", po::value<std::string>(), "output mesh (.off, .obj, .ply)")("json",
                                                                              "print one JSON object on stdout");
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "seam", code))
    return code;
  const int regions = static_cast<int>(vm.count("flip-faces") + vm.count("flip-region") + vm.count("flip-side") +
                                       vm.count("flip-ball") + vm.count("avoid"));
  if(regions != 1 || !vm.count("output")) {
    std::cerr << "resy seam: give one region (--flip-faces, --flip-region, --flip-side, --flip-ball or --avoid) and "
                 "--output\n"
              << options;
    return usage_exit_code;
  }
  const std::string path = vm["mesh"].as<std::string>(), output = vm["output"].as<std::string>();
  std::vector<std::string> inputs{path};
  for(const char* key : {"flip-region", "avoid"})
    if(vm.count(key))
      inputs.push_back(vm[key].as<std::string>());
  std::string side_loop, side;
  if(vm.count("flip-side")) {
    const std::string s = vm["flip-side"].as<std::string>();
    const auto colon = s.rfind(':');
    side_loop = colon == std::string::npos ? s : s.substr(0, colon);
    side = colon == std::string::npos ? "a" : s.substr(colon + 1);
    if(side != "a" && side != "b")
      return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--flip-side", "expected LOOP:a or LOOP:b");
    inputs.push_back(side_loop);
  }
  if(!design_cli::check_mesh_output(output, inputs, code))
    return code;
  std::shared_ptr<const ReSy::Surface> surface;
  if(!load_surface(path, surface, code))
    return code;

  std::vector<std::uint32_t> faces;
  ReSy::Error_detail detail;
  if(vm.count("flip-faces") && !design_cli::parse_ids(vm["flip-faces"].as<std::string>(), faces))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--flip-faces", "expected comma-separated face ids");
  if(vm.count("flip-region") && !design_cli::read_id_file(vm["flip-region"].as<std::string>(), faces, code))
    return code;
  if(vm.count("flip-side")) {
    ReSy::Edge_loop loop;
    if(!design_cli::read_loop(side_loop, *surface, loop, code))
      return code;
    if(const auto e = ReSy::faces_on_side(*surface, loop, side == "b", faces, &detail); e != ReSy::Error_code::OK)
      return fail(e, side_loop, detail.message);
  }
  if(vm.count("flip-ball")) {
    std::string s = vm["flip-ball"].as<std::string>();
    for(char& c : s)
      if(c == ',')
        c = ' ';
    std::istringstream in(s);
    double x[4];
    if(!(in >> x[0] >> x[1] >> x[2] >> x[3]))
      return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--flip-ball", "expected X,Y,Z,R");
    faces = ReSy::faces_within(*surface, {x[0], x[1], x[2]}, x[3]);
  }
  long seams_in_region = -1;
  if(vm.count("avoid")) {
    const std::string a = vm["avoid"].as<std::string>();
    std::vector<std::uint8_t> region(surface->number_of_faces(), 0);
    if(a.rfind("double-curve:", 0) == 0)
      region = ReSy::faces_near_double_curve(*surface, std::atoi(a.c_str() + 13));
    else {
      std::vector<std::uint32_t> ids;
      if(!design_cli::read_id_file(a, ids, code))
        return code;
      for(auto f : ids)
        if(f < region.size())
          region[f] = 1;
    }
    ReSy::Section section;
    seams_in_region = static_cast<long>(ReSy::section_avoiding(*surface, region, section));
    for(std::uint32_t f = 0; f < surface->number_of_faces(); ++f)
      if(section.is_reversed(f))
        faces.push_back(f);
  }
  ReSy::Triangle_soup result;
  ReSy::Seam_edit_report report;
  if(const auto e = ReSy::flip_region(*surface, faces, result, report, &detail); e != ReSy::Error_code::OK)
    return fail(e, path.empty() ? builtin_mesh_name : path, detail.message);
  if(!design_cli::write_mesh(output, result, code))
    return code;
  const ReSy::Topology_report topology = ReSy::compute_topology_report(result);
  if(vm.count("json")) {
    Json j;
    j["mesh"] = path.empty() ? builtin_mesh_name : path;
    j["output"] = output;
    j["flipped_faces"] = report.flipped_faces;
    j["region_boundary_edges"] = report.region_boundary_edges;
    j["seam_edges_before"] = report.seam_edges_before;
    j["seam_edges_after"] = report.seam_edges_after;
    j["seam_length_before"] = report.seam_length_before;
    j["seam_length_after"] = report.seam_length_after;
    j["seam_edges_in_region"] = seams_in_region >= 0 ? Json(seams_in_region) : Json(nullptr);
    const Json info = to_json(topology);
    merge_into(j, info);
    print_json(j);
  } else
    std::cout << report.flipped_faces << " faces reversed; seam edges as stored " << report.seam_edges_before << " -> "
              << report.seam_edges_after << "\nwrote " << output << " (" << topology.classification << ")\n";
  return 0;
}

const Registration registration(
    {"seam", "seam editing: reverse the stored vertex orders of a region (the seam moves by its boundary)", run_seam});

} // namespace
} // namespace resy_cli
