// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/design/Edge_loop.h>

#include <ReSy/surface/Surface.h>

#include "design/design_graph.h"
#include "design/loop_analysis.h"
#include "internal/Union_find.h"
#include "internal/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace ReSy {

using design_internal::invalid;
using design_internal::Vertex_graph;

const char* loop_kind_name(Loop_kind kind)
{
  switch(kind) {
  case Loop_kind::ONE_SIDED: return "one-sided";
  case Loop_kind::TWO_SIDED_NON_SEPARATING: return "two-sided non-separating";
  case Loop_kind::SEPARATING: return "separating";
  }
  return "unknown";
}

Error_code check_loop(const Surface& surface, const Edge_loop& loop, Error_detail* detail)
{
  const auto& ids = loop.vertices;
  const std::size_t V = surface.number_of_vertices();
  if(ids.size() < 3)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "a loop needs at least 3 vertices, this one has " + std::to_string(ids.size()));
  std::vector<std::uint8_t> seen(V, 0);
  for(std::uint32_t v : ids) {
    if(v >= V)
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "vertex " + std::to_string(v) + " is out of range (the mesh has " + std::to_string(V) +
                                ")");
    if(seen[v])
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "the path visits vertex " + std::to_string(v) + " twice (not a simple loop)");
    seen[v] = 1;
  }
  const Soup_connectivity& connectivity = surface.connectivity();
  const Vertex_graph graph(connectivity, V);
  const auto rim = design_internal::vertices_on_boundary_or_nonmanifold_edges(connectivity, V);
  for(std::size_t i = 0; i < ids.size(); ++i) {
    const std::uint32_t a = ids[i], b = ids[(i + 1) % ids.size()];
    if(rim[a])
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "vertex " + std::to_string(a) +
                                " lies on a boundary or non-manifold edge (a loop must run inside the surface)");
    if(surface.number_of_fans(a) != 1)
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "vertex " + std::to_string(a) + " has " + std::to_string(surface.number_of_fans(a)) +
                                " fans of triangles (a loop needs one)");
    const std::uint32_t e = graph.edge_between(a, b);
    if(e == invalid)
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "vertices " + std::to_string(a) + " and " + std::to_string(b) +
                                " are consecutive but share no edge");
    if(connectivity.edge_degree(e) != 2)
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "the edge " + std::to_string(a) + "-" + std::to_string(b) +
                                " does not have exactly two triangles");
  }
  return Error_code::OK;
}

Error_code make_loop_from_vertices(const Surface& surface, const std::vector<std::uint32_t>& input, Edge_loop& loop,
                                   const Loop_options& options, Loop_build_report* report, Error_detail* detail)
{
  const std::size_t V = surface.number_of_vertices();
  const Soup_connectivity& connectivity = surface.connectivity();
  const Vertex_graph graph(connectivity, V);
  std::vector<std::uint32_t> ids;
  for(std::uint32_t v : input) {
    if(v >= V || graph.degree(v) == 0)
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "vertex " + std::to_string(v) + (v >= V ? " is out of range" : " belongs to no edge"));
    if(ids.empty() || ids.back() != v)
      ids.push_back(v);
  }
  while(ids.size() > 1 && ids.back() == ids.front())
    ids.pop_back();
  if(ids.size() < 2)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "a loop needs at least 2 distinct vertices to join");

  // Blocked: the rim (boundary, non-manifold edges), the path so far and the inputs still to come.
  std::vector<std::uint8_t> blocked = design_internal::vertices_on_boundary_or_nonmanifold_edges(connectivity, V);
  for(std::uint32_t v : ids)
    blocked[v] = 1;
  std::vector<std::uint32_t> path{ids[0]};
  std::size_t joined = 0;
  std::vector<std::uint32_t> segment;
  for(std::size_t k = 0; k < ids.size(); ++k) {
    const std::uint32_t a = ids[k], b = ids[(k + 1) % ids.size()];
    const std::uint32_t e = graph.edge_between(a, b);
    if(e != invalid && connectivity.edge_degree(e) == 2)
      segment = {a, b};
    else if(!options.join_with_shortest_paths)
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "vertices " + std::to_string(a) + " and " + std::to_string(b) +
                                " are consecutive but share no interior edge");
    else {
      if(!design_internal::shortest_edge_path(graph, connectivity, surface.points(), a, b, blocked, segment))
        return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                              "no interior edge path from vertex " + std::to_string(a) + " to " + std::to_string(b) +
                                  " that avoids the loop so far");
      if(segment.size() > 2)
        ++joined;
    }
    for(std::size_t s = 1; s < segment.size(); ++s) {
      path.push_back(segment[s]);
      blocked[segment[s]] = 1;
    }
  }
  path.pop_back(); // the closing segment ends at ids[0]
  Edge_loop result;
  result.vertices = std::move(path);
  if(const Error_code status = check_loop(surface, result, detail); status != Error_code::OK)
    return status;
  loop = std::move(result);
  if(report)
    report->joined_segments = joined;
  return Error_code::OK;
}

