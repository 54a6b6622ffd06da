// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy streamlines [MESH] [--field FILE | -N n] [--lines K] [--separatrices OUT.obj] -o LINES.obj [--json]:
// streamlines of every member direction of an N-ReSy field, as OBJ polylines.
#include "field_cli_support.h"

#include <ReSy/field/Field_surface.h>
#include <ReSy/field/field_io.h>
#include <ReSy/field/singularities.h>
#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/topology/separatrices.h>
#include <ReSy/topology/streamlines.h>

#include <chrono>
#include <iostream>
#include <map>
#include <memory>

namespace resy_cli {
namespace {

struct Timings
{
  double field, trace, total;
};

void print_report(const po::variables_map& vm, const std::string& mesh_name, const ReSy::Field_surface& surface,
                  const ReSy::Reflection_field& field, const std::string& source,
                  const std::vector<ReSy::Streamline>& lines, const ReSy::Singularity_report& singularities,
                  const std::vector<ReSy::Separatrix>& separatrices, const Timings& seconds)
{
  std::map<std::string, std::size_t> stops;
  double total_length = 0.;
  std::size_t points = 0, seam_crossings = 0, closed = 0;
  for(const auto& line : lines) {
    ++stops[ReSy::streamline_stop_name(line.stop_forward)];
    if(line.stop_forward != ReSy::Streamline_stop::CLOSED)
      ++stops[ReSy::streamline_stop_name(line.stop_backward)];
    closed += line.stop_forward == ReSy::Streamline_stop::CLOSED;
    total_length += line.length;
    points += line.points.size();
    seam_crossings += line.seam_crossings;
  }
  if(vm.count("json")) {
    Json j;
    j["mesh"] = mesh_name;
    j["vertices"] = surface.number_of_used_vertices();
    j["faces"] = surface.number_of_faces();
    j["field"] = source;
    j["n"] = field.symmetry();
    j["families"] = ReSy::streamline_families(field.symmetry());
    j["lines"] = lines.size();
    j["closed_lines"] = closed;
    j["points"] = points;
    j["total_length"] = total_length;
    j["seam_crossings"] = seam_crossings;
    Json stop_counts = Json::object();
    for(const auto& [name, count] : stops)
      stop_counts[name] = count;
    j["line_ends"] = stop_counts;
    j["singularities"] = singularities.singularities.size();
    if(vm.count("separatrices")) {
      Json list = Json::array();
      for(const auto& x : separatrices) {
        Json s;
        s["singularity"] = x.singularity;
        s["face"] = x.face;
        s["index_numerator"] = x.index_numerator;
        s["direction"] = {x.radial.direction[0], x.radial.direction[1], x.radial.direction[2]};
        s["outgoing"] = x.radial.outgoing;
        s["points"] = x.line.points.size();
        s["length"] = x.line.length;
        s["stop"] = ReSy::streamline_stop_name(x.line.stop_forward);
        list.push_back(s);
      }
      j["separatrices"] = list;
    }
    j["output"] = vm.count("output") ? Json(vm["output"].as<std::string>()) : Json(nullptr);
    j["separatrices_output"] = vm.count("separatrices") ? Json(vm["separatrices"].as<std::string>()) : Json(nullptr);
    j["seconds_field"] = seconds.field;
    j["seconds_trace"] = seconds.trace;
    j["seconds"] = seconds.total;
    print_json(j);
  } else {
    std::cout << "mesh:                 " << mesh_name << " (" << surface.number_of_used_vertices() << " vertices, "
              << surface.number_of_faces() << " faces)\n"
              << "field:                " << source << ", N = " << field.symmetry() << ", "
              << singularities.singularities.size() << " singular triangles\n"
              << "streamlines:          " << lines.size() << " (" << closed << " closed), total length " << total_length
              << ", " << seam_crossings << " seam crossings\n";
    if(vm.count("separatrices"))
      std::cout << "separatrices:         " << separatrices.size() << "\n";
    if(vm.count("output"))
      std::cout << "wrote " << vm["output"].as<std::string>() << "\n";
    if(vm.count("separatrices"))
      std::cout << "wrote " << vm["separatrices"].as<std::string>() << "\n";
  }
}

/// the field of `--field FILE`, or the smoothest field with `-N` (default 4)
int run_streamlines(const std::vector<std::string>& args)
{
  po::options_description options("resy streamlines [MESH] [options]; without MESH the built-in Klein bottle");
  options.add_options()("help,h", "show this help")("mesh", po::value<std::string>()->default_value(""), "input mesh")(
      "field", po::value<std::string>(), "field file written by 'resy field' (default: the smoothest field)")(
      "symmetry,N", po::value<int>(), "symmetry order of the smoothest field (default 4)")(
      "lines", po::value<std::size_t>()->default_value(200), "number of streamlines (one per family and seed)")(
      "seed", po::value<std::uint32_t>()->default_value(1), "seed of the order in which triangles seed lines")(
      "step", po::value<double>()->default_value(0.), "integration step (0: a quarter of the mean edge length)")(
      "max-length", po::value<double>()->default_value(0.),
      "length limit per direction (0: 10 sqrt(area))")("through-singular", "do not stop at singular triangles")(
      "separatrices", po::value<std::string>(), "also write the separatrices of every singularity (.obj)")(
      "output,o", po::value<std::string>(), "write the streamlines (.obj polylines)")(
      "segments", "write every polyline as 2-point 'l' lines, one per segment (MeshLab and meshio drop longer ones)")(
      "json", "print one JSON object on stdout");
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "streamlines", code))
    return code;
  const auto start = std::chrono::steady_clock::now();
  const std::string path = vm["mesh"].as<std::string>();
  const std::string mesh_name = path.empty() ? builtin_mesh_name : path;
  if(vm["step"].as<double>() < 0. || vm["max-length"].as<double>() < 0.)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--step/--max-length", "must not be negative");
  if(!vm.count("output") && !vm.count("json") && !vm.count("separatrices"))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "streamlines",
                "nothing to do: give -o FILE, --separatrices FILE or --json");

  std::shared_ptr<const ReSy::Field_surface> surface;
  if(!load_field_surface(path, surface, code))
    return code;
  ReSy::Reflection_field field;
  std::string source;
  if(!load_or_compute_field(vm, surface, field, source, code))
    return code;
  const double seconds_field = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  ReSy::Streamline_options line_options;
  line_options.step = vm["step"].as<double>();
  line_options.max_length = vm["max-length"].as<double>();
  line_options.stop_at_singular_faces = vm.count("through-singular") == 0;
  ReSy::Streamline_placement placement;
  placement.lines = vm["lines"].as<std::size_t>();
  placement.seed = vm["seed"].as<std::uint32_t>();
  const auto trace_start = std::chrono::steady_clock::now();
  std::vector<ReSy::Streamline> lines;
  if(const auto e = ReSy::trace_streamlines(field, placement, line_options, lines); e != ReSy::Error_code::OK)
    return fail(e, "streamlines");
  std::vector<ReSy::Separatrix> separatrices;
  ReSy::Singularity_report singularities;
  if(const auto e = ReSy::compute_singularities(field, singularities); e != ReSy::Error_code::OK)
    return fail(e, "singularities");
  if(vm.count("separatrices"))
    if(const auto e = ReSy::trace_separatrices(field, singularities, line_options, separatrices);
       e != ReSy::Error_code::OK)
      return fail(e, "separatrices");
  const double seconds_trace = std::chrono::duration<double>(std::chrono::steady_clock::now() - trace_start).count();

  if(vm.count("output")) {
    const std::string out = vm["output"].as<std::string>();
    if(const auto e = ReSy::write_streamlines_obj(out, lines, vm.count("segments") > 0); e != ReSy::Error_code::OK)
      return fail(e, out);
  }
  if(vm.count("separatrices")) {
    const std::string out = vm["separatrices"].as<std::string>();
    if(const auto e = ReSy::write_separatrices_obj(out, separatrices, field.symmetry(), vm.count("segments") > 0);
       e != ReSy::Error_code::OK)
      return fail(e, out);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  print_report(vm, mesh_name, *surface, field, source, lines, singularities, separatrices,
               {seconds_field, seconds_trace, seconds});
  return 0;
}

const Registration registration({"streamlines", "streamlines and separatrices of an N-ReSy field as OBJ polylines",
                                 run_streamlines});

} // namespace
} // namespace resy_cli
