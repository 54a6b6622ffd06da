// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy cover [MESH] [--field F | -N n] --layout coincident|docking|pairwise [--offset D] [--spacing S]
//            [-o OUT.obj|OUT.ply] [--picture OUT.png] [--size S] [--no-self-intersections] [--no-refine] [--json]:
// the N-fold branched cover of an N-ReSy field, its cut graph and a layout glued by index (doc/cover.md).
#include "field_cli_support.h"

#include <ReSy/cover/Branched_cover.h>
#include <ReSy/cover/cover_cut_graph.h>
#include <ReSy/cover/cover_layout.h>
#include <ReSy/cover/write_cover.h>
#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/param/face_matchings.h>
#include <ReSy/render/render_surface.h>
#include <ReSy/surface/Topology_report.h>

#include <chrono>
#include <cmath>
#include <iostream>

namespace resy_cli {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

bool ends_with(const std::string& s, const std::string& suffix)
{
  if(s.size() < suffix.size())
    return false;
  for(std::size_t i = 0; i < suffix.size(); ++i)
    if(std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i])
      return false;
  return true;
}

const char* kind_name(ReSy::Cover_path_kind k)
{
  switch(k) {
  case ReSy::Cover_path_kind::GROUP: return "group";
  case ReSy::Cover_path_kind::CLOSING: return "closing";
  case ReSy::Cover_path_kind::LOOP: return "loop";
  case ReSy::Cover_path_kind::PARALLEL: return "parallel";
  case ReSy::Cover_path_kind::BOUNDARY: return "boundary";
  }
  return "?";
}

const char* group_name(ReSy::Cover_group_kind k)
{
  return k == ReSy::Cover_group_kind::PAIR ? "pair" : k == ReSy::Cover_group_kind::CHAIN ? "chain" : "mixed";
}

/*!
 * the layout shaded with one colour per layer through the public renderer only: three renders of
 * the soup in white, each with the per-sample intensity of one colour channel of the face seen there
 * (faces from the visibility buffer), combined channel by channel. Shading is linear in the
 * intensity, so the result is the layer colours lit once.
 */
ReSy::Error_code draw_picture(const std::string& path, const ReSy::Cover_layout& layout, int size,
                              ReSy::Error_detail& detail)
{
  std::shared_ptr<const ReSy::Surface> surface;
  if(const auto e = ReSy::make_surface(layout.soup, surface, ReSy::Surface_requirements(), &detail);
     e != ReSy::Error_code::OK)
    return e;
  const ReSy::Section section = ReSy::display_section(*surface);
  ReSy::Render_options options;
  options.width = options.height = size;
  options.front_color = options.back_color = {255, 255, 255, 255};
  ReSy::Image result(size, size);
  for(int channel = 0; channel < 3; ++channel) {
    ReSy::Surface_renderer renderer(*surface, section, options);
    if(const auto e = renderer.rasterize(); e != ReSy::Error_code::OK)
      return e;
    const ReSy::Surface_frame& frame = renderer.frame();
    std::vector<float> intensity(frame.keys.size(), 1.f);
    for(std::size_t s = 0; s < intensity.size(); ++s)
      if(frame.covered(s))
        intensity[s] = ReSy::cover_piece_color(layout, frame.face(s))[channel] / 255.f;
    renderer.set_sample_intensity(std::move(intensity));
    ReSy::Image image;
    if(const auto e = renderer.finish(image); e != ReSy::Error_code::OK)
      return e;
    for(std::size_t i = 0; i < image.pixels.size(); i += 4)
      result.pixels[i + channel] = image.pixels[i + channel];
  }
  return ReSy::write_png(path, result);
}

Json cut_json(const ReSy::Cover_cut_graph& cut)
{
  Json paths = Json::array();
  for(const auto& p : cut.paths)
    paths.push_back({{"kind", kind_name(p.kind)},
                     {"edges", p.edges.size()},
                     {"closed", p.closed},
                     {"one_sided", p.one_sided},
                     {"group", p.group},
                     {"jump", p.jump},
                     {"transpositions", p.transpositions},
                     {"fixed_sheets", p.fixed_sheets},
                     {"longest_cycle", p.longest_cycle}});
  return paths;
}

