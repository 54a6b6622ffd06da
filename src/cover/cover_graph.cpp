// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "cover/cover_graph.h"

#include "internal/geometry.h"

#include <algorithm>
#include <queue>
#include <set>
#include <unordered_set>

namespace ReSy {
namespace internal {

Base_graph::Base_graph(const Surface& surface, const Corner_geometry& geometry)
  : m_surface(&surface)
{
  const Soup_connectivity& c = surface.connectivity();
  const std::size_t V = surface.number_of_vertices(), E = c.number_of_edges();
  m_offsets.assign(V + 1, 0);
  for(std::uint32_t e = 0; e < E; ++e) {
    ++m_offsets[c.edge_vertices(e).first + 1];
    ++m_offsets[c.edge_vertices(e).second + 1];
  }
  for(std::size_t v = 0; v < V; ++v)
    m_offsets[v + 1] += m_offsets[v];
  m_edges.resize(m_offsets[V]);
  std::vector<std::uint32_t> fill(m_offsets.begin(), m_offsets.end() - 1);
  m_length.resize(E);
  m_boundary.assign(V, 0);
  for(std::uint32_t e = 0; e < E; ++e) {
    const auto ends = c.edge_vertices(e);
    m_edges[fill[ends.first]++] = e;
    m_edges[fill[ends.second]++] = e;
    const std::uint32_t side = c.sides_begin(e)[0], f = side / 3, k = side % 3;
    m_length[e] = distance(geometry.corners[f][k], geometry.corners[f][(k + 1) % 3]);
    if(c.is_boundary_edge(e))
      m_boundary[ends.first] = m_boundary[ends.second] = 1;
  }
}

Vertex_path Base_graph::shortest_path(std::uint32_t source, const std::vector<std::uint8_t>& target,
                                      const std::vector<std::uint8_t>& blocked) const
{
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  std::vector<double> distance_to(number_of_vertices(), std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t> via(number_of_vertices(), cover_invalid);
  distance_to[source] = 0.;
  queue.push({0., source});
  std::uint32_t found = cover_invalid;
  while(!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if(d > distance_to[v])
      continue;
    if(v != source && target[v]) {
      found = v;
      break;
    }
    if(v != source && blocked[v])
      continue;
    for(const std::uint32_t* it = edges_begin(v); it != edges_end(v); ++it) {
      const std::uint32_t w = other_end(*it, v);
      const double dw = d + m_length[*it];
      // ties by vertex index, so that the path does not depend on the edge order
      if(dw < distance_to[w] || (dw == distance_to[w] && via[w] != cover_invalid && *it < via[w])) {
        distance_to[w] = dw;
        via[w] = *it;
        queue.push({dw, w});
      }
    }
  }
  Vertex_path path;
  if(found == cover_invalid)
    return path;
  path.length = distance_to[found];
  for(std::uint32_t v = found; v != source;) {
    path.vertices.push_back(v);
    path.edges.push_back(via[v]);
    v = other_end(via[v], v);
  }
  path.vertices.push_back(source);
  std::reverse(path.vertices.begin(), path.vertices.end());
  std::reverse(path.edges.begin(), path.edges.end());
  return path;
}

std::vector<std::pair<double, std::uint32_t>> Base_graph::nearest(std::uint32_t source,
                                                                  const std::vector<std::uint8_t>& target,
                                                                  std::size_t count) const
{
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  std::vector<double> distance_to(number_of_vertices(), std::numeric_limits<double>::infinity());
  distance_to[source] = 0.;
  queue.push({0., source});
  std::vector<Item> out;
  while(!queue.empty() && out.size() < count) {
    const auto [d, v] = queue.top();
    queue.pop();
    if(d > distance_to[v])
      continue;
    if(v != source && target[v])
      out.push_back({d, v});
    for(const std::uint32_t* it = edges_begin(v); it != edges_end(v); ++it) {
      const std::uint32_t w = other_end(*it, v);
      if(d + m_length[*it] < distance_to[w]) {
        distance_to[w] = d + m_length[*it];
        queue.push({distance_to[w], w});
      }
    }
  }
  return out;
}

const std::vector<std::uint32_t>& Base_graph::fan(std::uint32_t v) const
{
  m_fan.clear();
  if(m_boundary[v] || m_surface->number_of_fans(v) != 1)
    return m_fan;
  bool closed = false;
  m_surface->oriented_fan(*m_surface->lifts_begin(v), m_corners, closed);
  if(!closed)
    return m_fan;
  for(const auto& c : m_corners)
    m_fan.push_back(c.corner / 3);
  return m_fan;
}

std::uint32_t carry_side(const Base_graph& graph, std::uint32_t v, std::uint32_t in, std::uint32_t a_in,
                         std::uint32_t out)
{
  const Surface& s = graph.surface();
  const std::uint32_t b_in = face_across(s, in, a_in);
  const std::vector<std::uint32_t>& fan = graph.fan(v);
  const std::size_t m = fan.size();
  if(m == 0)
    return cover_invalid;
  const auto out_faces = edge_faces(s, out);
  for(std::size_t i = 0; i < m; ++i) {
    if(fan[i] != a_in)
      continue;
    // the walk direction: away from b_in
    const int step = fan[(i + m - 1) % m] == b_in ? 1 : -1;
    if(fan[(i + m - 1) % m] != b_in && fan[(i + 1) % m] != b_in)
      continue;
    std::size_t j = i;
    for(std::size_t count = 0; count < m; ++count) {
      if(fan[j] == out_faces.first || fan[j] == out_faces.second) {
        // the face of `out` met first, on the side of a_in
        return fan[j];
      }
      j = (j + m + step) % m;
    }
  }
  return cover_invalid;
}

std::vector<std::uint32_t> side_faces(const Base_graph& graph, const std::vector<std::uint32_t>& vertices,
                                      const std::vector<std::uint32_t>& edges, const std::vector<std::uint32_t>& side_a,
                                      bool closed)
{
  const Surface& s = graph.surface();
  std::set<std::uint32_t> out(side_a.begin(), side_a.end());
  const std::size_t L = edges.size();
  for(std::size_t t = closed ? 0 : 1; t < L; ++t) {
    const std::uint32_t v = vertices[t], in = edges[(t + L - 1) % L], out_edge = edges[t], a = side_a[t];
    const std::vector<std::uint32_t> fan = graph.fan(v);
    const std::size_t m = fan.size();
    const std::uint32_t b = face_across(s, out_edge, a);
    const auto in_faces = edge_faces(s, in);
    for(std::size_t i = 0; i < m; ++i) {
      if(fan[i] != a)
        continue;
      const int step = fan[(i + m - 1) % m] == b ? 1 : -1;
      for(std::size_t j = i, count = 0; count < m; ++count, j = (j + m + step) % m) {
        out.insert(fan[j]);
        if(fan[j] == in_faces.first || fan[j] == in_faces.second)
          break;
      }
      break;
    }
  }
  return std::vector<std::uint32_t>(out.begin(), out.end());
}

std::vector<std::uint32_t> carry_along(const Base_graph& graph, const std::vector<std::uint32_t>& vertices,
                                       const std::vector<std::uint32_t>& edges, std::uint32_t a0)
{
  std::vector<std::uint32_t> side{a0};
  for(std::size_t i = 1; i < edges.size(); ++i) {
    const std::uint32_t a = carry_side(graph, vertices[i], edges[i - 1], side.back(), edges[i]);
    if(a == cover_invalid)
      return {};
    side.push_back(a);
  }
  return side;
}

std::vector<std::uint8_t> flood_faces(const Surface& surface, const std::vector<std::uint32_t>& seeds,
                                      const std::vector<std::uint8_t>& wall)
{
  std::vector<std::uint8_t> in(surface.number_of_faces(), 0);
  std::vector<std::uint32_t> stack;
  for(std::uint32_t f : seeds)
    if(!in[f]) {
      in[f] = 1;
      stack.push_back(f);
    }
  const Soup_connectivity& c = surface.connectivity();
  while(!stack.empty()) {
    const std::uint32_t f = stack.back();
    stack.pop_back();
    for(int k = 0; k < 3; ++k) {
      const std::uint32_t e = c.edge_of_side(3 * f + k);
      if(e == cover_invalid || wall[e] || c.edge_degree(e) != 2)
        continue;
      const std::uint32_t g = face_across(surface, e, f);
      if(!in[g]) {
        in[g] = 1;
        stack.push_back(g);
      }
    }
  }
  return in;
}

long euler_characteristic_of_faces(const Surface& surface, const std::vector<std::uint8_t>& faces)
{
  std::unordered_set<std::uint32_t> vertices, edges;
  long f_count = 0;
  for(std::uint32_t f = 0; f < faces.size(); ++f) {
    if(!faces[f])
      continue;
    ++f_count;
    for(int k = 0; k < 3; ++k) {
      vertices.insert(surface.triangles()[f][k]);
      edges.insert(surface.connectivity().edge_of_side(3 * f + k));
    }
  }
  return static_cast<long>(vertices.size()) - static_cast<long>(edges.size()) + f_count;
}

} // namespace internal
} // namespace ReSy
