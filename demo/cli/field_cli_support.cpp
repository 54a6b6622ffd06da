// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "field_cli_support.h"

#include <ReSy/field/field_io.h>
#include <ReSy/field/solve_reflection_field.h>

#include <iostream>

namespace resy_cli {

bool make_cli_field_surface(const std::shared_ptr<const ReSy::Surface>& surface, const std::string& name,
                            std::shared_ptr<const ReSy::Field_surface>& field_surface, int& exit_code)
{
  ReSy::Error_detail detail;
  if(const auto error = ReSy::make_field_surface(surface, field_surface, &detail); error != ReSy::Error_code::OK) {
    exit_code = fail(error, name, detail.message);
    return false;
  }
  return true;
}

bool load_field_surface(const std::string& path, std::shared_ptr<const ReSy::Field_surface>& field_surface,
                        int& exit_code)
{
  std::shared_ptr<const ReSy::Surface> surface;
  return load_surface(path, surface, exit_code) &&
         make_cli_field_surface(surface, path.empty() ? builtin_mesh_name : path, field_surface, exit_code);
}

bool read_field_file(const std::string& path, const std::shared_ptr<const ReSy::Field_surface>& surface,
                     ReSy::Reflection_field& field, int& exit_code)
{
  ReSy::Error_detail text;
  ReSy::Field_file_info info;
  if(const auto error = ReSy::read_reflection_field(path, surface, field, text, &info); error != ReSy::Error_code::OK) {
    std::string what = text.message.empty() ? ReSy::get_error_message(error) : text.message;
    if(text.line > 0)
      what = "line " + std::to_string(text.line) + ": " + what;
    exit_code = fail(error, path, what);
    return false;
  }
  if(!info.has_fingerprint) // an old file: accepted, but the user should know what was not checked
    std::cerr << "resy: " << path
              << ": warning: a field file of format version 1 has no fingerprint of its mesh; only the "
              << "vertex and face counts were checked (write it again with 'resy field' to bind it to its mesh)\n";
  return true;
}

bool load_or_compute_field(const po::variables_map& vm, const std::shared_ptr<const ReSy::Field_surface>& surface,
                           ReSy::Reflection_field& field, std::string& source, int& exit_code)
{
  if(vm.count("field")) {
    source = vm["field"].as<std::string>();
    if(!read_field_file(source, surface, field, exit_code))
      return false;
    if(vm.count("symmetry") && vm["symmetry"].as<int>() != field.symmetry()) {
      exit_code = fail(ReSy::Error_code::ERROR_INVALID_ARGUMENT, source,
                       "the field has N = " + std::to_string(field.symmetry()) + " but -N is " +
                           std::to_string(vm["symmetry"].as<int>()));
      return false;
    }
    return true;
  }
  source = "smooth";
  ReSy::Field_options options;
  options.n = vm.count("symmetry") ? vm["symmetry"].as<int>() : 4;
  ReSy::Field_report report;
  ReSy::Error_detail detail;
  if(const auto error = ReSy::compute_smoothest_field(surface, options, field, report, &detail);
     error != ReSy::Error_code::OK)
  {
    exit_code = fail(error, "smoothest field", detail.message);
    return false;
  }
  return true;
}

} // namespace resy_cli