Json report_json(const ReSy::Surface& base, const ReSy::Branched_cover& cover, const ReSy::Cover_cut_graph& cut,
                 const ReSy::Cover_layout& layout, const std::string& layout_name)
{
  const ReSy::Riemann_hurwitz& rh = cover.riemann_hurwitz;
  Json j;
  j["n"] = cover.n;
  j["base"] = to_json(ReSy::compute_topology_report(base));
  j["cover"] = to_json(cover.topology);
  j["riemann_hurwitz"] = {
      {"predicted", rh.predicted}, {"branching", rh.branching},         {"holds", rh.holds},
      {"measured", rh.measured},   {"branch_points", rh.branch_points}, {"lifts_hold", rh.lifts_hold}};
  j["refined_edges"] = cover.base.split_edges;
  j["layout"] = layout_name;
  j["cut_paths"] = cut_json(cut);
  Json groups = Json::array();
  for(const auto& g : cut.groups)
    groups.push_back({{"kind", group_name(g.kind)},
                      {"cones", g.cones},
                      {"index_numerators", g.numerators},
                      {"paths", g.paths},
                      {"polygon", g.polygon},
                      {"inside_faces", g.inside_faces}});
  j["groups"] = groups;
  j["ungrouped"] = cut.ungrouped;
  j["generator_loops"] = cut.generator_loops;
  j["essential_loops"] = cut.essential_loops;
  j["notes"] = cut.notes;
  j["tubes"] = layout.tubes.size();
  j["sealed_openings"] = layout.sealed_openings;
  j["openings"] = layout.openings;
  j["docking_stations"] = layout.stations.size();
  Json stations = Json::array();
  for(const auto& s : layout.stations)
    stations.push_back({{"layers", s.layers},
                        {"holes", s.holes},
                        {"euler_characteristic", s.euler_characteristic},
                        {"orientable", s.orientable},
                        {"genus", s.genus},
                        {"faces", s.faces}});
  j["stations"] = stations;
  j["layout_topology"] = to_json(layout.topology);
  j["matches_cover"] = layout.matches_cover;
  j["self_intersecting_pairs"] =
      layout.self_intersections_counted ? Json(layout.self_intersecting_pairs) : Json(nullptr);
  return j;
}

// the checks of the command line that need no mesh; 0 when they pass
int check_arguments(const po::variables_map& vm, const std::string& path, ReSy::Cover_layout_kind& kind)
{
  const std::string name = vm["layout"].as<std::string>();
  if(name == "coincident")
    kind = ReSy::Cover_layout_kind::COINCIDENT;
  else if(name == "docking")
    kind = ReSy::Cover_layout_kind::DOCKING;
  else if(name == "pairwise")
    kind = ReSy::Cover_layout_kind::PAIRWISE;
  else
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--layout",
                "must be coincident, docking or pairwise, not '" + name + "'");
  if(vm.count("symmetry") &&
     (vm["symmetry"].as<int>() < 1 || vm["symmetry"].as<int>() > ReSy::Field_options::max_symmetry))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "-N",
                "must be in [1, " + std::to_string(ReSy::Field_options::max_symmetry) + "]");
  if(!std::isfinite(vm["offset"].as<double>()))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--offset", "must be a finite number");
  if(!(vm["spacing"].as<double>() >= 0. && std::isfinite(vm["spacing"].as<double>())))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--spacing", "must be a number >= 0");
  if(vm["size"].as<int>() < 16 || vm["size"].as<int>() > 8192)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--size", "must be in [16, 8192]");
  for(const char* key : {"output", "picture"})
    if(vm.count(key)) {
      const std::string out = vm[key].as<std::string>();
      if(out == path || (vm.count("field") && out == vm["field"].as<std::string>()))
        return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, out, "the output would overwrite an input");
      const bool output = std::string(key) == "output";
      if(output ? !ends_with(out, ".obj") && !ends_with(out, ".ply") : !ends_with(out, ".png"))
        return fail(ReSy::Error_code::ERROR_UNKNOWN_FORMAT, out,
                    output ? "the cover is written as .obj or .ply" : "the picture is written as .png");
    }
  if(vm.count("output") && vm.count("picture") && vm["output"].as<std::string>() == vm["picture"].as<std::string>())
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, vm["output"].as<std::string>(),
                "--output and --picture are the same file");
  return 0;
}

