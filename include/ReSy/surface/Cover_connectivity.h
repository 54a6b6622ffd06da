// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SURFACE_COVER_CONNECTIVITY_H
#define RESY_SURFACE_COVER_CONNECTIVITY_H

#include <ReSy/surface/Soup_connectivity.h>

#include <cstdint>
#include <vector>

namespace ReSy {

/*!
 * \ingroup PkgReSyClasses
 * The orientation double cover of a triangle soup as index arrays (the compiled core behind
 * `Orientation_double_cover`). Every base triangle `f` has two oriented copies, cover faces
 * `2f` (the stored vertex order) and `2f+1` (reversed). Cover halfedge `h = 6f + 3s + k` lies in
 * copy `s` of `f` over side `k`: for `s = 0` it runs `v_k -> v_{k+1}`, for `s = 1` it runs
 * `v_{k+1} -> v_k`. Copies are glued so that the cover is consistently oriented; its vertices are
 * the classes of a union-find over corners glued across edges (never by position). Boundary and
 * non-manifold edges are left unglued.
 */
class Cover_connectivity
{
public:
  static constexpr std::uint32_t invalid = Soup_connectivity::invalid;

  explicit Cover_connectivity(const Soup_connectivity& connectivity);

  std::size_t number_of_halfedges() const { return m_opposite.size(); }
  std::size_t number_of_faces() const { return m_opposite.size() / 3; }
  std::size_t number_of_vertices() const { return m_vertex_base.size(); }
  std::size_t number_of_components() const { return m_number_of_components; }

  static std::uint32_t face(std::uint32_t h) { return h / 3; }
  static std::uint32_t base_face(std::uint32_t h) { return h / 6; }
  static bool is_reversed(std::uint32_t h) { return (h / 3) % 2 == 1; }
  static std::uint32_t base_side(std::uint32_t h) { return 3 * (h / 6) + h % 3; }
  static std::uint32_t next(std::uint32_t h)
  {
    const std::uint32_t base = h - h % 3, k = h % 3;
    return is_reversed(h) ? base + (k + 2) % 3 : base + (k + 1) % 3;
  }
  static std::uint32_t prev(std::uint32_t h) { return next(next(h)); }
  /// the halfedge of the other copy over the same base side: the paper's corner pair
  static std::uint32_t partner(std::uint32_t h) { return is_reversed(h) ? h - 3 : h + 3; }
  /// the halfedge glued to `h` across its edge, or `invalid` on a boundary or non-manifold edge
  std::uint32_t opposite(std::uint32_t h) const { return m_opposite[h]; }
  /// the cover vertex at the head (target) of `h`
  std::uint32_t target(std::uint32_t h) const { return m_head_vertex[h]; }
  std::uint32_t source(std::uint32_t h) const { return m_head_vertex[prev(h)]; }
  /// the first cover halfedge (in index order) whose head is cover vertex `v`
  std::uint32_t incoming_halfedge(std::uint32_t v) const { return m_vertex_halfedge[v]; }
  /// the base vertex under cover vertex `v`
  std::uint32_t base_vertex(std::uint32_t v) const { return m_vertex_base[v]; }
  /// the deck involution on cover vertices (the same base vertex and fan, the other copy)
  std::uint32_t deck_vertex(std::uint32_t v) const { return m_vertex_deck[v]; }
  /// connected component of cover face `cf`
  std::uint32_t face_component(std::uint32_t cf) const { return m_face_component[cf]; }
  /// true when base face `f` and its reversed copy lie in different cover components, i.e. the
  /// base component of `f` is orientable (only meaningful if that component has no non-manifold edge)
  bool lifts_to_two_components(std::uint32_t f) const { return m_face_component[2 * f] != m_face_component[2 * f + 1]; }
  /// number of cover boundary loops (each boundary loop of the base lifts to two of them)
  std::size_t number_of_boundary_loops() const { return m_number_of_boundary_loops; }
  /// cover boundary loop of an unglued halfedge, or `invalid` for a glued one
  std::uint32_t boundary_loop(std::uint32_t h) const { return m_boundary_loop[h]; }
  /// the next unglued halfedge along the boundary loop of unglued halfedge `h`
  std::uint32_t next_on_boundary(std::uint32_t h) const;

  const Soup_connectivity& base() const { return *m_base; }

private:
  const Soup_connectivity* m_base;
  std::vector<std::uint32_t> m_opposite;
  std::vector<std::uint32_t> m_head_vertex;
  std::vector<std::uint32_t> m_vertex_base;
  std::vector<std::uint32_t> m_vertex_halfedge;
  std::vector<std::uint32_t> m_vertex_deck;
  std::vector<std::uint32_t> m_face_component;
  std::vector<std::uint32_t> m_boundary_loop;
  std::size_t m_number_of_components = 0;
  std::size_t m_number_of_boundary_loops = 0;
};

} // namespace ReSy

#endif // RESY_SURFACE_COVER_CONNECTIVITY_H
