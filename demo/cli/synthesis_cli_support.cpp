// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "synthesis_cli_support.h"

#include "field_cli_support.h"

#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/param/face_matchings.h>
#include <ReSy/param/seamless_map.h>

#include <chrono>
#include <filesystem>
#include <iostream>

namespace resy_cli {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

bool same_soup(const ReSy::Triangle_soup& a, const ReSy::Triangle_soup& b)
{
  return a.points == b.points && a.triangles == b.triangles;
}

/// a seamless map computed from the mesh as `resy param` does by default
bool compute_map(const po::variables_map& vm, const std::string& command, Loaded_map& loaded, int& exit_code)
{
  const std::string path = vm["mesh"].as<std::string>();
  std::shared_ptr<const ReSy::Field_surface> surface;
  if(!load_field_surface(path, surface, exit_code))
    return false;
  ReSy::Field_options field_options;
  field_options.n = vm.count("symmetry") ? vm["symmetry"].as<int>() : 4;
  if(field_options.n != 4 && field_options.n != 6) {
    exit_code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "-N", "maps are made for N = 4 or N = 6");
    return false;
  }
  ReSy::Reflection_field field;
  ReSy::Field_report field_report;
  ReSy::Error_detail detail;
  if(const auto e = ReSy::compute_smoothest_field(surface, field_options, field, field_report, &detail);
     e != ReSy::Error_code::OK)
  {
    exit_code = fail(e, loaded.mesh_name, detail.message);
    return false;
  }
  ReSy::Face_matchings matchings;
  if(const auto e = ReSy::compute_face_matchings(*surface, field, matchings, &detail); e != ReSy::Error_code::OK) {
    exit_code = fail(e, loaded.mesh_name, detail.message);
    return false;
  }
  ReSy::Param_options param;
  if(vm.count("faces"))
    param.target_faces = vm["faces"].as<std::size_t>();
  ReSy::Seamless_map map;
  const ReSy::Surface& base = surface->surface();
  if(const auto e = ReSy::compute_seamless_map(base, ReSy::corner_geometry(base), matchings, param, map, &detail);
     e != ReSy::Error_code::OK)
  {
    exit_code = fail(e, loaded.mesh_name, detail.message);
    return false;
  }
  if(!map.is_seamless()) {
    exit_code =
        fail(ReSy::Error_code::ERROR_NOT_CONVERGED, loaded.mesh_name, "the computed map is not exactly seamless");
    return false;
  }
  std::cerr << "resy " << command << ": no --param given: the map was computed from the mesh (smoothest "
            << field_options.n << "-field, resy param's defaults)\n";
  loaded.surface = surface->surface_pointer();
  loaded.map = ReSy::corner_uv_map(map);
  loaded.scale = map.scale;
  loaded.source = "computed";
  return true;
}

} // namespace

void add_map_options(po::options_description& options)
{
  options.add_options()("mesh", po::value<std::string>()->default_value(""),
                        "input mesh; without it the built-in Klein bottle (or the mesh of --param)")(
      "param", po::value<std::string>(),
      "a map written by 'resy param -o' (OBJ, read back exactly); without it the map is computed here")(
      "symmetry,N", po::value<int>(), "N of a computed map: 4 (default) or 6")(
      "faces", po::value<std::size_t>(), "grid cells of a computed map (default: one per 8 triangles)");
}

