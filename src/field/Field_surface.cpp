// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/Field_surface.h>

#include "internal/Union_find.h"
#include "internal/geometry.h"

#include <CGAL/assertions.h>

#include <algorithm>
#include <cmath>

namespace ReSy {

namespace {

using internal::circle_distance;
using internal::cross;
using internal::dot;
using internal::norm;
using internal::normalize;
using internal::pi;
using internal::scale;
using internal::sub;
using internal::wrap_to_two_pi;

/// corner angles of one triangle; corners next to a zero-length edge get an equal share of what
/// the well-defined corners leave of π, so that angle sums stay meaningful on degenerate input
std::array<double, 3> triangle_angles(const Point_3d& p0, const Point_3d& p1, const Point_3d& p2)
{
  const Point_3d* p[3] = {&p0, &p1, &p2};
  std::array<double, 3> angle{};
  bool defined[3];
  double sum = 0.;
  int undefined = 0;
  for(int k = 0; k < 3; ++k) {
    const Vector_3d u = sub(*p[(k + 1) % 3], *p[k]), w = sub(*p[(k + 2) % 3], *p[k]);
    defined[k] = norm(u) > 0. && norm(w) > 0.;
    if(defined[k]) {
      angle[k] = std::atan2(norm(cross(u, w)), dot(u, w));
      sum += angle[k];
    } else
      ++undefined;
  }
  if(undefined > 0) {
    const double share = std::max(0., pi - sum) / undefined;
    for(int k = 0; k < 3; ++k)
      if(!defined[k])
        angle[k] = share;
  }
  return angle;
}

double clamped_cotangent(const Point_3d& apex, const Point_3d& a, const Point_3d& b)
{
  const Vector_3d u = sub(a, apex), w = sub(b, apex);
  const double c = dot(u, w), s = norm(cross(u, w));
  double cot;
  if(s > 0. && std::isfinite(c / s))
    cot = c / s;
  else
    cot = c > 0 ? Field_surface::max_cotangent : (c < 0 ? -Field_surface::max_cotangent : 0.);
  return std::clamp(cot, -Field_surface::max_cotangent, Field_surface::max_cotangent);
}

} // namespace

namespace internal {

/// The stages of `make_field_surface()`, each filling some arrays of the surface.
struct Field_surface_builder
{
  Field_surface& s;
  const Surface& surface;
  const Soup_connectivity& connectivity;
  const std::vector<Point_3d>& points;
  const std::vector<Triangle_indices>& triangles;
  std::vector<std::uint32_t> first_corner; // per vertex: its first corner 3f+k (smallest f)

