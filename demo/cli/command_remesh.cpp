// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy remesh [MESH] [--param P.obj | --field F | -N 4|6 --method smooth|curvature] [--faces N | --scale H]
//             [-o OUT.obj|.off|.ply] [--picture OUT.png] [--json]: a quad (N = 4) or triangle (N = 6)
// mesh along a seamless integer-grid map, as a polygon soup that is never cut open (doc/remesh.md).
#include "field_cli_support.h"

#include <ReSy/field/curvature_field.h>
#include <ReSy/remesh/Polygon_soup.h>
#include <ReSy/remesh/extract_grid_mesh.h>
#include <ReSy/remesh/read_param_obj.h>
#include <ReSy/remesh/remesh_surface.h>
#include <ReSy/render/render_surface.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <set>

namespace resy_cli {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

bool ends_with_any(const std::string& s, std::initializer_list<const char*> suffixes)
{
  for(const char* x : suffixes) {
    const std::string suffix(x);
    if(s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0)
      return true;
  }
  return false;
}

// What the command computed, whichever way the map came.
struct Remeshed
{
  std::shared_ptr<const ReSy::Surface> surface; ///< the input surface
  std::string source;                           ///< the field method, the field file or the param file
  ReSy::Seamless_map map;
  ReSy::Polygon_soup output;
  ReSy::Remesh_report report;
  double seconds_field = 0.;
};

// --param P.obj: the mesh and the exact map read back from the OBJ of resy param
bool from_param_file(const po::variables_map& vm, const std::string& path, Remeshed& r, int& code)
{
  const std::string file = vm["param"].as<std::string>();
  ReSy::Param_obj obj;
  ReSy::Error_detail detail;
  if(const auto e = ReSy::read_param_obj(file, obj, &detail); e != ReSy::Error_code::OK)
    return (code =
                fail(e, file,
                     (detail.line > 0 ? "line " + std::to_string(detail.line) + ": " : std::string()) + detail.message),
            false);
  if(!path.empty()) {
    // MESH beside --param must be the mesh the map was made for
    std::shared_ptr<const ReSy::Surface> mesh;
    if(!load_surface(path, mesh, code))
      return false;
    if(mesh->triangles() != obj.soup.triangles || mesh->points() != obj.soup.points)
      return (
          code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, file, "the map was made for another mesh than " + path),
          false);
  }
  if(!make_cli_surface(obj.soup, file, r.surface, code, ReSy::Surface_requirements::manifold()))
    return false;
  const auto clock = Clock::now();
  if(const auto e =
         ReSy::seamless_map_from_corners(*r.surface, obj.n, obj.scale, obj.section, obj.corner_uv, r.map, &detail);
     e != ReSy::Error_code::OK)
    return (code = fail(e, file, detail.message), false);
  r.report.seconds_map = seconds_since(clock);
  r.report.target_edge_length = r.map.scale > 0. ? 1. / r.map.scale : 0.;
  r.source = file;
  ReSy::Grid_mesh_options options;
  const auto extraction = Clock::now();
  if(const auto e = ReSy::extract_grid_mesh(*r.surface, ReSy::corner_geometry(*r.surface), r.map, options, r.output,
                                            r.report.mesh, &detail);
     e != ReSy::Error_code::OK)
    return (code = fail(e, file, detail.message), false);
  r.report.seconds_extraction = seconds_since(extraction);
  if(vm.count("no-distance"))
    return true;
  const auto distance = Clock::now();
  ReSy::Triangle_soup star;
  ReSy::star_subdivision(r.output, star);
  ReSy::Surface_distance_options distance_options;
  distance_options.spacing = r.report.target_edge_length / 8.;
  if(const auto e =
         ReSy::one_sided_hausdorff_distance(star, r.surface->soup(), distance_options, r.report.distance, &detail);
     e != ReSy::Error_code::OK)
    return (code = fail(e, file, detail.message), false);
  r.report.seconds_distance = seconds_since(distance);
  return true;
}

