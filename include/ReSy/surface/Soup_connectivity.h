// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SURFACE_SOUP_CONNECTIVITY_H
#define RESY_SURFACE_SOUP_CONNECTIVITY_H

#include <ReSy/Triangle_soup.h>

#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace ReSy {

/*!
 * \ingroup PkgReSyClasses
 * The undirected edges of a triangle soup and which triangle sides lie on them, with no
 * orientation assumed. Side `3f+k` of triangle `f` runs from `triangles[f][k]` to
 * `triangles[f][(k+1)%3]` as stored. Triangles with a repeated vertex have no edges (their sides
 * map to `invalid`) and belong to no component.
 */
class Soup_connectivity
{
public:
  static constexpr std::uint32_t invalid = std::numeric_limits<std::uint32_t>::max();

  explicit Soup_connectivity(const Triangle_soup& soup);

  std::size_t number_of_faces() const { return m_face_component.size(); }
  std::size_t number_of_edges() const { return m_edge_vertices.size(); }
  std::size_t number_of_components() const { return m_number_of_components; }

  /// the two vertices of edge `e`, smaller index first
  std::pair<std::uint32_t, std::uint32_t> edge_vertices(std::uint32_t e) const { return m_edge_vertices[e]; }
  /// the edge under side `side` (= 3f+k), or `invalid` for a triangle with a repeated vertex
  std::uint32_t edge_of_side(std::uint32_t side) const { return m_side_edge[side]; }
  /// number of triangle sides on edge `e`: 1 on the boundary, 2 inside, 3 or more when non-manifold
  std::uint32_t edge_degree(std::uint32_t e) const { return m_edge_offsets[e + 1] - m_edge_offsets[e]; }
  /// the sides on edge `e`, as a pointer range
  const std::uint32_t* sides_begin(std::uint32_t e) const { return m_edge_sides.data() + m_edge_offsets[e]; }
  const std::uint32_t* sides_end(std::uint32_t e) const { return m_edge_sides.data() + m_edge_offsets[e + 1]; }
  bool is_boundary_edge(std::uint32_t e) const { return edge_degree(e) == 1; }
  bool is_manifold_edge(std::uint32_t e) const { return edge_degree(e) <= 2; }
  /// the other side of a manifold interior edge, or `invalid`
  std::uint32_t opposite_side(std::uint32_t side) const;
  /// true for a manifold interior edge whose two triangles traverse it in the same direction
  bool is_seam_as_stored(std::uint32_t e) const { return m_seam_as_stored[e] != 0; }

  /// first and second vertex of a side, in the triangle's stored order
  std::uint32_t side_tail(std::uint32_t side) const { return (*m_triangles)[side / 3][side % 3]; }
  std::uint32_t side_head(std::uint32_t side) const { return (*m_triangles)[side / 3][(side % 3 + 1) % 3]; }

  /// connected component of face `f` (faces joined through any shared edge), or `invalid`
  std::uint32_t face_component(std::uint32_t f) const { return m_face_component[f]; }
  bool is_degenerate_indexing(std::uint32_t f) const { return m_face_component[f] == invalid; }

  const Triangle_soup& soup() const { return *m_soup; }

private:
  const Triangle_soup* m_soup;
  const std::vector<Triangle_indices>* m_triangles;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> m_edge_vertices;
  std::vector<std::uint32_t> m_side_edge;
  std::vector<std::uint32_t> m_edge_offsets; // CSR: sides of edge e are m_edge_sides[off[e] .. off[e+1])
  std::vector<std::uint32_t> m_edge_sides;
  std::vector<std::uint8_t> m_seam_as_stored;
  std::vector<std::uint32_t> m_face_component;
  std::size_t m_number_of_components = 0;
};

} // namespace ReSy

#endif // RESY_SURFACE_SOUP_CONNECTIVITY_H