  void build(const std::shared_ptr<const Surface>& input)
  {
    s.m_surface = input;
    face_geometry();
    fans();
    flattened_frames();
    face_angles();
    edges();
    vertex_edges();
    masses_and_components();
    boundary_loops();
    s.m_euler_characteristic = static_cast<long>(s.m_number_of_used_vertices) -
                               static_cast<long>(surface.number_of_edges()) +
                               static_cast<long>(surface.number_of_faces());
  }
  void face_geometry();
  void fans();
  void flattened_frames();
  void face_angles();
  void edges();
  void vertex_edges();
  void masses_and_components();
  void boundary_loops();
};

void Field_surface_builder::face_geometry()
{
  const std::size_t F = triangles.size();
  s.m_corner_angle.resize(3 * F);
  s.m_face_area.resize(F);
  s.m_face_frame.resize(3 * F);
  for(std::size_t f = 0; f < F; ++f) {
    const auto& t = triangles[f];
    const auto angles = triangle_angles(points[t[0]], points[t[1]], points[t[2]]);
    for(int k = 0; k < 3; ++k)
      s.m_corner_angle[3 * f + k] = angles[k];
    const Vector_3d u = sub(points[t[1]], points[t[0]]), w = sub(points[t[2]], points[t[0]]);
    Vector_3d n = cross(u, w);
    s.m_face_area[f] = surface.to_stored_length(0.5 * norm(n), 2);
    Vector_3d e1 = u;
    if(!normalize(e1)) {
      e1 = w;
      if(!normalize(e1))
        e1 = {1., 0., 0.};
    }
    if(!normalize(n)) {
      // A collinear triangle has no plane: take any normal perpendicular to e1.
      n = cross(e1, std::abs(e1[0]) < 0.9 ? Vector_3d{1., 0., 0.} : Vector_3d{0., 1., 0.});
      normalize(n);
    }
    s.m_face_frame[3 * f] = e1;
    s.m_face_frame[3 * f + 1] = cross(n, e1);
    s.m_face_frame[3 * f + 2] = n;
  }
}

void Field_surface_builder::fans()
{
  // The frame of v lives on the cover vertex at corner (f,+) of its first triangle; its fan is the
  // oriented one-ring of that lift in the double cover.
  const std::size_t V = points.size(), F = triangles.size();
  first_corner.assign(V, Field_surface::invalid);
  s.m_fan_offsets.assign(V + 1, 0);
  for(std::uint32_t f = 0; f < F; ++f)
    for(std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t v = triangles[f][k];
      ++s.m_fan_offsets[v + 1];
      if(first_corner[v] == Field_surface::invalid)
        first_corner[v] = 3 * f + k;
    }
  for(std::size_t v = 0; v < V; ++v)
    s.m_fan_offsets[v + 1] += s.m_fan_offsets[v];
  s.m_fan_corners.assign(3 * F, Field_surface::invalid);
  s.m_corner_orientation.assign(3 * F, 0);
  s.m_vertex_lift.assign(V, Field_surface::invalid);
  s.m_vertex_boundary.assign(V, 0);
  std::vector<Surface::Oriented_corner> fan;
  for(std::uint32_t v = 0; v < V; ++v) {
    if(first_corner[v] == Field_surface::invalid)
      continue;
    ++s.m_number_of_used_vertices;
    const std::uint32_t h0 = Surface::incoming_halfedge(first_corner[v], false);
    s.m_vertex_lift[v] = surface.corner_lift(first_corner[v], false);
    bool closed = false;
    surface.oriented_fan(s.m_vertex_lift[v], fan, closed, h0);
    s.m_vertex_boundary[v] = closed ? 0 : 1;
    std::uint32_t count = 0;
    for(const Surface::Oriented_corner& c : fan) {
      s.m_fan_corners[s.m_fan_offsets[v] + count++] = c.corner;
      s.m_corner_orientation[c.corner] = c.reversed ? -1 : 1;
    }
    CGAL_assertion(count == s.m_fan_offsets[v + 1] - s.m_fan_offsets[v]); // one fan per vertex (checked)
  }
}

void Field_surface_builder::flattened_frames()
{
  const std::size_t V = points.size(), F = triangles.size();
  s.m_cone_angle.assign(V, 0.);
  s.m_flattened_angle.assign(3 * F, 0.);
  s.m_fan_angle.assign(3 * F, 0.);
  for(std::uint32_t v = 0; v < V; ++v) {
    const std::uint32_t* begin = s.fan_begin(v);
    const std::uint32_t* end = s.fan_end(v);
    if(begin == end)
      continue;
    double cone = 0.;
    for(auto it = begin; it != end; ++it)
      cone += s.m_corner_angle[*it];
    s.m_cone_angle[v] = cone;
    const double target = s.m_vertex_boundary[v] ? pi : 2 * pi;
    const bool degenerate_star = !(cone > 1e-12);
    const double ratio = degenerate_star ? 0. : target / cone;
    double phi = 0.;
    for(auto it = begin; it != end; ++it) {
      s.m_fan_angle[*it] = phi;
      // A star of zero total angle has no shape: spread its fan evenly.
      const double beta = degenerate_star ? target / static_cast<double>(end - begin) : ratio * s.m_corner_angle[*it];
      s.m_flattened_angle[*it] = beta;
      phi += beta;
    }
  }
}

void Field_surface_builder::face_angles()
{
  const std::size_t F = triangles.size();
  s.m_face_curvature.resize(F);
  s.m_vertex_to_face_angle.resize(3 * F);
  for(std::uint32_t f = 0; f < F; ++f) {
    double sum = 0.;
    for(std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t c = 3 * f + k;
      sum += s.m_flattened_angle[c];
      const double theta_next =
          s.face_angle_of_direction(f, sub(points[triangles[f][(k + 1) % 3]], points[triangles[f][k]]));
      const double theta_bisector = theta_next + 0.5 * s.m_corner_angle[c];
      const double psi_bisector = s.m_fan_angle[c] + 0.5 * s.m_flattened_angle[c];
      s.m_vertex_to_face_angle[c] =
          s.m_corner_orientation[c] > 0 ? theta_bisector - psi_bisector : theta_bisector + psi_bisector;
    }
    s.m_face_curvature[f] = sum - pi;
  }
}

void Field_surface_builder::edges()
{
  const std::size_t E = connectivity.number_of_edges();
  s.m_edge_boundary.assign(E, 0);
  s.m_edge_flip.assign(E, 0);
  s.m_edge_transport.assign(E, 0.);
  s.m_edge_angle.assign(2 * E, 0.);
  s.m_edge_cotan.assign(E, 0.);
  double total_length = 0.;
  for(std::uint32_t e = 0; e < E; ++e) {
    const auto ends = connectivity.edge_vertices(e);
    const std::uint32_t i = ends.first, j = ends.second;
    s.m_edge_boundary[e] = connectivity.is_boundary_edge(e) ? 1 : 0;
    total_length += norm(sub(points[i], points[j]));
    const std::uint32_t side = connectivity.sides_begin(e)[0];
    const std::uint32_t f = side / 3, k = side % 3;
    const std::uint32_t c_tail = 3 * f + k, c_head = 3 * f + (k + 1) % 3;
    // The side runs tail -> head; phi_ij is the angle of i -> j in the frame of i.
    double phi_ij, phi_ji;
    std::uint32_t ci, cj;
    if(triangles[f][k] == i) {
      ci = c_tail;
      cj = c_head;
      phi_ij = s.edge_angle_next(ci);
      phi_ji = s.edge_angle_previous(cj);
    } else {
      cj = c_tail;
      ci = c_head;
      phi_ji = s.edge_angle_next(cj);
      phi_ij = s.edge_angle_previous(ci);
    }
    s.m_edge_angle[2 * e] = phi_ij;
    s.m_edge_angle[2 * e + 1] = phi_ji;
    const bool flip = s.m_corner_orientation[ci] != s.m_corner_orientation[cj];
    s.m_edge_flip[e] = flip ? 1 : 0;
    s.m_edge_transport[e] = flip ? pi + phi_ji + phi_ij : pi + phi_ji - phi_ij;
    double w = 0.;
    for(auto it = connectivity.sides_begin(e); it != connectivity.sides_end(e); ++it) {
      const std::uint32_t g = *it / 3, kk = *it % 3;
      const auto& t = triangles[g];
      w += 0.5 * clamped_cotangent(points[t[(kk + 2) % 3]], points[t[kk]], points[t[(kk + 1) % 3]]);
    }
    s.m_edge_cotan[e] = std::clamp(w, Field_surface::min_edge_weight, Field_surface::max_edge_weight);
  }
  s.m_mean_edge_length = E > 0 ? surface.to_stored_length(total_length / static_cast<double>(E)) : 0.;
}

void Field_surface_builder::vertex_edges()
{
  const std::size_t V = points.size(), E = connectivity.number_of_edges();
  s.m_vertex_edge_offsets.assign(V + 1, 0);
  for(std::uint32_t e = 0; e < E; ++e) {
    const auto ends = connectivity.edge_vertices(e);
    ++s.m_vertex_edge_offsets[ends.first + 1];
    ++s.m_vertex_edge_offsets[ends.second + 1];
  }
  for(std::size_t v = 0; v < V; ++v)
    s.m_vertex_edge_offsets[v + 1] += s.m_vertex_edge_offsets[v];
  s.m_vertex_edges.resize(2 * E);
  std::vector<std::uint32_t> fill(s.m_vertex_edge_offsets.begin(), s.m_vertex_edge_offsets.end() - 1);
  for(std::uint32_t e = 0; e < E; ++e) {
    const auto ends = connectivity.edge_vertices(e);
    s.m_vertex_edges[fill[ends.first]++] = e;
    s.m_vertex_edges[fill[ends.second]++] = e;
  }
}

void Field_surface_builder::masses_and_components()
{
  const std::size_t V = points.size(), F = triangles.size(), E = connectivity.number_of_edges();
  s.m_vertex_mass.assign(V, 0.);
  for(std::uint32_t f = 0; f < F; ++f)
    for(int k = 0; k < 3; ++k)
      s.m_vertex_mass[triangles[f][k]] += s.m_face_area[f] / 3.;
  double mean = 0.;
  for(std::uint32_t v = 0; v < V; ++v)
    mean += s.m_vertex_mass[v];
  mean /= static_cast<double>(std::max<std::size_t>(1, s.m_number_of_used_vertices));
  const double floor = mean > 0. ? 1e-12 * mean : 1.;
  for(std::uint32_t v = 0; v < V; ++v)
    if(s.is_used_vertex(v))
      s.m_vertex_mass[v] = std::max(s.m_vertex_mass[v], floor);
  s.m_vertex_component.assign(V, Field_surface::invalid);
  for(std::uint32_t v = 0; v < V; ++v)
    if(first_corner[v] != Field_surface::invalid)
      s.m_vertex_component[v] = connectivity.face_component(first_corner[v] / 3);
  s.m_component_has_boundary.assign(connectivity.number_of_components(), 0);
  for(std::uint32_t e = 0; e < E; ++e)
    if(s.m_edge_boundary[e])
      s.m_component_has_boundary[s.m_vertex_component[connectivity.edge_vertices(e).first]] = 1;
}

void Field_surface_builder::boundary_loops()
{
  const Cover_connectivity& cover = surface.cover_connectivity();
  const std::size_t V = points.size(), E = connectivity.number_of_edges();
  s.m_edge_loop.assign(E, Field_surface::invalid);
  s.m_boundary_tangent.assign(V, 0.);
  if(cover.number_of_boundary_loops() == 0)
    return;
  internal::Union_find loops(cover.number_of_boundary_loops());
  for(std::uint32_t e = 0; e < E; ++e)
    if(s.m_edge_boundary[e]) {
      const std::uint32_t side = connectivity.sides_begin(e)[0];
      const std::uint32_t f = side / 3, k = side % 3;
      loops.unite(cover.boundary_loop(Surface::cover_halfedge(f, false, k)),
                  cover.boundary_loop(Surface::cover_halfedge(f, true, k)));
    }
  std::vector<std::uint32_t> base_loop;
  s.m_number_of_boundary_loops = loops.compact(base_loop);
  // Each base loop is travelled as its lower-numbered cover lift runs.
  std::vector<std::uint32_t> representative(s.m_number_of_boundary_loops, Field_surface::invalid);
  for(std::uint32_t l = 0; l < cover.number_of_boundary_loops(); ++l)
    if(representative[base_loop[l]] == Field_surface::invalid)
      representative[base_loop[l]] = l;
  for(std::uint32_t e = 0; e < E; ++e) {
    if(!s.m_edge_boundary[e])
      continue;
    const std::uint32_t side = connectivity.sides_begin(e)[0];
    const std::uint32_t f = side / 3, k = side % 3;
    const std::uint32_t h = Surface::cover_halfedge(f, false, k);
    const std::uint32_t loop = base_loop[cover.boundary_loop(h)];
    s.m_edge_loop[e] = loop;
    // The lift on the representative loop runs v_k -> v_{k+1} (copy +) or v_{k+1} -> v_k (copy −).
    if(cover.boundary_loop(h) == representative[loop]) {
      const std::uint32_t c = 3 * f + k;
      s.m_boundary_tangent[triangles[f][k]] = s.edge_angle_next(c);
    } else {
      const std::uint32_t c = 3 * f + (k + 1) % 3;
      s.m_boundary_tangent[triangles[f][(k + 1) % 3]] = s.edge_angle_previous(c);
    }
  }
}

} // namespace internal

Error_code make_field_surface(const std::shared_ptr<const Surface>& input, std::shared_ptr<const Field_surface>& result,
                              Error_detail* detail)
{
  result.reset();
  if(!input)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "no surface");
  if(const Error_code code = input->check(Surface_requirements::manifold(), detail); code != Error_code::OK)
    return code;
  auto surface = std::make_shared<Field_surface>();
  // Every geometric quantity comes from the normalized points (an exact power-of-two scaling): angles,
  // frames and weights are those of the stored points, and nothing overflows at any input scale.
  internal::Field_surface_builder b{*surface,           *input, input->connectivity(), input->normalized_points(),
                                    input->triangles(), {}};
  b.build(input);
  result = std::move(surface);
  return Error_code::OK;
}

