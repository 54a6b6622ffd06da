// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/surface/Cover_connectivity.h>

#include "internal/Union_find.h"

namespace ReSy {

Cover_connectivity::Cover_connectivity(const Soup_connectivity& connectivity)
  : m_base(&connectivity)
{
  const std::size_t F = connectivity.number_of_faces();
  const std::size_t H = 6 * F;
  m_opposite.assign(H, invalid);

  // Glue copies across every manifold interior edge. The copy traversing a->b meets the
  // neighbour's copy traversing b->a: same copies if the stored orders disagree on the edge
  // (consistent), opposite copies if they agree (a seam as stored).
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
    if(connectivity.edge_degree(e) != 2)
      continue;
    const std::uint32_t a = connectivity.sides_begin(e)[0], b = connectivity.sides_begin(e)[1];
    const std::uint32_t ha = 6 * (a / 3) + a % 3, hb = 6 * (b / 3) + b % 3;
    const std::uint32_t swap = connectivity.is_seam_as_stored(e) ? 3 : 0;
    m_opposite[ha] = hb + swap;
    m_opposite[hb + swap] = ha;
    m_opposite[ha + 3] = hb + 3 - swap;
    m_opposite[hb + 3 - swap] = ha + 3;
  }

  // Cover vertices: the head corner of h is the tail corner of its glued halfedge o, i.e. the
  // head corner of prev(o). Faces with a repeated vertex take no part (they have no edges).
  internal::Union_find corners(H);
  for(std::uint32_t h = 0; h < H; ++h)
    if(m_opposite[h] != invalid)
      corners.unite(h, prev(m_opposite[h]));
  std::vector<std::uint32_t> corner_class;
  corners.compact(corner_class);
  // Renumber so that only corners of non-degenerate faces make vertices.
  std::vector<std::uint32_t> renumber(H, invalid);
  m_head_vertex.assign(H, invalid);
  const auto& triangles = connectivity.soup().triangles;
  for(std::uint32_t h = 0; h < H; ++h) {
    if(connectivity.is_degenerate_indexing(base_face(h)))
      continue;
    std::uint32_t& id = renumber[corner_class[h]];
    if(id == invalid) {
      id = static_cast<std::uint32_t>(m_vertex_base.size());
      m_vertex_halfedge.push_back(h);
      const std::uint32_t f = base_face(h), k = h % 3;
      m_vertex_base.push_back(is_reversed(h) ? triangles[f][k] : triangles[f][(k + 1) % 3]);
    }
    m_head_vertex[h] = id;
  }
  m_vertex_deck.assign(m_vertex_base.size(), invalid);
  for(std::uint32_t h = 0; h < H; h += 6)
    for(std::uint32_t k = 0; k < 3; ++k) {
      if(m_head_vertex[h + k] == invalid)
        continue;
      // head of (f,+,k) is v_{k+1}; in the reversed copy v_{k+1} is the head of side (k+1).
      const std::uint32_t v = m_head_vertex[h + k], w = m_head_vertex[h + 3 + (k + 1) % 3];
      m_vertex_deck[v] = w;
      m_vertex_deck[w] = v;
    }

  internal::Union_find faces(2 * F);
  for(std::uint32_t h = 0; h < H; ++h)
    if(m_opposite[h] != invalid)
      faces.unite(face(h), face(m_opposite[h]));
  m_number_of_components = faces.compact(m_face_component);
  // Degenerate faces each made two singleton classes above; do not count them as components.
  std::size_t degenerate = 0;
  for(std::uint32_t f = 0; f < F; ++f)
    degenerate += connectivity.is_degenerate_indexing(f) ? 2 : 0;
  m_number_of_components -= degenerate;
  if(degenerate) {
    // Keep component ids dense over the non-degenerate faces.
    std::vector<std::uint32_t> dense(2 * F, invalid);
    std::uint32_t next_id = 0;
    for(std::uint32_t cf = 0; cf < 2 * F; ++cf) {
      if(connectivity.is_degenerate_indexing(cf / 2)) {
        m_face_component[cf] = invalid;
        continue;
      }
      std::uint32_t& d = dense[m_face_component[cf]];
      if(d == invalid)
        d = next_id++;
      m_face_component[cf] = d;
    }
  }

  m_boundary_loop.assign(H, invalid);
  for(std::uint32_t h = 0; h < H; ++h) {
    if(m_opposite[h] != invalid || m_boundary_loop[h] != invalid || m_head_vertex[h] == invalid)
      continue;
    const auto loop = static_cast<std::uint32_t>(m_number_of_boundary_loops++);
    for(std::uint32_t x = h; m_boundary_loop[x] == invalid; x = next_on_boundary(x))
      m_boundary_loop[x] = loop;
  }
}

std::uint32_t Cover_connectivity::next_on_boundary(std::uint32_t h) const
{
  // Turn around the head vertex through glued edges until the next unglued halfedge; the cover
  // vertex has a single fan, so this ends.
  std::uint32_t x = next(h);
  while(m_opposite[x] != invalid)
    x = next(m_opposite[x]);
  return x;
}

} // namespace ReSy
