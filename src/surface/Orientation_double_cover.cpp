// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/surface/Orientation_double_cover.h>

#include "internal/cgal_compat.h"

#include <CGAL/boost/graph/iterator.h>

namespace ReSy {

Orientation_double_cover::Orientation_double_cover(const Surface& surface)
  : m_surface(&surface)
{
  build_connectivity();
  build_property_maps();
}

void Orientation_double_cover::build_connectivity()
{
  // Built directly from the cover's index arrays (no add_face searches): the halfedge pairs, face
  // and vertex numbering are ours, so cover face 2f+s is base face f in copy s.
  const Cover_connectivity& c = m_surface->cover_connectivity();
  const Soup_connectivity& base = m_surface->connectivity();
  constexpr std::uint32_t invalid = Cover_connectivity::invalid;
  const std::size_t H = c.number_of_halfedges();
  std::size_t unglued = 0, used = 0;
  for(std::uint32_t h = 0; h < H; ++h)
    if(c.target(h) != invalid) {
      ++used;
      unglued += c.opposite(h) == invalid;
    }
  m_mesh.clear();
  m_mesh.reserve(static_cast<Mesh::size_type>(c.number_of_vertices()),
                 static_cast<Mesh::size_type>((used + unglued) / 2), static_cast<Mesh::size_type>(c.number_of_faces()));
  const auto& points = m_surface->points();
  for(std::uint32_t v = 0; v < c.number_of_vertices(); ++v) {
    const auto& p = points[c.base_vertex(v)];
    m_mesh.add_vertex(Point_3(p[0], p[1], p[2]));
  }
  for(std::uint32_t f = 0; f < c.number_of_faces(); ++f)
    m_mesh.add_face();

  m_cover_halfedge.assign(H, invalid);
  for(std::uint32_t h = 0; h < H; ++h) {
    if(m_cover_halfedge[h] != invalid || c.target(h) == invalid)
      continue;
    const halfedge_descriptor mh = m_mesh.add_edge();
    m_cover_halfedge[h] = static_cast<std::uint32_t>(mh);
    if(c.opposite(h) != invalid)
      m_cover_halfedge[c.opposite(h)] = static_cast<std::uint32_t>(m_mesh.opposite(mh));
  }
  auto mesh_halfedge = [&](std::uint32_t h) { return halfedge_descriptor(m_cover_halfedge[h]); };
  for(std::uint32_t h = 0; h < H; ++h) {
    if(c.target(h) == invalid)
      continue;
    const halfedge_descriptor mh = mesh_halfedge(h);
    m_mesh.set_target(mh, vertex_descriptor(c.target(h)));
    m_mesh.set_face(mh, face_descriptor(Cover_connectivity::face(h)));
    m_mesh.set_next(mh, mesh_halfedge(Cover_connectivity::next(h)));
    m_mesh.set_halfedge(face_descriptor(Cover_connectivity::face(h)), mh);
    m_mesh.set_halfedge(vertex_descriptor(c.target(h)), mh);
  }
  // Border halfedges run against their loop: the border of x is followed by the border of the
  // unglued halfedge that precedes x on the loop. Border halfedges become the vertices' halfedges,
  // as CGAL expects on the boundary.
  for(std::uint32_t h = 0; h < H; ++h) {
    if(c.opposite(h) != invalid || c.target(h) == invalid)
      continue;
    const halfedge_descriptor border = m_mesh.opposite(mesh_halfedge(h));
    m_mesh.set_target(border, vertex_descriptor(c.source(h)));
    m_mesh.set_face(border, Mesh::null_face());
    m_mesh.set_next(m_mesh.opposite(mesh_halfedge(c.next_on_boundary(h))), border);
    m_mesh.set_halfedge(vertex_descriptor(c.source(h)), border);
  }
  // A triangle with a repeated vertex has no copy in the cover: its faces stay removed slots, so
  // that face 2f+s keeps its number.
  for(std::uint32_t f = 0; f < base.number_of_faces(); ++f)
    if(base.is_degenerate_indexing(f)) {
      m_mesh.remove_face(lift(f, false));
      m_mesh.remove_face(lift(f, true));
    }
}

void Orientation_double_cover::build_property_maps()
{
  const Cover_connectivity& c = m_surface->cover_connectivity();
  const Soup_connectivity& base = m_surface->connectivity();
  constexpr std::uint32_t invalid = Cover_connectivity::invalid;
  const std::size_t H = c.number_of_halfedges();
  m_base_face =
      internal::access_property_map(m_mesh.add_property_map<face_descriptor, std::uint32_t>("f:resy_base_face", 0));
  m_reversed = internal::access_property_map(m_mesh.add_property_map<face_descriptor, bool>("f:resy_reversed", false));
  m_base_vertex =
      internal::access_property_map(m_mesh.add_property_map<vertex_descriptor, std::uint32_t>("v:resy_base_vertex", 0));
  m_partner = internal::access_property_map(
      m_mesh.add_property_map<halfedge_descriptor, halfedge_descriptor>("h:resy_partner", Mesh::null_halfedge()));
  m_base_side = internal::access_property_map(
      m_mesh.add_property_map<halfedge_descriptor, std::uint32_t>("h:resy_base_side", invalid));
  m_seam =
      internal::access_property_map(m_mesh.add_property_map<edge_descriptor, bool>("e:resy_seam_as_stored", false));
  for(std::uint32_t f = 0; f < c.number_of_faces(); ++f) {
    m_base_face[face_descriptor(f)] = f / 2;
    m_reversed[face_descriptor(f)] = (f % 2) == 1;
  }
  for(std::uint32_t v = 0; v < c.number_of_vertices(); ++v)
    m_base_vertex[vertex_descriptor(v)] = c.base_vertex(v);
  for(std::uint32_t h = 0; h < H; ++h) {
    if(c.target(h) == invalid)
      continue;
    const halfedge_descriptor mh = halfedge_descriptor(m_cover_halfedge[h]);
    const halfedge_descriptor mp = halfedge_descriptor(m_cover_halfedge[Cover_connectivity::partner(h)]);
    const std::uint32_t side = Cover_connectivity::base_side(h);
    m_partner[mh] = mp;
    m_base_side[mh] = side;
    m_seam[m_mesh.edge(mh)] = base.is_seam_as_stored(base.edge_of_side(side));
    if(c.opposite(h) == invalid) { // boundary: the borders over the same base edge are partners too
      m_partner[m_mesh.opposite(mh)] = m_mesh.opposite(mp);
      m_base_side[m_mesh.opposite(mh)] = side;
    }
  }
}

Orientation_double_cover::vertex_descriptor Orientation_double_cover::lift(std::uint32_t v, std::uint32_t f,
                                                                           bool reversed) const
{
  const auto& t = m_surface->triangles()[f];
  const std::uint32_t k = t[0] == v ? 0 : t[1] == v ? 1 : 2;
  CGAL_precondition(t[k] == v);
  return vertex_descriptor(m_surface->corner_lift(3 * f + k, reversed));
}

std::vector<Orientation_double_cover::vertex_descriptor> Orientation_double_cover::lifts(std::uint32_t v) const
{
  std::vector<vertex_descriptor> result;
  for(auto it = m_surface->lifts_begin(v); it != m_surface->lifts_end(v); ++it)
    result.push_back(vertex_descriptor(*it));
  return result;
}

Orientation_double_cover::vertex_descriptor Orientation_double_cover::deck(vertex_descriptor v) const
{
  return vertex_descriptor(m_surface->deck_vertex(static_cast<std::uint32_t>(v)));
}

Orientation_double_cover::halfedge_descriptor Orientation_double_cover::deck(halfedge_descriptor h) const
{
  return m_mesh.opposite(m_partner[h]);
}

std::vector<Orientation_double_cover::Oriented_face> Orientation_double_cover::oriented_one_ring(
    vertex_descriptor lift) const
{
  std::vector<Oriented_face> ring;
  for(halfedge_descriptor h : CGAL::halfedges_around_target(m_mesh.halfedge(lift), m_mesh)) {
    const face_descriptor f = m_mesh.face(h);
    if(f != Mesh::null_face())
      ring.push_back({m_base_face[f], m_reversed[f]});
  }
  return ring;
}

std::vector<Orientation_double_cover::Oriented_face> Orientation_double_cover::oriented_one_ring(std::uint32_t v) const
{
  const auto& triangles = m_surface->triangles();
  for(std::uint32_t f = 0; f < triangles.size(); ++f)
    for(std::uint32_t w : triangles[f])
      if(w == v)
        return oriented_one_ring(lift(v, f, false));
  return {};
}

} // namespace ReSy
