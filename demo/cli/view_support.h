// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_DEMO_CLI_VIEW_SUPPORT_H
#define RESY_DEMO_CLI_VIEW_SUPPORT_H
// The interactive viewer page (doc/viewer.md): a folder with index.html, the page's scripts,
// three.js (copied from the build's web assets) and the surface, its section, seam, boundary,
// field and extra layers as base64-packed binary buffers in small script files, so that the page
// opens from the file system without a server and without network.

#include "cli_support.h"

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/field/Reflection_field.h>
#include <ReSy/surface/Surface.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace resy_cli {

/// An extra layer of the page: any triangle soup (an OBJ written by another command), drawn
/// double-sided since its triangles need not be consistently oriented, with its polygon edges.
struct Viewer_soup_layer
{
  std::string name;   ///< layer id in the page (`cover`, `remesh`, ...): letters, digits, `_`
  std::string label;  ///< what the layer toggle says
  std::string source; ///< the file it came from (reported)
  ReSy::Triangle_soup soup;
  /// the edges of the polygons as written (not the diagonals of split quads); empty: triangle edges
  std::vector<std::array<std::uint32_t, 2>> edges;
};

/// What the field layers of the page show (also used by `resy serve` for recomputed fields).
struct Viewer_field_options
{
  std::size_t streamlines = 400;          ///< lines traced with `ReSy::trace_streamlines`
  double streamline_length = 0.15;        ///< length limit per direction, as a fraction of sqrt(surface area)
  std::size_t max_glyph_vertices = 50000; ///< glyphs at every k-th vertex so that at most this many carry them
  double glyph_length = 0.4;              ///< glyph length as a fraction of the mean edge length
};

/// Knobs of `write_viewer()`.
struct Viewer_options
{
  std::string title;     ///< the page title (default: the mesh name)
  std::string mesh_name; ///< reported in the page
  Viewer_field_options field;
  std::vector<Viewer_soup_layer> soups; ///< extra layers (`--cover`, `--remesh`)
  /// where to look for `frame_NNNN.obj` and `layout_NNNN.obj` sequences (empty: the output folder)
  std::string frames_folder;
  std::size_t max_frames = 1000; ///< frames read per sequence
  /// input files of the run: none of the files the viewer writes may be one of them
  std::vector<std::string> inputs;
  /// the folder with index.html, viewer.js, viewer.css and lib/ (empty: `find_web_assets()`)
  std::string web_folder;
};

/// the folder of the page's sources and three.js: `$RESY_WEB_DIR`, the build tree's `web/` (set at
/// configure time) or `web/` and `../share/resy/web/` beside the executable; empty when none has
/// `index.html` and `lib/three.min.js`
std::string find_web_assets();

/*!
 * writes the viewer page of `surface` (shown with `ReSy::display_section()`, a short seam) and,
 * when `field` is not null, its streamlines, glyphs and singularities into the folder `dir`
 * (created if needed), plus `mesh.ply` (the soup exactly as stored, for `resy serve` and for
 * constraint files), `view.json` (the manifest) and the frame sequences found in
 * `options.frames_folder`. Every file is written to a temporary name and renamed.
 * `report` receives the JSON keys of `resy view` (doc/viewer.md).
 * \returns `OK`; `ERROR_CANNOT_OPEN_FILE` (no web assets), `ERROR_CANNOT_WRITE_FILE`,
 * `ERROR_INVALID_ARGUMENT` (an output would overwrite an input, or the field belongs to another
 * surface), or the error of reading a frame; `detail` says which file
 */
ReSy::Error_code write_viewer(const std::string& dir, const std::shared_ptr<const ReSy::Surface>& surface,
                              const ReSy::Reflection_field* field, const Viewer_options& options, Json& report,
                              ReSy::Error_detail* detail = nullptr);

/*!
 * the field layers of the page as JSON: `n`, `singularities` (each `face, position,
 * index_numerator, index_fraction`), `index_sum_numerator`, `euler_characteristic`, and `buffers`
 * with `streamlines` and `glyphs` (segment end points, base64 float32 triples). `write_viewer()`
 * stores it in `data/field.js`; `resy serve` returns it for a recomputed field.
 * \returns `OK` or the error of the streamline tracer
 */
ReSy::Error_code viewer_field_layers(const ReSy::Reflection_field& field, const Viewer_field_options& options,
                                     Json& layers);

/// reads an OBJ (or any mesh format) as an extra soup layer; the polygon edges are taken from the
/// OBJ `f` records. Prints `resy: FILE: problem` and returns false on failure
bool read_viewer_soup(const std::string& path, const std::string& name, const std::string& label,
                      Viewer_soup_layer& layer, int& exit_code);

/// standard base64 (RFC 4648, with padding) of `size` bytes
std::string base64_encode(const void* data, std::size_t size);

/// writes `content` to `path` through a temporary file in the same folder and a rename
ReSy::Error_code write_file_atomically(const std::string& path, const std::string& content);

} // namespace resy_cli

#endif // RESY_DEMO_CLI_VIEW_SUPPORT_H
