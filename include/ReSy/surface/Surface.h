// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SURFACE_SURFACE_H
#define RESY_SURFACE_SURFACE_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/surface/Cover_connectivity.h>
#include <ReSy/surface/Soup_connectivity.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <vector>

namespace ReSy {

class Orientation_double_cover;

/// What `make_surface()` accepts beyond valid indices and finite coordinates (which it always
/// requires). The defaults accept every soup a topology report can describe; algorithms that
/// need more ask the built surface with `Surface::check()` instead of validating again.
struct Surface_requirements
{
  bool allow_empty = true;             ///< false: a soup without triangles is `ERROR_EMPTY_MESH`
  bool allow_repeated_vertices = true; ///< false: a triangle with a repeated index is `ERROR_DEGENERATE_POLYGON`
  bool allow_nonmanifold_edges = true; ///< false: an edge with three or more triangles is `ERROR_NON_MANIFOLD_EDGE`
  bool allow_nonmanifold_vertices =
      true; ///< false: a vertex whose triangles form several fans is `ERROR_NON_MANIFOLD_VERTEX`

  /// what tangent-plane algorithms need (fields, tracers, parameterizations): a non-empty manifold
  /// soup with three distinct vertices per triangle
  static Surface_requirements manifold() { return {false, false, false, false}; }
};

/*!
 * \ingroup PkgReSyClasses
 * The one surface value every ReSy layer takes: a triangle soup exactly as stored, its edge table,
 * and its orientation double cover, built and validated once by `make_surface()` and shared
 * read-only (`std::shared_ptr<const Surface>`).
 *
 * **Numbering.** Base face `f`, vertex `v`, corner `c = 3f+k` (vertex `k` of `f`), side `3f+k`
 * (from `v_k` to `v_{k+1}` as stored), edge `e` (`connectivity()`). Copy `s` of face `f` is the
 * stored vertex order (`s = 0`) or the reversed one (`s = 1`): cover face `2f+s`, cover halfedge
 * `6f+3s+k` over side `k`. Cover vertices are the classes of corners glued across manifold edges.
 *
 * **Two views of the cover.** `cover_connectivity()` holds it as index arrays (fast loops);
 * `double_cover()` as a `CGAL::Surface_mesh` with property maps, for CGAL algorithms that need
 * halfedges (built on first use; include `<ReSy/surface/Orientation_double_cover.h>`). Both number
 * faces `2f+s` and vertices alike.
 */
class Surface
{
public:
  static constexpr std::uint32_t invalid = Soup_connectivity::invalid;

  /// a corner of a consistently oriented fan: the base corner `3f+k` and whether the fan sees its
  /// triangle in the reversed vertex order
  struct Oriented_corner
  {
    std::uint32_t corner;
    bool reversed;
  };

  /// the triangle side on the other side of an edge
  struct Across
  {
    std::uint32_t side =
        invalid; ///< the side `3g+j` of the neighbour on the same edge, `invalid` on a boundary or non-manifold edge
    bool seam_as_stored = false; ///< the two triangles traverse the edge in the same direction (a seam as stored)
  };

  Surface(const Surface&) = delete;
  Surface& operator=(const Surface&) = delete;
  ~Surface();

  // ---- the soup as stored ------------------------------------------------------------------
  const Triangle_soup& soup() const { return m_soup; }
  const std::vector<Point_3d>& points() const { return m_soup.points; }
  const std::vector<Triangle_indices>& triangles() const { return m_soup.triangles; }
  std::size_t number_of_vertices() const { return m_soup.points.size(); }
  std::size_t number_of_faces() const { return m_soup.triangles.size(); }
  std::size_t number_of_edges() const { return m_connectivity->number_of_edges(); }
  /// vertices that some triangle with three distinct indices refers to
  std::size_t number_of_used_vertices() const { return m_used_vertices; }
  /// the vertex at corner `c = 3f+k`
  std::uint32_t corner_vertex(std::uint32_t c) const { return m_soup.triangles[c / 3][c % 3]; }

