// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_RENDER_EXPORT_EDGES_H
#define RESY_RENDER_EXPORT_EDGES_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/render/Image.h>
#include <ReSy/surface/Section.h>
#include <ReSy/surface/Surface.h>

#include <string>
#include <vector>

namespace ReSy {

/// the kinds of edges that pictures and exports mark
enum class Edge_class
{
  SEAM,        ///< manifold interior edges where the section's chosen copies are not adjacent
  BOUNDARY,    ///< edges with one triangle
  NON_MANIFOLD ///< edges with three or more triangles
};

/// the edges of `connectivity` of class `kind` (the section matters for `SEAM` only), increasing
std::vector<std::uint32_t> select_edges(const Surface& surface, const Section& section, Edge_class kind);

/// A named set of edges, written as one OBJ group.
struct Edge_group
{
  std::string name;
  std::vector<std::uint32_t> edges;
};

/// A chain of soup vertices; a closed chain repeats its first vertex at the end.
using Vertex_chain = std::vector<std::uint32_t>;

/*!
 * \ingroup PkgReSyFunctions
 * joins `edges` into maximal chains: open chains run between vertices where the number of
 * selected edges is not two, the remaining edges form closed loops. Every edge is in exactly one
 * chain; the result is deterministic (chains start at the smallest vertex or edge index).
 */
std::vector<Vertex_chain> chain_edges(const Surface& surface, const std::vector<std::uint32_t>& edges);

/*!
 * \ingroup PkgReSyFunctions
 * writes the groups as OBJ polylines: the used vertices (`v`), then per group `g NAME` and one
 * `l` line per chain of `chain_edges()`, or with `segments` one 2-point `l` line per edge of the
 * chain (what MeshLab and meshio read; they drop longer `l` lines). Coordinates round-trip (17 digits).
 * \returns `Error_code::OK`, `ERROR_INVALID_ARGUMENT` for an edge index out of range, or
 * `ERROR_CANNOT_WRITE_FILE` (a partly written file is removed)
 */
Error_code write_edges_obj(const std::string& path, const Surface& surface, const std::vector<Edge_group>& groups,
                           bool segments = false);

/// Colours of `edge_class_vertex_colors()`.
struct Vertex_color_options
{
  Color_rgba8 plain{200, 200, 200, 255};
  Color_rgba8 seam{0, 160, 60, 255};
  Color_rgba8 boundary{20, 20, 20, 255};
  Color_rgba8 nonmanifold{220, 20, 60, 255};
};

/// per soup vertex: the colour of the most important edge class it touches (non-manifold, then
/// boundary, then seam), else `plain`
std::vector<Color_rgba8> edge_class_vertex_colors(const Surface& surface, const Section& section,
                                                  const Vertex_color_options& options = Vertex_color_options());

/*!
 * \ingroup PkgReSyFunctions
 * writes a binary little-endian PLY with float coordinates, per-vertex colours (`red green blue
 * alpha` as uchar) and the triangles in the vertex orders of `section`'s chosen copies, so that a
 * viewer with back-face colouring shows the seam. Triangles with a repeated vertex are kept as stored.
 * \returns `Error_code::OK`, `ERROR_INVALID_ARGUMENT` when `colors` or `section` do not match the
 * soup's sizes, `ERROR_INDEX_OUT_OF_RANGE`, or `ERROR_CANNOT_WRITE_FILE`
 */
Error_code write_colored_ply(const std::string& path, const Triangle_soup& soup, const Section& section,
                             const std::vector<Color_rgba8>& colors);

} // namespace ReSy

#endif // RESY_RENDER_EXPORT_EDGES_H