Error_code make_field_surface(const Triangle_soup& soup, std::shared_ptr<const Field_surface>& result,
                              Error_detail* detail)
{
  result.reset();
  std::shared_ptr<const Surface> surface;
  if(const Error_code code = make_surface(soup, surface, Surface_requirements::manifold(), detail);
     code != Error_code::OK)
    return code;
  return make_field_surface(surface, result, detail);
}

// ---- tangent directions ---------------------------------------------------------------------

Vector_3d Field_surface::corner_wedge_direction(std::uint32_t c, double lambda) const
{
  const std::uint32_t f = c / 3, k = c % 3;
  const auto& t = soup().triangles[f];
  const Point_3d& p = surface().normalized_points()[t[k]];
  // The fan's first edge of the corner goes to a, the second to b.
  const std::uint32_t a = m_corner_orientation[c] > 0 ? t[(k + 1) % 3] : t[(k + 2) % 3];
  const std::uint32_t b = m_corner_orientation[c] > 0 ? t[(k + 2) % 3] : t[(k + 1) % 3];
  Vector_3d ea = sub(surface().normalized_points()[a], p);
  if(!normalize(ea))
    return face_e1(f);
  const Vector_3d pb = sub(surface().normalized_points()[b], p);
  Vector_3d tb = sub(pb, scale(ea, dot(pb, ea)));
  if(!normalize(tb))
    return ea;
  return internal::add(scale(ea, std::cos(lambda)), scale(tb, std::sin(lambda)));
}

