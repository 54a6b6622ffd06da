// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/cover/Branched_cover.h>

#include "cover/cover_base.h"
#include "internal/Union_find.h"
#include "internal/geometry.h"

#include <algorithm>
#include <numeric>
#include <string>

namespace ReSy {

namespace {

// the local index (0, 1, 2) of vertex v in triangle t
std::uint32_t local_index(const Triangle_indices& t, std::uint32_t v) { return t[0] == v ? 0u : (t[1] == v ? 1u : 2u); }

Error_code check_inputs(const Surface& surface, const Corner_geometry& geometry, const Face_matchings& m,
                        Error_detail* detail)
{
  if(const Error_code code = surface.check(Surface_requirements::manifold(), detail); code != Error_code::OK)
    return code;
  if(m.n < 1 || m.face_angle.size() != surface.number_of_faces() || m.matching.size() != surface.number_of_edges() ||
     m.vertex_numerator.size() != surface.number_of_vertices())
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the face matchings do not belong to this surface");
  if(geometry.corners.size() != surface.number_of_faces())
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          std::to_string(geometry.corners.size()) + " corner triples for " +
                              std::to_string(surface.number_of_faces()) + " triangles");
  return check_corner_geometry(surface, geometry, 1e-9, detail);
}

// glues the corners (from, j, v) and (to, σ(j), v) across every interior edge; writes the cover
// vertex of every corner 3(N f + j) + k
std::size_t glue_corners(const Surface& surface, const Face_matchings& m, std::vector<std::uint32_t>& vertex_of_corner)
{
  const int n = m.n;
  const Soup_connectivity& connectivity = surface.connectivity();
  internal::Union_find corners(3 * static_cast<std::size_t>(n) * surface.number_of_faces());
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
    if(connectivity.edge_degree(e) != 2)
      continue;
    const std::uint32_t f = m.edge_from[e], g = m.edge_to[e];
    const Triangle_indices& tf = surface.triangles()[f];
    const Triangle_indices& tg = surface.triangles()[g];
    const auto ends = connectivity.edge_vertices(e);
    for(std::uint32_t v : {ends.first, ends.second}) {
      const std::uint32_t kf = local_index(tf, v), kg = local_index(tg, v);
      for(int j = 0; j < n; ++j) {
        const std::uint32_t a = 3 * (n * f + j) + kf;
        const std::uint32_t b = 3 * (n * g + apply(m.matching[e], j, n)) + kg;
        corners.unite(a, b);
      }
    }
  }
  return corners.compact(vertex_of_corner);
}

// the first base edge whose N cover edges do not join N different pairs of cover vertices
std::uint32_t first_collapsed_edge(const Surface& surface, int n, const std::vector<std::uint32_t>& vertex_of_corner)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs(n);
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
    const std::uint32_t side = connectivity.sides_begin(e)[0], f = side / 3, k = side % 3;
    for(int j = 0; j < n; ++j) {
      const std::uint32_t a = vertex_of_corner[3 * (n * f + j) + k],
                          b = vertex_of_corner[3 * (n * f + j) + (k + 1) % 3];
      pairs[j] = {std::min(a, b), std::max(a, b)};
    }
    std::sort(pairs.begin(), pairs.end());
    if(std::adjacent_find(pairs.begin(), pairs.end()) != pairs.end())
      return e;
  }
  return Cover_base::invalid;
}

long gcd_with(long k, long n) { return std::gcd(k < 0 ? -k : k, n); }

} // namespace

Riemann_hurwitz predict_riemann_hurwitz(const Surface& surface, const Face_matchings& m)
{
  Riemann_hurwitz rh;
  const std::vector<std::uint8_t> on_boundary = internal::boundary_vertices(surface);
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v)
    if(surface.number_of_fans(v) > 0 && !on_boundary[v]) {
      const long b = m.n - gcd_with(m.vertex_numerator[v], m.n);
      rh.branching += b;
      rh.branch_points += b > 0 ? 1 : 0;
    }
  rh.predicted = m.n * m.euler_characteristic - rh.branching;
  return rh;
}