// a field (computed or read), then the whole pipeline of remesh_surface()
bool from_field(const po::variables_map& vm, const std::string& path, const std::string& mesh_name, Remeshed& r,
                int& code)
{
  std::shared_ptr<const ReSy::Field_surface> surface;
  if(!load_field_surface(path, surface, code))
    return false;
  r.surface = surface->surface_pointer();
  ReSy::Error_detail detail;
  const auto clock = Clock::now();
  ReSy::Reflection_field field;
  const std::string method = vm["method"].as<std::string>();
  r.source = method;
  if(method == "curvature" && !vm.count("field")) {
    ReSy::Curvature_field_options curvature;
    curvature.field.n = vm.count("symmetry") ? vm["symmetry"].as<int>() : 4;
    ReSy::Curvature_field_report curvature_report;
    if(const auto e = ReSy::compute_curvature_aligned_field(surface, curvature, field, curvature_report, &detail);
       e != ReSy::Error_code::OK)
      return (code = fail(e, mesh_name, detail.message), false);
  } else if(!load_or_compute_field(vm, surface, field, r.source, code)) {
    return false;
  }
  if(field.symmetry() != 4 && field.symmetry() != 6)
    return (code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, r.source,
                        "remeshing needs N = 4 (quads) or N = 6 (triangles)"),
            false);
  r.seconds_field = seconds_since(clock);
  ReSy::Remesh_options options;
  if(vm.count("scale"))
    options.param.scale = vm["scale"].as<double>();
  if(vm.count("faces"))
    options.param.target_faces = vm["faces"].as<std::size_t>();
  options.param.stiffening_iterations = vm["stiffening"].as<int>();
  options.measure_distance = !vm.count("no-distance");
  if(const auto e = ReSy::remesh_surface(*surface, field, options, r.output, r.map, r.report, &detail);
     e != ReSy::Error_code::OK)
  {
    if(r.map.report.flipped_triangles > 0)
      std::cerr << "resy remesh: the map has " << r.map.report.flipped_triangles << " flipped triangles ("
                << r.map.report.winding_vertices << " winding vertices); try another --faces or --scale\n";
    return (code = fail(e, mesh_name, detail.message), false);
  }
  return true;
}

// the remeshed soup shaded by its display section with its seam, the polygon edges drawn over it and
// the irregular vertices as dots (red: fewer edges than N, blue: more)
ReSy::Error_code draw_picture(const std::string& path, const Remeshed& r, int size, ReSy::Error_detail& detail)
{
  ReSy::Triangle_soup star;
  ReSy::star_subdivision(r.output, star);
  std::shared_ptr<const ReSy::Surface> shown;
  if(const auto e = ReSy::make_surface(std::move(star), shown, ReSy::Surface_requirements(), &detail);
     e != ReSy::Error_code::OK)
    return e;
  const ReSy::Section section = ReSy::display_section(*shown);
  ReSy::Render_options options;
  options.width = options.height = size;
  options.draw_seams = true;
  options.draw_boundary = true;
  options.line_width = 2.5;
  ReSy::Surface_renderer renderer(*shown, section, options);
  if(const auto e = renderer.rasterize(); e != ReSy::Error_code::OK)
    return e;
  std::set<std::pair<std::uint32_t, std::uint32_t>> drawn;
  std::map<std::uint32_t, std::size_t> valence;
  for(const auto& polygon : r.output.polygons)
    for(std::size_t k = 0; k < polygon.size(); ++k) {
      const std::uint32_t a = polygon[k], b = polygon[(k + 1) % polygon.size()];
      if(!drawn.insert({std::min(a, b), std::max(a, b)}).second)
        continue;
      ++valence[a];
      ++valence[b];
      ReSy::Render_polyline line;
      line.points = {r.output.points[a], r.output.points[b]};
      line.color = {40, 40, 40, 255};
      line.width = 1.2;
      renderer.add_polyline(std::move(line));
    }
  const std::size_t regular = static_cast<std::size_t>(r.map.n == 4 ? 4 : 6);
  for(const auto& [v, k] : valence)
    if(k != regular && r.report.mesh.output.boundary_edges == 0) {
      ReSy::Render_marker marker;
      marker.position = r.output.points[v];
      marker.color = k < regular ? ReSy::Color_rgba8{220, 30, 30, 255} : ReSy::Color_rgba8{30, 60, 220, 255};
      marker.radius = 3.5;
      renderer.add_marker(marker);
    }
  ReSy::Image image;
  if(const auto e = renderer.finish(image); e != ReSy::Error_code::OK)
    return e;
  return ReSy::write_png(path, image);
}

Json histogram(const std::vector<std::size_t>& counts, long skip = -1)
{
  Json j = Json::object();
  for(std::size_t k = 0; k < counts.size(); ++k)
    if(counts[k] > 0 && static_cast<long>(k) != skip)
      j[std::to_string(k)] = counts[k];
  return j;
}

