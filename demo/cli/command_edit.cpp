// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy edit [MESH] [--field FILE] (--cancel I J | --move I --to X,Y,Z | --reduce [--max-distance D])
//           -o OUT [--json]: topological editing of an N-ReSy field (singularity indices I, J as
//           'resy field' lists them: the singular triangles in increasing order).
#include "field_cli_support.h"

#include <ReSy/field/Field_surface.h>
#include <ReSy/field/field_io.h>
#include <ReSy/field/singularities.h>
#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/topology/edit_singularities.h>

#include <chrono>
#include <iostream>
#include <memory>
#include <sstream>

namespace resy_cli {
namespace {

bool parse_point(const std::string& text, ReSy::Point_3d& p)
{
  std::string s = text;
  for(char& c : s)
    if(c == ',')
      c = ' ';
  std::istringstream in(s);
  if(!(in >> p[0] >> p[1] >> p[2]))
    return false;
  std::string rest;
  return !(in >> rest);
}

Json singularity_list(const ReSy::Singularity_report& report)
{
  Json list = Json::array();
  for(const auto& s : report.singularities) {
    Json k;
    k["face"] = s.face;
    k["index_numerator"] = s.index_numerator;
    k["position"] = {s.position[0], s.position[1], s.position[2]};
    list.push_back(k);
  }
  return list;
}

int run_edit(const std::vector<std::string>& args)
{
  po::options_description options("resy edit [MESH] [options]; without MESH the built-in Klein bottle");
  options.add_options()("help,h", "show this help")("mesh", po::value<std::string>()->default_value(""), "input mesh")(
      "field", po::value<std::string>(), "field file written by 'resy field' (default: the smoothest field)")(
      "symmetry,N", po::value<int>(), "symmetry order of the smoothest field (default 4)")(
      "cancel", po::value<std::vector<std::size_t>>()->multitoken(), "cancel singularities I and J (opposite indices)")(
      "move", po::value<std::size_t>(), "move singularity I (index +-1/N) ...")(
      "to", po::value<std::string>(), "... to the surface point nearest to X,Y,Z")(
      "reduce", "cancel all close pairs of opposite singularities (noise)")(
      "max-distance", po::value<double>()->default_value(0.),
      "--reduce: pair distance threshold (0: 4 mean edge lengths)")(
      "rings", po::value<int>()->default_value(ReSy::Edit_options().initial_rings), "initial dilation of the region")(
      "max-rings", po::value<int>()->default_value(ReSy::Edit_options().max_rings),
      "largest dilation tried")("output,o", po::value<std::string>(),
                                "write the edited field (text format)")("json", "print one JSON object on stdout");
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "edit", code))
    return code;
  const auto start = std::chrono::steady_clock::now();
  const std::string path = vm["mesh"].as<std::string>();
  const std::string mesh_name = path.empty() ? builtin_mesh_name : path;
  const int operations = (vm.count("cancel") ? 1 : 0) + (vm.count("move") ? 1 : 0) + (vm.count("reduce") ? 1 : 0);
  if(operations != 1)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "edit",
                "give exactly one of --cancel I J, --move I --to X,Y,Z, --reduce");
  if(vm.count("cancel") && vm["cancel"].as<std::vector<std::size_t>>().size() != 2)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--cancel", "needs two singularity indices");
  ReSy::Point_3d target{0., 0., 0.};
  if(vm.count("move") && (!vm.count("to") || !parse_point(vm["to"].as<std::string>(), target)))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--move", "needs --to X,Y,Z");
  ReSy::Edit_options edit_options;
  edit_options.initial_rings = vm["rings"].as<int>();
  edit_options.max_rings = vm["max-rings"].as<int>();
  if(edit_options.initial_rings < 0 || edit_options.max_rings < edit_options.initial_rings)
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--rings/--max-rings", "need 0 <= rings <= max-rings");

  std::shared_ptr<const ReSy::Field_surface> surface;
  if(!load_field_surface(path, surface, code))
    return code;
  ReSy::Reflection_field field;
  std::string source;
  if(!load_or_compute_field(vm, surface, field, source, code))
    return code;
  ReSy::Singularity_report before;
  if(const auto e = ReSy::compute_singularities(field, before); e != ReSy::Error_code::OK)
    return fail(e, source, "the field has no singularities to edit");

  ReSy::Reflection_field result;
  ReSy::Edit_report edit;
  ReSy::Reduction_report reduction;
  std::string operation;
  ReSy::Error_code error = ReSy::Error_code::OK;
  bool success = true;
  std::string reason;
  if(vm.count("cancel")) {
    operation = "cancel";
    const auto pair = vm["cancel"].as<std::vector<std::size_t>>();
    error = ReSy::cancel_singularity_pair(field, pair[0], pair[1], edit_options, result, edit);
    success = edit.success;
    reason = edit.reason;
  } else if(vm.count("move")) {
    operation = "move";
    error = ReSy::move_singularity(field, vm["move"].as<std::size_t>(), target, edit_options, result, edit);
    success = edit.success;
    reason = edit.reason;
  } else {
    operation = "reduce";
    ReSy::Reduction_options reduction_options;
    reduction_options.max_distance = vm["max-distance"].as<double>();
    reduction_options.edit = edit_options;
    error = ReSy::reduce_singularities(field, reduction_options, result, reduction);
    reason = "cancelled " + std::to_string(reduction.cancellations) +
             " pairs or clusters: " + std::to_string(reduction.singularities_before) + " -> " +
             std::to_string(reduction.singularities_after) + " singular triangles";
  }
  if(error != ReSy::Error_code::OK)
    return fail(error, operation, reason);
  ReSy::Singularity_report after;
  if(const auto e = ReSy::compute_singularities(result, after); e != ReSy::Error_code::OK)
    return fail(e, operation, "the edited field is empty");
  if(success && vm.count("output")) {
    const std::string out = vm["output"].as<std::string>();
    if(const auto e = ReSy::write_reflection_field(out, result, &after); e != ReSy::Error_code::OK)
      return fail(e, out);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int n = field.symmetry();
  if(vm.count("json")) {
    Json j;
    j["mesh"] = mesh_name;
    j["field"] = source;
    j["n"] = n;
    j["operation"] = operation;
    j["success"] = success;
    j["reason"] = reason;
    if(operation != "reduce") {
      j["rings"] = edit.rings;
      j["region_faces"] = edit.region_faces.size();
      j["free_vertices"] = edit.free_vertices;
      if(operation == "move")
        j["target_face"] = edit.target_face;
    } else {
      j["cancellations"] = reduction.cancellations;
      j["refused_pairs"] = reduction.refused_pairs;
      j["max_distance"] = reduction.max_distance;
    }
    j["singularities_before"] = before.singularities.size();
    j["singularities_after"] = after.singularities.size();
    j["index_sum_numerator_before"] = before.numerator_sum;
    j["index_sum_numerator_after"] = after.numerator_sum;
    j["euler_characteristic"] = after.euler_characteristic;
    j["singularities"] = singularity_list(after);
    j["output"] = success && vm.count("output") ? Json(vm["output"].as<std::string>()) : Json(nullptr);
    j["seconds"] = seconds;
    if(!success) { // a refusal is an error: the keys every error object has (doc/cli.md)
      j["error"] = ReSy::get_error_name(ReSy::Error_code::ERROR_INVALID_ARGUMENT);
      j["code"] = ReSy::exit_code(ReSy::Error_code::ERROR_INVALID_ARGUMENT);
      j["message"] = "refused: " + reason;
    }
    print_json(j);
  } else {
    std::cout << "mesh:                 " << mesh_name << "\n"
              << "field:                " << source << ", N = " << n << "\n"
              << operation << ":" << std::string(operation.size() < 21 ? 21 - operation.size() : 1, ' ') << reason
              << "\n"
              << "singular triangles:   " << before.singularities.size() << " -> " << after.singularities.size()
              << ", index sum " << before.numerator_sum << "/" << n << " -> " << after.numerator_sum << "/" << n
              << "\n";
    if(success && vm.count("output"))
      std::cout << "wrote " << vm["output"].as<std::string>() << "\n";
  }
  if(!success) {
    std::cerr << "resy edit: refused: " << reason << "\n";
    return ReSy::exit_code(ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  }
  return 0;
}

const Registration registration({"edit",
                                 "topological editing: cancel a singularity pair, move a singularity, reduce noise",
                                 run_edit});

} // namespace
} // namespace resy_cli
