// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SRC_COVER_COVER_GRAPH_H
#define RESY_SRC_COVER_COVER_GRAPH_H

// Private to the cover layer: the primal graph of a base surface (vertex–edge adjacency, edge
// lengths from the corner geometry), shortest paths with blocked vertices, and the fans used to
// carry a side along a path.

#include <ReSy/param/Corner_geometry.h>
#include <ReSy/surface/Surface.h>

#include <cstdint>
#include <limits>
#include <vector>

namespace ReSy {
namespace internal {

constexpr std::uint32_t cover_invalid = std::numeric_limits<std::uint32_t>::max();

/// A vertex path: `vertices[i]` and `vertices[i+1]` joined by `edges[i]`.
struct Vertex_path
{
  std::vector<std::uint32_t> vertices;
  std::vector<std::uint32_t> edges;
  double length = 0.;
  bool empty() const { return vertices.empty(); }
};

class Base_graph
{
public:
  Base_graph(const Surface& surface, const Corner_geometry& geometry);

  const Surface& surface() const { return *m_surface; }
  std::size_t number_of_vertices() const { return m_offsets.size() - 1; }
  /// the edges at `v`, as a pointer range
  const std::uint32_t* edges_begin(std::uint32_t v) const { return m_edges.data() + m_offsets[v]; }
  const std::uint32_t* edges_end(std::uint32_t v) const { return m_edges.data() + m_offsets[v + 1]; }
  std::uint32_t other_end(std::uint32_t e, std::uint32_t v) const
  {
    const auto ends = m_surface->connectivity().edge_vertices(e);
    return ends.first == v ? ends.second : ends.first;
  }
  double length(std::uint32_t e) const { return m_length[e]; }
  bool is_boundary_vertex(std::uint32_t v) const { return m_boundary[v] != 0; }

  /*!
   * the shortest path from `source` to the nearest vertex with `target[v]` set, through vertices
   * with `blocked[v]` unset (a target may be blocked; the source is never tested); empty when none
   * is reachable
   */
  Vertex_path shortest_path(std::uint32_t source, const std::vector<std::uint8_t>& target,
                            const std::vector<std::uint8_t>& blocked) const;
  /// the `count` nearest vertices with `target[v]` set (the source excluded), nearest first, with distances
  std::vector<std::pair<double, std::uint32_t>> nearest(std::uint32_t source, const std::vector<std::uint8_t>& target,
                                                        std::size_t count) const;

  /// the faces around interior vertex `v` in cyclic order (consecutive faces share an edge at `v`);
  /// empty for a boundary vertex
  const std::vector<std::uint32_t>& fan(std::uint32_t v) const;

private:
  const Surface* m_surface;
  std::vector<std::uint32_t> m_offsets, m_edges;
  std::vector<double> m_length;
  std::vector<std::uint8_t> m_boundary;
  mutable std::vector<std::uint32_t> m_fan;
  mutable std::vector<Surface::Oriented_corner> m_corners;
};

/// the two faces of interior edge `e`
inline std::pair<std::uint32_t, std::uint32_t> edge_faces(const Surface& surface, std::uint32_t e)
{
  const Soup_connectivity& c = surface.connectivity();
  return {c.sides_begin(e)[0] / 3, c.sides_begin(e)[1] / 3};
}

/// the face across `e` from `f`
inline std::uint32_t face_across(const Surface& surface, std::uint32_t e, std::uint32_t f)
{
  const auto fs = edge_faces(surface, e);
  return fs.first == f ? fs.second : fs.first;
}

/*!
 * carries side A from edge `in` to edge `out` through the fan of their common interior vertex `v`:
 * the face of `out` reached from `a_in` (the face of `in` on side A) walking around `v` away from
 * the other face of `in`
 */
std::uint32_t carry_side(const Base_graph& graph, std::uint32_t v, std::uint32_t in, std::uint32_t a_in,
                         std::uint32_t out);

/*!
 * the faces that touch the path `vertices`/`edges` on side A (`side_a[i]` the face of `edges[i]` on
 * side A): those faces and, at every inner vertex (every vertex of a closed path), the sector of its
 * fan between the two path edges on side A; sorted
 */
std::vector<std::uint32_t> side_faces(const Base_graph& graph, const std::vector<std::uint32_t>& vertices,
                                      const std::vector<std::uint32_t>& edges, const std::vector<std::uint32_t>& side_a,
                                      bool closed);

/// side A carried along an open path from `a0`, the face of its first edge on side A (empty if it cannot be)
std::vector<std::uint32_t> carry_along(const Base_graph& graph, const std::vector<std::uint32_t>& vertices,
                                       const std::vector<std::uint32_t>& edges, std::uint32_t a0);

/// the faces reachable from `seeds` across edges with `wall[e]` unset
std::vector<std::uint8_t> flood_faces(const Surface& surface, const std::vector<std::uint32_t>& seeds,
                                      const std::vector<std::uint8_t>& wall);

/// `V − E + F` of a set of faces (its vertices and edges counted once)
long euler_characteristic_of_faces(const Surface& surface, const std::vector<std::uint8_t>& faces);

} // namespace internal
} // namespace ReSy

#endif // RESY_SRC_COVER_COVER_GRAPH_H