  // ---- the edge table and the cover as index arrays -----------------------------------------
  const Soup_connectivity& connectivity() const { return *m_connectivity; }
  const Cover_connectivity& cover_connectivity() const { return *m_cover; }
  /// the cover as a `CGAL::Surface_mesh` with property maps (built on the first call; thread-safe)
  const Orientation_double_cover& double_cover() const;

  // ---- named accessors ----------------------------------------------------------------------
  /// cover face of copy `reversed` of base face `f`
  static std::uint32_t cover_face(std::uint32_t f, bool reversed) { return 2 * f + (reversed ? 1u : 0u); }
  /// cover halfedge over side `k` of copy `reversed` of `f` (it runs `v_k -> v_{k+1}` in the stored
  /// copy and `v_{k+1} -> v_k` in the reversed one)
  static std::uint32_t cover_halfedge(std::uint32_t f, bool reversed, std::uint32_t k)
  {
    return 6 * f + (reversed ? 3u : 0u) + k;
  }
  /// the base corner at the head of cover halfedge `h`
  static std::uint32_t head_corner(std::uint32_t h)
  {
    const std::uint32_t f = h / 6, k = h % 3;
    return 3 * f + (Cover_connectivity::is_reversed(h) ? k : (k + 1) % 3);
  }
  /// the cover halfedge of copy `reversed` of corner `c`'s triangle that ends at the corner
  static std::uint32_t incoming_halfedge(std::uint32_t c, bool reversed)
  {
    const std::uint32_t f = c / 3, k = c % 3;
    return reversed ? cover_halfedge(f, true, k) : cover_halfedge(f, false, (k + 2) % 3);
  }
  /// the cover vertex over corner `c` in copy `reversed` of its triangle
  std::uint32_t corner_lift(std::uint32_t c, bool reversed) const
  {
    return m_cover->target(incoming_halfedge(c, reversed));
  }
  /// the neighbour across side `3f+k`, with the flip bit
  Across across(std::uint32_t side) const
  {
    Across a;
    a.side = m_connectivity->opposite_side(side);
    if(a.side != invalid)
      a.seam_as_stored = m_connectivity->is_seam_as_stored(m_connectivity->edge_of_side(side));
    return a;
  }
  /// every cover vertex over base vertex `v` (two per fan of triangles), as a pointer range
  const std::uint32_t* lifts_begin(std::uint32_t v) const { return m_lifts.data() + m_lift_offsets[v]; }
  const std::uint32_t* lifts_end(std::uint32_t v) const { return m_lifts.data() + m_lift_offsets[v + 1]; }
  /// the number of fans of triangles at `v` (0 for an unused vertex, 1 for a manifold vertex)
  std::size_t number_of_fans(std::uint32_t v) const { return (m_lift_offsets[v + 1] - m_lift_offsets[v]) / 2; }
  /// the deck involution: the other copy of the same face, vertex (same fan) or halfedge (the
  /// halfedge with the same ends over the same base edge, in the other copy layer)
  static std::uint32_t deck_face(std::uint32_t cover_face) { return cover_face ^ 1u; }
  std::uint32_t deck_vertex(std::uint32_t cover_vertex) const { return m_cover->deck_vertex(cover_vertex); }
  std::uint32_t deck_halfedge(std::uint32_t h) const { return m_cover->opposite(Cover_connectivity::partner(h)); }
  /*!
   * the consistently oriented one-ring of cover vertex `lift`: its corners counter-clockwise in
   * the cover's orientation, each with the copy the fan sees. An interior fan starts at the corner
   * whose incoming halfedge is `start` (any incoming halfedge of `lift`; `invalid`: the vertex's
   * first corner), a fan with boundary at its clockwise end. `closed` tells which.
   */
  void oriented_fan(std::uint32_t lift, std::vector<Oriented_corner>& fan, bool& closed,
                    std::uint32_t start = invalid) const;
  /// an incoming cover halfedge of cover vertex `lift` (the first in halfedge order)
  std::uint32_t incoming_halfedge_of(std::uint32_t lift) const { return m_cover->incoming_halfedge(lift); }