Json report_json(const std::string& mesh, const Remeshed& r)
{
  const ReSy::Grid_mesh_report& m = r.report.mesh;
  const ReSy::Param_report& p = r.map.report;
  Json j;
  j["mesh"] = mesh;
  j["source"] = r.source;
  j["n"] = r.map.n;
  j["input"] = to_json(ReSy::compute_topology_report(*r.surface));
  j["output"] = to_json(m.output.topology);
  j["topology_preserved"] = m.topology_preserved;
  j["faces_by_degree"] = histogram(m.output.faces_by_degree);
  j["expected_faces"] = m.expected_faces;
  j["expected_faces_exact"] = m.expected_faces_exact;
  j["irregular_vertices"] = histogram(m.output.interior_valence, r.map.n == 4 ? 4 : 6);
  j["vertex_valences"] = histogram(m.output.interior_valence);
  j["boundary_valences"] = histogram(m.output.boundary_valence);
  Json cones = Json::array();
  for(const auto& c : m.cones)
    cones.push_back(
        {{"vertex", c.vertex},
         {"index_numerator", c.index_numerator},
         {"output_vertex", c.output_vertex == ReSy::Surface::invalid ? Json(nullptr) : Json(c.output_vertex)},
         {"valence", c.valence}});
  j["cones"] = cones;
  const bool measured = r.report.distance.samples > 0;
  j["hausdorff_distance"] = measured ? Json(r.report.distance.max_distance) : Json(nullptr);
  j["hausdorff_mean_distance"] = measured ? Json(r.report.distance.mean_distance) : Json(nullptr);
  j["hausdorff_samples"] = r.report.distance.samples;
  j["hausdorff_spacing"] = r.report.distance.spacing;
  j["target_edge_length"] = r.report.target_edge_length;
  j["scale"] = r.map.scale;
  j["seamless"] = r.map.is_seamless();
  j["flipped_triangles"] = p.flipped_triangles;
  j["degenerate_triangles"] = p.degenerate_triangles;
  j["reflection_transitions"] = p.reflection_transitions;
  j["uv_area_exact"] = p.uv_area_exact;
  j["inverted_faces"] = m.inverted_faces;
  j["pieces"] = m.pieces;
  j["grid_points_at_vertices"] = m.grid_points_at_vertices;
  j["grid_points_on_edges"] = m.grid_points_on_edges;
  j["grid_points_in_faces"] = m.grid_points_in_faces;
  j["seconds_field"] = r.seconds_field;
  j["seconds_matchings"] = r.report.seconds_matchings;
  j["seconds_map"] = r.report.seconds_map;
  j["seconds_extraction"] = r.report.seconds_extraction;
  j["seconds_distance"] = r.report.seconds_distance;
  return j;
}

// the usage checks that need no mesh; returns 0 when the options are fine
int check_options(const po::variables_map& vm, const std::string& path)
{
  const std::string method = vm["method"].as<std::string>();
  if(method != "smooth" && method != "curvature")
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--method",
                "must be 'smooth' or 'curvature', not '" + method + "'");
  if(vm.count("symmetry") && vm["symmetry"].as<int>() != 4 && vm["symmetry"].as<int>() != 6)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "-N", "remeshing needs N = 4 (quads) or N = 6 (triangles)");
  if(vm.count("param") && (vm.count("field") || vm.count("symmetry") || vm.count("scale") || vm.count("faces")))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--param",
                "the map file fixes the field, N and the scale: give none of them");
  if(vm.count("scale") && vm.count("faces"))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--scale", "give --scale or --faces, not both");
  if(vm.count("scale") && !(vm["scale"].as<double>() > 0. && std::isfinite(vm["scale"].as<double>())))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--scale", "must be a positive number");
  if(vm.count("faces") && vm["faces"].as<std::size_t>() == 0)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--faces", "must be positive");
  if(vm["size"].as<int>() < 16 || vm["size"].as<int>() > 8192)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--size", "must be in [16, 8192]");
  std::vector<std::string> inputs = {path};
  for(const char* key : {"param", "field"})
    if(vm.count(key))
      inputs.push_back(vm[key].as<std::string>());
  for(const char* key : {"output", "picture"})
    if(vm.count(key)) {
      const std::string out = vm[key].as<std::string>();
      for(const std::string& in : inputs)
        if(out == in)
          return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, out, "the output would overwrite an input");
      const bool mesh = std::string(key) == "output";
      if(mesh ? !ends_with_any(out, {".obj", ".OBJ", ".off", ".OFF", ".ply", ".PLY"})
              : !ends_with_any(out, {".png", ".PNG"}))
        return fail(ReSy::Error_code::ERROR_UNKNOWN_FORMAT, out,
                    mesh ? "the mesh is written as .obj, .off or .ply" : "the picture is written as .png");
    }
  if(vm.count("output") && vm.count("picture") && vm["output"].as<std::string>() == vm["picture"].as<std::string>())
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, vm["output"].as<std::string>(),
                "--output and --picture are the same file");
  return 0;
}

