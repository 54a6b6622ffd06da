// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy stripes [MESH] [--field F] [--frequency F] -o OUT.obj [--phases P.obj] [--picture P.png]
//              [--json]: stripe patterns along a line field (Knöppel et al. 2015), no global map and
//              no orientation (doc/synthesis.md).
#include "field_cli_support.h"
#include "render_cli_support.h"
#include "synthesis_cli_support.h"

#include <ReSy/field/singularities.h>
#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/render/render_surface.h>
#include <ReSy/synthesis/stripes.h>

#include <chrono>
#include <cmath>
#include <iostream>

namespace resy_cli {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

bool draw_picture(const po::variables_map& vm, const ReSy::Surface& surface, const ReSy::Stripe_pattern& pattern,
                  int& exit_code)
{
  const std::string path = vm["picture"].as<std::string>();
  ReSy::Stripe_render_options options;
  if(!read_picture_options(vm, options.render, exit_code))
    return false;
  ReSy::Image image;
  if(const auto e = ReSy::render_stripes(surface, ReSy::display_section(surface), pattern, options, image);
     e != ReSy::Error_code::OK)
  {
    exit_code = fail(e, path);
    return false;
  }
  if(const auto e = ReSy::write_png(path, image); e != ReSy::Error_code::OK) {
    exit_code = fail(e, path);
    return false;
  }
  return true;
}

int run_stripes(const std::vector<std::string>& args)
{
  po::options_description options("resy stripes [MESH] [options]; without MESH the built-in Klein bottle");
  options.add_options()("help,h", "show this help")("mesh", po::value<std::string>()->default_value(""), "input mesh")(
      "field", po::value<std::string>(),
      "a line field (N = 2) written by 'resy field -N 2'; default: the smoothest one")(
      "frequency", po::value<double>()->default_value(0.),
      "stripes per unit length (0: one per 8 mean edge lengths, at most a quarter period per edge)")(
      "output,o", po::value<std::string>(), "the stripe curves as OBJ polylines")(
      "phases", po::value<std::string>(),
      "the surface with one vt per corner (phase / 2 pi), its .mtl and a stripe tile (.obj)")(
      "picture", po::value<std::string>(), "draw the stripes on the surface (.png)")("json",
                                                                                     "print one JSON object on stdout");
  add_picture_options(options);
  po::positional_options_description positional;
  positional.add("mesh", 1);
  po::variables_map vm;
  int code = 0;
  if(!parse(args, options, positional, vm, "stripes", code))
    return code;
  const auto start = Clock::now();
  const std::string output = vm.count("output") ? vm["output"].as<std::string>() : "";
  const std::string phases = vm.count("phases") ? vm["phases"].as<std::string>() : "";
  const std::string picture = vm.count("picture") ? vm["picture"].as<std::string>() : "";
  if(output.empty() && phases.empty() && picture.empty() && !vm.count("json"))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "-o",
                "give an output (-o OUT.obj, --phases P.obj or --picture P.png)");
  for(const auto& [path, suffix] :
      {std::pair<std::string, const char*>{output, ".obj"}, {phases, ".obj"}, {picture, ".png"}})
    if(!path.empty() && !has_suffix(path, {suffix}))
      return fail(ReSy::Error_code::ERROR_UNKNOWN_FORMAT, path, std::string("expected a ") + suffix + " file");
  std::vector<std::string> outputs{output, phases, picture};
  if(!phases.empty())
    for(const char* suffix : {".mtl", "_texture.png"})
      outputs.push_back(phases.substr(0, phases.size() - 4) + suffix);
  if(!outputs_are_new(outputs, {vm["mesh"].as<std::string>(), vm.count("field") ? vm["field"].as<std::string>() : ""},
                      code))
    return code;
  const double frequency = vm["frequency"].as<double>();
  if(!(frequency >= 0.) || !std::isfinite(frequency))
    return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, "--frequency", "must be >= 0");
  const std::string path = vm["mesh"].as<std::string>(), mesh_name = path.empty() ? builtin_mesh_name : path;
  std::shared_ptr<const ReSy::Field_surface> surface;
  if(!load_field_surface(path, surface, code))
    return code;
  auto clock = Clock::now();
  ReSy::Reflection_field field;
  std::string source = "smooth";
  if(vm.count("field")) {
    source = vm["field"].as<std::string>();
    if(!read_field_file(source, surface, field, code))
      return code;
    if(field.symmetry() != 2)
      return fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, source,
                  "stripes follow a line field (N = 2), this field has N = " + std::to_string(field.symmetry()));
  } else {
    ReSy::Field_options field_options;
    field_options.n = 2;
    ReSy::Field_report field_report;
    ReSy::Error_detail field_detail;
    if(const auto e = ReSy::compute_smoothest_field(surface, field_options, field, field_report, &field_detail);
       e != ReSy::Error_code::OK)
      return fail(e, "smoothest line field", field_detail.message);
  }
  const double seconds_field = seconds_since(clock);
  ReSy::Singularity_report singularities;
  if(const auto e = ReSy::compute_singularities(field, singularities); e != ReSy::Error_code::OK)
    return fail(e, "singularities", "the line field is empty");
  std::size_t half_index = 0;
  for(int k : singularities.face_numerators)
    half_index += (k % 2 != 0) ? 1 : 0;
  ReSy::Stripe_options stripe_options;
  stripe_options.frequency = frequency;
  ReSy::Stripe_pattern pattern;
  ReSy::Stripe_report report;
  ReSy::Error_detail detail;
  if(const auto e = ReSy::compute_stripe_pattern(field, stripe_options, pattern, report, &detail);
     e != ReSy::Error_code::OK)
    return fail(e, mesh_name, detail.message);
  std::vector<ReSy::Stripe_polyline> lines;
  ReSy::compute_stripe_lines(surface->surface(), pattern, lines);
  if(!output.empty())
    if(const auto e = ReSy::write_stripe_lines_obj(output, lines, &detail); e != ReSy::Error_code::OK)
      return fail(e, output, detail.message);
  if(!phases.empty())
    if(const auto e = ReSy::write_stripe_phases_obj(phases, surface->surface(), pattern, &detail);
       e != ReSy::Error_code::OK)
      return fail(e, phases, detail.message);
  if(!picture.empty() && !draw_picture(vm, surface->surface(), pattern, code))
    return code;
  if(!report.converged)
    std::cerr << "resy stripes: warning: the eigenvector did not converge (residual " << report.residual << ")\n";
  if(vm.count("json")) {
    Json j;
    j["mesh"] = mesh_name;
    j["field"] = source;
    j["n"] = 2;
    j["vertices"] = report.vertices;
    j["faces"] = report.faces;
    j["components"] = report.components;
    j["euler_characteristic"] = singularities.euler_characteristic;
    j["frequency"] = report.frequency;
    j["eigenvalue"] = report.eigenvalue;
    j["iterations"] = report.iterations;
    j["residual"] = report.residual;
    j["converged"] = report.converged;
    j["field_singularities"] = singularities.singularities.size();
    j["half_index_singularities"] = half_index;
    j["regular_faces"] = report.regular_faces;
    j["branch_faces"] = report.branch_faces;
    j["field_singular_faces"] = report.field_singular_faces;
    j["absolute_winding_sum"] = report.absolute_winding_sum;
    j["sign_flip_edges"] = report.sign_flip_edges;
    j["max_edge_phase"] = report.max_edge_phase;
    j["max_corner_phase_difference"] = report.max_corner_phase_difference;
    j["stripe_lines"] = lines.size();
    j["output"] = output.empty() ? Json(nullptr) : Json(output);
    j["phases"] = phases.empty() ? Json(nullptr) : Json(phases);
    j["picture"] = picture.empty() ? Json(nullptr) : Json(picture);
    j["seconds_field"] = seconds_field;
    j["seconds_assembly"] = report.seconds_assembly;
    j["seconds_solve"] = report.seconds_solve;
    j["seconds_factorization"] = report.seconds_factorization;
    j["seconds_phases"] = report.seconds_phases;
    j["seconds"] = seconds_since(start);
    print_json(j);
  } else {
    std::cout << "mesh:     " << mesh_name << " (" << report.faces << " faces), line field " << source << " with "
              << half_index << " half-index singular triangles\n"
              << "stripes:  frequency " << report.frequency << ", eigenvalue " << report.eigenvalue << " ("
              << report.iterations << " iterations)\n"
              << "faces:    " << report.regular_faces << " regular, " << report.branch_faces << " with a branch point, "
              << report.field_singular_faces << " at field singularities; " << lines.size() << " stripe curves\n";
  }
  return 0;
}

const Registration registration({"stripes", "stripe patterns along a line field (no global map, no orientation)",
                                 run_stripes});

} // namespace
} // namespace resy_cli
