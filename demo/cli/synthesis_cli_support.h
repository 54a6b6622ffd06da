// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_DEMO_CLI_SYNTHESIS_CLI_SUPPORT_H
#define RESY_DEMO_CLI_SYNTHESIS_CLI_SUPPORT_H

#include "cli_support.h"

#include <ReSy/synthesis/Corner_uv_map.h>
#include <ReSy/synthesis/Lattice_pattern.h>

#include <memory>
#include <string>
#include <vector>

namespace resy_cli {

/// A surface with the seamless map `texture` and `displace` read it through.
struct Loaded_map
{
  std::shared_ptr<const ReSy::Surface> surface;
  ReSy::Corner_uv_map map;
  ReSy::Uv_map_check check;
  std::string mesh_name;
  std::string source;     ///< "file" (read back exactly from --param) or "computed" (resy param's defaults)
  std::string param_path; ///< --param, or empty
  double scale = 0.;      ///< grid lines per unit length
  double seconds = 0.;
};

/// MESH (positional), `--param P.obj`, `-N`, `--faces` (the cells of a computed map)
void add_map_options(po::options_description& options);

/// `--param P.obj` read back exactly (MESH, when given, must be the soup it was written for), or a
/// map computed from MESH with the param layer (smoothest N-field, `resy param`'s defaults); the map
/// must be seamless (checked in integers). Prints the error and returns false on failure.
bool load_map(const po::variables_map& vm, const std::string& command, Loaded_map& loaded, int& exit_code);

/// `--pattern`, `--line-width`, `--no-symmetrize`, `--tile-size`
void add_pattern_options(po::options_description& options, const std::string& default_pattern);

/// the pattern of the options for N = `n`; `tile` is set when it is a user tile
bool make_cli_pattern(const po::variables_map& vm, int n, ReSy::Lattice_pattern& pattern, ReSy::Tile_report& tile,
                      bool& has_tile, int& exit_code);

/// the JSON keys of the map: mesh, param, map_source, n, scale, vertices, faces, cut_edges,
/// reflection_transitions, seam_edges, flipped_triangles
Json map_json(const Loaded_map& loaded);
/// the JSON object of a user tile (or null)
Json tile_json(const ReSy::Tile_report& tile, bool has_tile);

/// false (after printing the error) when one of `outputs` equals one of `inputs` or two outputs coincide
bool outputs_are_new(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs, int& exit_code);

/// One stage of the synthesis pictures for `resy demo`: run `command` with `args`, then show
/// `picture` (a file in the demo folder) with `caption`.
struct Synthesis_demo_stage
{
  std::string key, title, command;
  std::vector<std::string> args;
  std::string picture, caption;
};

/*!
 * the stages that make the textured Klein bottle, the displaced surface and the striped surface
 * of `resy demo` (as doc/fig/synthesis_*.png): `resy param` (N = 4, about 300 quads) on `mesh`
 * (empty: the built-in Klein bottle), `resy texture` through that map, `resy displace` with the
 * pseudo-scalar pattern (1 level: 4 triangles per input triangle, 37 k on the Klein bottle) and `resy stripes`.
 * `folder` is the demo folder, `size` the picture size (WxH).
 */
std::vector<Synthesis_demo_stage> synthesis_demo_stages(const std::string& mesh, const std::string& folder,
                                                        const std::string& size);

} // namespace resy_cli

#endif // RESY_DEMO_CLI_SYNTHESIS_CLI_SUPPORT_H
