// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/Design_element.h>

#include <ReSy/field/Reflection_field.h>
#include "field/field_constraints.h"
#include "internal/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ReSy {

namespace {
constexpr double pi = 3.14159265358979323846;
/// the outermost ring of a singular element must resolve its winding: |k| times the largest angle
/// step between neighbouring outer vertices, as seen from the centre, stays below this
constexpr double singular_ring_resolution = 0.75 * pi;
constexpr int max_singular_rings = 8;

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
    const double d =
        internal::dot(internal::sub(surface.soup().points[v], p), internal::sub(surface.soup().points[v], p));
    if(d < best_distance) {
      best_distance = d;
      best = v;
    }
  }
  return best;
}

namespace internal {

namespace {

/// A frame map z_chart = a·z (or a·conj(z)) from a vertex frame into the element's chart.
struct Chart_map
{
  std::complex<double> a{1., 0.};
  bool conjugate = false;
  std::complex<double> apply(std::complex<double> z) const { return a * (conjugate ? std::conj(z) : z); }
  /// the power representative in the vertex frame of a chart direction of angle `theta`
  std::complex<double> vertex_value(double theta, int n) const
  {
    const std::complex<double> u = std::pow(std::conj(a), n) * power_of_angle(theta, n);
    return conjugate ? std::conj(u) : u;
  }
};

/*
 * The element's neighbourhood as a discrete chart: the seeds get exact maps (the face frame
 * through the vertex-to-face transport, or the vertex's own frame) and positions; every other
 * vertex within `rings` edges is reached breadth first and gets its parent's map composed with
 * the edge transport, and its parent's position plus the unfolded edge (a discrete exponential
 * map). Values built from these maps are transport-consistent, so the winding of a singular
 * element survives curvature and seams, and they do not depend on the stored vertex orders.
 */
struct Element_chart
{
  std::vector<std::uint32_t> vertices; // breadth-first order
  std::vector<int> distance;
  std::vector<Chart_map> map;
  std::vector<std::complex<double>> position;
};

/*
 * Spreads the holonomy of the region over all its edges. The breadth-first maps are exact along
 * tree edges and carry the whole curvature of the region on the edges where branches meet; there
 * a singular element's winding step and the defect can add up past π and lose a turn. A few
 * Gauss–Seidel sweeps of the N = 1 connection Laplacian (seeds fixed) make the chart frames as
 * parallel as possible everywhere, then the positions are re-solved as the least-squares
 * unfolding of the edges in those frames.
 */
void relax_chart(const Field_surface& surface, const std::vector<int>& distance_of, Element_chart& chart)
{
  const std::size_t count = chart.vertices.size();
  struct Link
  {
    std::size_t other;
    std::complex<double> beta; // a_self ≈ a_other · beta
    std::complex<double> step; // position_self − position_other, in the other's frame
    std::complex<double> back; // position_other − position_self, in the own frame
  };
  std::vector<std::vector<Link>> links(count);
  std::vector<std::size_t> slot(surface.number_of_vertices(), 0);
  for(std::size_t q = 0; q < count; ++q)
    slot[chart.vertices[q]] = q;
  const auto& points = surface.soup().points;
  for(std::size_t q = 0; q < count; ++q) {
    const std::uint32_t w = chart.vertices[q];
    for(auto it = surface.vertex_edges_begin(w); it != surface.vertex_edges_end(w); ++it) {
      const std::uint32_t e = *it;
      const auto& ends = surface.edge_vertices(e);
      const int end_w = ends[0] == w ? 0 : 1;
      const std::uint32_t v = ends[1 - end_w];
      if(distance_of[v] < 0)
        continue;
      const std::size_t r = slot[v];
      // Skip edges whose handedness disagrees with the chart (the region is not a disk there).
      if((chart.map[q].conjugate != chart.map[r].conjugate) != surface.edge_flips(e))
        continue;
      const std::complex<double> b = transport_along_edge(surface, e, 1, w, 1.);
      const double length = internal::norm(internal::sub(points[w], points[v]));
      Link link;
      link.other = r;
      link.beta = chart.map[r].conjugate ? std::conj(b) : b;
      link.step = std::polar(length, surface.edge_angle(e, 1 - end_w)); // v -> w, frame of v
      link.back = std::polar(length, surface.edge_angle(e, end_w));     // w -> v, frame of w
      links[q].push_back(link);
    }
  }
  const int sweeps = 60;
  for(int sweep = 0; sweep < sweeps; ++sweep)
    for(std::size_t q = 0; q < count; ++q) {
      if(chart.distance[q] == 0 || links[q].empty())
        continue;
      std::complex<double> sum = 0.;
      for(const Link& l : links[q])
        sum += chart.map[l.other].a * l.beta;
      if(std::abs(sum) > 0.)
        chart.map[q].a = sum / std::abs(sum);
    }
  for(int sweep = 0; sweep < sweeps; ++sweep)
    for(std::size_t q = 0; q < count; ++q) {
      if(chart.distance[q] == 0 || links[q].empty())
        continue;
      std::complex<double> sum = 0.;
      for(const Link& l : links[q])
        sum += chart.position[l.other] + 0.5 * (chart.map[l.other].apply(l.step) - chart.map[q].apply(l.back));
      chart.position[q] = sum / static_cast<double>(links[q].size());
    }
}

void build_chart(const Field_surface& surface, const Surface_location& location, int rings,
                 std::vector<int>& distance_of, Element_chart& chart)
{
  const auto& triangles = surface.soup().triangles;
  const auto& points = surface.soup().points;
  chart = Element_chart();
  if(location.kind == Surface_location::Kind::FACE) {
    const std::uint32_t f = location.index;
    const Point_3d centre = location_point(surface, location);
    // Seeds in increasing vertex order, so that the search does not depend on the stored order.
    std::array<int, 3> order{{0, 1, 2}};
    std::sort(order.begin(), order.end(), [&](int x, int y) { return triangles[f][x] < triangles[f][y]; });
    for(int k : order) {
      const std::uint32_t c = 3 * f + static_cast<std::uint32_t>(k);
      const Vector_3d d = sub(points[triangles[f][k]], centre);
      chart.vertices.push_back(triangles[f][k]);
      chart.distance.push_back(0);
      chart.map.push_back({std::polar(1., surface.vertex_to_face_angle(c)), surface.corner_orientation(c) < 0});
      chart.position.emplace_back(dot(d, surface.face_e1(f)), dot(d, surface.face_e2(f)));
    }
  } else {
    chart.vertices.push_back(location.index);
    chart.distance.push_back(0);
    chart.map.push_back(Chart_map());
    chart.position.emplace_back(0., 0.);
  }
  for(std::uint32_t v : chart.vertices)
    distance_of[v] = 0;
  for(std::size_t q = 0; q < chart.vertices.size(); ++q) {
    if(chart.distance[q] >= rings)
      continue;
    const std::uint32_t v = chart.vertices[q];
    for(auto it = surface.vertex_edges_begin(v); it != surface.vertex_edges_end(v); ++it) {
      const std::uint32_t e = *it;
      const auto& ends = surface.edge_vertices(e);
      const int end = ends[0] == v ? 0 : 1;
      const std::uint32_t w = ends[1 - end];
      if(distance_of[w] >= 0)
        continue;
      distance_of[w] = chart.distance[q] + 1;
      // T_wv maps w's frame to v's: z -> b·z or b·conj(z); the chart map of w is M_v ∘ T_wv.
      const std::complex<double> b = transport_along_edge(surface, e, 1, w, 1.);
      const Chart_map mv = chart.map[q];
      Chart_map mw;
      mw.a = mv.a * (mv.conjugate ? std::conj(b) : b);
      mw.conjugate = mv.conjugate != surface.edge_flips(e);
      const double length = norm(sub(points[w], points[v]));
      const std::complex<double> position =
          chart.position[q] + mv.apply(std::polar(length, surface.edge_angle(e, end)));
      chart.vertices.push_back(w);
      chart.distance.push_back(chart.distance[q] + 1);
      chart.map.push_back(mw);
      chart.position.push_back(position);
    }
  }
  relax_chart(surface, distance_of, chart);
  for(std::uint32_t v : chart.vertices)
    distance_of[v] = -1;
}

struct Element_values
{
  std::vector<std::uint32_t> vertices;
  std::vector<std::complex<double>> values;
};

} // namespace

namespace {

/// checks one element; `bary` receives its normalized barycentric coordinates
Error_code check_element(const Field_surface& surface, const Design_element& element, const std::string& name,
                         std::array<double, 3>& bary, Error_detail* detail)
{
  const Surface_location& location = element.location;
  bary = location.barycentric;
  if(location.kind == Surface_location::Kind::FACE) {
    if(location.index >= surface.number_of_faces())
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            name + ": face " + std::to_string(location.index) + " does not exist");
    double sum = 0.;
    for(double b : bary) {
      if(!std::isfinite(b) || b < -1e-9)
        return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                              name + ": barycentric coordinates must be finite and non-negative");
      sum += b;
    }
    if(!(sum > 0.))
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, name + ": barycentric coordinates sum to zero");
    for(double& b : bary)
      b = std::max(0., b) / sum;
  } else if(location.index >= surface.number_of_vertices() || !surface.is_used_vertex(location.index))
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          name + ": vertex " + std::to_string(location.index) + " is not a vertex of the mesh");
  for(double d : element.direction)
    if(!std::isfinite(d))
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, name + ": the direction is not finite");
  if(!std::isfinite(element.weight) || element.weight < 0.)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          name + ": the weight must be finite and non-negative");
  if(element.rings < -1 || element.rings > 16)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, name + ": rings must be between -1 and 16");
  const bool is_singular = element.kind == Design_element_kind::SINGULAR;
  if(!is_singular && !(norm(element.direction) > 0.))
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          name + ": a regular element needs a nonzero direction");
  if(is_singular && element.index_numerator == 0)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          name + ": a singular element needs a nonzero index numerator k");
  return Error_code::OK;
}

