// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/Design_element.h>

#include <ReSy/field/Reflection_field.h>
#include <ReSy/field/internal/field_constraints.h>
#include <ReSy/field/internal/vector_3d.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ReSy {

namespace {
constexpr double pi = 3.14159265358979323846;
/// the outermost ring of a singular element must resolve its winding: |k| times the largest angle
/// step between neighbouring outer vertices, as seen from the centre, stays below this
constexpr double singular_ring_resolution = 0.75 * pi;
constexpr int max_singular_rings = 4;

double wrap_to_pi(double a)
{
  a = std::fmod(a + pi, 2 * pi);
  return (a < 0 ? a + 2 * pi : a) - pi;
}
} // namespace

Point_3d location_point(const Field_surface& surface, const Surface_location& location)
{
  const auto& points = surface.soup().points;
  if(location.kind == Surface_location::Kind::VERTEX)
    return points[location.index];
  const auto& t = surface.soup().triangles[location.index];
  Point_3d p{0., 0., 0.};
  for(int k = 0; k < 3; ++k)
    for(int d = 0; d < 3; ++d)
      p[d] += location.barycentric[k] * points[t[k]][d];
  return p;
}

std::uint32_t nearest_vertex(const Field_surface& surface, const Point_3d& p)
{
  std::uint32_t best = Field_surface::invalid;
  double best_distance = std::numeric_limits<double>::infinity();
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v) {
    if(!surface.is_used_vertex(v))
      continue;
    const double d = internal::dot(internal::sub(surface.soup().points[v], p), internal::sub(surface.soup().points[v], p));
    if(d < best_distance) {
      best_distance = d;
      best = v;
    }
  }
  return best;
}

