// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_DEMO_CLI_RENDER_CLI_SUPPORT_H
#define RESY_DEMO_CLI_RENDER_CLI_SUPPORT_H

#include "cli_support.h"

#include <ReSy/field/Reflection_field.h>
#include <ReSy/field/singularities.h>
#include <ReSy/surface/Section.h>
#include <ReSy/surface/Surface.h>

#include <string>

namespace resy_cli {

/// the mesh options shared by `render`, `export` and `hatch`: a file, or `--shape NAME`
void add_surface_options(po::options_description& options);

/// `--up x|y|z`: the axis drawn upwards (render and hatch; scans are often y-up)
void add_up_option(po::options_description& options);
/// turns `soup` so that axis `up` ("x", "y" or "z") becomes z, by a cyclic permutation of the
/// coordinates (a rotation: orientations, and so fields, are kept); false for another name
bool turn_up_to_z(const std::string& up, ReSy::Triangle_soup& soup);

/// loads the surface named by the options (`--shape` wins over MESH) with `load_surface()`; prints the
/// error and returns false on failure
bool load_surface(const po::variables_map& vm, std::shared_ptr<const ReSy::Surface>& surface, std::string& name,
                  int& exit_code);

/// the section named by `--section` (`display`: short seam, closed orientable parts outside-out;
/// `stored`: every triangle as stored); returns false after printing an error for an unknown name
bool choose_section(const po::variables_map& vm, const ReSy::Surface& surface, ReSy::Section& section, int& exit_code);

/// the field options shared by `render` and `hatch`: `--field FILE|smooth`, `--symmetry N`
void add_field_options(po::options_description& options);

/// A field loaded (or computed) for the soup, with its singularities.
struct Loaded_field
{
  ReSy::Reflection_field field;
  ReSy::Singularity_report singularities;
  std::string source;
};

/// loads `--field` for `surface` (a file written by `resy field`, or `smooth`: the smoothest field of
/// `--symmetry` N computed here); prints the error and returns false on failure
bool load_field(const po::variables_map& vm, const std::shared_ptr<const ReSy::Surface>& surface, Loaded_field& loaded,
                int& exit_code);

/// parses "AxB" (for example `--size 800x600`) into two integers; false if malformed
bool parse_pair(const std::string& text, char separator, double& a, double& b);

} // namespace resy_cli

#endif // RESY_DEMO_CLI_RENDER_CLI_SUPPORT_H
