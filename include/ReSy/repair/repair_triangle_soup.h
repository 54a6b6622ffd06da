// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_REPAIR_REPAIR_TRIANGLE_SOUP_H
#define RESY_REPAIR_REPAIR_TRIANGLE_SOUP_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/surface/Topology_report.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ReSy {

/// Knobs of `repair_triangle_soup()`. Every step can be switched off; they run in the order listed.
struct Repair_options
{
  /// 0: merge only points with exactly equal coordinates (-0 equals +0). T > 0: merge points at
  /// distance at most T times the bounding-box diagonal of all points, transitively (the classes
  /// are the connected components of the "closer than the tolerance" graph, so they do not depend
  /// on the order of the points). Negative or non-finite values give `ERROR_INVALID_ARGUMENT`.
  double weld_tolerance = 0.;
  bool merge_duplicate_points = true;
  /// drop triangles with a repeated vertex index or exactly zero area (exact collinearity test)
  bool drop_degenerate_faces = true;
  /// drop triangles with the vertex set of an earlier triangle, whatever their order or orientation
  bool drop_duplicate_faces = true;
  /// drop points that no triangle uses (off by default: vertex indices are kept where possible)
  bool drop_unreferenced_vertices = false;
  /// around an edge with 3 or more faces, pair the faces whose sheets continue (closest to flat) and
  /// give each pair its own edge; a face left without partner gets a boundary edge there
  bool split_nonmanifold_edges = true;
  /// give every fan of a vertex its own vertex (a copy of the point). When false, only the endpoints
  /// of split non-manifold edges are split, as the edge split needs
  bool split_nonmanifold_vertices = true;
};

/// What `repair_triangle_soup()` changed, by kind, and the topology before and after.
struct Repair_report
{
  std::size_t input_points = 0;
  std::size_t input_triangles = 0;
  double weld_distance = 0.;                ///< the absolute merge distance used (T x diagonal; 0 for exact)
  std::size_t merged_points = 0;            ///< points merged into another one (input points that disappeared)
  double max_merge_distance = 0.;           ///< largest distance from a merged point to the point it became
  std::size_t dropped_degenerate_faces = 0; ///< repeated index or zero area, after merging
  std::size_t dropped_zero_area_faces = 0;  ///< of which: distinct indices but collinear points
  /// of which: faces whose distinct input vertices were merged (a sign of a too large weld tolerance)
  std::size_t collapsed_faces = 0;
  std::size_t dropped_duplicate_faces = 0;
  std::size_t dropped_unreferenced_vertices = 0;
  std::size_t split_nonmanifold_edges = 0; ///< edges with 3 or more faces that were split
  std::size_t added_edges = 0;    ///< edges added by those splits (an edge of k pairs and singles becomes k edges)
  std::size_t unpaired_sides = 0; ///< faces at a split edge left without partner: each now has a boundary edge there
  /// edges cut open where two face pairs of a split edge would still have shared both endpoints (the
  /// soup cannot store two edges between the same two vertices); 0 on any reasonable mesh
  std::size_t cut_edges = 0;
  std::size_t split_nonmanifold_vertices = 0; ///< vertices whose faces formed several fans, now one vertex per fan
  std::size_t added_vertices = 0;             ///< point copies added by the splits (the only duplication repair does)

  Topology_report before; ///< `compute_topology_report()` of the input
  Topology_report after;  ///< of the result
  /// true when the surface itself changed (classification, chi, orientability, components or
  /// boundary loops): welding a parametrisation grid or splitting a non-manifold edge does this on purpose
  bool topology_changed = false;
  std::string topology_change; ///< one line such as "disk -> Klein bottle", empty if unchanged

  std::vector<std::uint32_t> vertex_source; ///< per output point: the input point whose coordinates it has
  std::vector<std::uint32_t> face_source;   ///< per output triangle: the input triangle it is

  /// true when nothing was changed (all counts zero)
  bool is_unchanged() const;
};

/*!
 * \ingroup PkgReSyFunctions
 * repairs a noisy triangle soup in place, in this order: (a) merge duplicate points, (b) drop
 * triangles that became degenerate, (c) drop duplicate triangles (the first is kept), (d) drop
 * unreferenced points if asked, (e) split non-manifold edges, (f) split non-manifold vertices.
 * The result has an orientation double cover (no edge with 3 or more faces) when (e) is on.
 *
 * A triangle's vertex order is never changed (only its indices are renamed), surviving triangles
 * keep their relative order, and surviving points keep their relative order with added copies at
 * the end. Points are duplicated only by (e) and (f).
 *
 * \returns `Error_code::OK`; `ERROR_EMPTY_MESH` when `soup` has no triangle or none survives;
 * `ERROR_INDEX_OUT_OF_RANGE`, `ERROR_NON_FINITE_COORDINATE`, `ERROR_INVALID_ARGUMENT` (bad
 * tolerance) or `ERROR_SIZE_LIMIT` (more than 2^32 - 1 points after splitting). On failure `soup`
 * is unchanged.
 */
Error_code repair_triangle_soup(Triangle_soup& soup, Repair_report& report,
                                const Repair_options& options = Repair_options());

/// one line describing the change between two topology reports, e.g. "disk -> Klein bottle", or
/// an empty string when they describe the same surface
std::string describe_topology_change(const Topology_report& before, const Topology_report& after);

} // namespace ReSy

#endif // RESY_REPAIR_REPAIR_TRIANGLE_SOUP_H