double Field_surface::corner_wedge_angle(std::uint32_t c, const Vector_3d& d, double& in_plane) const
{
  const std::uint32_t f = c / 3, k = c % 3;
  const auto& t = soup().triangles[f];
  const Point_3d& p = surface().normalized_points()[t[k]];
  const std::uint32_t a = m_corner_orientation[c] > 0 ? t[(k + 1) % 3] : t[(k + 2) % 3];
  const std::uint32_t b = m_corner_orientation[c] > 0 ? t[(k + 2) % 3] : t[(k + 1) % 3];
  const Vector_3d& n = face_normal(f);
  const Vector_3d dp = sub(d, scale(n, dot(d, n)));
  in_plane = norm(dp);
  Vector_3d ea = sub(surface().normalized_points()[a], p);
  if(!normalize(ea))
    return 0.;
  const Vector_3d pb = sub(surface().normalized_points()[b], p);
  Vector_3d tb = sub(pb, scale(ea, dot(pb, ea)));
  if(!normalize(tb))
    return std::atan2(0., dot(dp, ea));
  return std::atan2(dot(dp, tb), dot(dp, ea));
}

Vector_3d Field_surface::vertex_direction(std::uint32_t v, double psi) const
{
  const std::uint32_t* begin = fan_begin(v);
  const std::uint32_t* end = fan_end(v);
  if(begin == end)
    return {0., 0., 0.};
  psi = wrap_to_two_pi(psi);
  if(is_boundary_vertex(v)) {
    // The half-disk's ends map to the two boundary edges: snap rounding noise onto them, since
    // the extension to (π, 2π) by −direction(ψ − π) is discontinuous there.
    if(std::abs(psi - pi) < 1e-9)
      psi = pi;
    else if(2 * pi - psi < 1e-9)
      psi = 0.;
  }
  if(is_boundary_vertex(v) && psi > pi) {
    const Vector_3d d = vertex_direction(v, psi - pi);
    return scale(d, -1.);
  }
  const std::uint32_t* it = begin;
  while(it + 1 != end && psi >= m_fan_angle[*it] + m_flattened_angle[*it])
    ++it;
  const std::uint32_t c = *it;
  const double beta = m_flattened_angle[c], alpha = m_corner_angle[c];
  const double lambda = beta > 0. ? std::clamp((psi - m_fan_angle[c]) / beta, 0., 1.) * alpha : 0.;
  return corner_wedge_direction(c, lambda);
}

