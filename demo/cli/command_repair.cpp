// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy repair [MESH] -o OUT [--weld-tolerance T] [--json]: merge, drop, split, and say what changed.
#include "cli_support.h"

#include <ReSy/repair/repair_triangle_soup.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace resy_cli {
namespace {

int run_repair(const std::vector<std::string>& args)
{
  po::options_description options("resy repair [MESH] -o OUT [options]; without MESH the built-in Klein bottle");
  options.add_options()("help,h",
                        "show this help")("mesh", po::value<std::string>()->default_value(""),
                                          "input mesh (OFF, OBJ, PLY, STL, or - for standard input with --format)")(
      "output,o", po::value<std::string>(), "output mesh (OFF, OBJ or PLY, or - for standard output with --format)")(
      "format", po::value<std::string>(),
      "the format of a mesh read from or written to -: off, obj, ply (ply-binary for output)")(
      "weld-tolerance", po::value<double>()->default_value(0.),
      "merge points closer than T x bounding-box diagonal (0: only exactly equal points)")(
      "drop-unreferenced", "also drop points that no triangle uses")(
      "keep-nonmanifold-vertices", "split only what non-manifold edges need, keep other multi-fan vertices")(
      "json", "print one JSON object on stdout");
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "repair", code))
    return code;
  if(!vm.count("output")) {
    std::cerr << options;
    return usage_fail("the output file is required (-o OUT)");
  }
  const std::string path = vm["mesh"].as<std::string>();
  const std::string output = vm["output"].as<std::string>();
  ReSy::Repair_options repair_options;
  repair_options.weld_tolerance = vm["weld-tolerance"].as<double>();
  repair_options.drop_unreferenced_vertices = vm.count("drop-unreferenced") > 0;
  repair_options.split_nonmanifold_vertices = vm.count("keep-nonmanifold-vertices") == 0;
  if(!std::isfinite(repair_options.weld_tolerance) || repair_options.weld_tolerance < 0.)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--weld-tolerance", "must be a finite number >= 0");
  if(!check_stream_output(output, code))
    return code;
  if(output != standard_stream && (ReSy::format_from_extension(output) == ReSy::Mesh_format::UNKNOWN ||
                                   ReSy::format_from_extension(output) == ReSy::Mesh_format::STL_ASCII))
    return fail(ReSy::Error_code::ERROR_UNKNOWN_FORMAT, output, "the output must end in .off, .obj or .ply");

  const auto start = std::chrono::steady_clock::now();
  ReSy::Triangle_soup soup;
  ReSy::Read_report read;
  ReSy::Read_options read_options;
  read_options.drop_degenerate_polygons = true; // repair exists for such files: count them, go on
  if(const auto error = load_mesh(path, soup, read, read_options); error != ReSy::Error_code::OK)
    return ReSy::exit_code(error);
  const std::string name = path.empty() ? builtin_mesh_name : path == standard_stream ? "<stdin>" : path;
  if(soup.triangles.empty())
    return fail(ReSy::Error_code::ERROR_EMPTY_MESH, name,
                read.dropped_degenerate_polygons > 0
                    ? "no polygon left: all " + std::to_string(read.dropped_degenerate_polygons) +
                          " polygons are degenerate"
                    : "the mesh has no polygon");

  ReSy::Repair_report report;
  progress("repairing " + name);
  if(const auto error = ReSy::repair_triangle_soup(soup, report, repair_options); error != ReSy::Error_code::OK) {
    std::string message = ReSy::get_error_message(error);
    if(error == ReSy::Error_code::ERROR_EMPTY_MESH)
      message = "no triangle survives the repair: all " + std::to_string(report.input_triangles) +
                " triangles are degenerate (a repeated vertex or zero area)";
    return fail(error, name, message);
  }
  // Merging beyond the tolerance (chains of close points) or inside a triangle means the tolerance
  // is of the size of the mesh's edges: say so, the topology report alone does not tell why.
  if(report.collapsed_faces > 0)
    std::cerr << "resy repair: warning: welding collapsed " << report.collapsed_faces
              << " triangles (the tolerance reaches the size of mesh edges)\n";
  if(report.weld_distance > 0. && report.max_merge_distance > report.weld_distance)
    std::cerr << "resy repair: warning: chains of close points merged points up to " << report.max_merge_distance
              << " apart (tolerance distance " << report.weld_distance << ")\n";
  if(!write_mesh(output, soup, code))
    return code;
  progress_end();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if(vm.count("json")) {
    const Json changes = changes_to_json(report, read.dropped_degenerate_polygons);
    Json j;
    j["mesh"] = name;
    j["format"] = path.empty() ? "generated" : ReSy::format_name(read.format);
    j["output"] = output;
    j["weld_tolerance"] = repair_options.weld_tolerance;
    j["weld_distance"] = report.weld_distance;
    j["max_merge_distance"] = report.max_merge_distance;
    j["changes"] = changes;
    j["topology_changed"] = report.topology_changed;
    j["topology_change"] = report.topology_change;
    j["before"] = to_json(report.before);
    const Json after = to_json(report.after);
    j["after"] = after;
    // architecture.md section 4: the info keys of the result also at the top level
    for(const auto& [key, value] : after.items())
      j[key] = value;
    j["seconds"] = seconds;
    print_json(j);
  } else {
    std::ostringstream s;
    s << "mesh:                 " << name << "\n"
      << "written:              " << output << "\n";
    auto line = [&](const char* what, std::size_t n) {
      if(n > 0)
        s << "  " << std::left << std::setw(30) << what << n << "\n";
    };
    const bool any = read.dropped_degenerate_polygons > 0 || !report.is_unchanged();
    s << "changes:              " << (any ? "" : "none") << "\n";
    line("degenerate polygons dropped", read.dropped_degenerate_polygons);
    line("points merged", report.merged_points);
    line("degenerate faces dropped", report.dropped_degenerate_faces);
    line("duplicate faces dropped", report.dropped_duplicate_faces);
    line("unreferenced points dropped", report.dropped_unreferenced_vertices);
    line("non-manifold edges split", report.split_nonmanifold_edges);
    line("edges added", report.added_edges);
    line("sides left as boundary", report.unpaired_sides);
    line("edges cut open", report.cut_edges);
    line("non-manifold vertices split", report.split_nonmanifold_vertices);
    line("points added (copies)", report.added_vertices);
    if(report.weld_distance > 0.)
      s << "weld distance:        " << report.weld_distance << " (largest merge " << report.max_merge_distance << ")\n";
    s << "topology:             "
      << (report.topology_changed ? "CHANGED: " + report.topology_change
                                  : "unchanged (" + report.after.classification + ")")
      << "\n--- result ---\n"
      << to_text(report.after);
    human_out(output) << s.str();
  }
  return 0;
}

const Registration registration({"repair",
                                 "merge duplicate points, drop degenerate/duplicate faces, split non-manifold parts",
                                 run_repair});

} // namespace
} // namespace resy_cli
