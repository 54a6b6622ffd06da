// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "cover/cover_base.h"

#include "internal/geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>

namespace ReSy {
namespace internal {

std::vector<std::uint32_t> edges_between_branch_points(const Surface& surface, const Face_matchings& matchings)
{
  std::vector<std::uint32_t> out;
  const Soup_connectivity& connectivity = surface.connectivity();
  const int n = matchings.n;
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
    const auto ends = connectivity.edge_vertices(e);
    if(matchings.vertex_numerator[ends.first] % n != 0 && matchings.vertex_numerator[ends.second] % n != 0)
      out.push_back(e);
  }
  return out;
}

std::vector<std::uint8_t> boundary_vertices(const Surface& surface)
{
  std::vector<std::uint8_t> out(surface.number_of_vertices(), 0);
  const Soup_connectivity& connectivity = surface.connectivity();
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e)
    if(connectivity.is_boundary_edge(e)) {
      out[connectivity.edge_vertices(e).first] = 1;
      out[connectivity.edge_vertices(e).second] = 1;
    }
  return out;
}

namespace {

// the children of one face in local indices: 0, 1, 2 its stored vertices, 3 + k the midpoint of
// side k (v_k -> v_{k+1}); every child keeps the parent's cyclic order
std::vector<std::array<int, 3>> children_of(const std::array<bool, 3>& marked)
{
  const int count = int(marked[0]) + int(marked[1]) + int(marked[2]);
  if(count == 0)
    return {{{0, 1, 2}}};
  if(count == 3)
    return {{{0, 3, 5}}, {{3, 1, 4}}, {{5, 4, 2}}, {{3, 4, 5}}};
  for(int k = 0; k < 3; ++k) {
    const int a = k, b = (k + 1) % 3, c = (k + 2) % 3;
    if(count == 1 && marked[k])
      return {{{a, 3 + k, c}}, {{3 + k, b, c}}};
    if(count == 2 && marked[k] && marked[b]) // sides k (a b) and k+1 (b c); m1 = 3 + k, m2 = 3 + b
      return {{{3 + k, b, 3 + b}}, {{a, 3 + k, 3 + b}}, {{a, 3 + b, c}}};
  }
  return {};
}

Point_3d midpoint(const Point_3d& a, const Point_3d& b)
{
  return {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
}

// the angle of the 3D direction `d` in the face frame of triangle `f` of `geometry`
double frame_angle(const Corner_geometry& geometry, std::uint32_t f, const Vector_3d& d)
{
  const Vector_3d e1 = face_frame_direction(geometry, f, 0.), e2 = face_frame_direction(geometry, f, pi / 2);
  return std::atan2(dot(d, e2), dot(d, e1));
}

} // namespace

Error_code make_cover_base(const std::shared_ptr<const Surface>& surface, const Corner_geometry& geometry,
                           const Face_matchings& matchings, const std::vector<std::uint32_t>& split, Cover_base& base,
                           Error_detail* detail)
{
  base = Cover_base();
  const std::size_t F = surface->number_of_faces(), V = surface->number_of_vertices();
  if(split.empty()) {
    base.surface = surface;
    base.geometry = geometry;
    base.matchings = matchings;
    base.input_face.resize(F);
    std::iota(base.input_face.begin(), base.input_face.end(), 0u);
    base.input_vertex.resize(V);
    std::iota(base.input_vertex.begin(), base.input_vertex.end(), 0u);
    return Error_code::OK;
  }
  const Soup_connectivity& connectivity = surface->connectivity();
  std::vector<std::uint32_t> midpoint_of(surface->number_of_edges(), Cover_base::invalid);
  Triangle_soup soup;
  soup.points = surface->points();
  for(std::uint32_t e : split) {
    midpoint_of[e] = static_cast<std::uint32_t>(soup.points.size());
    const auto ends = connectivity.edge_vertices(e);
    soup.points.push_back(midpoint(surface->points()[ends.first], surface->points()[ends.second]));
  }
  soup.triangles = surface->triangles();
  Corner_geometry refined = geometry;
  base.input_face.resize(F);
  std::iota(base.input_face.begin(), base.input_face.end(), 0u);
  std::vector<Vector_3d> parent_direction(F);
  for(std::uint32_t f = 0; f < F; ++f) {
    parent_direction[f] = face_frame_direction(geometry, f, matchings.face_angle[f]);
    std::array<bool, 3> marked{};
    std::array<std::uint32_t, 6> vertex{};
    std::array<Point_3d, 6> corner{};
    for(int k = 0; k < 3; ++k) {
      const std::uint32_t e = connectivity.edge_of_side(3 * f + k);
      marked[k] = midpoint_of[e] != Cover_base::invalid;
      vertex[k] = surface->triangles()[f][k];
      corner[k] = geometry.corners[f][k];
      vertex[3 + k] = marked[k] ? midpoint_of[e] : Cover_base::invalid;
      corner[3 + k] = midpoint(geometry.corners[f][k], geometry.corners[f][(k + 1) % 3]);
    }
    const auto children = children_of(marked);
    for(std::size_t c = 0; c < children.size(); ++c) {
      const Triangle_indices t{vertex[children[c][0]], vertex[children[c][1]], vertex[children[c][2]]};
      const std::array<Point_3d, 3> p{corner[children[c][0]], corner[children[c][1]], corner[children[c][2]]};
      if(c == 0) {
        soup.triangles[f] = t;
        refined.corners[f] = p;
      } else {
        soup.triangles.push_back(t);
        refined.corners.push_back(p);
        base.input_face.push_back(f);
      }
    }
  }
  std::shared_ptr<const Surface> refined_surface;
  if(const Error_code code = make_surface(std::move(soup), refined_surface, Surface_requirements::manifold(), detail);
     code != Error_code::OK)
    return code;
  const int n = matchings.n;
  std::vector<std::complex<double>> values(refined_surface->number_of_faces());
  for(std::uint32_t f = 0; f < values.size(); ++f)
    values[f] = std::polar(1., n * frame_angle(refined, f, parent_direction[base.input_face[f]]));
  if(const Error_code code = compute_face_matchings(*refined_surface, refined, n, values, base.matchings, detail);
     code != Error_code::OK)
    return code;
  for(std::uint32_t v = 0; v < refined_surface->number_of_vertices(); ++v)
    if(base.matchings.vertex_numerator[v] != (v < V ? matchings.vertex_numerator[v] : 0))
      return fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                  "refining the edges between branch points changed the index of vertex " + std::to_string(v) +
                      " from " + std::to_string(v < V ? matchings.vertex_numerator[v] : 0) + "/" + std::to_string(n) +
                      " to " + std::to_string(base.matchings.vertex_numerator[v]) + "/" + std::to_string(n));
  base.input_vertex.assign(refined_surface->number_of_vertices(), Cover_base::invalid);
  std::iota(base.input_vertex.begin(), base.input_vertex.begin() + V, 0u);
  base.surface = std::move(refined_surface);
  base.geometry = std::move(refined);
  base.split_edges = split.size();
  return Error_code::OK;
}

} // namespace internal
} // namespace ReSy
