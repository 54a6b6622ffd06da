// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/surface/Surface.h>

#include <ReSy/surface/Orientation_double_cover.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace ReSy {

Surface::~Surface() = default;

const Orientation_double_cover& Surface::double_cover() const
{
  std::call_once(m_double_cover_once, [this] { m_double_cover.reset(new Orientation_double_cover(*this)); });
  return *m_double_cover;
}

void Surface::normalize_geometry()
{
  const auto& b = m_bounding_box;
  // The largest extent (no squares: they could overflow), or the largest coordinate for a point.
  double extent = std::max({b[3] - b[0], b[4] - b[1], b[5] - b[2]});
  if(!(extent > 0.) || !std::isfinite(extent))
    extent = std::max({std::abs(b[0]), std::abs(b[1]), std::abs(b[2]), std::abs(b[3]), std::abs(b[4]), std::abs(b[5])});
  m_scale_exponent = extent > 0. && std::isfinite(extent) ? std::ilogb(extent) : 0;
}

const std::vector<Point_3d>& Surface::normalized_points() const
{
  std::call_once(m_normalized_once, [this] {
    const double factor = std::ldexp(1., -m_scale_exponent); // a power of two: the products are exact
    m_normalized_points.resize(m_soup.points.size());
    for(std::size_t v = 0; v < m_soup.points.size(); ++v)
      for(int i = 0; i < 3; ++i)
        m_normalized_points[v][i] = m_soup.points[v][i] * factor;
  });
  return m_normalized_points;
}

void Surface::build_lifts()
{
  const Cover_connectivity& c = *m_cover;
  const std::size_t V = m_soup.points.size(), CV = c.number_of_vertices();
  m_lift_offsets.assign(V + 1, 0);
  for(std::uint32_t w = 0; w < CV; ++w)
    ++m_lift_offsets[c.base_vertex(w) + 1];
  for(std::size_t v = 0; v < V; ++v)
    m_lift_offsets[v + 1] += m_lift_offsets[v];
  m_lifts.resize(CV);
  std::vector<std::uint32_t> fill(m_lift_offsets.begin(), m_lift_offsets.end() - 1);
  for(std::uint32_t w = 0; w < CV; ++w)
    m_lifts[fill[c.base_vertex(w)]++] = w;
  m_used_vertices = 0;
  for(std::size_t v = 0; v < V; ++v) {
    const std::uint32_t lifts = m_lift_offsets[v + 1] - m_lift_offsets[v];
    m_used_vertices += lifts > 0;
    if(lifts > 2 && m_nonmanifold_vertices++ == 0)
      m_first_nonmanifold_vertex = static_cast<std::uint32_t>(v);
  }
}

void Surface::oriented_fan(std::uint32_t lift, std::vector<Oriented_corner>& fan, bool& closed,
                           std::uint32_t start) const
{
  // The one-ring of a lift is a one-ring of the cover mesh: walked there with CGAL's halfedge
  // operations (the mesh mirrors the index arrays, so the order is the arrays' order too).
  using halfedge_descriptor = Orientation_double_cover::halfedge_descriptor;
  const Orientation_double_cover& cover = double_cover();
  const Orientation_double_cover::Mesh& mesh = cover.cover();
  const auto base_side = cover.base_side_map();
  fan.clear();
  closed = false;
  const std::uint32_t h0 = start == invalid ? m_cover->incoming_halfedge(lift) : start;
  if(h0 == invalid)
    return;
  const halfedge_descriptor first_try = cover.halfedge(h0 / 6, Cover_connectivity::is_reversed(h0), h0 % 3);
  // Turn clockwise (h -> opposite(next(h))) to the boundary, or all the way round.
  halfedge_descriptor first = first_try;
  bool boundary = false;
  for(halfedge_descriptor h = first_try;;) {
    const halfedge_descriptor o = mesh.opposite(mesh.next(h));
    if(mesh.is_border(o)) {
      first = h;
      boundary = true;
      break;
    }
    h = o;
    if(h == first_try)
      break;
  }
  // Counter-clockwise: h_{i+1} = prev(opposite(h_i)).
  for(halfedge_descriptor h = first;;) {
    const std::uint32_t side = base_side[h];
    const bool reversed = static_cast<std::uint32_t>(mesh.face(h)) % 2 == 1;
    fan.push_back({head_corner(cover_halfedge(side / 3, reversed, side % 3)), reversed});
    const halfedge_descriptor o = mesh.opposite(h);
    if(mesh.is_border(o))
      break;
    h = mesh.prev(o);
    if(h == first) {
      closed = !boundary;
      break;
    }
  }
}