/// the direction's angle in the chart: the face frame, or the vertex frame
double chart_angle_of_direction(const Field_surface& surface, const Surface_location& at, const Vector_3d& direction)
{
  return at.kind == Surface_location::Kind::FACE ? surface.face_angle_of_direction(at.index, direction)
                                                 : surface.vertex_angle_of_direction(at.index, direction);
}

/// a regular element: the chart direction carried to every vertex within its rings
void regular_values(const Field_surface& surface, int n, const Design_element& element, const Surface_location& at,
                    std::vector<int>& distance_of, Element_values& result)
{
  const double theta = chart_angle_of_direction(surface, at, element.direction);
  Element_chart chart;
  build_chart(surface, at, std::max(0, element.rings), distance_of, chart);
  for(std::size_t q = 0; q < chart.vertices.size(); ++q) {
    result.vertices.push_back(chart.vertices[q]);
    result.values.push_back(chart.map[q].vertex_value(theta, n));
  }
}

/// The reference direction in chart angles: given, else towards the lowest-numbered seed (or
/// neighbour of a vertex location) off the centre: independent of the stored vertex orders.
double reference_angle(const Field_surface& surface, const Design_element& element, const Surface_location& at,
                       const Element_chart& chart)
{
  if(norm(element.direction) > 0.)
    return chart_angle_of_direction(surface, at, element.direction);
  const bool in_face = at.kind == Surface_location::Kind::FACE;
  const double scale = std::max(surface.mean_edge_length(), 1e-300);
  std::uint32_t best = Field_surface::invalid;
  std::size_t best_q = 0;
  for(std::size_t q = 0; q < chart.vertices.size(); ++q)
    if(chart.distance[q] <= (in_face ? 0 : 1) && std::abs(chart.position[q]) > 1e-9 * scale && chart.vertices[q] < best)
    {
      best = chart.vertices[q];
      best_q = q;
    }
  return best != Field_surface::invalid ? std::arg(chart.position[best_q]) : 0.;
}

