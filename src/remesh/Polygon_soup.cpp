// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/remesh/Polygon_soup.h>

#include <ReSy/surface/Surface.h>

#include "internal/exact_predicates.h"
#include "remesh/polygon_edges.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

namespace ReSy {

namespace internal {

void polygon_edges(const Polygon_soup& soup, std::vector<Polygon_edge>& edges)
{
  edges.clear();
  std::vector<std::pair<std::uint64_t, std::uint8_t>> sides; // (packed min/max, 1 if traversed max -> min)
  for(const auto& polygon : soup.polygons)
    for(std::size_t k = 0; k < polygon.size(); ++k) {
      const std::uint32_t a = polygon[k], b = polygon[(k + 1) % polygon.size()];
      if(a == b)
        continue;
      const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
      sides.emplace_back((std::uint64_t(lo) << 32) | hi, a > b ? 1 : 0);
    }
  std::sort(sides.begin(), sides.end());
  for(std::size_t i = 0; i < sides.size();) {
    std::size_t j = i;
    std::size_t forward = 0;
    while(j < sides.size() && sides[j].first == sides[i].first)
      forward += sides[j++].second == 0;
    Polygon_edge e;
    e.a = static_cast<std::uint32_t>(sides[i].first >> 32);
    e.b = static_cast<std::uint32_t>(sides[i].first & 0xffffffffu);
    e.sides = static_cast<std::uint32_t>(j - i);
    e.seam_as_stored = e.sides == 2 && forward != 1;
    edges.push_back(e);
    i = j;
  }
}

void vertex_valences(const Polygon_soup& soup, const std::vector<Polygon_edge>& edges,
                     std::vector<std::uint32_t>& valence, std::vector<std::uint8_t>& on_boundary)
{
  valence.assign(soup.points.size(), 0);
  on_boundary.assign(soup.points.size(), 0);
  for(const Polygon_edge& e : edges) {
    ++valence[e.a];
    ++valence[e.b];
    if(e.sides == 1)
      on_boundary[e.a] = on_boundary[e.b] = 1;
  }
}

} // namespace internal

void star_subdivision(const Polygon_soup& soup, Triangle_soup& triangles, std::vector<std::uint32_t>* polygon_of)
{
  triangles.points = soup.points;
  triangles.triangles.clear();
  if(polygon_of)
    polygon_of->clear();
  const std::uint32_t V = static_cast<std::uint32_t>(soup.points.size());
  for(std::uint32_t p = 0; p < soup.polygons.size(); ++p) {
    const auto& polygon = soup.polygons[p];
    Point_3d centre{0., 0., 0.};
    for(std::uint32_t v : polygon)
      for(int d = 0; d < 3; ++d)
        centre[d] += soup.points[v][d];
    for(int d = 0; d < 3; ++d)
      centre[d] /= static_cast<double>(std::max<std::size_t>(polygon.size(), 1));
    triangles.points.push_back(centre);
    for(std::size_t k = 0; k < polygon.size(); ++k) {
      triangles.triangles.push_back({polygon[k], polygon[(k + 1) % polygon.size()], V + p});
      if(polygon_of)
        polygon_of->push_back(p);
    }
  }
}

namespace {

template <typename T>
void count_into(std::vector<T>& histogram, std::size_t k)
{
  if(histogram.size() <= k)
    histogram.resize(k + 1, 0);
  ++histogram[k];
}

// the star subdivision's report with the counts of the polygon soup
Error_code polygon_topology(const Polygon_soup& soup, Topology_report& topology, Error_detail* detail)
{
  Triangle_soup star;
  std::vector<std::uint32_t> polygon_of;
  star_subdivision(soup, star, &polygon_of);
  std::shared_ptr<const Surface> surface;
  if(const Error_code e = make_surface(std::move(star), surface, Surface_requirements(), detail); e != Error_code::OK)
    return e;
  topology = compute_topology_report(*surface);
  const Soup_connectivity& connectivity = surface->connectivity();
  const std::size_t P = soup.polygons.size();
  std::vector<std::size_t> polygons_in(topology.component_reports.size(), 0), sides_in(polygons_in.size(), 0),
      degenerate_in(polygons_in.size(), 0);
  std::size_t sides = 0, degenerate = 0;
  std::uint32_t first_triangle = 0;
  for(std::uint32_t p = 0; p < P; ++p) {
    const auto& polygon = soup.polygons[p];
    const Point_3d& centre = surface->points()[soup.points.size() + p];
    bool bad = false;
    for(std::size_t k = 0; k < polygon.size(); ++k) {
      const std::uint32_t a = polygon[k], b = polygon[(k + 1) % polygon.size()];
      bad = bad || a == b || std::count(polygon.begin(), polygon.end(), a) > 1 ||
            internal::are_collinear(soup.points[a], soup.points[b], centre);
    }
    degenerate += bad;
    sides += polygon.size();
    const std::uint32_t c = connectivity.face_component(first_triangle);
    if(c != Soup_connectivity::invalid) {
      ++polygons_in[c];
      sides_in[c] += polygon.size();
      degenerate_in[c] += bad;
    }
    first_triangle += static_cast<std::uint32_t>(polygon.size());
  }
  topology.vertices -= P;
  topology.edges -= sides;
  topology.faces = P;
  topology.degenerate_faces = degenerate;
  for(std::size_t c = 0; c < topology.component_reports.size(); ++c) {
    Component_report& r = topology.component_reports[c];
    r.vertices -= polygons_in[c];
    r.edges -= sides_in[c];
    r.faces = polygons_in[c];
    r.degenerate_faces = degenerate_in[c];
  }
  return Error_code::OK;
}

} // namespace

Error_code describe_polygon_soup(const Polygon_soup& soup, Polygon_soup_report& report, Error_detail* detail)
{
  report = Polygon_soup_report();
  for(std::size_t v = 0; v < soup.points.size(); ++v)
    for(double x : soup.points[v])
      if(!std::isfinite(x))
        return internal::fail(Error_code::ERROR_NON_FINITE_COORDINATE, detail,
                              "point " + std::to_string(v) + " is not finite");
  std::vector<std::uint8_t> used(soup.points.size(), 0);
  for(std::size_t p = 0; p < soup.polygons.size(); ++p) {
    const auto& polygon = soup.polygons[p];
    if(polygon.size() < 3)
      return internal::fail(Error_code::ERROR_DEGENERATE_POLYGON, detail,
                            "polygon " + std::to_string(p) + " has fewer than 3 vertices");
    bool repeated = false;
    for(std::size_t k = 0; k < polygon.size(); ++k) {
      if(polygon[k] >= soup.points.size())
        return internal::fail(Error_code::ERROR_INDEX_OUT_OF_RANGE, detail,
                              "polygon " + std::to_string(p) + " refers to vertex " + std::to_string(polygon[k]));
      used[polygon[k]] = 1;
      repeated = repeated || std::count(polygon.begin(), polygon.end(), polygon[k]) > 1;
    }
    report.repeated_vertex_polygons += repeated;
    count_into(report.faces_by_degree, polygon.size());
  }
  report.faces = soup.polygons.size();
  report.vertices = static_cast<std::size_t>(std::count(used.begin(), used.end(), 1));
  std::vector<internal::Polygon_edge> edges;
  internal::polygon_edges(soup, edges);
  report.edges = edges.size();
  for(const auto& e : edges) {
    report.boundary_edges += e.sides == 1;
    report.nonmanifold_edges += e.sides > 2;
  }
  std::vector<std::uint32_t> valence;
  std::vector<std::uint8_t> on_boundary;
  internal::vertex_valences(soup, edges, valence, on_boundary);
  for(std::size_t v = 0; v < soup.points.size(); ++v)
    if(used[v])
      count_into(on_boundary[v] ? report.boundary_valence : report.interior_valence, valence[v]);
  return polygon_topology(soup, report.topology, detail);
}

} // namespace ReSy