Error_code make_loop_from_points(const Surface& surface, const std::vector<Point_3d>& points, Edge_loop& loop,
                                 const Loop_options& options, Loop_build_report* report, Error_detail* detail)
{
  const std::size_t V = surface.number_of_vertices();
  const Vertex_graph graph(surface.connectivity(), V);
  std::vector<std::uint32_t> ids;
  std::vector<double> distances;
  for(std::size_t k = 0; k < points.size(); ++k) {
    const Point_3d& p = points[k];
    if(!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      return internal::fail(Error_code::ERROR_NON_FINITE_COORDINATE, detail,
                            "point " + std::to_string(k) + " is not finite");
    std::uint32_t best = invalid;
    double best_d = std::numeric_limits<double>::infinity();
    for(std::uint32_t v = 0; v < V; ++v)
      if(graph.degree(v) > 0) {
        const double d = internal::distance(p, surface.points()[v]);
        if(d < best_d) {
          best_d = d;
          best = v;
        }
      }
    if(best == invalid)
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the surface has no edge to snap to");
    ids.push_back(best);
    distances.push_back(best_d);
  }
  Loop_build_report local;
  if(const Error_code status = make_loop_from_vertices(surface, ids, loop, options, &local, detail);
     status != Error_code::OK)
    return status;
  if(report) {
    *report = local;
    report->snapped_vertices = ids;
    report->snap_distances = distances;
  }
  return Error_code::OK;
}

namespace design_internal {

namespace {

// The cover halfedge over edge (a, b) that leaves cover vertex `w` (over a).
std::uint32_t halfedge_from(const Surface& surface, const Vertex_graph& graph, std::uint32_t w, std::uint32_t a,
                            std::uint32_t b)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  const Cover_connectivity& cover = surface.cover_connectivity();
  const std::uint32_t e = graph.edge_between(a, b);
  for(const std::uint32_t* s = connectivity.sides_begin(e); s != connectivity.sides_end(e); ++s)
    for(bool reversed : {false, true}) {
      const std::uint32_t h = Surface::cover_halfedge(*s / 3, reversed, *s % 3);
      if(cover.source(h) == w)
        return h;
    }
  return invalid;
}

// The base faces of the lift's arc at a vertex: from cover halfedge `first` (outgoing) turning
// through opposite(prev(h)) until prev(h) == `last` (incoming).
void sweep(const Cover_connectivity& cover, std::uint32_t first, std::uint32_t last, std::vector<std::uint32_t>& faces)
{
  faces.clear();
  std::uint32_t h = first;
  for(std::size_t guard = 0; guard < cover.number_of_halfedges(); ++guard) {
    faces.push_back(Cover_connectivity::base_face(h));
    const std::uint32_t p = Cover_connectivity::prev(h);
    if(p == last)
      return;
    h = cover.opposite(p);
    if(h == invalid)
      return; // not reached for a checked loop (its vertices are interior)
  }
}

} // namespace

void analyze_loop(const Surface& surface, const Edge_loop& loop, Loop_analysis& analysis)
{
  const auto& v = loop.vertices;
  const std::size_t m = v.size();
  const Soup_connectivity& connectivity = surface.connectivity();
  const Cover_connectivity& cover = surface.cover_connectivity();
  const Vertex_graph graph(connectivity, surface.number_of_vertices());
  analysis = Loop_analysis();
  analysis.m = m;

  // The lift: from the lift of v0 in the stored copy of a triangle on the first edge.
  const std::uint32_t side0 = *connectivity.sides_begin(graph.edge_between(v[0], v[1]));
  const std::uint32_t f0 = side0 / 3;
  std::uint32_t k0 = 0;
  while(surface.triangles()[f0][k0] != v[0])
    ++k0;
  const std::uint32_t w0 = surface.corner_lift(3 * f0 + k0, false);
  std::uint32_t w = w0;
  for(std::size_t i = 0; i < 2 * m; ++i) {
    const std::uint32_t h = halfedge_from(surface, graph, w, v[i % m], v[(i + 1) % m]);
    analysis.lift.push_back(h);
    w = cover.target(h);
    if(i + 1 == m && w == w0) {
      analysis.two_sided = true;
      break;
    }
  }
  const std::size_t L = analysis.lift.size();
  analysis.left.resize(m);
  analysis.right.resize(m);
  for(std::size_t i = 0; i < m; ++i) {
    const std::uint32_t out = analysis.lift[i], in = analysis.lift[(i + L - 1) % L];
    sweep(cover, out, in, analysis.left[i]);
    sweep(cover, cover.opposite(in), cover.opposite(out), analysis.right[i]);
  }

  // Components after the cut: faces joined across interior edges that are not on the loop.
  const std::size_t F = surface.number_of_faces();
  std::vector<std::uint8_t> on_loop(connectivity.number_of_edges(), 0);
  for(std::size_t i = 0; i < m; ++i)
    on_loop[graph.edge_between(v[i], v[(i + 1) % m])] = 1;
  internal::Union_find classes(F);
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e)
    if(!on_loop[e] && connectivity.edge_degree(e) == 2)
      classes.unite(*connectivity.sides_begin(e) / 3, *(connectivity.sides_begin(e) + 1) / 3);
  const std::uint32_t component = connectivity.face_component(f0);
  const std::uint32_t left_class = classes.find(analysis.left[0][0]), right_class = classes.find(analysis.right[0][0]);
  analysis.separating = analysis.two_sided && left_class != right_class;

  analysis.face_side.assign(F, 2);
  if(analysis.separating) {
    std::size_t count[2] = {0, 0};
    std::uint32_t lowest[2] = {invalid, invalid};
    for(std::uint32_t f = 0; f < F; ++f) {
      if(connectivity.face_component(f) != component)
        continue;
      const int s = classes.find(f) == left_class ? 0 : 1;
      ++count[s];
      lowest[s] = std::min(lowest[s], f);
    }
    analysis.a_is_left = count[0] < count[1] || (count[0] == count[1] && lowest[0] < lowest[1]);
    for(std::uint32_t f = 0; f < F; ++f)
      if(connectivity.face_component(f) == component)
        analysis.face_side[f] = ((classes.find(f) == left_class) == analysis.a_is_left) ? 0 : 1;
  } else {
    std::uint32_t lowest_left = invalid, lowest_right = invalid;
    for(std::size_t i = 0; i < m; ++i) {
      for(auto f : analysis.left[i])
        lowest_left = std::min(lowest_left, f);
      for(auto f : analysis.right[i])
        lowest_right = std::min(lowest_right, f);
    }
    analysis.a_is_left = !analysis.two_sided || lowest_left < lowest_right;
    for(std::size_t i = 0; i < m; ++i) {
      for(auto f : analysis.left[i])
        analysis.face_side[f] = analysis.a_is_left ? 0 : 1;
      for(auto f : analysis.right[i])
        analysis.face_side[f] = analysis.a_is_left ? 1 : 0;
    }
  }
  for(auto s : analysis.face_side)
    if(s < 2)
      ++analysis.side_faces[analysis.two_sided ? s : 0]; // a one-sided loop has no sides: all touching faces count once
}

