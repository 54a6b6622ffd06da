// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/curvature_directions.h>

#include <ReSy/surface/Orientation_double_cover.h>

#include "internal/geometry.h"

#include <CGAL/Eigen_svd.h>
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>

namespace ReSy {

namespace {

/// The one-ring neighbours of every used base vertex, read from the one-ring of its frame's lift in
/// the double cover (a `CGAL::Surface_mesh`), ordered by edge index; CSR over base vertices.
struct One_rings
{
  std::vector<std::uint32_t> offsets{0};
  std::vector<std::uint32_t> neighbours;

  explicit One_rings(const Field_surface& surface)
  {
    const Orientation_double_cover& cover = surface.surface().double_cover();
    const Orientation_double_cover::Mesh& mesh = cover.cover();
    const auto base_vertex = cover.base_vertex_map();
    const auto base_side = cover.base_side_map();
    const Soup_connectivity& connectivity = surface.surface().connectivity();
    const std::size_t V = surface.number_of_vertices();
    offsets.assign(V + 1, 0);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> ring; // (edge, neighbour)
    for(std::uint32_t v = 0; v < V; ++v) {
      if(surface.is_used_vertex(v)) {
        ring.clear();
        const Orientation_double_cover::vertex_descriptor lift(surface.vertex_lift(v));
        for(const auto h : CGAL::halfedges_around_target(mesh.halfedge(lift), mesh))
          ring.emplace_back(connectivity.edge_of_side(base_side[h]), base_vertex[mesh.source(h)]);
        std::sort(ring.begin(), ring.end());
        for(const auto& [e, b] : ring)
          neighbours.push_back(b);
      }
      offsets[v + 1] = static_cast<std::uint32_t>(neighbours.size());
    }
  }
};

} // namespace

Vector_3d vertex_lift_normal(const Field_surface& surface, std::uint32_t v)
{
  Vector_3d n{0., 0., 0.};
  for(auto it = surface.fan_begin(v); it != surface.fan_end(v); ++it) {
    const std::uint32_t c = *it;
    const double w = surface.corner_angle(c) * surface.corner_orientation(c);
    n = internal::add(n, internal::scale(surface.face_normal(Field_surface::corner_face(c)), w));
  }
  if(!internal::normalize(n))
    return {0., 0., 0.};
  return n;
}

Error_code estimate_principal_curvatures(const Field_surface& surface, const Curvature_options& options,
                                         std::vector<Principal_curvatures>& curvatures, Error_detail* detail)
{
  curvatures.clear();
  if(options.degree < 1 || options.degree > 4)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the jet degree must be between 1 and 4");
  if(options.min_rings < 1 || options.max_rings < options.min_rings || options.max_rings > 64)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the rings must satisfy 1 <= min_rings <= max_rings <= 64");
  using Kernel = CGAL::Simple_cartesian<double>;
  using Fitting = CGAL::Monge_via_jet_fitting<Kernel, CGAL::Simple_cartesian<double>, CGAL::Eigen_svd>;
  const int d = options.degree;
  const std::size_t coefficients = static_cast<std::size_t>((d + 1) * (d + 2) / 2);
  const std::size_t needed =
      options.min_points > 0 ? std::max(options.min_points, coefficients) : std::max<std::size_t>(12, 2 * coefficients);
  const std::size_t V = surface.number_of_vertices();
  // The fit runs on the normalized points (exact power-of-two scaling, see Surface), curvatures are
  // converted back to the units of the stored points.
  const auto& points = surface.surface().normalized_points();
  const int exponent = surface.surface().scale_exponent();
  curvatures.assign(V, Principal_curvatures());
  // Ring gathering by breadth-first search over the cover's one-rings, with a per-vertex stamp.
  const One_rings rings_of(surface);
  std::vector<std::uint32_t> stamp(V, Field_surface::invalid);
  std::vector<std::uint32_t> ring, next, gathered;
  std::vector<Kernel::Point_3> sample;
  for(std::uint32_t v = 0; v < V; ++v) {
    if(!surface.is_used_vertex(v))
      continue;
    gathered.assign(1, v);
    ring.assign(1, v);
    stamp[v] = v;
    int rings = 0;
    while(rings < options.max_rings && (rings < options.min_rings || gathered.size() < needed) && !ring.empty()) {
      next.clear();
      for(std::uint32_t a : ring)
        for(std::uint32_t i = rings_of.offsets[a]; i < rings_of.offsets[a + 1]; ++i) {
          const std::uint32_t b = rings_of.neighbours[i];
          if(stamp[b] != v) {
            stamp[b] = v;
            next.push_back(b);
            gathered.push_back(b);
          }
        }
      ring.swap(next);
      ++rings;
    }
    Principal_curvatures& out = curvatures[v];
    out.points = gathered.size();
    out.rings = rings;
    if(gathered.size() < coefficients)
      continue;
    sample.clear();
    for(std::uint32_t a : gathered) // the vertex first: it is the origin of the fit
      sample.emplace_back(points[a][0], points[a][1], points[a][2]);
    Fitting fitting;
    const Fitting::Monge_form form =
        fitting(sample.begin(), sample.end(), static_cast<std::size_t>(d), static_cast<std::size_t>(std::min(d, 2)));
    if(d < 2 || form.coefficients().size() < 2)
      continue;
    Fitting::Monge_form oriented = form;
    Vector_3d normal = vertex_lift_normal(surface, v);
    if(internal::norm(normal) > 0.)
      oriented.comply_wrt_given_normal(Kernel::Vector_3(normal[0], normal[1], normal[2]));
    const auto n = oriented.normal_direction();
    const auto d1 = oriented.maximal_principal_direction();
    const auto d2 = oriented.minimal_principal_direction();
    out.k_max = std::ldexp(oriented.principal_curvatures(0), -exponent);
    out.k_min = std::ldexp(oriented.principal_curvatures(1), -exponent);
    out.normal = {n.x(), n.y(), n.z()};
    out.d_max = {d1.x(), d1.y(), d1.z()};
    out.d_min = {d2.x(), d2.y(), d2.z()};
    out.valid = std::isfinite(out.k_max) && std::isfinite(out.k_min) && internal::norm(out.d_max) > 0.5 &&
                internal::norm(out.d_min) > 0.5 && std::isfinite(internal::norm(out.normal));
    if(out.valid && out.k_max < out.k_min) {
      std::swap(out.k_max, out.k_min);
      std::swap(out.d_max, out.d_min);
    }
  }
  return Error_code::OK;
}

} // namespace ReSy