  // ---- what the soup has (found once by make_surface) ----------------------------------------
  std::size_t number_of_repeated_vertex_faces() const { return m_repeated_vertex_faces; }
  std::size_t number_of_nonmanifold_edges() const { return m_nonmanifold_edges; }
  std::size_t number_of_nonmanifold_vertices() const { return m_nonmanifold_vertices; }
  /// true when no triangle has a repeated index, no edge has three or more triangles and no vertex
  /// has several fans
  bool is_manifold() const
  {
    return m_repeated_vertex_faces == 0 && m_nonmanifold_edges == 0 && m_nonmanifold_vertices == 0;
  }
  /// `OK` if the surface meets `requirements`; otherwise the error of the first violation, with
  /// `detail` naming the element (what `make_surface()` would have said with those requirements)
  Error_code check(const Surface_requirements& requirements, Error_detail* detail = nullptr) const;

  /// the axis-aligned bounding box of the used vertices: `{min x, min y, min z, max x, max y, max z}`
  const std::array<double, 6>& bounding_box() const { return m_bounding_box; }

  // ---- geometry for numerics at any scale ----------------------------------------------------
  /*!
   * the points scaled by `2^-scale_exponent()`, where the exponent puts the largest extent of the
   * bounding box in [1, 2). Numerical layers compute on these: products of coordinates (areas, Gram
   * determinants, masses) then stay far from overflow and underflow for any input scale, and since
   * the scaling is a power of two it is exact, so angles, unit vectors and ratios are bit for bit those
   * of the stored points and lengths convert back exactly (`to_stored_length()`).
   */
  const std::vector<Point_3d>& normalized_points() const;
  int scale_exponent() const { return m_scale_exponent; }
  /// a length (or, with `power` 2, an area) of the normalized frame in the units of the stored points
  double to_stored_length(double length, int power = 1) const { return std::ldexp(length, power * m_scale_exponent); }

private:
  friend Error_code make_surface(Triangle_soup, std::shared_ptr<const Surface>&, const Surface_requirements&,
                                 Error_detail*);
  Surface() = default;
  void normalize_geometry();
  void build_lifts();

  Triangle_soup m_soup;
  std::unique_ptr<Soup_connectivity> m_connectivity;
  std::unique_ptr<Cover_connectivity> m_cover;
  std::vector<std::uint32_t> m_lift_offsets{0};
  std::vector<std::uint32_t> m_lifts;
  std::size_t m_used_vertices = 0;
  std::size_t m_repeated_vertex_faces = 0;
  std::size_t m_nonmanifold_edges = 0;
  std::size_t m_nonmanifold_vertices = 0;
  std::uint32_t m_first_repeated_vertex_face = invalid;
  std::uint32_t m_first_nonmanifold_edge = invalid;
  std::uint32_t m_first_nonmanifold_vertex = invalid;
  std::array<double, 6> m_bounding_box{{0., 0., 0., 0., 0., 0.}};
  int m_scale_exponent = 0;
  mutable std::once_flag m_normalized_once;
  mutable std::vector<Point_3d> m_normalized_points;
  mutable std::once_flag m_double_cover_once;
  mutable std::unique_ptr<Orientation_double_cover> m_double_cover;
};

/*!
 * \ingroup PkgReSyFunctions
 * builds the surface of `soup` (moved in) and its orientation double cover. This is the only
 * place where ReSy validates a soup: indices in range and finite coordinates of used vertices
 * always, the rest as `requirements` says.
 * \returns `OK`; `ERROR_INDEX_OUT_OF_RANGE`, `ERROR_NON_FINITE_COORDINATE`, `ERROR_SIZE_LIMIT`
 * (more than 2^32/6 triangles); or, when `requirements` forbids them, `ERROR_EMPTY_MESH`,
 * `ERROR_DEGENERATE_POLYGON`, `ERROR_NON_MANIFOLD_EDGE`, `ERROR_NON_MANIFOLD_VERTEX`. `detail`
 * names the first offending element. On failure `surface` is reset.
 */
Error_code make_surface(Triangle_soup soup, std::shared_ptr<const Surface>& surface,
                        const Surface_requirements& requirements = Surface_requirements(),
                        Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_SURFACE_SURFACE_H