bool load_map(const po::variables_map& vm, const std::string& command, Loaded_map& loaded, int& exit_code)
{
  const auto start = Clock::now();
  const std::string path = vm["mesh"].as<std::string>();
  loaded.mesh_name = path.empty() ? builtin_mesh_name : path;
  if(vm.count("faces") && vm["faces"].as<std::size_t>() == 0) {
    exit_code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--faces", "must be positive");
    return false;
  }
  ReSy::Error_detail detail;
  if(!vm.count("param")) {
    if(!compute_map(vm, command, loaded, exit_code))
      return false;
  } else {
    loaded.param_path = vm["param"].as<std::string>();
    ReSy::Triangle_soup soup;
    ReSy::Param_obj_info info;
    if(const auto e = ReSy::read_param_obj(loaded.param_path, soup, loaded.map, info, &detail);
       e != ReSy::Error_code::OK) {
      exit_code = fail(e, loaded.param_path + (detail.line ? ": line " + std::to_string(detail.line) : std::string()),
                       detail.message);
      return false;
    }
    if(vm.count("symmetry") && vm["symmetry"].as<int>() != info.n) {
      exit_code =
          fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, loaded.param_path,
               "the map has N = " + std::to_string(info.n) + " but -N is " + std::to_string(vm["symmetry"].as<int>()));
      return false;
    }
    if(path.empty()) {
      loaded.mesh_name = loaded.param_path;
    } else {
      ReSy::Triangle_soup mesh;
      ReSy::Read_report read;
      if(const auto e = load_mesh(path, mesh, read); e != ReSy::Error_code::OK) {
        exit_code = ReSy::exit_code(e);
        return false;
      }
      if(!same_soup(mesh, soup)) {
        exit_code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, loaded.param_path,
                         "the map was not made for " + path +
                             " (its points or triangles differ); give the map alone or its own mesh");
        return false;
      }
    }
    if(!make_cli_surface(std::move(soup), loaded.mesh_name, loaded.surface, exit_code,
                         ReSy::Surface_requirements::manifold()))
      return false;
    loaded.scale = info.scale;
    loaded.source = "file";
  }
  if(const auto e = ReSy::check_corner_uv_map(*loaded.surface, loaded.map, loaded.check, &detail);
     e != ReSy::Error_code::OK)
  {
    exit_code = fail(e, loaded.param_path.empty() ? loaded.mesh_name : loaded.param_path, detail.message);
    return false;
  }
  if(!loaded.check.seamless) {
    exit_code =
        fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, loaded.param_path.empty() ? loaded.mesh_name : loaded.param_path,
             "the map is not seamless at edge " + std::to_string(loaded.check.first_bad_edge) +
                 " (no transition of the group carries one side to the other, or it reflects off the seam): a texture "
                 "would tear");
    return false;
  }
  if(loaded.check.flipped_triangles > 0)
    std::cerr << "resy " << command << ": warning: the map has " << loaded.check.flipped_triangles
              << " flipped triangles (the pattern is continuous but folded there)\n";
  loaded.seconds = seconds_since(start);
  return true;
}

void add_pattern_options(po::options_description& options, const std::string& default_pattern)
{
  options.add_options()("pattern", po::value<std::string>()->default_value(default_pattern),
                        "grid, checker, hex (N = 6), weave, pseudo, image:FILE.png or pseudo-image:FILE.png")(
      "line-width", po::value<double>()->default_value(0.08), "grid and hex line width in cell sides, in (0, 0.5]")(
      "no-symmetrize", "refuse an image tile that is not invariant under the group instead of averaging it")(
      "tile-size", po::value<int>()->default_value(0),
      "resample image tiles to this square size (0: the image's larger side, at most 1024)");
}

bool make_cli_pattern(const po::variables_map& vm, int n, ReSy::Lattice_pattern& pattern, ReSy::Tile_report& tile,
                      bool& has_tile, int& exit_code)
{
  ReSy::Pattern_options options;
  options.line_width = vm["line-width"].as<double>();
  options.symmetrize = vm.count("no-symmetrize") == 0;
  options.tile_size = vm["tile-size"].as<int>();
  const std::string spec = vm["pattern"].as<std::string>();
  has_tile = spec.rfind("image:", 0) == 0 || spec.rfind("pseudo-image:", 0) == 0;
  ReSy::Error_detail detail;
  if(const auto e = ReSy::make_pattern(spec, n, options, pattern, &tile, &detail); e != ReSy::Error_code::OK) {
    exit_code = fail(e, "--pattern " + spec, detail.message);
    return false;
  }
  return true;
}

