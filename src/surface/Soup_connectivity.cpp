// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/surface/Soup_connectivity.h>

#include "internal/Union_find.h"

#include <algorithm>

namespace ReSy {

namespace {

bool has_repeated_vertex(const Triangle_indices& t) { return t[0] == t[1] || t[1] == t[2] || t[2] == t[0]; }

} // namespace

Soup_connectivity::Soup_connectivity(const Triangle_soup& soup)
  : m_soup(&soup)
  , m_triangles(&soup.triangles)
{
  const auto& triangles = soup.triangles;
  const std::size_t F = triangles.size();
  const std::size_t V = soup.points.size();
  m_side_edge.assign(3 * F, invalid);

  // Bucket the sides by their smaller vertex (counting sort), then sort each small bucket by the
  // larger one: linear time in practice, and no 64-bit keys for millions of sides.
  std::vector<std::uint32_t> bucket_offsets(V + 1, 0);
  for(std::size_t f = 0; f < F; ++f) {
    if(has_repeated_vertex(triangles[f]))
      continue;
    for(int k = 0; k < 3; ++k)
      ++bucket_offsets[std::min(triangles[f][k], triangles[f][(k + 1) % 3]) + 1];
  }
  for(std::size_t v = 0; v < V; ++v)
    bucket_offsets[v + 1] += bucket_offsets[v];
  // Each entry is the key (larger vertex << 32 | side): sorting the keys of a bucket orders its
  // sides by edge, then by side index, with no indirection in the comparisons.
  std::vector<std::uint64_t> bucket(bucket_offsets[V]);
  {
    std::vector<std::uint32_t> fill(bucket_offsets.begin(), bucket_offsets.end() - 1);
    for(std::size_t f = 0; f < F; ++f) {
      if(has_repeated_vertex(triangles[f]))
        continue;
      for(std::uint32_t k = 0; k < 3; ++k) {
        const std::uint32_t a = triangles[f][k], b = triangles[f][(k + 1) % 3];
        bucket[fill[std::min(a, b)]++] = (std::uint64_t(std::max(a, b)) << 32) | static_cast<std::uint32_t>(3 * f + k);
      }
    }
  }

  m_edge_offsets.reserve(bucket.size() / 2 + 2);
  m_edge_sides.reserve(bucket.size());
  m_edge_offsets.push_back(0);
  for(std::size_t v = 0; v < V; ++v) {
    auto b = bucket.begin() + bucket_offsets[v], e = bucket.begin() + bucket_offsets[v + 1];
    std::sort(b, e);
    for(auto it = b; it != e;) {
      auto run = it;
      const std::uint32_t w = static_cast<std::uint32_t>(*it >> 32);
      while(run != e && static_cast<std::uint32_t>(*run >> 32) == w)
        ++run;
      const auto edge = static_cast<std::uint32_t>(m_edge_vertices.size());
      m_edge_vertices.emplace_back(static_cast<std::uint32_t>(v), w);
      for(auto x = it; x != run; ++x) {
        const auto side = static_cast<std::uint32_t>(*x & 0xffffffffu);
        m_side_edge[side] = edge;
        m_edge_sides.push_back(side);
      }
      m_edge_offsets.push_back(static_cast<std::uint32_t>(m_edge_sides.size()));
      it = run;
    }
  }

  const std::size_t E = m_edge_vertices.size();
  m_seam_as_stored.assign(E, 0);
  for(std::size_t e = 0; e < E; ++e)
    if(edge_degree(static_cast<std::uint32_t>(e)) == 2) {
      const std::uint32_t a = m_edge_sides[m_edge_offsets[e]], b = m_edge_sides[m_edge_offsets[e] + 1];
      m_seam_as_stored[e] = side_tail(a) == side_tail(b);
    }

  // Components through any shared edge, manifold or not: a non-manifold edge still connects.
  internal::Union_find components(F);
  for(std::size_t e = 0; e < E; ++e)
    for(std::uint32_t i = m_edge_offsets[e] + 1; i < m_edge_offsets[e + 1]; ++i)
      components.unite(m_edge_sides[m_edge_offsets[e]] / 3, m_edge_sides[i] / 3);
  std::vector<std::uint32_t> root_id(F, invalid);
  m_face_component.assign(F, invalid);
  std::uint32_t count = 0;
  for(std::size_t f = 0; f < F; ++f) {
    if(has_repeated_vertex(triangles[f]))
      continue;
    const std::uint32_t r = components.find(static_cast<std::uint32_t>(f));
    if(root_id[r] == invalid)
      root_id[r] = count++;
    m_face_component[f] = root_id[r];
  }
  m_number_of_components = count;
}

std::uint32_t Soup_connectivity::opposite_side(std::uint32_t side) const
{
  const std::uint32_t e = m_side_edge[side];
  if(e == invalid || edge_degree(e) != 2)
    return invalid;
  const std::uint32_t a = m_edge_sides[m_edge_offsets[e]];
  return a == side ? m_edge_sides[m_edge_offsets[e] + 1] : a;
}

} // namespace ReSy
