// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/param/face_matchings.h>

#include <ReSy/field/singularities.h>

#include "internal/geometry.h"
#include "param/param_charts.h"

#include <cmath>
#include <string>

namespace ReSy {

int apply(const Dihedral_element& g, int j, int n)
{
  const int x = ((g.l ? -j : j) + g.m) % n;
  return x < 0 ? x + n : x;
}

Dihedral_element compose(const Dihedral_element& a, const Dihedral_element& b, int n)
{
  int m = ((a.l ? -b.m : b.m) + a.m) % n;
  if(m < 0)
    m += n;
  return {m, (a.l + b.l) % 2};
}

Dihedral_element inverse(const Dihedral_element& g, int n)
{
  if(g.l)
    return g;
  return {g.m == 0 ? 0 : n - g.m, 0};
}

namespace {

using internal::pi;
using internal::two_pi;

// The principal matching of one interior edge (see Face_matchings): phi = N arg(T(z_from)/z_to).
void match_edge(const Surface& surface, const internal::Param_charts& charts, std::uint32_t e, Face_matchings& out)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  std::uint32_t side_from = connectivity.sides_begin(e)[0], side_to = connectivity.sides_begin(e)[1];
  if(side_from / 3 > side_to / 3)
    std::swap(side_from, side_to);
  const std::uint32_t f = side_from / 3, g = side_to / 3;
  const bool seam = connectivity.is_seam_as_stored(e);
  const int n = out.n;
  const double arg_f = std::arg(charts.edge_direction(side_from));
  const double arg_g = std::arg(charts.edge_direction(side_to));
  const double transported = seam ? arg_g + arg_f - out.face_angle[f] : arg_g - arg_f + out.face_angle[f];
  const double phi = n * (transported - out.face_angle[g]);
  const double turns = std::round(phi / two_pi);
  int m = static_cast<int>(std::fmod(turns, static_cast<double>(n)));
  if(m < 0)
    m += n;
  out.edge_from[e] = f;
  out.edge_to[e] = g;
  out.matching[e] = {m, seam ? 1 : 0};
  out.mismatch[e] = phi - two_pi * turns;
  out.reflection_edges += seam ? 1 : 0;
}

// Δ of a walk step from face a to face b across edge e, in b's stored frame:
// Arg(u_b conj(T(u_a))) (math.md §2.1); from -> to is −δ, the reverse of a seam edge too.
double step_delta(const Face_matchings& m, const Soup_connectivity& connectivity, std::uint32_t e, std::uint32_t a)
{
  const double delta = m.mismatch[e];
  if(a == m.edge_from[e] || connectivity.is_seam_as_stored(e))
    return -delta;
  return delta;
}

void add_residual(double x, Face_matchings& out)
{
  const double r = std::abs(x - std::round(x));
  out.max_rounding_residual = std::max(out.max_rounding_residual, r);
  out.inexact_vertices += r > index_rounding_tolerance ? 1 : 0;
}

// N·I(v) by the oriented fan of one lift of v (its corners counter-clockwise, each with the copy seen).
void interior_index(const Surface& surface, const internal::Param_charts& charts, std::uint32_t v, Face_matchings& out,
                    std::vector<Surface::Oriented_corner>& fan)
{
  bool closed = false;
  surface.oriented_fan(*surface.lifts_begin(v), fan, closed);
  if(!closed)
    return;
  double x = out.n * two_pi;
  for(std::size_t i = 0; i < fan.size(); ++i) {
    const Surface::Oriented_corner& c = fan[i];
    const Surface::Oriented_corner& next = fan[(i + 1) % fan.size()];
    x -= out.n * charts.corner_angle(c.corner);
    // counter-clockwise in the copy seen: from edge (v, v_{k+1}) to edge (v, v_{k+2}) of the stored
    // order, or the other way round in the reversed copy
    const std::uint32_t f = c.corner / 3, k = c.corner % 3;
    std::uint32_t side = 3 * f + (c.reversed ? k : (k + 2) % 3);
    double sense = 1.;
    if(surface.across(side).side / 3 != next.corner / 3) {
      // the fan runs the other way round: the sum then measures −N·I(v)
      side = 3 * f + (c.reversed ? (k + 2) % 3 : k);
      sense = -1.;
    }
    const std::uint32_t e = surface.connectivity().edge_of_side(side);
    x += sense * (next.reversed ? -1. : 1.) * step_delta(out, surface.connectivity(), e, f);
  }
  x /= two_pi;
  add_residual(x, out);
  out.vertex_numerator[v] = static_cast<int>(std::lround(x));
}

// The closed walk through the fans of the vertices of the boundary loop of `start` (a boundary
// edge): returns N times the loop's turning divided by 2π, marks the loop's edges.
double boundary_loop_sum(const Surface& surface, const internal::Param_charts& charts, std::uint32_t start,
                         std::uint32_t loop, Face_matchings& out)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  const auto& triangles = surface.triangles();
  const std::uint32_t side0 = connectivity.sides_begin(start)[0];
  std::uint32_t f = side0 / 3;
  std::uint32_t kv = (side0 % 3 + 1) % 3; // walk around the head of the start side first
  int s = -1;
  out.boundary_loop_of_edge[start] = loop;
  double x = out.n * (pi - charts.corner_angle(3 * f + kv));
  const std::size_t guard = 6 * surface.number_of_faces() + 6;
  for(std::size_t step = 0; step < guard; ++step) {
    const std::uint32_t side = 3 * f + (s > 0 ? (kv + 2) % 3 : kv);
    const std::uint32_t e = connectivity.edge_of_side(side);
    const std::uint32_t v = triangles[f][kv];
    if(connectivity.is_boundary_edge(e)) {
      const std::uint32_t w =
          connectivity.side_tail(side) == v ? connectivity.side_head(side) : connectivity.side_tail(side);
      if(e == start)
        return x / two_pi;
      out.boundary_loop_of_edge[e] = loop;
      kv = triangles[f][0] == w ? 0 : (triangles[f][1] == w ? 1 : 2);
      x += out.n * (pi - charts.corner_angle(3 * f + kv));
      continue;
    }
    const Surface::Across across = surface.across(side);
    const std::uint32_t g = across.side / 3;
    if(across.seam_as_stored)
      s = -s;
    x += s * step_delta(out, connectivity, e, f);
    f = g;
    kv = triangles[g][0] == v ? 0 : (triangles[g][1] == v ? 1 : 2);
    x -= out.n * charts.corner_angle(3 * f + kv);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

} // namespace

Error_code compute_face_matchings(const Surface& surface, const Corner_geometry& geometry, int n,
                                  const std::vector<std::complex<double>>& face_values, Face_matchings& out,
                                  Error_detail* detail)
{
  out = Face_matchings();
  if(const Error_code code = surface.check(Surface_requirements::manifold(), detail); code != Error_code::OK)
    return code;
  if(n < 1)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the symmetry order must be at least 1");
  if(face_values.size() != surface.number_of_faces())
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          std::to_string(face_values.size()) + " face values for " +
                              std::to_string(surface.number_of_faces()) + " triangles");
  if(const Error_code code = check_corner_geometry(surface, geometry, 1e-9, detail); code != Error_code::OK)
    return code;
  const internal::Param_charts charts(surface, geometry);
  const std::size_t F = surface.number_of_faces(), E = surface.number_of_edges(), V = surface.number_of_vertices();
  out.n = n;
  out.face_value = face_values;
  out.face_angle.resize(F);
  for(std::size_t f = 0; f < F; ++f) {
    const std::complex<double> u = face_values[f];
    if(!std::isfinite(u.real()) || !std::isfinite(u.imag()))
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "face " + std::to_string(f) + " has a non-finite field value");
    out.zero_faces += u == std::complex<double>(0., 0.) ? 1 : 0;
    out.face_angle[f] = std::arg(u) / n;
  }
  out.edge_from.assign(E, Face_matchings::invalid);
  out.edge_to.assign(E, Face_matchings::invalid);
  out.matching.assign(E, Dihedral_element());
  out.mismatch.assign(E, 0.);
  out.boundary_loop_of_edge.assign(E, Face_matchings::invalid);
  for(std::uint32_t e = 0; e < E; ++e)
    if(surface.connectivity().edge_degree(e) == 2)
      match_edge(surface, charts, e, out);

  out.vertex_numerator.assign(V, 0);
  std::vector<Surface::Oriented_corner> fan;
  for(std::uint32_t v = 0; v < V; ++v)
    if(surface.number_of_fans(v) == 1) {
      interior_index(surface, charts, v, out, fan);
      out.numerator_sum += out.vertex_numerator[v];
      if(out.vertex_numerator[v] != 0)
        out.cones.push_back(v);
    }
  for(std::uint32_t e = 0; e < E; ++e)
    if(surface.connectivity().is_boundary_edge(e) && out.boundary_loop_of_edge[e] == Face_matchings::invalid) {
      const double x =
          boundary_loop_sum(surface, charts, e, static_cast<std::uint32_t>(out.boundary_turning.size()), out);
      if(!std::isfinite(x))
        return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                              "the boundary loop of edge " + std::to_string(e) + " does not close");
      add_residual(x, out);
      out.boundary_turning.push_back(std::lround(x));
      out.boundary_turning_sum += out.boundary_turning.back();
    }

  long used = 0;
  for(std::uint32_t v = 0; v < V; ++v)
    used += surface.number_of_fans(v) > 0 ? 1 : 0;
  out.euler_characteristic = used - static_cast<long>(E) + static_cast<long>(F);
  if(out.numerator_sum + out.boundary_turning_sum != n * out.euler_characteristic)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the vertex indices sum to " + std::to_string(out.numerator_sum) + "/" + std::to_string(n) +
                              " and the boundary turning to " + std::to_string(out.boundary_turning_sum) + "/" +
                              std::to_string(n) + ", not N chi = " + std::to_string(n * out.euler_characteristic) +
                              "/" + std::to_string(n) + " (largest rounding residual " +
                              std::to_string(out.max_rounding_residual) + ")");
  return Error_code::OK;
}

Error_code compute_face_matchings(const Field_surface& surface, const Reflection_field& field, Face_matchings& out,
                                  Error_detail* detail)
{
  out = Face_matchings();
  if(field.is_empty() || &field.surface() != &surface)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          field.is_empty() ? "the field is empty" : "the field belongs to another surface");
  std::vector<std::complex<double>> values(surface.number_of_faces());
  const std::array<double, 3> barycentre{{1. / 3, 1. / 3, 1. / 3}};
  for(std::uint32_t f = 0; f < values.size(); ++f)
    values[f] = field.face_representative(f, barycentre);
  return compute_face_matchings(surface.surface(), corner_geometry(surface.surface()), field.symmetry(), values, out,
                                detail);
}

} // namespace ReSy