/// Automatic size of a singular element: the fewest rings whose outermost ring resolves the winding.
int automatic_rings(const Field_surface& surface, int k_index, int max_rings, double theta_ref,
                    const Element_chart& chart, std::vector<int>& distance_of)
{
  auto chart_angle = [&](std::size_t q) { return std::arg(chart.position[q]) - theta_ref; };
  std::vector<std::size_t> slot(surface.number_of_vertices(), 0);
  for(std::size_t q = 0; q < chart.vertices.size(); ++q) {
    distance_of[chart.vertices[q]] = chart.distance[q];
    slot[chart.vertices[q]] = q;
  }
  int rings = 1;
  for(; rings < max_rings; ++rings) {
    double worst = 0.;
    bool grew = false;
    for(std::size_t q = 0; q < chart.vertices.size(); ++q) {
      if(chart.distance[q] != rings)
        continue;
      grew = true;
      const std::uint32_t v = chart.vertices[q];
      for(auto it = surface.vertex_edges_begin(v); it != surface.vertex_edges_end(v); ++it) {
        const auto& ends = surface.edge_vertices(*it);
        const std::uint32_t w = ends[0] == v ? ends[1] : ends[0];
        if(distance_of[w] == rings)
          worst = std::max(worst, std::abs(wrap_to_pi(chart_angle(slot[w]) - chart_angle(q))));
      }
    }
    if(!grew || worst * std::abs(k_index) < singular_ring_resolution)
      break;
  }
  for(std::uint32_t v : chart.vertices)
    distance_of[v] = -1;
  return rings;
}