Error_code compute_branched_cover(const std::shared_ptr<const Surface>& surface, const Corner_geometry& geometry,
                                  const Face_matchings& matchings, Branched_cover& cover, const Cover_options& options,
                                  Error_detail* detail)
{
  cover = Branched_cover();
  if(!surface)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "no surface");
  if(const Error_code code = check_inputs(*surface, geometry, matchings, detail); code != Error_code::OK)
    return code;
  const std::vector<std::uint32_t> split = options.refine_adjacent_branch_points
                                               ? internal::edges_between_branch_points(*surface, matchings)
                                               : std::vector<std::uint32_t>();
  Cover_base base;
  if(const Error_code code = internal::make_cover_base(surface, geometry, matchings, split, base, detail);
     code != Error_code::OK)
    return code;
  const Surface& s = *base.surface;
  const Face_matchings& m = base.matchings;
  const int n = m.n;
  std::vector<std::uint32_t> vertex_of_corner;
  const std::size_t vertices = glue_corners(s, m, vertex_of_corner);
  if(const std::uint32_t e = first_collapsed_edge(s, n, vertex_of_corner); e != Cover_base::invalid) {
    const auto ends = s.connectivity().edge_vertices(e);
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the branch points " + std::to_string(ends.first) + " and " + std::to_string(ends.second) +
                              " share edge " + std::to_string(e) +
                              ": its cover edges join the same cover vertices, so the cover is no simplicial complex "
                              "(allow the refinement of edges between branch points)");
  }
  const std::size_t F = s.number_of_faces();
  cover.n = n;
  cover.soup.points.resize(vertices);
  cover.base_vertex.assign(vertices, Cover_base::invalid);
  cover.soup.triangles.resize(F * n);
  cover.base_face.resize(F * n);
  cover.sheet.resize(F * n);
  cover.direction.resize(F * n);
  for(std::uint32_t f = 0; f < F; ++f)
    for(int j = 0; j < n; ++j) {
      const std::uint32_t c = n * f + j;
      for(int k = 0; k < 3; ++k) {
        const std::uint32_t w = vertex_of_corner[3 * c + k];
        cover.soup.triangles[c][k] = w;
        cover.base_vertex[w] = s.triangles()[f][k];
        cover.soup.points[w] = s.points()[s.triangles()[f][k]];
      }
      cover.base_face[c] = f;
      cover.sheet[c] = static_cast<std::uint32_t>(j);
      cover.direction[c] = face_frame_direction(base.geometry, f, m.face_angle[f] + internal::two_pi * j / n);
    }
  if(const Error_code code = make_surface(cover.soup, cover.surface, Surface_requirements(), detail);
     code != Error_code::OK)
    return code;
  cover.topology = compute_topology_report(*cover.surface);
  Riemann_hurwitz& rh = cover.riemann_hurwitz;
  rh = predict_riemann_hurwitz(s, m);
  rh.measured = cover.topology.euler_characteristic;
  rh.holds = rh.predicted == rh.measured;
  // lifts: gcd(k, N) over an interior vertex, N over a boundary vertex
  std::vector<std::uint32_t> lifts(s.number_of_vertices(), 0);
  for(std::uint32_t w = 0; w < vertices; ++w)
    ++lifts[cover.base_vertex[w]];
  const std::vector<std::uint8_t> on_boundary = internal::boundary_vertices(s);
  rh.lifts_hold = true;
  for(std::uint32_t v = 0; v < s.number_of_vertices(); ++v)
    if(s.number_of_fans(v) > 0)
      rh.lifts_hold = rh.lifts_hold &&
                      lifts[v] == static_cast<std::uint32_t>(on_boundary[v] ? n : gcd_with(m.vertex_numerator[v], n));
  cover.base = std::move(base);
  return Error_code::OK;
}

Error_code compute_branched_cover(const std::shared_ptr<const Surface>& surface, const Face_matchings& matchings,
                                  Branched_cover& cover, const Cover_options& options, Error_detail* detail)
{
  if(!surface)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "no surface");
  return compute_branched_cover(surface, corner_geometry(*surface), matchings, cover, options, detail);
}

} // namespace ReSy
