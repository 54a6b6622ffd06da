// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_DEMO_CLI_RENDER_CLI_SUPPORT_H
#define RESY_DEMO_CLI_RENDER_CLI_SUPPORT_H

#include "cli_support.h"

#include <ReSy/field/Reflection_field.h>
#include <ReSy/field/singularities.h>
#include <ReSy/render/render_surface.h>
#include <ReSy/surface/Section.h>
#include <ReSy/surface/Surface.h>

#include <initializer_list>
#include <memory>
#include <string>

namespace resy_cli {

/// the mesh options shared by `render`, `export` and `hatch`: a file, or `--shape NAME`
void add_surface_options(po::options_description& options);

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

/// A surface loaded for a picture or an export, with the section to show.
struct Shown_surface
{
  std::shared_ptr<const ReSy::Surface> surface;
  std::string name;
  ReSy::Section section;
};

/// `load_surface()` followed by `choose_section()`; prints the error and returns false on failure
bool load_shown_surface(const po::variables_map& vm, Shown_surface& shown, int& exit_code);

/// the picture options shared by `render` and `hatch`: `--size`, `--view`, `--up`, `--orthographic`
void add_picture_options(po::options_description& options);

/// reads the options of `add_picture_options()` into `render` (size, view); prints the error and
/// returns false for a malformed or out-of-range value
bool read_picture_options(const po::variables_map& vm, ReSy::Render_options& render, int& exit_code);

/// true if `path` ends with one of `suffixes`
bool has_suffix(const std::string& path, std::initializer_list<const char*> suffixes);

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

/// `load_shown_surface()`, then the field of `--field` (`load_field()`) when one is given
bool load_shown_surface_and_field(const po::variables_map& vm, Shown_surface& shown, Loaded_field& loaded,
                                  int& exit_code);

/// parses "AxB" (for example `--size 800x600`) into two integers; false if malformed
bool parse_pair(const std::string& text, char separator, double& a, double& b);

} // namespace resy_cli

#endif // RESY_DEMO_CLI_RENDER_CLI_SUPPORT_H
