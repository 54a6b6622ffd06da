// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_DEMO_CLI_FIELD_CLI_SUPPORT_H
#define RESY_DEMO_CLI_FIELD_CLI_SUPPORT_H

#include "cli_support.h"

#include <ReSy/field/Field_surface.h>
#include <ReSy/field/Reflection_field.h>

#include <memory>
#include <string>

namespace resy_cli {

/// the frames a field needs on a loaded surface; prints the error and returns false on failure
bool make_cli_field_surface(const std::shared_ptr<const ReSy::Surface>& surface, const std::string& name,
                            std::shared_ptr<const ReSy::Field_surface>& field_surface, int& exit_code);

/// `load_surface()` followed by `make_cli_field_surface()`
bool load_field_surface(const std::string& path, std::shared_ptr<const ReSy::Field_surface>& surface, int& exit_code);

/// reads a field file written by `resy field` for `surface`; prints `resy: FILE: line L: problem` and
/// returns false on failure
bool read_field_file(const std::string& path, const std::shared_ptr<const ReSy::Field_surface>& surface,
                     ReSy::Reflection_field& field, int& exit_code);

/// `--field FILE` (checked against `-N` when given), or the smoothest field of `-N` (default 4)
bool load_or_compute_field(const po::variables_map& vm, const std::shared_ptr<const ReSy::Field_surface>& surface,
                           ReSy::Reflection_field& field, std::string& source, int& exit_code);

} // namespace resy_cli

#endif // RESY_DEMO_CLI_FIELD_CLI_SUPPORT_H