/// a singular element of index k/N: the winding direction field θ_ref + k·(chart angle)/N
void singular_values(const Field_surface& surface, int n, const Design_element& element, const Surface_location& at,
                     std::vector<int>& distance_of, Element_values& result)
{
  const int k_index = element.index_numerator;
  const double scale = std::max(surface.mean_edge_length(), 1e-300);
  const int max_rings = element.rings >= 0 ? std::max(1, element.rings) : max_singular_rings;
  Element_chart chart;
  build_chart(surface, at, max_rings, distance_of, chart);
  const double theta_ref = reference_angle(surface, element, at, chart);
  auto chart_angle = [&](std::size_t q) { return std::arg(chart.position[q]) - theta_ref; };
  const int rings =
      element.rings < 0 ? automatic_rings(surface, k_index, max_rings, theta_ref, chart, distance_of) : max_rings;
  for(std::size_t q = 0; q < chart.vertices.size(); ++q) {
    if(chart.distance[q] > rings || !(std::abs(chart.position[q]) > 1e-9 * scale))
      continue; // outside the chosen rings, or the centre itself (left free)
    const double theta = theta_ref + k_index * chart_angle(q) / n;
    result.vertices.push_back(chart.vertices[q]);
    result.values.push_back(chart.map[q].vertex_value(theta, n));
  }
}

} // namespace

Error_code add_design_elements(const Field_surface& surface, int n, const std::vector<Design_element>& elements,
                               Field_constraints& constraints,
                               std::vector<std::vector<std::uint32_t>>& element_vertices, Error_detail* detail)
{
  element_vertices.assign(elements.size(), {});
  std::vector<int> distance_of(surface.number_of_vertices(), -1);
  for(std::size_t index = 0; index < elements.size(); ++index) {
    const Design_element& element = elements[index];
    std::array<double, 3> bary;
    if(const Error_code code = check_element(surface, element, "design element " + std::to_string(index), bary, detail);
       code != Error_code::OK)
      return code;
    const Surface_location at{element.location.kind, element.location.index, bary};
    Element_values result;
    if(element.kind == Design_element_kind::SINGULAR)
      singular_values(surface, n, element, at, distance_of, result);
    else
      regular_values(surface, n, element, at, distance_of, result);
    // Overlapping elements add up, as Palacios–Zhang sum their basis fields.
    for(std::size_t q = 0; q < result.vertices.size(); ++q) {
      const std::uint32_t v = result.vertices[q];
      if(element.weight == 0.) {
        constraints.hard_value[v] =
            constraints.is_hard[v] ? constraints.hard_value[v] + result.values[q] : result.values[q];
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
