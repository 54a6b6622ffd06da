// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_DESIGN_EDGE_LOOP_H
#define RESY_DESIGN_EDGE_LOOP_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>

#include <cstdint>
#include <string>
#include <vector>

namespace ReSy {

class Surface;

/*!
 * \ingroup PkgReSyClasses
 * A closed edge path on a surface: vertex ids in path order; consecutive ids (and the last and the
 * first) are the two ends of an edge. The first id is not repeated at the end.
 */
struct Edge_loop
{
  std::vector<std::uint32_t> vertices;
};

/// What kind of loop a simple closed edge path is, decided on the orientation double cover.
enum class Loop_kind
{
  ONE_SIDED = 0,                ///< lifts to one loop of twice the length (a Möbius neighbourhood)
  TWO_SIDED_NON_SEPARATING = 1, ///< lifts to two loops; cutting leaves the component connected
  SEPARATING = 2                ///< cutting leaves two components (always two-sided)
};

/// `"one-sided"`, `"two-sided non-separating"` or `"separating"`
const char* loop_kind_name(Loop_kind kind);

/// What `classify_loop()` found.
struct Loop_report
{
  std::size_t vertices = 0;
  double length = 0.;      ///< Euclidean length of the edge path
  bool two_sided = false;  ///< the lift to the double cover closes after one turn
  bool separating = false; ///< cutting leaves two components
  Loop_kind kind = Loop_kind::ONE_SIDED;
  /// for a separating loop: the faces of each side. Side `a` is the side with fewer faces (with
  /// equal counts, the side of the lowest face index); it is what `attach_part()` removes by default.
  /// For a non-separating loop: the faces touching the loop on each side (two-sided), or all faces
  /// touching it (one-sided, in `side_a_faces`).
  std::size_t side_a_faces = 0, side_b_faces = 0;
  long side_a_euler_characteristic = 0,
       side_b_euler_characteristic = 0; ///< separating only: V - E + F of each side with the loop
};

/// Knobs of the loop builders.
struct Loop_options
{
  /// join consecutive ids that are not adjacent by a shortest edge path (Dijkstra on edge lengths);
  /// false: such ids are refused
  bool join_with_shortest_paths = true;
};

/// What the loop builders did.
struct Loop_build_report
{
  std::size_t joined_segments = 0; ///< consecutive inputs that were joined by a shortest path of two or more edges
  std::vector<std::uint32_t> snapped_vertices; ///< `make_loop_from_points()`: the vertex each point snapped to
  std::vector<double> snap_distances;          ///< and its distance
};

/*!
 * \ingroup PkgReSyFunctions
 * builds a closed loop through `ids` in order, joining consecutive ids that are not adjacent by a
 * shortest edge path through interior edges (vertices already on the loop are avoided, so the result
 * stays simple where it can), then checks it with `check_loop()`.
 * \returns `OK`, or `ERROR_INVALID_ARGUMENT` with the reason in `detail`: fewer than 3 distinct ids,
 * an id out of range or unused, no interior edge path, or a loop that `check_loop()` refuses
 */
Error_code make_loop_from_vertices(const Surface& surface, const std::vector<std::uint32_t>& ids, Edge_loop& loop,
                                   const Loop_options& options = Loop_options(), Loop_build_report* report = nullptr,
                                   Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * snaps each point to the nearest used vertex of the surface (Euclidean, ties to the lower id), drops
 * repeated consecutive snaps, and joins them with `make_loop_from_vertices()`.
 * \returns as `make_loop_from_vertices()`; also `ERROR_NON_FINITE_COORDINATE` for a point with a NaN
 */
Error_code make_loop_from_points(const Surface& surface, const std::vector<Point_3d>& points, Edge_loop& loop,
                                 const Loop_options& options = Loop_options(), Loop_build_report* report = nullptr,
                                 Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * checks that `loop` is a closed simple edge path on `surface` that can be cut: at least 3 vertices,
 * ids in range, no id twice, consecutive ids joined by an edge with exactly two triangles, no vertex
 * of the loop on a boundary or non-manifold edge, and every loop vertex with a single fan of triangles.
 * \returns `OK` or `ERROR_INVALID_ARGUMENT` with the first violation in `detail`
 */
Error_code check_loop(const Surface& surface, const Edge_loop& loop, Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * classifies `loop` (after `check_loop()`): two-sided iff its lift to the orientation double cover
 * closes after one turn, separating iff cutting along it leaves two components. Neither answer
 * depends on the stored vertex orders.
 */
Error_code classify_loop(const Surface& surface, const Edge_loop& loop, Loop_report& report,
                         Error_detail* detail = nullptr);

/// The result of `cut_along_loop()`.
struct Loop_cut
{
  /// the surface cut open: the loop's vertices are duplicated (new ids `V + i`, at the same
  /// positions) for the triangles on side b
  Triangle_soup soup;
  bool two_sided = false;
  /// the boundary loops the cut made, as vertex cycles of `soup`: two of m vertices (side a keeps the
  /// original ids, side b the new ones, both in the loop's order) for a two-sided loop; one of 2m
  /// vertices for a one-sided loop
  std::vector<std::vector<std::uint32_t>> boundaries;
  /// per face: 0 side a, 1 side b, 2 neither (a face that does not touch the loop, when the loop does
  /// not separate, or a face of another component). For a one-sided loop the two arcs at each
  /// vertex are labelled 0 and 1 locally (there is no global side).
  std::vector<std::uint8_t> face_side;
};

/*!
 * \ingroup PkgReSyFunctions
 * cuts `surface` along `loop` (after `check_loop()`). At each loop vertex the triangles are split
 * into the two arcs on either side of the path, found on the double cover: the lift of the loop runs
 * along cover halfedges, and the arc of a lift between its incoming and outgoing halfedges is one
 * side. Sides are named as in `Loop_report`.
 */
Error_code cut_along_loop(const Surface& surface, const Edge_loop& loop, Loop_cut& cut, Error_detail* detail = nullptr);

/// The header of a loop file (the format of the ReSy viewer, `doc/design.md`).
struct Loop_file_info
{
  std::size_t mesh_vertices = 0, mesh_faces = 0; ///< the mesh the loop belongs to
  bool closed = true;
};

/*!
 * \ingroup PkgReSyFunctions
 * reads a loop file: `RESY_LOOP 1`, then `vertices V`, `faces F`, `closed 0|1` and `count K` (keys in
 * any order, `count` last), then K vertex ids, one per line; `#` starts a comment.
 * \returns `OK`, `ERROR_CANNOT_OPEN_FILE`, `ERROR_MALFORMED_FILE`, `ERROR_TRUNCATED_FILE` or
 * `ERROR_SIZE_LIMIT` (more than 2^26 ids), with the line in `detail`
 */
Error_code read_loop_file(const std::string& path, Edge_loop& loop, Loop_file_info& info,
                          Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * reads a loop file for `surface`: refuses a file written for a mesh with other vertex or face
 * counts or an open path (`ERROR_INVALID_ARGUMENT`), and joins ids that are not adjacent by shortest
 * paths (loops written by hand may list only some vertices) with `make_loop_from_vertices()`
 */
Error_code read_loop_file(const std::string& path, const Surface& surface, Edge_loop& loop,
                          Loop_build_report* report = nullptr, Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * writes `loop` of `surface` as a loop file (`closed 1`), to a temporary file in the same folder that
 * is then renamed over `path`
 * \returns `OK` or `ERROR_CANNOT_WRITE_FILE`
 */
Error_code write_loop_file(const std::string& path, const Surface& surface, const Edge_loop& loop,
                           const std::string& comment = std::string(), Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_DESIGN_EDGE_LOOP_H