Error_code Surface::check(const Surface_requirements& requirements, Error_detail* detail) const
{
  using internal::fail;
  if(!requirements.allow_empty && m_soup.triangles.empty())
    return fail(Error_code::ERROR_EMPTY_MESH, detail, "the mesh has no triangles");
  if(!requirements.allow_repeated_vertices && m_repeated_vertex_faces > 0)
    return fail(Error_code::ERROR_DEGENERATE_POLYGON, detail,
                "triangle " + std::to_string(m_first_repeated_vertex_face) + " has a repeated vertex");
  if(!requirements.allow_nonmanifold_edges && m_nonmanifold_edges > 0) {
    const auto ends = m_connectivity->edge_vertices(m_first_nonmanifold_edge);
    return fail(Error_code::ERROR_NON_MANIFOLD_EDGE, detail,
                "edge (" + std::to_string(ends.first) + ", " + std::to_string(ends.second) + ") has " +
                    std::to_string(m_connectivity->edge_degree(m_first_nonmanifold_edge)) +
                    " triangles; run 'resy repair' to split it");
  }
  if(!requirements.allow_nonmanifold_vertices && m_nonmanifold_vertices > 0)
    return fail(Error_code::ERROR_NON_MANIFOLD_VERTEX, detail,
                "vertex " + std::to_string(m_first_nonmanifold_vertex) + " has " +
                    std::to_string(number_of_fans(m_first_nonmanifold_vertex)) +
                    " separate fans of triangles; run 'resy repair' to split it");
  return Error_code::OK;
}

Error_code make_surface(Triangle_soup soup, std::shared_ptr<const Surface>& result,
                        const Surface_requirements& requirements, Error_detail* detail)
{
  using internal::fail;
  result.reset();
  const std::size_t V = soup.points.size(), F = soup.triangles.size();
  if(V >= Surface::invalid || F >= Surface::invalid / 6)
    return fail(Error_code::ERROR_SIZE_LIMIT, detail, "the mesh is too large for 32-bit indices");
  std::shared_ptr<Surface> surface(new Surface());
  Surface& s = *surface;
  std::vector<std::uint8_t> used(V, 0);
  for(std::uint32_t f = 0; f < F; ++f) {
    const auto& t = soup.triangles[f];
    for(int k = 0; k < 3; ++k) {
      if(t[k] >= V)
        return fail(Error_code::ERROR_INDEX_OUT_OF_RANGE, detail,
                    "triangle " + std::to_string(f) + " refers to vertex " + std::to_string(t[k]) + " but there are " +
                        std::to_string(V) + " points");
      used[t[k]] = 1;
    }
    if((t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) && s.m_repeated_vertex_faces++ == 0)
      s.m_first_repeated_vertex_face = f;
  }
  std::array<double, 6> box{{HUGE_VAL, HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
  for(std::size_t v = 0; v < V; ++v) {
    if(!used[v])
      continue;
    for(int i = 0; i < 3; ++i) {
      const double x = soup.points[v][i];
      if(!std::isfinite(x))
        return fail(Error_code::ERROR_NON_FINITE_COORDINATE, detail,
                    "vertex " + std::to_string(v) + " has a non-finite coordinate");
      box[i] = std::min(box[i], x);
      box[3 + i] = std::max(box[3 + i], x);
    }
  }
  s.m_bounding_box = box[0] <= box[3] ? box : std::array<double, 6>{{0., 0., 0., 0., 0., 0.}};
  s.m_soup = std::move(soup);
  s.normalize_geometry();
  s.m_connectivity = std::make_unique<Soup_connectivity>(s.m_soup);
  for(std::uint32_t e = 0; e < s.m_connectivity->number_of_edges(); ++e)
    if(!s.m_connectivity->is_manifold_edge(e) && s.m_nonmanifold_edges++ == 0)
      s.m_first_nonmanifold_edge = e;
  s.m_cover = std::make_unique<Cover_connectivity>(*s.m_connectivity);
  s.build_lifts();
  if(const Error_code code = s.check(requirements, detail); code != Error_code::OK)
    return code;
  result = std::move(surface);
  return Error_code::OK;
}

} // namespace ReSy
