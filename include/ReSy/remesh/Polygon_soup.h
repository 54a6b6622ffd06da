// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_REMESH_POLYGON_SOUP_H
#define RESY_REMESH_POLYGON_SOUP_H

#include <ReSy/Error_code.h>
#include <ReSy/IO/write_triangle_soup.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/surface/Topology_report.h>

#include <cstdint>
#include <string>
#include <vector>

namespace ReSy {

/*!
 * \ingroup PkgReSyClasses
 * A polygon soup glued by index, as the remesher writes it: points and polygons whose vertex cycles
 * are kept as stored. No orientation is implied, exactly as for `Triangle_soup`: two polygons sharing
 * an edge may traverse it in the same direction (a *seam as stored*). This is how a quad mesh of a
 * Klein bottle exists at all: a halfedge structure cannot hold it.
 */
struct Polygon_soup
{
  std::vector<Point_3d> points;
  /// per polygon its vertex cycle (at least three indices)
  std::vector<std::vector<std::uint32_t>> polygons;
  /// per polygon the input triangle it was started from (its vertex cycle is counter-clockwise in
  /// the parameter plane of that triangle's section copy); empty when the soup was not extracted
  std::vector<std::uint32_t> polygon_origin;

  std::size_t number_of_points() const { return points.size(); }
  std::size_t number_of_polygons() const { return polygons.size(); }
};

/*!
 * \ingroup PkgReSyFunctions
 * the star subdivision of `soup`: every polygon `(v_0 … v_{d−1})` becomes the `d` triangles
 * `(v_k, v_{k+1}, c)` around a new vertex `c` at the average of its vertices (points `0 … V−1` are
 * kept, centre `V + p` belongs to polygon `p`; triangle `t` belongs to polygon `polygon_of[t]`).
 * The subdivision has the same Euler characteristic, orientability, boundary loops, components,
 * seam edges and non-manifold edges and vertices as the polygon soup (each new vertex is an interior
 * disk, each polygon side keeps its direction), so the triangle-soup topology report applies to it.
 * \pre every index is below `soup.points.size()`
 */
void star_subdivision(const Polygon_soup& soup, Triangle_soup& triangles,
                      std::vector<std::uint32_t>* polygon_of = nullptr);

/// What `describe_polygon_soup()` counts: the shape of a polygon mesh.
struct Polygon_soup_report
{
  std::size_t vertices = 0;                 ///< points used by some polygon
  std::size_t edges = 0;                    ///< undirected edges (vertex pairs of consecutive cycle entries)
  std::size_t faces = 0;                    ///< polygons
  std::size_t boundary_edges = 0;           ///< edges with one polygon side
  std::size_t nonmanifold_edges = 0;        ///< edges with three or more polygon sides
  std::size_t repeated_vertex_polygons = 0; ///< polygons with an index twice in their cycle
  /// `faces_by_degree[d]`: polygons with `d` vertices
  std::vector<std::size_t> faces_by_degree;
  /// `interior_valence[k]`: used vertices off the boundary with `k` incident edges
  std::vector<std::size_t> interior_valence;
  /// `boundary_valence[k]`: vertices on a boundary edge with `k` incident edges
  std::vector<std::size_t> boundary_valence;
  /// the topology report of the polygon soup: computed on its star subdivision (double-cover based)
  /// with the vertex, edge and face counts of the whole soup and of each component corrected back
  /// to the polygons; `degenerate_faces` counts polygons with a repeated vertex or a degenerate star triangle
  Topology_report topology;
};

/*!
 * \ingroup PkgReSyFunctions
 * counts the polygons by degree and the vertices by valence, and computes the topology report of
 * `soup` (see `Polygon_soup_report::topology`).
 * \returns `OK`; `ERROR_INDEX_OUT_OF_RANGE` or `ERROR_NON_FINITE_COORDINATE` for a soup no reader
 * would return; `ERROR_DEGENERATE_POLYGON` for a polygon with fewer than three vertices
 */
Error_code describe_polygon_soup(const Polygon_soup& soup, Polygon_soup_report& report, Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * writes `soup` to `path` as OBJ, OFF or PLY (by the extension; PLY as ASCII, or binary little-endian
 * when `options.binary`), keeping every polygon's vertex cycle and every index, polygons as polygons
 * (quads stay quads). The file is written to a temporary file in the same folder and renamed.
 * \returns `OK`; `ERROR_UNKNOWN_FORMAT` (also `.stl`); `ERROR_CANNOT_WRITE_FILE` (nothing is left
 * behind); before writing, `ERROR_NON_FINITE_COORDINATE`, `ERROR_INDEX_OUT_OF_RANGE` or
 * `ERROR_DEGENERATE_POLYGON` (fewer than three vertices, or more than 255: the PLY count is a byte) for
 * a soup the readers would reject
 */
Error_code write_polygon_soup(const std::string& path, const Polygon_soup& soup,
                              const Write_options& options = Write_options(), Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_REMESH_POLYGON_SOUP_H