int run_remesh(const std::vector<std::string>& args)
{
  po::options_description options(
      "resy remesh [MESH] [options]; without MESH (and without --param) the built-in Klein bottle");
  options.add_options()("help,h", "show this help")("mesh", po::value<std::string>()->default_value(""),
                                                    "input mesh (closed)")(
      "param", po::value<std::string>(),
      "the OBJ written by resy param -o (mesh and exact map); MESH optional, then checked")(
      "field", po::value<std::string>(), "a field file written by resy field (instead of computing one)")(
      "symmetry,N", po::value<int>(), "4 (quads) or 6 (triangles); default 4")(
      "method", po::value<std::string>()->default_value("smooth"), "field to compute: smooth or curvature")(
      "scale", po::value<double>(), "grid lines per unit length (edge length 1/H)")(
      "faces", po::value<std::size_t>(), "wanted number of faces (default: one cell per 8 input triangles)")(
      "stiffening", po::value<int>()->default_value(5), "at most K re-solves of the map stiffening flipped triangles")(
      "output,o", po::value<std::string>(), "write the polygon mesh (.obj, .off or .ply; quads stay quads)")(
      "picture", po::value<std::string>(), "draw the result with its seam (.png)")(
      "no-distance", "skip the Hausdorff distance to the input (the slowest check at 50k triangles)")(
      "size", po::value<int>()->default_value(800), "picture size in pixels")("json",
                                                                              "print one JSON object on stdout");
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "remesh", code))
    return code;
  const auto start = Clock::now();
  const std::string path = vm["mesh"].as<std::string>();
  const std::string mesh_name =
      vm.count("param") ? vm["param"].as<std::string>() : (path.empty() ? builtin_mesh_name : path);
  if(const int e = check_options(vm, path); e != 0)
    return e;
  Remeshed r;
  if(vm.count("param") ? !from_param_file(vm, path, r, code) : !from_field(vm, path, mesh_name, r, code))
    return code;
  ReSy::Error_detail detail;
  if(vm.count("output"))
    if(const auto e =
           ReSy::write_polygon_soup(vm["output"].as<std::string>(), r.output, ReSy::Write_options(), &detail);
       e != ReSy::Error_code::OK)
      return fail(e, vm["output"].as<std::string>(), detail.message);
  if(vm.count("picture"))
    if(const auto e = draw_picture(vm["picture"].as<std::string>(), r, vm["size"].as<int>(), detail);
       e != ReSy::Error_code::OK)
      return fail(e, vm["picture"].as<std::string>(), detail.message);
  const ReSy::Grid_mesh_report& m = r.report.mesh;
  if(vm.count("json")) {
    Json j = report_json(mesh_name, r);
    j["output_file"] = vm.count("output") ? Json(vm["output"].as<std::string>()) : Json(nullptr);
    j["picture"] = vm.count("picture") ? Json(vm["picture"].as<std::string>()) : Json(nullptr);
    j["seconds"] = seconds_since(start);
    print_json(j);
  } else {
    const ReSy::Topology_report& t = m.output.topology;
    std::cout << "mesh:        " << mesh_name << " (" << r.surface->number_of_faces() << " triangles), N = " << r.map.n
              << ", " << r.source << "\n"
              << "result:      " << m.faces << (r.map.n == 4 ? " quads" : " triangles") << " (the uv area promises "
              << m.expected_faces_exact << "), " << m.vertices << " vertices, " << m.edges << " edges, " << m.seam_edges
              << " seam edges as stored\n"
              << "topology:    " << t.classification << ", chi " << t.euler_characteristic
              << (m.topology_preserved ? " (preserved)" : " (CHANGED)") << "\n"
              << "distance:    ";
    if(r.report.distance.samples > 0)
      std::cout << "Hausdorff " << r.report.distance.max_distance << " to the input (edge length "
                << r.report.target_edge_length << ")\n";
    else
      std::cout << "not measured\n";
  }
  return 0;
}

const Registration registration({"remesh", "quad or triangle mesh along a seamless map, never cut open (polygon soup)",
                                 run_remesh});

} // namespace
} // namespace resy_cli
