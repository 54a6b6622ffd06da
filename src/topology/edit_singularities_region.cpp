// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Regions and paths of the singularity edits, and the topology of a set of triangles.
#include "topology/edit_singularities_internal.h"

#include "internal/Union_find.h"
#include "internal/geometry.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace ReSy {
namespace internal {
namespace edit {

Point_3d centroid(const Field_surface& surface, std::uint32_t f)
{
  const auto& t = surface.soup().triangles[f];
  Point_3d c{0., 0., 0.};
  for(int k = 0; k < 3; ++k)
    for(int d = 0; d < 3; ++d)
      c[d] += surface.soup().points[t[k]][d] / 3.;
  return c;
}

/// Dijkstra on the dual graph (faces joined through interior edges, centroid distances) from
/// `source`; faces with `blocked[f]` are never entered. Stops at `target` (or at `limit`).
/// Returns the distances of settled faces and their predecessors.
void dual_distances(const Face_charts& charts, const std::vector<Point_3d>& centroids, std::uint32_t source,
                    std::uint32_t target, const std::vector<std::uint8_t>& blocked, double limit,
                    std::unordered_map<std::uint32_t, double>& distance,
                    std::unordered_map<std::uint32_t, std::uint32_t>& previous)
{
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  distance.clear();
  previous.clear();
  distance[source] = 0.;
  queue.push({0., source});
  while(!queue.empty()) {
    const auto [d, f] = queue.top();
    queue.pop();
    if(d > distance[f])
      continue;
    if(f == target || d > limit)
      break;
    for(std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t other = charts.opposite_side(3 * f + k);
      if(other == invalid)
        continue;
      const std::uint32_t g = other / 3;
      if(blocked[g] && g != target)
        continue;
      const double nd = d + internal::distance(centroids[f], centroids[g]);
      const auto it = distance.find(g);
      if(it == distance.end() || nd < it->second) {
        distance[g] = nd;
        previous[g] = f;
        queue.push({nd, g});
      }
    }
  }
}

/// the faces of the dual path from `source` to `target`, or empty if there is none
std::vector<std::uint32_t> dual_path(const Face_charts& charts, const std::vector<Point_3d>& centroids,
                                     std::uint32_t source, std::uint32_t target,
                                     const std::vector<std::uint8_t>& blocked)
{
  std::unordered_map<std::uint32_t, double> distance;
  std::unordered_map<std::uint32_t, std::uint32_t> previous;
  dual_distances(charts, centroids, source, target, blocked, std::numeric_limits<double>::infinity(), distance,
                 previous);
  std::vector<std::uint32_t> path;
  if(!distance.count(target))
    return path;
  for(std::uint32_t f = target;; f = previous[f]) {
    path.push_back(f);
    if(f == source)
      break;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

/// `faces` dilated by `rings` vertex rings (every face sharing a vertex with the set is added)
std::vector<std::uint8_t> dilate(const Field_surface& surface, const std::vector<std::uint32_t>& faces, int rings)
{
  std::vector<std::uint8_t> in(surface.number_of_faces(), 0);
  std::vector<std::uint32_t> current = faces;
  for(std::uint32_t f : faces)
    in[f] = 1;
  std::vector<std::uint8_t> seen_vertex(surface.number_of_vertices(), 0);
  for(int r = 0; r < rings; ++r) {
    std::vector<std::uint32_t> added;
    for(std::uint32_t f : current)
      for(std::uint32_t v : surface.soup().triangles[f]) {
        if(seen_vertex[v])
          continue;
        seen_vertex[v] = 1;
        for(auto it = surface.fan_begin(v); it != surface.fan_end(v); ++it) {
          const std::uint32_t g = Field_surface::corner_face(*it);
          if(!in[g]) {
            in[g] = 1;
            added.push_back(g);
          }
        }
      }
    current.insert(current.end(), added.begin(), added.end());
  }
  return in;
}

std::vector<std::uint32_t> members(const std::vector<std::uint8_t>& in)
{
  std::vector<std::uint32_t> out;
  for(std::uint32_t f = 0; f < in.size(); ++f)
    if(in[f])
      out.push_back(f);
  return out;
}

/// vertices whose whole star lies in the region and that are not on the surface boundary
std::vector<std::uint8_t> interior_vertices(const Field_surface& surface, const std::vector<std::uint8_t>& in)
{
  std::vector<std::uint8_t> interior(surface.number_of_vertices(), 0);
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v) {
    if(!surface.is_used_vertex(v) || surface.is_boundary_vertex(v))
      continue;
    bool all = true;
    for(auto it = surface.fan_begin(v); it != surface.fan_end(v) && all; ++it)
      all = in[Field_surface::corner_face(*it)] != 0;
    interior[v] = all ? 1 : 0;
  }
  return interior;
}

} // namespace edit
} // namespace internal

Region_topology region_topology(const Field_surface& surface, const std::vector<std::uint32_t>& faces)
{
  Region_topology t;
  std::vector<std::uint32_t> list = faces;
  std::sort(list.begin(), list.end());
  list.erase(std::unique(list.begin(), list.end()), list.end());
  t.faces = list.size();
  std::unordered_map<std::uint32_t, int> edge_sides;
  std::unordered_map<std::uint32_t, std::uint32_t> vertex_id;
  for(std::uint32_t f : list) {
    for(std::uint32_t k = 0; k < 3; ++k) {
      ++edge_sides[surface.edge_of_side(3 * f + k)];
      vertex_id.emplace(surface.soup().triangles[f][k], static_cast<std::uint32_t>(vertex_id.size()));
    }
  }
  t.vertices = vertex_id.size();
  t.edges = edge_sides.size();
  t.euler_characteristic = static_cast<long>(t.vertices) - static_cast<long>(t.edges) + static_cast<long>(t.faces);
  // Components through edges: faces sharing an edge of the region.
  {
    std::unordered_map<std::uint32_t, std::uint32_t> face_id;
    for(std::uint32_t f : list)
      face_id.emplace(f, static_cast<std::uint32_t>(face_id.size()));
    internal::Union_find components(list.size());
    std::unordered_map<std::uint32_t, std::uint32_t> first_face_of_edge;
    for(std::uint32_t f : list)
      for(std::uint32_t k = 0; k < 3; ++k) {
        const std::uint32_t e = surface.edge_of_side(3 * f + k);
        const auto it = first_face_of_edge.find(e);
        if(it == first_face_of_edge.end())
          first_face_of_edge.emplace(e, f);
        else
          components.unite(face_id[it->second], face_id[f]);
      }
    std::vector<std::uint32_t> labels;
    t.components = list.empty() ? 0 : components.compact(labels);
  }
  // Boundary: edges with exactly one side in the region (an edge of the surface boundary too).
  std::unordered_map<std::uint32_t, int> boundary_degree;
  internal::Union_find loops(vertex_id.size());
  std::size_t boundary_edges = 0;
  for(const auto& [e, sides] : edge_sides)
    if(sides == 1) {
      ++boundary_edges;
      const auto& ends = surface.edge_vertices(e);
      ++boundary_degree[ends[0]];
      ++boundary_degree[ends[1]];
      loops.unite(vertex_id[ends[0]], vertex_id[ends[1]]);
    }
  for(const auto& [v, degree] : boundary_degree)
    if(degree != 2)
      t.manifold_boundary = false;
  if(boundary_edges > 0) {
    std::vector<std::uint32_t> labels;
    loops.compact(labels);
    std::vector<std::uint8_t> seen(vertex_id.size(), 0);
    for(const auto& [v, degree] : boundary_degree) {
      const std::uint32_t label = labels[vertex_id[v]];
      if(!seen[label]) {
        seen[label] = 1;
        ++t.boundary_loops;
      }
    }
  }
  return t;
}

} // namespace ReSy