long euler_characteristic_of_faces(const Surface& surface, const std::vector<std::uint8_t>& faces)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  std::vector<std::uint8_t> vertex(surface.number_of_vertices(), 0);
  long F = 0, V = 0, E = 0;
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f)
    if(faces[f] && !connectivity.is_degenerate_indexing(f)) {
      ++F;
      for(auto x : surface.triangles()[f])
        if(!vertex[x]) {
          vertex[x] = 1;
          ++V;
        }
    }
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e)
    for(const std::uint32_t* s = connectivity.sides_begin(e); s != connectivity.sides_end(e); ++s)
      if(faces[*s / 3]) {
        ++E;
        break;
      }
  return V - E + F;
}

} // namespace design_internal

Error_code classify_loop(const Surface& surface, const Edge_loop& loop, Loop_report& report, Error_detail* detail)
{
  if(const Error_code status = check_loop(surface, loop, detail); status != Error_code::OK)
    return status;
  design_internal::Loop_analysis analysis;
  design_internal::analyze_loop(surface, loop, analysis);
  Loop_report r;
  r.vertices = loop.vertices.size();
  for(std::size_t i = 0; i < r.vertices; ++i)
    r.length +=
        internal::distance(surface.points()[loop.vertices[i]], surface.points()[loop.vertices[(i + 1) % r.vertices]]);
  r.two_sided = analysis.two_sided;
  r.separating = analysis.separating;
  r.kind = analysis.separating  ? Loop_kind::SEPARATING
           : analysis.two_sided ? Loop_kind::TWO_SIDED_NON_SEPARATING
                                : Loop_kind::ONE_SIDED;
  r.side_a_faces = analysis.side_faces[0];
  r.side_b_faces = analysis.side_faces[1];
  if(analysis.separating)
    for(int s = 0; s < 2; ++s) {
      std::vector<std::uint8_t> faces(surface.number_of_faces(), 0);
      for(std::size_t f = 0; f < faces.size(); ++f)
        faces[f] = analysis.face_side[f] == s ? 1 : 0;
      (s == 0 ? r.side_a_euler_characteristic : r.side_b_euler_characteristic) =
          design_internal::euler_characteristic_of_faces(surface, faces);
    }
  report = r;
  return Error_code::OK;
}

