// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SRC_DESIGN_DESIGN_GRAPH_H
#define RESY_SRC_DESIGN_DESIGN_GRAPH_H

// Private to the design layer: the vertex graph of a soup's edge table (who is next to whom),
// shortest edge paths, rings of faces and vertices, and small soup utilities.

#include <ReSy/Triangle_soup.h>
#include <ReSy/surface/Soup_connectivity.h>

#include <cstdint>
#include <vector>

namespace ReSy {
namespace design_internal {

constexpr std::uint32_t invalid = Soup_connectivity::invalid;

/// For every vertex, its neighbours and the edges to them (CSR), built from the edge table.
class Vertex_graph
{
public:
  explicit Vertex_graph(const Soup_connectivity& connectivity, std::size_t number_of_vertices);

  std::size_t number_of_vertices() const { return m_offsets.size() - 1; }
  std::uint32_t degree(std::uint32_t v) const { return m_offsets[v + 1] - m_offsets[v]; }
  std::uint32_t neighbor(std::uint32_t v, std::uint32_t k) const { return m_neighbors[m_offsets[v] + k]; }
  std::uint32_t edge(std::uint32_t v, std::uint32_t k) const { return m_edges[m_offsets[v] + k]; }
  /// the edge between `a` and `b`, or `invalid`
  std::uint32_t edge_between(std::uint32_t a, std::uint32_t b) const;

private:
  std::vector<std::uint32_t> m_offsets, m_neighbors, m_edges;
};

/// per vertex: 1 if some boundary edge (one triangle) or non-manifold edge ends there
std::vector<std::uint8_t> vertices_on_boundary_or_nonmanifold_edges(const Soup_connectivity& connectivity,
                                                                    std::size_t number_of_vertices);

/*!
 * the shortest path from `from` to `to` (Dijkstra on Euclidean edge lengths) through edges with
 * exactly two triangles whose ends are not `blocked` (`to` may be blocked: it is the target). The
 * path lists the vertices from `from` to `to`; false when there is none.
 */
bool shortest_edge_path(const Vertex_graph& graph, const Soup_connectivity& connectivity,
                        const std::vector<Point_3d>& points, std::uint32_t from, std::uint32_t to,
                        const std::vector<std::uint8_t>& blocked, std::vector<std::uint32_t>& path);

/// per vertex, the number of edges to the nearest vertex of `seeds` (`invalid` when unreachable or
/// farther than `max_rings`)
std::vector<std::uint32_t> vertex_ring_distance(const Vertex_graph& graph, const std::vector<std::uint32_t>& seeds,
                                                std::uint32_t max_rings);

/// grows a face set by `rings` rings: a face joins when it shares a vertex with a face of the set
void grow_faces_by_rings(const Triangle_soup& soup, std::vector<std::uint8_t>& faces, int rings);

/// drops unreferenced points and renumbers the rest in order; `old_to_new` receives the map
/// (`invalid` for dropped points)
void compact_points(Triangle_soup& soup, std::vector<std::uint32_t>* old_to_new = nullptr);

} // namespace design_internal
} // namespace ReSy

#endif // RESY_SRC_DESIGN_DESIGN_GRAPH_H
