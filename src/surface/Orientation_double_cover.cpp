// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/surface/Orientation_double_cover.h>

#include <ReSy/internal/cgal_compat.h>

#include <CGAL/boost/graph/iterator.h>

namespace ReSy {

Error_code Orientation_double_cover::create(const Triangle_soup& soup, std::unique_ptr<Orientation_double_cover>& result)
{
  result.reset();
  if(soup.triangles.empty())
    return Error_code::ERROR_EMPTY_MESH;
  for(const auto& t : soup.triangles) {
    if(t[0] >= soup.points.size() || t[1] >= soup.points.size() || t[2] >= soup.points.size())
      return Error_code::ERROR_INDEX_OUT_OF_RANGE;
    if(t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
      return Error_code::ERROR_DEGENERATE_POLYGON;
  }
  std::unique_ptr<Orientation_double_cover> surface(new Orientation_double_cover());
  surface->m_soup = soup;
  surface->m_connectivity = std::make_unique<Soup_connectivity>(surface->m_soup);
  for(std::uint32_t e = 0; e < surface->m_connectivity->number_of_edges(); ++e)
    if(!surface->m_connectivity->is_manifold_edge(e))
      return Error_code::ERROR_NON_MANIFOLD_EDGE;
  surface->m_cover_connectivity = std::make_unique<Cover_connectivity>(*surface->m_connectivity);
  surface->m_section = Section(soup.triangles.size());
  surface->build_mesh();
  result = std::move(surface);
  return Error_code::OK;
}

void Orientation_double_cover::build_mesh()
{
  // Built directly from the cover's index arrays (no add_face searches): the halfedge pairs, face
  // and vertex numbering are ours, so cover face 2f+s is base face f in copy s.
  const Cover_connectivity& c = *m_cover_connectivity;
  constexpr std::uint32_t invalid = Cover_connectivity::invalid;
  const std::size_t H = c.number_of_halfedges();
  std::size_t unglued = 0;
  for(std::uint32_t h = 0; h < H; ++h)
    unglued += c.opposite(h) == invalid;
  m_mesh.clear();
  m_mesh.reserve(static_cast<Mesh::size_type>(c.number_of_vertices()), static_cast<Mesh::size_type>((H + unglued) / 2),
                 static_cast<Mesh::size_type>(c.number_of_faces()));
  for(std::uint32_t v = 0; v < c.number_of_vertices(); ++v) {
    const auto& p = m_soup.points[c.base_vertex(v)];
    m_mesh.add_vertex(Point_3(p[0], p[1], p[2]));
  }
  for(std::uint32_t f = 0; f < c.number_of_faces(); ++f)
    m_mesh.add_face();

  m_cover_halfedge.assign(H, invalid);
  for(std::uint32_t h = 0; h < H; ++h) {
    if(m_cover_halfedge[h] != invalid)
      continue;
    const halfedge_descriptor mh = m_mesh.add_edge();
    m_cover_halfedge[h] = static_cast<std::uint32_t>(mh);
    if(c.opposite(h) != invalid)
      m_cover_halfedge[c.opposite(h)] = static_cast<std::uint32_t>(m_mesh.opposite(mh));
  }
  auto mesh_halfedge = [&](std::uint32_t h) { return halfedge_descriptor(m_cover_halfedge[h]); };
  for(std::uint32_t h = 0; h < H; ++h) {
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
    if(c.opposite(h) != invalid)
      continue;
    const halfedge_descriptor border = m_mesh.opposite(mesh_halfedge(h));
    m_mesh.set_target(border, vertex_descriptor(c.source(h)));
    m_mesh.set_face(border, Mesh::null_face());
    m_mesh.set_next(m_mesh.opposite(mesh_halfedge(c.next_on_boundary(h))), border);
    m_mesh.set_halfedge(vertex_descriptor(c.source(h)), border);
  }

  m_base_face = internal::access_property_map(m_mesh.add_property_map<face_descriptor, std::uint32_t>("f:resy_base_face", 0));
  m_reversed = internal::access_property_map(m_mesh.add_property_map<face_descriptor, bool>("f:resy_reversed", false));
  m_base_vertex = internal::access_property_map(m_mesh.add_property_map<vertex_descriptor, std::uint32_t>("v:resy_base_vertex", 0));
  m_partner = internal::access_property_map(
    m_mesh.add_property_map<halfedge_descriptor, halfedge_descriptor>("h:resy_partner", Mesh::null_halfedge()));
  for(std::uint32_t f = 0; f < c.number_of_faces(); ++f) {
    m_base_face[face_descriptor(f)] = f / 2;
    m_reversed[face_descriptor(f)] = (f % 2) == 1;
  }
  for(std::uint32_t v = 0; v < c.number_of_vertices(); ++v)
    m_base_vertex[vertex_descriptor(v)] = c.base_vertex(v);
  for(std::uint32_t h = 0; h < H; ++h) {
    const halfedge_descriptor mh = mesh_halfedge(h), mp = mesh_halfedge(Cover_connectivity::partner(h));
    m_partner[mh] = mp;
    if(c.opposite(h) == invalid) // boundary: the borders over the same base edge are partners too
      m_partner[m_mesh.opposite(mh)] = m_mesh.opposite(mp);
  }
}

Orientation_double_cover::vertex_descriptor Orientation_double_cover::lift(std::uint32_t v, std::uint32_t f, bool reversed) const
{
  const auto& t = m_soup.triangles[f];
  const std::uint32_t k = t[0] == v ? 0 : t[1] == v ? 1 : 2;
  CGAL_precondition(t[k] == v);
  // In copy (f,+) side k-1 ends at v_k; in copy (f,-) side k does.
  const std::uint32_t h = reversed ? 6 * f + 3 + k : 6 * f + (k + 2) % 3;
  return vertex_descriptor(m_cover_connectivity->target(h));
}

std::vector<Orientation_double_cover::vertex_descriptor> Orientation_double_cover::lifts(std::uint32_t v) const
{
  std::vector<vertex_descriptor> result;
  for(vertex_descriptor w : m_mesh.vertices())
    if(m_base_vertex[w] == v)
      result.push_back(w);
  return result;
}

Orientation_double_cover::vertex_descriptor Orientation_double_cover::deck(vertex_descriptor v) const
{
  return vertex_descriptor(m_cover_connectivity->deck_vertex(static_cast<std::uint32_t>(v)));
}

Orientation_double_cover::halfedge_descriptor Orientation_double_cover::deck(halfedge_descriptor h) const
{
  return m_mesh.opposite(m_partner[h]);
}

std::vector<Orientation_double_cover::Oriented_face> Orientation_double_cover::oriented_one_ring(vertex_descriptor lift) const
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
  for(std::uint32_t f = 0; f < m_soup.triangles.size(); ++f)
    for(std::uint32_t w : m_soup.triangles[f])
      if(w == v)
        return oriented_one_ring(lift(v, f, false));
  return {};
}

void Orientation_double_cover::set_section(const Section& section)
{
  CGAL_precondition(section.size() == m_soup.triangles.size());
  m_section = section;
}

void Orientation_double_cover::flip_section(const std::vector<std::uint32_t>& faces) { m_section.flip(faces); }

} // namespace ReSy
