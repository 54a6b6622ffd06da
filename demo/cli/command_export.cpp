// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy export [MESH] --seams L.obj --boundary L.obj --colored C.ply: files for other viewers.
#include "render_cli_support.h"

#include <ReSy/render/export_edges.h>

#include <iostream>
#include <map>

namespace resy_cli {
namespace {

int run_export(const std::vector<std::string>& args)
{
  po::options_description options(
      "resy export [MESH] [--seams OBJ] [--boundary OBJ] [--nonmanifold OBJ] [--colored PLY]\n"
      "Edges as OBJ polylines ('l' lines, one group per kind; give the same file twice to get both\n"
      "groups in it) and a PLY with vertex colours (seam green, boundary black, non-manifold red)\n"
      "and the triangles in the vertex orders of the chosen section");
  options.add_options()("help,h", "show this help");
  add_surface_options(options);
  options.add_options()("seams", po::value<std::string>(), "write the seam edges to this .obj")(
      "boundary", po::value<std::string>(), "write the boundary edges to this .obj")(
      "nonmanifold", po::value<std::string>(),
      "write the non-manifold edges to this .obj")("colored", po::value<std::string>(), "write a vertex-coloured .ply")(
      "segments", "write every polyline as 2-point 'l' lines, one per edge (MeshLab and meshio drop longer ones)")(
      "json", "print one JSON object on stdout");
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "export", code))
    return code;
  if(!vm.count("seams") && !vm.count("boundary") && !vm.count("nonmanifold") && !vm.count("colored"))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "export",
                "nothing to write: give --seams, --boundary, --nonmanifold or --colored");

  Shown_surface shown;
  if(!load_shown_surface(vm, shown, code))
    return code;
  const std::string& name = shown.name;
  const std::shared_ptr<const ReSy::Surface>& surface = shown.surface;
  const ReSy::Section& section = shown.section;

  Json j;
  j["mesh"] = name;
  j["section"] = vm["section"].as<std::string>();
  // Several kinds may share one file: collect the groups per path (in a fixed order).
  std::map<std::string, std::vector<ReSy::Edge_group>> files;
  const std::pair<const char*, ReSy::Edge_class> kinds[] = {{"seams", ReSy::Edge_class::SEAM},
                                                            {"boundary", ReSy::Edge_class::BOUNDARY},
                                                            {"nonmanifold", ReSy::Edge_class::NON_MANIFOLD}};
  for(const auto& [flag, kind] : kinds) {
    if(!vm.count(flag))
      continue;
    ReSy::Edge_group group{flag, ReSy::select_edges(*surface, section, kind)};
    j[std::string(flag) + "_edges"] = group.edges.size();
    j[std::string(flag) + "_polylines"] = ReSy::chain_edges(*surface, group.edges).size();
    files[vm[flag].as<std::string>()].push_back(std::move(group));
  }
  for(const auto& [path, groups] : files)
    if(const auto error = ReSy::write_edges_obj(path, *surface, groups, vm.count("segments") > 0);
       error != ReSy::Error_code::OK)
      return fail(error, path);
  if(vm.count("colored")) {
    const std::string path = vm["colored"].as<std::string>();
    const auto colors = ReSy::edge_class_vertex_colors(*surface, section);
    if(const auto error = ReSy::write_colored_ply(path, surface->soup(), section, colors);
       error != ReSy::Error_code::OK)
      return fail(error, path);
    j["colored"] = path;
  }
  Json outputs = Json::array();
  for(const auto& entry : files)
    outputs.push_back(entry.first);
  j["obj_files"] = outputs;
  if(vm.count("json"))
    print_json(j);
  else
    std::cout << j.dump(2) << "\n";
  return 0;
}

const Registration registration({"export", "seams/boundaries as OBJ polylines, vertex-coloured PLY", run_export});

} // namespace
} // namespace resy_cli