double Field_surface::vertex_angle_of_direction(std::uint32_t v, const Vector_3d& d) const
{
  const std::uint32_t* begin = fan_begin(v);
  const std::uint32_t* end = fan_end(v);
  if(begin == end)
    return 0.;
  struct Best
  {
    double outside = 1e300, in_plane = -1., lambda = 0.;
    std::uint32_t corner = 0;
  };
  auto search = [&](const Vector_3d& direction) {
    Best best;
    for(auto it = begin; it != end; ++it) {
      double in_plane = 0.;
      const double lambda = corner_wedge_angle(*it, direction, in_plane);
      const double alpha = m_corner_angle[*it];
      const double outside = (lambda >= 0. && lambda <= alpha)
                                 ? 0.
                                 : std::min(circle_distance(lambda, 0.), circle_distance(lambda, alpha));
      if(outside < best.outside - 1e-12 || (outside <= best.outside + 1e-12 && in_plane > best.in_plane)) {
        best.outside = outside;
        best.in_plane = in_plane;
        best.lambda = lambda;
        best.corner = *it;
      }
    }
    return best;
  };
  auto angle_of = [&](const Best& b) {
    const std::uint32_t c = b.corner;
    const double alpha = m_corner_angle[c];
    double lambda = b.lambda;
    if(!(lambda >= 0. && lambda <= alpha))
      lambda = circle_distance(lambda, 0.) <= circle_distance(lambda, alpha) ? 0. : alpha;
    return m_fan_angle[c] + (alpha > 0. ? m_flattened_angle[c] * lambda / alpha : 0.);
  };
  // d or −d: whichever lies in a wedge, and the more in-plane one if both do (at boundary and
  // saddle vertices an outward or opposite direction can project into some other wedge).
  const Best forward = search(d);
  const Best backward = search(scale(d, -1.));
  const bool use_backward =
      backward.outside < forward.outside - 1e-12 ||
      (backward.outside <= forward.outside + 1e-12 && backward.in_plane > forward.in_plane + 1e-12);
  return use_backward ? angle_of(backward) + pi : angle_of(forward);
}

Vector_3d Field_surface::face_direction(std::uint32_t f, double theta) const
{
  return internal::add(scale(face_e1(f), std::cos(theta)), scale(face_e2(f), std::sin(theta)));
}

double Field_surface::face_angle_of_direction(std::uint32_t f, const Vector_3d& d) const
{
  return std::atan2(dot(d, face_e2(f)), dot(d, face_e1(f)));
}

} // namespace ReSy