Error_code cut_along_loop(const Surface& surface, const Edge_loop& loop, Loop_cut& cut, Error_detail* detail)
{
  if(const Error_code status = check_loop(surface, loop, detail); status != Error_code::OK)
    return status;
  design_internal::Loop_analysis analysis;
  design_internal::analyze_loop(surface, loop, analysis);
  const std::size_t m = analysis.m;
  const auto V = static_cast<std::uint32_t>(surface.number_of_vertices());
  Loop_cut result;
  result.soup = surface.soup();
  result.two_sided = analysis.two_sided;
  for(std::size_t i = 0; i < m; ++i)
    result.soup.points.push_back(surface.points()[loop.vertices[i]]);
  // The arc that gets the new ids: side b (right of the lift when side a is its left).
  for(std::size_t i = 0; i < m; ++i) {
    const auto& moved = analysis.a_is_left ? analysis.right[i] : analysis.left[i];
    for(std::uint32_t f : moved)
      for(auto& x : result.soup.triangles[f])
        if(x == loop.vertices[i])
          x = V + static_cast<std::uint32_t>(i);
  }
  std::vector<std::uint32_t> a = loop.vertices, b(m);
  for(std::size_t i = 0; i < m; ++i)
    b[i] = V + static_cast<std::uint32_t>(i);
  if(analysis.two_sided)
    result.boundaries = {a, b};
  else {
    a.insert(a.end(), b.begin(), b.end());
    result.boundaries = {a};
  }
  result.face_side = analysis.face_side;
  cut = std::move(result);
  return Error_code::OK;
}

} // namespace ReSy