Json map_json(const Loaded_map& loaded)
{
  Json j;
  j["mesh"] = loaded.mesh_name;
  j["param"] = loaded.param_path.empty() ? Json(nullptr) : Json(loaded.param_path);
  j["map_source"] = loaded.source;
  j["n"] = loaded.map.n;
  j["scale"] = loaded.scale;
  j["vertices"] = loaded.surface->number_of_used_vertices();
  j["faces"] = loaded.surface->number_of_faces();
  j["cut_edges"] = loaded.check.cut_edges;
  j["reflection_transitions"] = loaded.check.reflection_transitions;
  j["seam_edges"] = loaded.check.seam_edges;
  j["flipped_triangles"] = loaded.check.flipped_triangles;
  return j;
}

Json tile_json(const ReSy::Tile_report& tile, bool has_tile)
{
  if(!has_tile)
    return Json(nullptr);
  return Json{{"image_width", tile.image_width}, {"image_height", tile.image_height}, {"tile_size", tile.tile_size},
              {"resampled", tile.resampled},     {"group_order", tile.group_order},   {"asymmetry", tile.asymmetry},
              {"symmetrized", tile.symmetrized}};
}

bool outputs_are_new(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs, int& exit_code)
{
  auto same = [](const std::string& a, const std::string& b) {
    std::error_code error;
    if(std::filesystem::exists(a, error) && std::filesystem::exists(b, error))
      return std::filesystem::equivalent(a, b, error);
    return std::filesystem::weakly_canonical(a, error) == std::filesystem::weakly_canonical(b, error);
  };
  for(std::size_t i = 0; i < outputs.size(); ++i) {
    if(outputs[i].empty())
      continue;
    for(const auto& in : inputs)
      if(!in.empty() && same(outputs[i], in)) {
        exit_code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, outputs[i], "the output would overwrite an input");
        return false;
      }
    for(std::size_t k = 0; k < i; ++k)
      if(!outputs[k].empty() && same(outputs[i], outputs[k])) {
        exit_code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, outputs[i], "two outputs are the same file");
        return false;
      }
  }
  return true;
}

std::vector<Synthesis_demo_stage> synthesis_demo_stages(const std::string& mesh, const std::string& folder,
                                                        const std::string& size)
{
  const auto in = [&](const std::string& file) { return (std::filesystem::path(folder) / file).string(); };
  std::vector<std::string> m;
  if(!mesh.empty())
    m.push_back(mesh);
  auto with_mesh = [&](std::vector<std::string> a) {
    a.insert(a.begin(), m.begin(), m.end());
    return a;
  };
  std::vector<Synthesis_demo_stage> stages;
  stages.push_back({"param_map", "seamless 4-map with reflection transitions", "param",
                    with_mesh({"--json", "-N", "4", "--faces", "300", "-o", in("param.obj")}), "", ""});
  stages.push_back(
      {"texture",
       "texture through the map",
       "texture",
       {"--json", "--param", in("param.obj"), "--pattern", "checker", "-o", in("synthesis_texture.png"), "--obj",
        in("textured.obj"), "--size", size},
       "synthesis_texture.png",
       "A p4m-invariant checker read through the seamless map: it runs on across the green seam, where the map's "
       "transitions reflect, with no jump (the largest colour jump across a cut edge is in report.json)."});
  stages.push_back(
      {"displace",
       "geometry synthesis by displacement",
       "displace",
       {"--json", "--param", in("param.obj"), "--pattern", "pseudo", "--levels", "1", "-o", in("displaced.obj"),
        "--picture", in("synthesis_displaced.png"), "--size", size},
       "synthesis_displaced.png",
       "Displacement along the section's normal by a pseudo-scalar height (h(Mx+t) = det(M) h(x)): the normal flips at "
       "the seam and so does the height, so bumps and dents meet there without a tear; the topology is the input's."});
  stages.push_back(
      {"stripes", "stripe pattern of the smoothest line field", "stripes",
       with_mesh({"--json", "-o", in("stripes.obj"), "--phases", in("stripes_phases.obj"), "--picture",
                  in("synthesis_stripes.png"), "--size", size}),
       "synthesis_stripes.png",
       "Stripes along the smoothest 2-field (Knoeppel et al. 2015): one eigenvector, no global map, no orientation; "
       "the stripes fork only in the marked triangles."});
  return stages;
}

} // namespace resy_cli
