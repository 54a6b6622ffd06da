// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_REMESH_EXTRACT_GRID_MESH_H
#define RESY_REMESH_EXTRACT_GRID_MESH_H

#include <ReSy/Error_code.h>
#include <ReSy/param/Corner_geometry.h>
#include <ReSy/param/seamless_map.h>
#include <ReSy/remesh/Polygon_soup.h>
#include <ReSy/surface/Surface.h>

#include <cstdint>
#include <string>
#include <vector>

namespace ReSy {

/// Knobs of `extract_grid_mesh()`.
struct Grid_mesh_options
{
  /// check the result against the input by the double-cover topology report (same Euler
  /// characteristic, orientability, components and boundary loops) and refuse it otherwise
  bool check_topology = true;
  /// refuse (`ERROR_SIZE_LIMIT`) before any work when the uv area promises more cells than this, or
  /// when the cells to test (the triangles' bounding boxes in the grid) exceed 16 × (this + triangles)
  std::size_t max_faces = std::size_t(1) << 26;
};

/// A cone of the map and the vertex it became.
struct Grid_mesh_cone
{
  std::uint32_t vertex = 0; ///< input vertex
  int index_numerator = 0;  ///< k (index k/N)
  std::uint32_t output_vertex = 0;
  std::size_t valence = 0; ///< its valence in the output (N − k for a valid map)
};

/// What `extract_grid_mesh()` did and what the result is.
struct Grid_mesh_report
{
  int n = 0;                   ///< 4: quads, 6: triangles
  std::size_t pieces = 0;      ///< (triangle, grid cell) pairs with a common interior
  std::size_t glued_sides = 0; ///< piece adjacencies across triangle sides
  std::size_t grid_points_at_vertices = 0, grid_points_on_edges = 0, grid_points_in_faces = 0;
  /// the cells the parameter area promises: the exact uv area in cell units (quads for N = 4,
  /// twice the lattice area for N = 6), −1 if it is no integer
  long expected_faces = -1;
  std::string expected_faces_exact; ///< the same as an exact rational "p" or "p/q"
  std::size_t faces = 0, vertices = 0, edges = 0;
  std::size_t seam_edges = 0; ///< output edges whose two polygons traverse them in the same direction
  /// polygons whose normal (the vector area of their vertex cycle) points against the surface they
  /// cover (the section normals of their pieces' triangles, each turned into the polygon's
  /// orientation): geometric fold-overs of the output; 0 is
  /// expected but not guaranteed where the grid is coarse against the curvature (reported, not refused);
  /// meaningful for embedded surfaces (a quotient model places a vertex by one of its triangles)
  std::size_t inverted_faces = 0;
  std::vector<Grid_mesh_cone> cones; ///< the map's cones (from `map.cut`, or found from the uv angle sums)
  Polygon_soup_report output;        ///< degrees, valences and topology of the result
  bool topology_preserved = false;   ///< χ, orientability, components and boundary loops equal to the input's
  double seconds = 0.;
};

/*!
 * \ingroup PkgReSyFunctions
 * extracts the quad mesh (N = 4) or triangle mesh (N = 6) of the integer grid of a seamless map, as
 * a polygon soup glued by index, without cutting the surface open (phase2.md §2.2, math-phase2.md §2):
 *
 * 1. per triangle, its *pieces*: the grid cells (unit squares `[i,i+1]×[j,j+1]` for N = 4; for N = 6
 *    the two triangles of each unit square of the lattice coordinates `(a, b)`, cut by `a + b ∈ Z`,
 *    i.e. the iso-lines of the three families) whose interior meets the triangle's interior, decided
 *    exactly from the int64 corner numerators (separating axes, 128-bit integers);
 * 2. across every triangle side, a piece is glued to the piece of the image cell `T_e(cell)` in the
 *    neighbour, where the side passes through the open cell (exact rational clipping); the seam enters
 *    only here, through the transition that maps the cell and its corner labels (a reflection
 *    reverses their cyclic order);
 * 3. each class of glued pieces is one output polygon; the labels are carried along the gluing from its
 *    first piece, so its vertex cycle is counter-clockwise in that piece's parameter chart, i.e. in the
 *    orientation of the section copy of the triangle it starts in (`polygon_origin`): the soup is
 *    inconsistently ordered exactly where the surface is non-orientable;
 * 4. grid points are the output vertices, keyed without orientation by the input vertex, the input
 *    edge and the exact barycentric weight of its larger vertex, or the face and the lattice point,
 *    and placed by barycentric interpolation in `geometry`.
 *
 * The result is then checked: every polygon has N distinct corners (4 or 3), every edge two polygons
 * (one on the input boundary), `faces = expected_faces`, no non-manifold vertex, and with
 * `options.check_topology` the topology of the input.
 *
 * **Refused** (`ERROR_INVALID_ARGUMENT`, the message gives the count; nothing is output): N other
 * than 4 and 6, a map that does not fit the surface, a non-manifold surface, flipped or degenerate
 * uv triangles (v1 does not extract from fold-overs: never holes or non-manifold output), an edge
 * where the transition does not hold exactly, boundary edges that do not lie on grid lines, and any
 * result that fails the checks above (a grid too coarse for the mesh, a map that winds).
 *
 * **Boundaries.** The param layer refuses surfaces with boundary for now; this function accepts a
 * map whose boundary edges lie on grid lines (a boundary-aligned map) and keeps the boundary loops.
 * \returns `OK` or `ERROR_INVALID_ARGUMENT` as above; `ERROR_SIZE_LIMIT` for a grid beyond
 * `options.max_faces`; the error of `Surface::check()` for a non-manifold surface
 */
Error_code extract_grid_mesh(const Surface& surface, const Corner_geometry& geometry, const Seamless_map& map,
                             const Grid_mesh_options& options, Polygon_soup& output, Grid_mesh_report& report,
                             Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * rebuilds the part of a `Seamless_map` that extraction needs from exact per-corner parameter values
 * (for example the `vt` of an OBJ written by `write_param_obj()`): `n`, `scale`, `cut.section`,
 * `corner_numerator`, `corner_uv`, the transition of every edge and the exact validity entries of
 * `report` (`flipped_triangles`, `degenerate_triangles`, `uv_area`, `uv_area_exact`, `grid_cells`,
 * `seamless_error`, `constraint_residual`); the cut graph's tree and cones stay empty.
 *
 * `corner_uv` are points of the plane (N = 4: the lattice coordinates; N = 6: `(a + b/2, b√3/2)`),
 * read back to multiples of 2^−20: exactly for N = 4 (the value times 2^20 must be an integer), for
 * N = 6 by rounding the lattice coordinates and checking that they reproduce the points to 1e−9.
 * The transition of edge `e` (from its smaller face index to the larger, as `Seamless_map` says) is the
 * element of `D_N ⋉ Z^2` (N = 6: `D_6 ⋉ Z[ω]`) that maps the edge's two corner values in one face to
 * those in the other, a reflection exactly where `section` has a seam.
 * \returns `OK`; `ERROR_INVALID_ARGUMENT` (message with the count) when a value is not on the
 * 2^−20 grid, N is not 4 or 6, sizes do not match, or some edge has no such transition
 * (`map.report.seamless_error` is then 1)
 */
Error_code seamless_map_from_corners(const Surface& surface, int n, double scale, const Section& section,
                                     const std::vector<std::array<double, 2>>& corner_uv, Seamless_map& map,
                                     Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_REMESH_EXTRACT_GRID_MESH_H