namespace internal {

namespace {

Error_code fail(Error_code code, const std::string& what, std::string* message)
{
  if(message)
    *message = what;
  return code;
}

/// the power representative at vertex k of face f whose value in the face frame is `u_face`
std::complex<double> face_to_vertex(const Field_surface& surface, std::uint32_t f, int k, int n, std::complex<double> u_face)
{
  const std::uint32_t c = 3 * f + static_cast<std::uint32_t>(k);
  const std::complex<double> rotation = power_of_angle(surface.vertex_to_face_angle(c), n);
  // u_face = rotation·u (orientation +1) or rotation·conj(u) (orientation −1)
  return surface.corner_orientation(c) > 0 ? std::conj(rotation) * u_face : rotation * std::conj(u_face);
}

/// vertices within `rings` edges of `seeds`, with their ring distance
void grow_rings(const Field_surface& surface, const std::vector<std::uint32_t>& seeds, int rings,
                std::vector<std::uint32_t>& vertices, std::vector<int>& distance_of, std::vector<int>& distance)
{
  vertices.clear();
  distance.clear();
  for(std::uint32_t s : seeds)
    if(distance_of[s] < 0) {
      distance_of[s] = 0;
      vertices.push_back(s);
      distance.push_back(0);
    }
  for(std::size_t q = 0; q < vertices.size(); ++q) {
    const std::uint32_t v = vertices[q];
    if(distance[q] >= rings)
      continue;
    for(auto it = surface.vertex_edges_begin(v); it != surface.vertex_edges_end(v); ++it) {
      const auto& ends = surface.edge_vertices(*it);
      const std::uint32_t w = ends[0] == v ? ends[1] : ends[0];
      if(distance_of[w] < 0) {
        distance_of[w] = distance[q] + 1;
        vertices.push_back(w);
        distance.push_back(distance[q] + 1);
      }
    }
  }
}

void clear_rings(const std::vector<std::uint32_t>& vertices, std::vector<int>& distance_of)
{
  for(std::uint32_t v : vertices)
    distance_of[v] = -1;
}

struct Element_values
{
  std::vector<std::uint32_t> vertices;
  std::vector<std::complex<double>> values;
};

} // namespace

Error_code add_design_elements(const Field_surface& surface, int n, const std::vector<Design_element>& elements,
                               Field_constraints& constraints, std::vector<std::vector<std::uint32_t>>& element_vertices,
                               std::string* message)
{
  const auto& triangles = surface.soup().triangles;
  const auto& points = surface.soup().points;
  element_vertices.assign(elements.size(), {});
  std::vector<int> distance_of(surface.number_of_vertices(), -1);
  std::vector<std::uint32_t> region;
  std::vector<int> distance;

  for(std::size_t index = 0; index < elements.size(); ++index) {
    const Design_element& element = elements[index];
    const std::string name = "design element " + std::to_string(index);
    // ---- validation ----
    const Surface_location& location = element.location;
    std::array<double, 3> bary = location.barycentric;
    if(location.kind == Surface_location::Kind::FACE) {
      if(location.index >= surface.number_of_faces())
        return fail(Error_code::ERROR_INVALID_ARGUMENT,
                    name + ": face " + std::to_string(location.index) + " does not exist", message);
      double sum = 0.;
      for(double b : bary) {
        if(!std::isfinite(b) || b < -1e-9)
          return fail(Error_code::ERROR_INVALID_ARGUMENT, name + ": barycentric coordinates must be finite and non-negative",
                      message);
        sum += b;
      }
      if(!(sum > 0.))
        return fail(Error_code::ERROR_INVALID_ARGUMENT, name + ": barycentric coordinates sum to zero", message);
      for(double& b : bary)
        b = std::max(0., b) / sum;
    } else if(location.index >= surface.number_of_vertices() || !surface.is_used_vertex(location.index))
      return fail(Error_code::ERROR_INVALID_ARGUMENT,
                  name + ": vertex " + std::to_string(location.index) + " is not a vertex of the mesh", message);
    for(double d : element.direction)
      if(!std::isfinite(d))
        return fail(Error_code::ERROR_INVALID_ARGUMENT, name + ": the direction is not finite", message);
    if(!std::isfinite(element.weight) || element.weight < 0.)
      return fail(Error_code::ERROR_INVALID_ARGUMENT, name + ": the weight must be finite and non-negative", message);
    if(element.rings < -1 || element.rings > 16)
      return fail(Error_code::ERROR_INVALID_ARGUMENT, name + ": rings must be between -1 and 16", message);
    const bool is_singular = element.kind == Design_element_kind::SINGULAR;
    if(!is_singular && !(norm(element.direction) > 0.))
      return fail(Error_code::ERROR_INVALID_ARGUMENT, name + ": a regular element needs a nonzero direction", message);
    if(is_singular && element.index_numerator == 0)
      return fail(Error_code::ERROR_INVALID_ARGUMENT, name + ": a singular element needs a nonzero index numerator k",
                  message);

    const bool in_face = location.kind == Surface_location::Kind::FACE;
    // The chart face: the element's face, or the first face around its vertex.
    const std::uint32_t f = in_face ? location.index : surface.fan_begin(location.index)[0] / 3;
    std::vector<std::uint32_t> seeds;
    if(in_face)
      seeds.assign(triangles[f].begin(), triangles[f].end());
    else
      seeds.push_back(location.index);

    Element_values result;
    if(!is_singular) {
      const int rings = std::max(0, element.rings);
      grow_rings(surface, seeds, rings, region, distance_of, distance);
      const std::complex<double> u_face = power_of_angle(surface.face_angle_of_direction(f, element.direction), n);
      for(std::uint32_t v : region) {
        int k = -1;
        if(in_face)
          for(int kk = 0; kk < 3; ++kk)
            if(triangles[f][kk] == v)
              k = kk;
        result.vertices.push_back(v);
        result.values.push_back(k >= 0 ? face_to_vertex(surface, f, k, n, u_face)
                                       : power_of_angle(surface.vertex_angle_of_direction(v, element.direction), n));
      }
      clear_rings(region, distance_of);
    } else {
      const int k_index = element.index_numerator;
      const Point_3d centre = location_point(surface, Surface_location{location.kind, location.index, bary});
      const double scale = std::max(surface.mean_edge_length(), 1e-300);
      auto chart_vector = [&](std::uint32_t v) {
        const Vector_3d d = sub(points[v], centre);
        const Vector_3d& nf = surface.face_normal(f);
        return sub(d, internal::scale(nf, dot(d, nf)));
      };
      // Reference direction: given, else towards the face's lowest-numbered vertex off the centre.
      double theta_ref = 0.;
      {
        Vector_3d ref = element.direction;
        if(!(norm(ref) > 0.)) {
          std::uint32_t best = Field_surface::invalid;
          for(std::uint32_t v : triangles[f])
            if(norm(chart_vector(v)) > 1e-9 * scale && (best == Field_surface::invalid || v < best))
              best = v;
          ref = best == Field_surface::invalid ? surface.face_e1(f) : chart_vector(best);
        }
        theta_ref = surface.face_angle_of_direction(f, ref);
      }
      auto chart_angle = [&](std::uint32_t v) { return surface.face_angle_of_direction(f, chart_vector(v)) - theta_ref; };

      int rings = element.rings;
      if(rings < 0) {
        for(rings = 1; rings < max_singular_rings; ++rings) {
          grow_rings(surface, seeds, rings, region, distance_of, distance);
          double worst = 0.;
          bool grew = false;
          for(std::size_t q = 0; q < region.size(); ++q) {
            if(distance[q] != rings)
              continue;
            grew = true;
            for(auto it = surface.vertex_edges_begin(region[q]); it != surface.vertex_edges_end(region[q]); ++it) {
              const auto& ends = surface.edge_vertices(*it);
              const std::uint32_t w = ends[0] == region[q] ? ends[1] : ends[0];
              if(distance_of[w] == rings)
                worst = std::max(worst, std::abs(wrap_to_pi(chart_angle(w) - chart_angle(region[q]))));
            }
          }
          clear_rings(region, distance_of);
          if(!grew || worst * std::abs(k_index) < singular_ring_resolution)
            break;
        }
      }
      grow_rings(surface, seeds, rings, region, distance_of, distance);
      for(std::uint32_t v : region) {
        const Vector_3d w = chart_vector(v);
        if(!(norm(w) > 1e-9 * scale))
          continue; // the centre itself stays free
        const double theta = theta_ref + k_index * chart_angle(v) / n;
        int k = -1;
        for(int kk = 0; kk < 3; ++kk)
          if(triangles[f][kk] == v)
            k = kk;
        result.vertices.push_back(v);
        result.values.push_back(k >= 0 ? face_to_vertex(surface, f, k, n, power_of_angle(theta, n))
                                       : power_of_angle(surface.vertex_angle_of_direction(v, surface.face_direction(f, theta)), n));
      }
      clear_rings(region, distance_of);
    }

    // ---- accumulate (overlapping elements add up, as Palacios–Zhang sum their basis fields) ----
    for(std::size_t q = 0; q < result.vertices.size(); ++q) {
      const std::uint32_t v = result.vertices[q];
      if(element.weight == 0.) {
        constraints.hard_value[v] = constraints.is_hard[v] ? constraints.hard_value[v] + result.values[q] : result.values[q];
        constraints.is_hard[v] = 1;
      } else {
        constraints.soft_weight[v] += element.weight;
        constraints.soft_target[v] += element.weight * result.values[q];
      }
    }
    element_vertices[index] = std::move(result.vertices);
  }
  return Error_code::OK;
}

void add_aligned_boundary(const Field_surface& surface, int n, Field_constraints& constraints)
{
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v)
    if(surface.is_used_vertex(v) && surface.is_boundary_vertex(v)) {
      constraints.is_hard[v] = 1;
      constraints.hard_value[v] = power_of_angle(surface.boundary_tangent_angle(v), n);
      constraints.soft_weight[v] = 0.;
      constraints.soft_target[v] = 0.;
    }
}

} // namespace internal
} // namespace ReSy
