// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "design/assembly.h"

#include "design/design_graph.h"
#include "design/placement.h"
#include "internal/geometry.h"

#include <ReSy/surface/Soup_connectivity.h>

#include <algorithm>
#include <cmath>

namespace ReSy {
namespace design_internal {

namespace {

// the loop resampled at `n` points evenly spaced in its index parameter
std::vector<Point_3d> resample(const std::vector<Point_3d>& loop, std::size_t n)
{
  const std::size_t m = loop.size();
  std::vector<Point_3d> out(n);
  for(std::size_t k = 0; k < n; ++k) {
    const double x = static_cast<double>(k) * m / n;
    const std::size_t i = static_cast<std::size_t>(x) % m;
    out[k] = internal::lerp(loop[i], loop[(i + 1) % m], x - std::floor(x));
  }
  return out;
}

Point_3d mirror(const Point_3d& p, const Point_3d& c, const Point_3d& unit_normal)
{
  const double d = internal::dot(internal::sub(p, c), unit_normal);
  return internal::sub(p, internal::scale(unit_normal, 2. * d));
}

} // namespace

void start_assembly(const Surface& surface, const Triangle_soup* cut, const std::vector<std::uint8_t>& keep,
                    const Design_options& options, Assembly& assembly, Design_report& report)
{
  assembly = Assembly();
  assembly.soup.points = cut ? cut->points : surface.points();
  const auto& triangles = cut ? cut->triangles : surface.triangles();
  std::vector<std::uint8_t> allowed_input(surface.number_of_faces(), 0);
  for(std::uint32_t f : options.allowed_faces)
    if(f < allowed_input.size())
      allowed_input[f] = 1;
  if(options.count_self_intersections || options.control) {
    find_intersecting_pairs(surface.points(), surface.triangles(), assembly.input_pairs);
    report.self_intersecting_pairs_before = static_cast<long>(assembly.input_pairs.size());
    for(const auto& q : assembly.input_pairs)
      allowed_input[q.first] = allowed_input[q.second] = 1;
  }
  for(std::size_t f = 0; f < triangles.size(); ++f)
    if(keep[f]) {
      assembly.soup.triangles.push_back(triangles[f]);
      assembly.allowed.push_back(allowed_input[f]);
    }
}

void append_new_triangles(Assembly& assembly, const std::vector<Triangle_indices>& triangles)
{
  for(const auto& t : triangles) {
    assembly.soup.triangles.push_back(t);
    assembly.allowed.push_back(1);
  }
}

void zip_rings(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b,
               std::vector<Triangle_indices>& out)
{
  const std::size_t p = a.size(), q = b.size();
  std::size_t i = 0, j = 0;
  while(i < p || j < q) {
    // advance on a while its next parameter (i+1)/p comes before b's next (j+1)/q (exact integers)
    if(j == q || (i < p && (i + 1) * q < (j + 1) * p)) {
      out.push_back({a[i % p], b[j % q], a[(i + 1) % p]});
      ++i;
    } else {
      out.push_back({a[i % p], b[j % q], b[(j + 1) % q]});
      ++j;
    }
  }
}

std::size_t part_boundary_size(Part_kind kind, std::size_t m)
{
  // The disk is cheap at any count (its rings are bounded); the other parts are built with a
  // boundary of at most 64 vertices and joined to longer loops by a ring of triangles.
  if(kind == Part_kind::DISK)
    return m;
  return std::min<std::size_t>(m, 64);
}

void place_part(const Canonical_part& part, const std::vector<std::uint32_t>& loop, const Point_3d& away,
                Gluing_direction direction, double flatten, Assembly& assembly, Design_report& report)
{
  const std::size_t m = loop.size(), m0 = part.boundary.size();
  std::vector<Point_3d> target(m);
  for(std::size_t i = 0; i < m; ++i)
    target[i] = assembly.soup.points[loop[i]];
  const std::vector<Point_3d> fitted_to = m0 == m ? target : resample(target, m0);
  Point_3d loop_center, normal;
  polygon_plane(target, loop_center, normal);
  if(!internal::normalize(normal))
    normal = {0., 0., 1.};
  if(internal::dot(internal::sub(away, loop_center), normal) < 0.)
    normal = internal::scale(normal, -1.);

  std::vector<Point_3d> points = part.soup.points;
  const int wanted = direction == Gluing_direction::FORWARD ? 1 : direction == Gluing_direction::BACKWARD ? -1 : 0;
  auto fit_now = [&]() {
    std::vector<Point_3d> boundary(m0);
    for(std::size_t k = 0; k < m0; ++k)
      boundary[k] = points[part.boundary[k]];
    return fit_boundary(boundary, fitted_to, wanted);
  };
  Boundary_fit fit = fit_now();
  Point_3d centroid{0., 0., 0.};
  for(const auto& p : points)
    centroid = internal::add(centroid, internal::scale(p, 1. / points.size()));
  if(internal::dot(internal::sub(fit.transform.apply(centroid), loop_center), normal) < 0.) {
    std::vector<Point_3d> boundary(m0);
    for(std::size_t k = 0; k < m0; ++k)
      boundary[k] = points[part.boundary[k]];
    Point_3d c, n;
    polygon_plane(boundary, c, n);
    if(internal::normalize(n)) {
      for(auto& p : points)
        p = mirror(p, c, n);
      fit = fit_now();
      report.placement_mirrored = true;
    }
  }
  double edge = 0.;
  for(std::size_t i = 0; i < m; ++i)
    edge += internal::distance(target[i], target[(i + 1) % m]) / m;
  const Point_3d lift = m0 < m ? internal::scale(normal, edge) : Point_3d{0., 0., 0.};

  // Glue by index: part boundary vertex sigma(i) = shift + direction i becomes loop vertex i.
  std::vector<std::uint32_t> id(points.size(), invalid);
  std::vector<std::uint32_t> ring(m0);
  for(std::size_t i = 0; i < m0; ++i) {
    const std::size_t k = fit.direction > 0 ? (fit.shift + i) % m0 : (fit.shift + m0 - i) % m0;
    if(m0 == m)
      id[part.boundary[k]] = loop[i];
    ring[i] = part.boundary[k];
  }
  std::vector<std::uint32_t> moving;
  for(std::size_t k = 0; k < points.size(); ++k)
    if(id[k] == invalid) {
      id[k] = static_cast<std::uint32_t>(assembly.soup.points.size());
      assembly.soup.points.push_back(internal::add(fit.transform.apply(points[k]), lift));
      moving.push_back(id[k]);
    }
  std::vector<Triangle_indices> added;
  for(const auto& t : part.soup.triangles)
    added.push_back({id[t[0]], id[t[1]], id[t[2]]});
  for(auto& r : ring)
    r = id[r];
  if(m0 < m)
    zip_rings(loop, ring, added);
  append_new_triangles(assembly, added);
  report.added_faces += added.size();
  assembly.collar_seeds.insert(assembly.collar_seeds.end(), loop.begin(), loop.end());
  if(m0 < m)
    assembly.collar_seeds.insert(assembly.collar_seeds.end(), ring.begin(), ring.end());
  report.placement_shift = fit.shift;
  report.placement_reversed = fit.direction < 0;
  report.placement_rms = fit.rms;
  report.placement_scale = fit.transform.scale;

  for(std::uint32_t v : moving) {
    Point_3d& p = assembly.soup.points[v];
    const double d = internal::dot(internal::sub(p, loop_center), normal);
    p = internal::sub(p, internal::scale(normal, (1. - flatten) * d));
  }
}

Error_code build_with_control(const Assembly_builder& build, const Design_options& options, Design_report& report,
                              Triangle_soup& result, Error_detail* detail)
{
  const Design_report start = report;
  double flatten = 1.;
  for(int h = 0;; ++h) {
    Assembly assembly;
    Design_report attempt = start;
    if(const Error_code status = build(flatten, assembly, attempt); status != Error_code::OK)
      return internal::fail(status, detail, "the parts could not be built");
    attempt.placement_halvings = h;
    Triangle_soup out;
    if(const Error_code status = finish_assembly(assembly, options, attempt, out, detail); status != Error_code::OK)
      return status;
    if(!options.control || attempt.pairs_outside_allowed == 0) {
      report = std::move(attempt);
      result = std::move(out);
      return Error_code::OK;
    }
    if(h == options.max_halvings)
      return internal::fail(Error_code::ERROR_NOT_CONVERGED, detail,
                            "control: " + std::to_string(attempt.pairs_outside_allowed) +
                                " intersecting pairs outside the allowed set remain after " + std::to_string(h) +
                                " flattenings of the part");
    flatten *= 0.5;
  }
}

Error_code finish_assembly(Assembly& assembly, const Design_options& options, Design_report& report,
                           Triangle_soup& result, Error_detail* detail)
{
  Triangle_soup& soup = assembly.soup;
  {
    const Soup_connectivity connectivity(soup);
    const Vertex_graph graph(connectivity, soup.points.size());
    const auto ring = vertex_ring_distance(graph, assembly.collar_seeds,
                                           static_cast<std::uint32_t>(std::max(0, options.collar_rings)));
    std::vector<std::uint8_t> movable(soup.points.size(), 0);
    for(std::size_t v = 0; v < movable.size(); ++v)
      if(ring[v] != invalid) {
        movable[v] = 1;
        ++report.collar_vertices;
      }
    const Relax_result relax =
        relax_vertices(soup, movable, std::max(0, options.relaxation_iterations), options.relaxation_step,
                       options.control ? &assembly.allowed : nullptr, options.max_halvings);
    report.relaxation_iterations = relax.iterations;
    report.relaxation_halvings = relax.halvings;
    report.relaxation_rejected = relax.rejected;
  }
  if(options.count_self_intersections || options.control) {
    std::vector<Face_pair> pairs;
    find_intersecting_pairs(soup.points, soup.triangles, pairs);
    report.self_intersecting_pairs_after = static_cast<long>(pairs.size());
    report.pairs_outside_allowed = static_cast<long>(count_pairs_outside(pairs, assembly.allowed));
  }
  compact_points(soup);
  report.after = compute_topology_report(soup);
  const bool chi_ok = report.after.euler_characteristic == report.expected_euler_characteristic;
  const bool orientable_ok =
      report.expected_orientable == Tristate::UNKNOWN || report.after.orientable == report.expected_orientable;
  if(!chi_ok || !orientable_ok)
    return internal::fail(
        Error_code::ERROR_INVALID_ARGUMENT, detail,
        "internal error: the result has Euler characteristic " + std::to_string(report.after.euler_characteristic) +
            " (expected " + std::to_string(report.expected_euler_characteristic) + ") and is " +
            (report.after.orientable == Tristate::YES ? "orientable" : "not orientable") + "; nothing was written");
  result = std::move(soup);
  return Error_code::OK;
}

Point_3d centroid_of_faces(const Surface& surface, const std::vector<std::uint8_t>& faces)
{
  Point_3d c{0., 0., 0.};
  double n = 0.;
  for(std::size_t f = 0; f < faces.size(); ++f)
    if(faces[f])
      for(auto v : surface.triangles()[f]) {
        c = internal::add(c, surface.points()[v]);
        n += 1.;
      }
  return n > 0. ? internal::scale(c, 1. / n) : c;
}

Topology_report topology_of_faces(const Surface& surface, const std::vector<std::uint8_t>& faces)
{
  Triangle_soup soup;
  soup.points = surface.points();
  for(std::size_t f = 0; f < faces.size(); ++f)
    if(faces[f])
      soup.triangles.push_back(surface.triangles()[f]);
  compact_points(soup);
  return compute_topology_report(soup);
}

} // namespace design_internal
} // namespace ReSy