int run_cover(const std::vector<std::string>& args)
{
  po::options_description options("resy cover [MESH] [options]; without MESH the built-in Klein bottle");
  options.add_options()("help,h", "show this help")("mesh", po::value<std::string>()->default_value(""), "input mesh")(
      "field", po::value<std::string>(), "a field file written by resy field (instead of the smoothest field)")(
      "symmetry,N", po::value<int>(), "symmetry order of the smoothest field (default 4)")(
      "layout", po::value<std::string>()->default_value("coincident"), "coincident, docking or pairwise")(
      "offset", po::value<double>()->default_value(0.), "coincident: move layer i by i * D along the section normal")(
      "spacing", po::value<double>()->default_value(0.), "docking, pairwise: distance between layers (0: automatic)")(
      "output,o", po::value<std::string>(),
      "write the layout (.obj with a group per layer and a .mtl, or .ply with face colours)")(
      "picture", po::value<std::string>(), "draw the layout with one colour per layer (.png)")(
      "size", po::value<int>()->default_value(800),
      "picture size in pixels")("no-self-intersections", "do not count the intersecting triangle pairs of the layout")(
      "no-refine", "refuse (instead of splitting) edges whose two ends are branch points")(
      "json", "print one JSON object on stdout");
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "cover", code))
    return code;
  const auto start = Clock::now();
  const std::string path = vm["mesh"].as<std::string>();
  const std::string mesh_name = path.empty() ? builtin_mesh_name : path;
  ReSy::Cover_layout_options layout_options;
  if(const int e = check_arguments(vm, path, layout_options.kind); e != 0)
    return e;
  layout_options.offset = vm["offset"].as<double>();
  layout_options.spacing = vm["spacing"].as<double>();
  layout_options.count_self_intersections = !vm.count("no-self-intersections");

  std::shared_ptr<const ReSy::Field_surface> surface;
  if(!load_field_surface(path, surface, code))
    return code;
  ReSy::Error_detail detail;
  auto clock = Clock::now();
  ReSy::Reflection_field field;
  std::string source;
  if(!load_or_compute_field(vm, surface, field, source, code))
    return code;
  const double seconds_field = seconds_since(clock);
  clock = Clock::now();
  ReSy::Face_matchings matchings;
  if(const auto e = ReSy::compute_face_matchings(*surface, field, matchings, &detail); e != ReSy::Error_code::OK)
    return fail(e, mesh_name, detail.message);
  ReSy::Cover_options cover_options;
  cover_options.refine_adjacent_branch_points = !vm.count("no-refine");
  ReSy::Branched_cover cover;
  if(const auto e = ReSy::compute_branched_cover(surface->surface_pointer(), matchings, cover, cover_options, &detail);
     e != ReSy::Error_code::OK)
    return fail(e, mesh_name, detail.message);
  const double seconds_cover = seconds_since(clock);
  clock = Clock::now();
  ReSy::Cover_cut_options cut_options;
  cut_options.polygonal = layout_options.kind == ReSy::Cover_layout_kind::PAIRWISE;
  ReSy::Cover_cut_graph cut;
  if(const auto e = ReSy::compute_cover_cut_graph(cover.base, cut, cut_options, &detail); e != ReSy::Error_code::OK)
    return fail(e, mesh_name, detail.message);
  const double seconds_cut = seconds_since(clock);
  clock = Clock::now();
  ReSy::Cover_layout layout;
  if(const auto e = ReSy::compute_cover_layout(cover, cut, layout_options, layout, &detail); e != ReSy::Error_code::OK)
    return fail(e, mesh_name, detail.message + "; nothing written");
  const double seconds_layout = seconds_since(clock);
  if(vm.count("output"))
    if(const auto e = ReSy::write_cover_layout(vm["output"].as<std::string>(), layout, &detail);
       e != ReSy::Error_code::OK)
      return fail(e, vm["output"].as<std::string>(), detail.message);
  if(vm.count("picture"))
    if(const auto e = draw_picture(vm["picture"].as<std::string>(), layout, vm["size"].as<int>(), detail);
       e != ReSy::Error_code::OK)
      return fail(e, vm["picture"].as<std::string>(), detail.message);
  if(!cover.riemann_hurwitz.holds)
    std::cerr << "resy cover: warning: Riemann-Hurwitz does not hold (predicted " << cover.riemann_hurwitz.predicted
              << ", measured " << cover.riemann_hurwitz.measured << ")\n";
  if(vm.count("json")) {
    Json j = report_json(surface->surface(), cover, cut, layout, vm["layout"].as<std::string>());
    j["mesh"] = mesh_name;
    j["field"] = source;
    j["output"] = vm.count("output") ? Json(vm["output"].as<std::string>()) : Json(nullptr);
    j["picture"] = vm.count("picture") ? Json(vm["picture"].as<std::string>()) : Json(nullptr);
    j["seconds_field"] = seconds_field;
    j["seconds_cover"] = seconds_cover;
    j["seconds_cut"] = seconds_cut;
    j["seconds_layout"] = seconds_layout;
    j["seconds"] = seconds_since(start);
    print_json(j);
  } else {
    const ReSy::Riemann_hurwitz& rh = cover.riemann_hurwitz;
    std::cout << "mesh:      " << mesh_name << " (chi " << matchings.euler_characteristic << "), N = " << cover.n
              << ", field " << source << "\n"
              << "cover:     " << cover.topology.classification << ", chi " << cover.topology.euler_characteristic
              << " (" << (rh.holds ? "=" : "!=") << " Riemann-Hurwitz " << rh.predicted << ", " << rh.branch_points
              << " branch points)\n"
              << "cut graph: " << cut.groups.size() << " groups, " << cut.paths.size() << " paths, "
              << cut.essential_loops << " loops\n"
              << "layout:    " << vm["layout"].as<std::string>() << ", " << layout.tubes.size() << " tubes, "
              << layout.stations.size() << " docking stations, "
              << (layout.matches_cover ? "same surface as the cover" : "NOT the cover") << "\n";
  }
  return 0;
}

const Registration registration({"cover", "branched covering space of a field: layers, tubes, docking stations",
                                 run_cover});

} // namespace
} // namespace resy_cli
