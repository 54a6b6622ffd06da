// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_COVER_BRANCHED_COVER_H
#define RESY_COVER_BRANCHED_COVER_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/field/Field_surface.h>
#include <ReSy/param/Corner_geometry.h>
#include <ReSy/param/face_matchings.h>
#include <ReSy/surface/Surface.h>
#include <ReSy/surface/Topology_report.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace ReSy {

/*!
 * \ingroup PkgReSyClasses
 * The surface a branched cover is built on: the input surface, or its local refinement when two
 * branch points shared an edge (math-phase2.md §5.1: the cover would then be no simplicial complex).
 * A refined base keeps every input vertex and face number: edges whose two ends are branch points
 * are split at their midpoints, face `f` keeps its first child under its own number and the other
 * children are appended; new vertices are appended after the input's. Children keep the stored
 * orientation of their parent and the parent's 3D directions (`face_angle` re-expressed in the
 * child's frame); the matchings and indices of the refined base are recomputed by
 * `compute_face_matchings()`, so the input cones keep their numerators and the new vertices get 0.
 */
struct Cover_base
{
  static constexpr std::uint32_t invalid = std::numeric_limits<std::uint32_t>::max();

  std::shared_ptr<const Surface> surface;  ///< the base surface the cover is built on
  Corner_geometry geometry;                ///< its corner positions
  Face_matchings matchings;                ///< its face field, matchings and indices
  std::vector<std::uint32_t> input_face;   ///< per face: the input face it lies in
  std::vector<std::uint32_t> input_vertex; ///< per vertex: the input vertex, or `invalid` for a midpoint
  std::size_t split_edges = 0;             ///< input edges split by the refinement (0: the base is the input)

  std::size_t number_of_faces() const { return input_face.size(); }
  bool is_branch_point(std::uint32_t v) const
  {
    return matchings.n > 0 && matchings.vertex_numerator[v] % matchings.n != 0;
  }
};

/// The Riemann–Hurwitz check of a cover: `χ(cover) = N·χ(S) − Σ_p (N − gcd(k_p, N))` (math.md §6.2).
struct Riemann_hurwitz
{
  long predicted = 0;            ///< `N·χ(S) − branching`
  long branching = 0;            ///< `Σ_p (N − gcd(k_p, N))` over the interior vertices
  long measured = 0;             ///< χ of the cover soup (V − E + F)
  std::size_t branch_points = 0; ///< vertices with `k_p ≢ 0 (mod N)`
  bool holds = false;            ///< `predicted == measured`
  bool lifts_hold = false;       ///< every interior vertex has `gcd(k_p, N)` lifts, every boundary vertex N
};

/// Knobs of `compute_branched_cover()`.
struct Cover_options
{
  /// split every edge whose two ends are branch points before building the cover; false: refuse
  /// such a field when the cover would not be a simplicial complex
  bool refine_adjacent_branch_points = true;
};

/*!
 * \ingroup PkgReSyClasses
 * The N-fold branched cover of an N-ReSy field (math-phase2.md §5.1, the paper's §6).
 *
 * **Faces.** Cover face `c = N·f + j` is label `j` of base face `f` (the direction
 * `face_angle[f] + 2πj/N` of `base.matchings`), with the vertices of `f` in its stored order.
 * **Vertices** are the classes of the corners `(f, j, k)` glued across every interior edge `e`:
 * corner `(from, j, v)` with corner `(to, σ_e(j), v)` for both ends `v` of `e`, `σ_e` the matching
 * of `e` (a reflection `j ↦ m − j` across a seam as stored is simply another permutation). They are
 * numbered by their first corner in the order `(f, j, k)`. `soup.points[w]` is the point of the base
 * vertex under `w`, so the soup is the cover drawn over the base (all layers at the base positions).
 * **Directions.** `direction[c]` is the 3D unit vector of label `j` of `f` (cookbook §5.6): the lifted
 * vector field, continuous across every cover edge by construction.
 */
struct Branched_cover
{
  int n = 0;
  Cover_base base;                        ///< the (possibly refined) base
  Triangle_soup soup;                     ///< N triangles per base face
  std::vector<std::uint32_t> base_face;   ///< per cover face: `c / N`, its face of `base`
  std::vector<std::uint32_t> sheet;       ///< per cover face: `c mod N`, its label in the base face
  std::vector<std::uint32_t> base_vertex; ///< per cover vertex: the vertex of `base` under it
  std::vector<Vector_3d> direction;       ///< per cover face: the lifted unit vector
  std::shared_ptr<const Surface> surface; ///< the cover soup as a `Surface` (default requirements)
  Topology_report topology;               ///< the phase-1 report of `surface`
  Riemann_hurwitz riemann_hurwitz;

  std::size_t number_of_faces() const { return soup.triangles.size(); }
  std::size_t number_of_vertices() const { return soup.points.size(); }
};

/*!
 * \ingroup PkgReSyFunctions
 * the branched cover of the face field `matchings` on `surface` with the corner positions
 * `geometry` (see `Branched_cover`). Edges joining two branch points are split first (see
 * `Cover_base`) unless `options` forbids it.
 * \returns `OK`; the errors of `Surface::check()` for a non-manifold surface; `ERROR_INVALID_ARGUMENT`
 * when `matchings` or `geometry` do not fit `surface`, or when two branch points share an edge, the
 * cover edges over it would coincide and refinement is off (`detail` names the edge)
 */
Error_code compute_branched_cover(const std::shared_ptr<const Surface>& surface, const Corner_geometry& geometry,
                                  const Face_matchings& matchings, Branched_cover& cover,
                                  const Cover_options& options = Cover_options(), Error_detail* detail = nullptr);

/// the same for a surface embedded by its points (`corner_geometry(*surface)`)
Error_code compute_branched_cover(const std::shared_ptr<const Surface>& surface, const Face_matchings& matchings,
                                  Branched_cover& cover, const Cover_options& options = Cover_options(),
                                  Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * the Riemann–Hurwitz prediction of the cover of `matchings` on `surface` (no cover is built):
 * `predicted`, `branching` and `branch_points`; `measured`, `holds` and `lifts_hold` are left as they are.
 */
Riemann_hurwitz predict_riemann_hurwitz(const Surface& surface, const Face_matchings& matchings);

} // namespace ReSy

#endif // RESY_COVER_BRANCHED_COVER_H
