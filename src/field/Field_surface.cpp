// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/Field_surface.h>

#include <ReSy/field/internal/vector_3d.h>
#include <ReSy/internal/Union_find.h>
#include <ReSy/surface/Cover_connectivity.h>
#include <ReSy/surface/Soup_connectivity.h>

#include <algorithm>
#include <cmath>

namespace ReSy {

namespace {

constexpr double pi = 3.14159265358979323846;

using internal::cross;
using internal::dot;
using internal::norm;
using internal::normalize;
using internal::scale;
using internal::sub;

Error_code fail(Error_code code, const std::string& what, std::string* message)
{
  if(message)
    *message = what;
  return code;
}

double wrap_to_two_pi(double a)
{
  a = std::fmod(a, 2 * pi);
  return a < 0 ? a + 2 * pi : a;
}

/// angular distance between two angles on the circle
double circle_distance(double a, double b)
{
  const double d = wrap_to_two_pi(a - b);
  return std::min(d, 2 * pi - d);
}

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

Error_code make_field_surface(const Triangle_soup& input, std::shared_ptr<const Field_surface>& result, std::string* message)
{
  result.reset();
  if(input.triangles.empty())
    return fail(Error_code::ERROR_EMPTY_MESH, "the mesh has no triangles", message);
  const std::size_t V = input.points.size(), F = input.triangles.size();
  if(V >= Field_surface::invalid || 6 * F >= Field_surface::invalid)
    return fail(Error_code::ERROR_SIZE_LIMIT, "the mesh is too large for 32-bit indices", message);
  for(std::size_t f = 0; f < F; ++f) {
    const auto& t = input.triangles[f];
    for(int k = 0; k < 3; ++k)
      if(t[k] >= V)
        return fail(Error_code::ERROR_INDEX_OUT_OF_RANGE,
                    "triangle " + std::to_string(f) + " refers to vertex " + std::to_string(t[k]) + " but there are " +
                      std::to_string(V) + " points",
                    message);
    if(t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
      return fail(Error_code::ERROR_DEGENERATE_POLYGON, "triangle " + std::to_string(f) + " has a repeated vertex", message);
    for(int k = 0; k < 3; ++k)
      for(double x : input.points[t[k]])
        if(!std::isfinite(x))
          return fail(Error_code::ERROR_NON_FINITE_COORDINATE,
                      "vertex " + std::to_string(t[k]) + " has a non-finite coordinate", message);
  }

  auto surface = std::make_shared<Field_surface>();
  Field_surface& s = *surface;
  s.m_soup = input;
  const auto& points = s.m_soup.points;
  const auto& triangles = s.m_soup.triangles;

  const Soup_connectivity connectivity(s.m_soup);
  const std::size_t E = connectivity.number_of_edges();
  for(std::uint32_t e = 0; e < E; ++e)
    if(!connectivity.is_manifold_edge(e)) {
      const auto ends = connectivity.edge_vertices(e);
      return fail(Error_code::ERROR_NON_MANIFOLD_EDGE,
                  "edge (" + std::to_string(ends.first) + ", " + std::to_string(ends.second) + ") has " +
                    std::to_string(connectivity.edge_degree(e)) + " triangles; run 'resy repair' to split it",
                  message);
    }
  const Cover_connectivity cover(connectivity);

  // A manifold vertex has exactly two lifts (one per local orientation); more means several fans.
  {
    std::vector<std::uint32_t> lifts(V, 0);
    for(std::uint32_t c = 0; c < cover.number_of_vertices(); ++c)
      ++lifts[cover.base_vertex(c)];
    for(std::uint32_t v = 0; v < V; ++v)
      if(lifts[v] > 2)
        return fail(Error_code::ERROR_NON_MANIFOLD_VERTEX,
                    "vertex " + std::to_string(v) + " has " + std::to_string(lifts[v] / 2) +
                      " separate fans of triangles; run 'resy repair' to split it",
                    message);
  }

  // ---- per-face geometry ----------------------------------------------------------------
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
    s.m_face_area[f] = 0.5 * norm(n);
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

  // ---- fans -------------------------------------------------------------------------------
  std::vector<std::uint32_t> first_corner(V, Field_surface::invalid);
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

  auto corner_of_incoming = [](std::uint32_t h) {
    // the head of (f, s, kk) is v_{kk+1} for s = 0 and v_kk for s = 1
    const std::uint32_t f = h / 6, kk = h % 3;
    return 3 * f + (Cover_connectivity::is_reversed(h) ? kk : (kk + 1) % 3);
  };
  for(std::uint32_t v = 0; v < V; ++v) {
    if(first_corner[v] == Field_surface::invalid)
      continue;
    ++s.m_number_of_used_vertices;
    const std::uint32_t degree = s.m_fan_offsets[v + 1] - s.m_fan_offsets[v];
    const std::uint32_t f0 = first_corner[v] / 3, k0 = first_corner[v] % 3;
    const std::uint32_t h0 = 6 * f0 + (k0 + 2) % 3; // (f0, +) side v_{k-1} -> v_k: incoming
    s.m_vertex_lift[v] = cover.target(h0);
    // Turn clockwise (h -> opposite(next(h))) to the boundary, or all the way round.
    std::uint32_t start = h0;
    bool boundary = false;
    for(std::uint32_t h = h0, steps = 0;; ++steps) {
      const std::uint32_t o = cover.opposite(Cover_connectivity::next(h));
      if(o == Cover_connectivity::invalid) {
        start = h;
        boundary = true;
        break;
      }
      h = o;
      if(h == h0 || steps > degree)
        break;
    }
    s.m_vertex_boundary[v] = boundary ? 1 : 0;
    // Counter-clockwise: h_{i+1} = prev(opposite(h_i)).
    std::uint32_t count = 0, h = start;
    bool closed = false;
    while(count < degree) {
      const std::uint32_t c = corner_of_incoming(h);
      s.m_fan_corners[s.m_fan_offsets[v] + count++] = c;
      s.m_corner_orientation[c] = Cover_connectivity::is_reversed(h) ? -1 : 1;
      const std::uint32_t o = cover.opposite(h);
      if(o == Cover_connectivity::invalid)
        break;
      h = Cover_connectivity::prev(o);
      if(h == start) {
        closed = true;
        break;
      }
    }
    if(count != degree || boundary == closed)
      return fail(Error_code::ERROR_NON_MANIFOLD_VERTEX,
                  "the triangles at vertex " + std::to_string(v) + " do not form one fan; run 'resy repair'", message);
  }

  // ---- flattened frames ---------------------------------------------------------------------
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
  s.m_face_curvature.resize(F);
  s.m_vertex_to_face_angle.resize(3 * F);
  for(std::uint32_t f = 0; f < F; ++f) {
    double sum = 0.;
    for(std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t c = 3 * f + k;
      sum += s.m_flattened_angle[c];
      const double theta_next = s.face_angle_of_direction(f, sub(points[triangles[f][(k + 1) % 3]], points[triangles[f][k]]));
      const double theta_bisector = theta_next + 0.5 * s.m_corner_angle[c];
      const double psi_bisector = s.m_fan_angle[c] + 0.5 * s.m_flattened_angle[c];
      s.m_vertex_to_face_angle[c] =
        s.m_corner_orientation[c] > 0 ? theta_bisector - psi_bisector : theta_bisector + psi_bisector;
    }
    s.m_face_curvature[f] = sum - pi;
  }

  // ---- edges --------------------------------------------------------------------------------
  s.m_side_edge.resize(3 * F);
  for(std::uint32_t side = 0; side < 3 * F; ++side)
    s.m_side_edge[side] = connectivity.edge_of_side(side);
  s.m_edge_vertices.resize(E);
  s.m_edge_boundary.assign(E, 0);
  s.m_edge_flip.assign(E, 0);
  s.m_edge_transport.assign(E, 0.);
  s.m_edge_angle.assign(2 * E, 0.);
  s.m_edge_cotan.assign(E, 0.);
  double total_length = 0.;
  for(std::uint32_t e = 0; e < E; ++e) {
    const auto ends = connectivity.edge_vertices(e);
    const std::uint32_t i = ends.first, j = ends.second;
    s.m_edge_vertices[e] = {i, j};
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
  s.m_mean_edge_length = E > 0 ? total_length / static_cast<double>(E) : 0.;

  s.m_vertex_edge_offsets.assign(V + 1, 0);
  for(std::uint32_t e = 0; e < E; ++e) {
    ++s.m_vertex_edge_offsets[s.m_edge_vertices[e][0] + 1];
    ++s.m_vertex_edge_offsets[s.m_edge_vertices[e][1] + 1];
  }
  for(std::size_t v = 0; v < V; ++v)
    s.m_vertex_edge_offsets[v + 1] += s.m_vertex_edge_offsets[v];
  s.m_vertex_edges.resize(2 * E);
  {
    std::vector<std::uint32_t> fill(s.m_vertex_edge_offsets.begin(), s.m_vertex_edge_offsets.end() - 1);
    for(std::uint32_t e = 0; e < E; ++e)
      for(int end = 0; end < 2; ++end)
        s.m_vertex_edges[fill[s.m_edge_vertices[e][end]]++] = e;
  }

  // ---- masses, components ------------------------------------------------------------------
  s.m_vertex_mass.assign(V, 0.);
  for(std::uint32_t f = 0; f < F; ++f)
    for(int k = 0; k < 3; ++k)
      s.m_vertex_mass[triangles[f][k]] += s.m_face_area[f] / 3.;
  {
    double mean = 0.;
    for(std::uint32_t v = 0; v < V; ++v)
      mean += s.m_vertex_mass[v];
    mean /= static_cast<double>(std::max<std::size_t>(1, s.m_number_of_used_vertices));
    const double floor = mean > 0. ? 1e-12 * mean : 1.;
    for(std::uint32_t v = 0; v < V; ++v)
      if(s.is_used_vertex(v))
        s.m_vertex_mass[v] = std::max(s.m_vertex_mass[v], floor);
  }
  s.m_vertex_component.assign(V, Field_surface::invalid);
  for(std::uint32_t v = 0; v < V; ++v)
    if(first_corner[v] != Field_surface::invalid)
      s.m_vertex_component[v] = connectivity.face_component(first_corner[v] / 3);
  s.m_component_has_boundary.assign(connectivity.number_of_components(), 0);
  for(std::uint32_t e = 0; e < E; ++e)
    if(s.m_edge_boundary[e])
      s.m_component_has_boundary[s.m_vertex_component[s.m_edge_vertices[e][0]]] = 1;

  // ---- boundary loops and tangents --------------------------------------------------------
  s.m_edge_loop.assign(E, Field_surface::invalid);
  s.m_boundary_tangent.assign(V, 0.);
  if(cover.number_of_boundary_loops() > 0) {
    internal::Union_find loops(cover.number_of_boundary_loops());
    for(std::uint32_t e = 0; e < E; ++e)
      if(s.m_edge_boundary[e]) {
        const std::uint32_t side = connectivity.sides_begin(e)[0];
        const std::uint32_t h = 6 * (side / 3) + side % 3;
        loops.unite(cover.boundary_loop(h), cover.boundary_loop(h + 3));
      }
    std::vector<std::uint32_t> base_loop;
    s.m_number_of_boundary_loops = loops.compact(base_loop);
    // Each base loop is travelled as its lower-numbered cover lift runs.
    std::vector<std::uint32_t> representative(s.m_number_of_boundary_loops, Field_surface::invalid);
    for(std::uint32_t l = 0; l < cover.number_of_boundary_loops(); ++l)
      if(representative[base_loop[l]] == Field_surface::invalid)
        representative[base_loop[l]] = l;
    for(std::uint32_t e = 0; e < E; ++e)
      if(s.m_edge_boundary[e]) {
        const std::uint32_t side = connectivity.sides_begin(e)[0];
        const std::uint32_t f = side / 3, k = side % 3;
        const std::uint32_t h = 6 * f + k;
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

  s.m_euler_characteristic =
    static_cast<long>(s.m_number_of_used_vertices) - static_cast<long>(E) + static_cast<long>(F);
  result = std::move(surface);
  return Error_code::OK;
}

// ---- tangent directions ---------------------------------------------------------------------

Vector_3d Field_surface::corner_wedge_direction(std::uint32_t c, double lambda) const
{
  const std::uint32_t f = c / 3, k = c % 3;
  const auto& t = m_soup.triangles[f];
  const Point_3d& p = m_soup.points[t[k]];
  // The fan's first edge of the corner goes to a, the second to b.
  const std::uint32_t a = m_corner_orientation[c] > 0 ? t[(k + 1) % 3] : t[(k + 2) % 3];
  const std::uint32_t b = m_corner_orientation[c] > 0 ? t[(k + 2) % 3] : t[(k + 1) % 3];
  Vector_3d ea = sub(m_soup.points[a], p);
  if(!normalize(ea))
    return face_e1(f);
  const Vector_3d pb = sub(m_soup.points[b], p);
  Vector_3d tb = sub(pb, scale(ea, dot(pb, ea)));
  if(!normalize(tb))
    return ea;
  return internal::add(scale(ea, std::cos(lambda)), scale(tb, std::sin(lambda)));
}

double Field_surface::corner_wedge_angle(std::uint32_t c, const Vector_3d& d, double& in_plane) const
{
  const std::uint32_t f = c / 3, k = c % 3;
  const auto& t = m_soup.triangles[f];
  const Point_3d& p = m_soup.points[t[k]];
  const std::uint32_t a = m_corner_orientation[c] > 0 ? t[(k + 1) % 3] : t[(k + 2) % 3];
  const std::uint32_t b = m_corner_orientation[c] > 0 ? t[(k + 2) % 3] : t[(k + 1) % 3];
  const Vector_3d& n = face_normal(f);
  const Vector_3d dp = sub(d, scale(n, dot(d, n)));
  in_plane = norm(dp);
  Vector_3d ea = sub(m_soup.points[a], p);
  if(!normalize(ea))
    return 0.;
  const Vector_3d pb = sub(m_soup.points[b], p);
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
      const double outside = (lambda >= 0. && lambda <= alpha) ? 0. : std::min(circle_distance(lambda, 0.), circle_distance(lambda, alpha));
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
  const bool use_backward = backward.outside < forward.outside - 1e-12 ||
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
