// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "design/design_graph.h"

#include "internal/geometry.h"

#include <algorithm>
#include <deque>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace ReSy {
namespace design_internal {

Vertex_graph::Vertex_graph(const Soup_connectivity& connectivity, std::size_t number_of_vertices)
  : m_offsets(number_of_vertices + 1, 0)
{
  const std::size_t E = connectivity.number_of_edges();
  for(std::uint32_t e = 0; e < E; ++e) {
    const auto ab = connectivity.edge_vertices(e);
    ++m_offsets[ab.first + 1];
    ++m_offsets[ab.second + 1];
  }
  for(std::size_t v = 0; v < number_of_vertices; ++v)
    m_offsets[v + 1] += m_offsets[v];
  m_neighbors.resize(2 * E);
  m_edges.resize(2 * E);
  std::vector<std::uint32_t> fill(m_offsets.begin(), m_offsets.end() - 1);
  for(std::uint32_t e = 0; e < E; ++e) {
    const auto ab = connectivity.edge_vertices(e);
    m_neighbors[fill[ab.first]] = ab.second;
    m_edges[fill[ab.first]++] = e;
    m_neighbors[fill[ab.second]] = ab.first;
    m_edges[fill[ab.second]++] = e;
  }
}

std::uint32_t Vertex_graph::edge_between(std::uint32_t a, std::uint32_t b) const
{
  if(a >= number_of_vertices() || b >= number_of_vertices())
    return invalid;
  for(std::uint32_t k = m_offsets[a]; k < m_offsets[a + 1]; ++k)
    if(m_neighbors[k] == b)
      return m_edges[k];
  return invalid;
}

std::vector<std::uint8_t> vertices_on_boundary_or_nonmanifold_edges(const Soup_connectivity& connectivity,
                                                                    std::size_t number_of_vertices)
{
  std::vector<std::uint8_t> flag(number_of_vertices, 0);
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e)
    if(connectivity.edge_degree(e) != 2) {
      const auto ab = connectivity.edge_vertices(e);
      flag[ab.first] = flag[ab.second] = 1;
    }
  return flag;
}

bool shortest_edge_path(const Vertex_graph& graph, const Soup_connectivity& connectivity,
                        const std::vector<Point_3d>& points, std::uint32_t from, std::uint32_t to,
                        const std::vector<std::uint8_t>& blocked, std::vector<std::uint32_t>& path)
{
  const std::size_t V = graph.number_of_vertices();
  std::vector<double> distance(V, std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t> parent(V, invalid);
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  distance[from] = 0.;
  queue.push({0., from});
  while(!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if(d > distance[v])
      continue;
    if(v == to)
      break;
    for(std::uint32_t k = 0; k < graph.degree(v); ++k) {
      const std::uint32_t w = graph.neighbor(v, k);
      if(connectivity.edge_degree(graph.edge(v, k)) != 2 || (w != to && blocked[w]))
        continue;
      const double nd = d + internal::distance(points[v], points[w]);
      // ties broken by the smaller vertex id, so the path does not depend on the heap's order
      if(nd < distance[w] || (nd == distance[w] && v < parent[w])) {
        distance[w] = nd;
        parent[w] = v;
        queue.push({nd, w});
      }
    }
  }
  if(from != to && parent[to] == invalid)
    return false;
  path.clear();
  for(std::uint32_t v = to; v != from; v = parent[v])
    path.push_back(v);
  path.push_back(from);
  std::reverse(path.begin(), path.end());
  return true;
}

std::vector<std::uint32_t> vertex_ring_distance(const Vertex_graph& graph, const std::vector<std::uint32_t>& seeds,
                                                std::uint32_t max_rings)
{
  std::vector<std::uint32_t> ring(graph.number_of_vertices(), invalid);
  std::deque<std::uint32_t> queue;
  for(std::uint32_t s : seeds)
    if(ring[s] == invalid) {
      ring[s] = 0;
      queue.push_back(s);
    }
  while(!queue.empty()) {
    const std::uint32_t v = queue.front();
    queue.pop_front();
    if(ring[v] >= max_rings)
      continue;
    for(std::uint32_t k = 0; k < graph.degree(v); ++k) {
      const std::uint32_t w = graph.neighbor(v, k);
      if(ring[w] == invalid) {
        ring[w] = ring[v] + 1;
        queue.push_back(w);
      }
    }
  }
  return ring;
}

void grow_faces_by_rings(const Triangle_soup& soup, std::vector<std::uint8_t>& faces, int rings)
{
  std::vector<std::uint8_t> vertex(soup.points.size(), 0);
  for(int r = 0; r < rings; ++r) {
    for(std::size_t f = 0; f < soup.triangles.size(); ++f)
      if(faces[f])
        for(auto v : soup.triangles[f])
          vertex[v] = 1;
    for(std::size_t f = 0; f < soup.triangles.size(); ++f)
      if(!faces[f])
        for(auto v : soup.triangles[f])
          if(vertex[v])
            faces[f] = 1;
  }
}

void compact_points(Triangle_soup& soup, std::vector<std::uint32_t>* old_to_new)
{
  std::vector<std::uint32_t> map(soup.points.size(), invalid);
  std::vector<std::uint8_t> used(soup.points.size(), 0);
  for(const auto& t : soup.triangles)
    for(auto v : t)
      used[v] = 1;
  std::vector<Point_3d> points;
  for(std::size_t v = 0; v < soup.points.size(); ++v)
    if(used[v]) {
      map[v] = static_cast<std::uint32_t>(points.size());
      points.push_back(soup.points[v]);
    }
  for(auto& t : soup.triangles)
    for(auto& v : t)
      v = map[v];
  soup.points = std::move(points);
  if(old_to_new)
    *old_to_new = std::move(map);
}

} // namespace design_internal
} // namespace ReSy
