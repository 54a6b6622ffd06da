// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/repair/repair_triangle_soup.h>

#include "internal/Union_find.h"
#include "internal/exact_predicates.h"
#include "repair/repair_steps.h"
#include <ReSy/surface/Soup_connectivity.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <utility>

namespace ReSy {

namespace {

constexpr std::uint32_t invalid = Soup_connectivity::invalid;

bool has_repeated_index(const Triangle_indices& t) { return t[0] == t[1] || t[1] == t[2] || t[2] == t[0]; }

Point_3d minus(const Point_3d& p, const Point_3d& q) { return {p[0] - q[0], p[1] - q[1], p[2] - q[2]}; }
double dot(const Point_3d& p, const Point_3d& q) { return p[0] * q[0] + p[1] * q[1] + p[2] * q[2]; }
Point_3d cross(const Point_3d& p, const Point_3d& q)
{
  return {p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]};
}

/// the direction of every face on edge `e` around it, in a frame that depends on the edge only
std::vector<double> face_angles_around_edge(const Triangle_soup& soup, const Soup_connectivity& connectivity, std::uint32_t e)
{
  const auto [u, w] = connectivity.edge_vertices(e);
  const Point_3d d = minus(soup.points[w], soup.points[u]);
  // First frame axis: the coordinate axis most orthogonal to the edge, made orthogonal to it.
  int axis = 0;
  for(int i = 1; i < 3; ++i)
    if(std::abs(d[i]) < std::abs(d[axis]))
      axis = i;
  Point_3d e1{0., 0., 0.};
  e1[axis] = 1.;
  const double dd = dot(d, d);
  const double along = dd > 0. ? dot(e1, d) / dd : 0.;
  for(int i = 0; i < 3; ++i)
    e1[i] -= along * d[i];
  const Point_3d e2 = cross(d, e1); // orthogonal to both; lengths do not matter for atan2 after scaling
  const double n1 = std::sqrt(dot(e1, e1)), n2 = std::sqrt(dot(e2, e2));
  std::vector<double> angles;
  for(const std::uint32_t* s = connectivity.sides_begin(e); s != connectivity.sides_end(e); ++s) {
    const auto& t = soup.triangles[*s / 3];
    const std::uint32_t opposite = t[(*s % 3 + 2) % 3];
    const Point_3d r = minus(soup.points[opposite], soup.points[u]);
    const double x = n1 > 0. ? dot(r, e1) / n1 : 0., y = n2 > 0. ? dot(r, e2) / n2 : 0.;
    angles.push_back(std::atan2(y, x));
  }
  return angles;
}

/// the corner (3f + position) of vertex `v` in face `f`
std::uint32_t corner_of(const std::vector<Triangle_indices>& triangles, std::uint32_t f, std::uint32_t v)
{
  const auto& t = triangles[f];
  return 3 * f + (t[0] == v ? 0 : t[1] == v ? 1 : 2);
}

/// Steps (e) and (f) on a soup without degenerate indexing: glue sides, take corner classes as
/// vertices. Appends point copies to `work.points` and their sources to `vertex_source`.
void split_nonmanifold(Triangle_soup& work,
                       std::vector<std::uint32_t>& vertex_source,
                       Repair_report& report,
                       const Repair_options& options)
{
  const std::size_t F = work.triangles.size();
  const std::size_t V = work.points.size();
  std::vector<std::uint32_t> glued(3 * F, invalid); // side -> side glued to it
  std::vector<std::vector<std::uint32_t>> kept_together; // sides of non-manifold edges kept whole
  std::vector<std::uint8_t> on_split_edge(V, 0);
  bool any_split = false;
  {
    const Soup_connectivity connectivity(work);
    for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
      const std::uint32_t degree = connectivity.edge_degree(e);
      const std::uint32_t* sides = connectivity.sides_begin(e);
      if(degree == 2) {
        glued[sides[0]] = sides[1];
        glued[sides[1]] = sides[0];
      } else if(degree >= 3) {
        if(!options.split_nonmanifold_edges) {
          kept_together.emplace_back(sides, sides + degree);
          continue;
        }
        const std::vector<int> partner = internal::pair_faces_around_edge(face_angles_around_edge(work, connectivity, e));
        std::size_t groups = 0;
        for(std::uint32_t i = 0; i < degree; ++i) {
          if(partner[i] < 0) {
            ++groups;
            ++report.unpaired_sides;
          } else {
            glued[sides[i]] = sides[partner[i]];
            groups += static_cast<std::uint32_t>(partner[i]) > i;
          }
        }
        ++report.split_nonmanifold_edges;
        report.added_edges += groups - 1;
        const auto [u, w] = connectivity.edge_vertices(e);
        on_split_edge[u] = on_split_edge[w] = 1;
        any_split = true;
      }
    }
  }

  const std::vector<Triangle_indices> input = work.triangles;
  for(;;) {
    internal::Union_find corners(3 * F);
    auto glue_sides = [&](std::uint32_t s, std::uint32_t t) {
      const std::uint32_t fs = s / 3, ft = t / 3;
      const std::uint32_t tail = input[fs][s % 3], head = input[fs][(s % 3 + 1) % 3];
      corners.unite(3 * fs + s % 3, corner_of(input, ft, tail));
      corners.unite(3 * fs + (s % 3 + 1) % 3, corner_of(input, ft, head));
    };
    for(std::uint32_t s = 0; s < 3 * F; ++s)
      if(glued[s] != invalid && s < glued[s])
        glue_sides(s, glued[s]);
    for(const auto& sides : kept_together)
      for(std::size_t i = 1; i < sides.size(); ++i)
        glue_sides(sides[0], sides[i]);
    std::vector<std::uint32_t> corner_class;
    const std::size_t classes = corners.compact(corner_class);

    // The first fan of a vertex (in corner order) keeps its index; the others get copies.
    std::vector<std::uint32_t> class_vertex(classes, invalid);
    std::vector<std::uint8_t> taken(V, 0);
    std::vector<std::uint32_t> copies_of(V, 0);
    Triangle_soup result{std::vector<Point_3d>(work.points.begin(), work.points.begin() + static_cast<std::ptrdiff_t>(V)),
                         input};
    std::vector<std::uint32_t> result_source(vertex_source.begin(), vertex_source.begin() + static_cast<std::ptrdiff_t>(V));
    for(std::uint32_t c = 0; c < 3 * F; ++c) {
      std::uint32_t& id = class_vertex[corner_class[c]];
      const std::uint32_t v = input[c / 3][c % 3];
      if(id == invalid) {
        if(!taken[v] || (!options.split_nonmanifold_vertices && !on_split_edge[v])) {
          id = v;
          taken[v] = 1;
        } else {
          id = static_cast<std::uint32_t>(result.points.size());
          result.points.push_back(work.points[v]);
          result_source.push_back(vertex_source[v]);
          ++copies_of[v];
        }
      }
      result.triangles[c / 3][c % 3] = id;
    }

    // Two face groups of a split edge still sharing both endpoints would be one edge again (a soup
    // cannot store two edges between the same vertices). Cut such a group off at one endpoint by
    // ungluing its faces' other sides there; then its corners there meet no other group's.
    bool cut = false;
    if(any_split) {
      const Soup_connectivity check(result);
      for(std::uint32_t e = 0; e < check.number_of_edges(); ++e) {
        if(check.edge_degree(e) < 3)
          continue;
        const std::uint32_t* sides = check.sides_begin(e);
        const std::uint32_t first_partner = glued[sides[0]]; // sides[0] and its partner stay
        const std::uint32_t endpoint = check.edge_vertices(e).first;
        for(std::uint32_t i = 1; i < check.edge_degree(e); ++i) {
          const std::uint32_t s = sides[i];
          if(s == first_partner)
            continue;
          // The side of the same face at the endpoint: the one whose head is the endpoint (the
          // side ending where s starts, or the one after s).
          const std::uint32_t f = s / 3, k = s % 3;
          const std::uint32_t other = result.triangles[f][k] == endpoint ? 3 * f + (k + 2) % 3 : 3 * f + (k + 1) % 3;
          if(glued[other] != invalid) {
            glued[glued[other]] = invalid;
            glued[other] = invalid;
            ++report.cut_edges;
            cut = true;
          }
        }
      }
    }
    if(cut)
      continue;

    for(std::uint32_t v = 0; v < V; ++v)
      if(copies_of[v] > 0) {
        ++report.split_nonmanifold_vertices;
        report.added_vertices += copies_of[v];
      }
    work = std::move(result);
    vertex_source = std::move(result_source);
    return;
  }
}

} // namespace

bool Repair_report::is_unchanged() const
{
  return merged_points == 0 && dropped_degenerate_faces == 0 && dropped_duplicate_faces == 0 &&
         dropped_unreferenced_vertices == 0 && split_nonmanifold_edges == 0 && cut_edges == 0 &&
         split_nonmanifold_vertices == 0 && added_vertices == 0;
}

std::string describe_topology_change(const Topology_report& before, const Topology_report& after)
{
  auto name = [](Tristate t) { return t == Tristate::YES ? "orientable" : t == Tristate::NO ? "non-orientable" : "orientability unknown"; };
  std::ostringstream s;
  if(before.classification != after.classification)
    s << before.classification << " -> " << after.classification;
  else if(before.euler_characteristic != after.euler_characteristic || before.orientable != after.orientable ||
          before.components != after.components || before.boundary_loops != after.boundary_loops)
    s << before.classification << ": chi " << before.euler_characteristic << " -> " << after.euler_characteristic << ", "
      << name(before.orientable) << " -> " << name(after.orientable) << ", " << before.components << " -> "
      << after.components << " components, " << before.boundary_loops << " -> " << after.boundary_loops << " boundary loops";
  return s.str();
}

Error_code repair_triangle_soup(Triangle_soup& soup, Repair_report& report, const Repair_options& options)
{
  report = Repair_report();
  report.input_points = soup.points.size();
  report.input_triangles = soup.triangles.size();
  if(!std::isfinite(options.weld_tolerance) || options.weld_tolerance < 0.)
    return Error_code::ERROR_INVALID_ARGUMENT;
  if(soup.triangles.empty())
    return Error_code::ERROR_EMPTY_MESH;
  for(const auto& t : soup.triangles)
    for(std::uint32_t v : t)
      if(v >= soup.points.size())
        return Error_code::ERROR_INDEX_OUT_OF_RANGE;
  for(const auto& p : soup.points)
    if(!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      return Error_code::ERROR_NON_FINITE_COORDINATE;
  if(soup.points.size() >= invalid)
    return Error_code::ERROR_SIZE_LIMIT;

  report.before = compute_topology_report(soup);

  // (a) Merge points; the merged soup keeps the first point of every class, in order.
  Triangle_soup work;
  std::vector<std::uint32_t> vertex_source;
  work.triangles = soup.triangles;
  if(options.merge_duplicate_points) {
    double distance = 0.;
    if(options.weld_tolerance > 0.) {
      Point_3d lo = soup.points.front(), hi = lo;
      for(const auto& p : soup.points)
        for(int i = 0; i < 3; ++i) {
          lo[i] = std::min(lo[i], p[i]);
          hi[i] = std::max(hi[i], p[i]);
        }
      const Point_3d diagonal = minus(hi, lo);
      distance = options.weld_tolerance * std::sqrt(dot(diagonal, diagonal));
      if(!std::isfinite(distance))
        return Error_code::ERROR_INVALID_ARGUMENT;
    }
    report.weld_distance = distance;
    std::vector<std::uint32_t> point_class;
    report.max_merge_distance = internal::weld_points(soup.points, distance, point_class, vertex_source);
    report.merged_points = soup.points.size() - vertex_source.size();
    work.points.reserve(vertex_source.size());
    for(std::uint32_t p : vertex_source)
      work.points.push_back(soup.points[p]);
    for(auto& t : work.triangles)
      for(auto& v : t)
        v = point_class[v];
  } else {
    work.points = soup.points;
    vertex_source.resize(soup.points.size());
    std::iota(vertex_source.begin(), vertex_source.end(), 0u);
  }

  // (b) and (c): degenerate, then duplicate triangles (same vertex set, the first is kept).
  const std::size_t F = work.triangles.size();
  std::vector<std::uint8_t> keep(F, 1);
  if(options.drop_degenerate_faces)
    for(std::size_t f = 0; f < F; ++f) {
      const auto& t = work.triangles[f];
      if(has_repeated_index(t)) {
        keep[f] = 0;
        ++report.dropped_degenerate_faces;
        report.collapsed_faces += !has_repeated_index(soup.triangles[f]);
      } else if(internal::are_collinear(work.points[t[0]], work.points[t[1]], work.points[t[2]])) {
        keep[f] = 0;
        ++report.dropped_degenerate_faces;
        ++report.dropped_zero_area_faces;
      }
    }
  if(options.drop_duplicate_faces) {
    std::vector<std::pair<Triangle_indices, std::uint32_t>> keyed;
    keyed.reserve(F);
    for(std::uint32_t f = 0; f < F; ++f)
      if(keep[f]) {
        Triangle_indices key = work.triangles[f];
        std::sort(key.begin(), key.end());
        keyed.emplace_back(key, f);
      }
    std::sort(keyed.begin(), keyed.end());
    for(std::size_t i = 1; i < keyed.size(); ++i)
      if(keyed[i].first == keyed[i - 1].first) {
        keep[keyed[i].second] = 0;
        ++report.dropped_duplicate_faces;
      }
  }
  {
    std::size_t out = 0;
    for(std::uint32_t f = 0; f < F; ++f)
      if(keep[f]) {
        work.triangles[out++] = work.triangles[f];
        report.face_source.push_back(f);
      }
    work.triangles.resize(out);
  }
  if(work.triangles.empty())
    return Error_code::ERROR_EMPTY_MESH;

  // (e) and (f). With degenerate faces kept, those with a repeated index take no part.
  {
    std::vector<Triangle_indices> skipped;
    std::vector<std::size_t> skipped_at;
    if(!options.drop_degenerate_faces) {
      std::size_t out = 0;
      for(std::size_t f = 0; f < work.triangles.size(); ++f) {
        if(has_repeated_index(work.triangles[f])) {
          skipped.push_back(work.triangles[f]);
          skipped_at.push_back(f);
        } else {
          work.triangles[out++] = work.triangles[f];
        }
      }
      work.triangles.resize(out);
    }
    if(options.split_nonmanifold_edges || options.split_nonmanifold_vertices)
      split_nonmanifold(work, vertex_source, report, options);
    if(!skipped.empty()) {
      std::vector<Triangle_indices> all;
      all.reserve(work.triangles.size() + skipped.size());
      std::size_t next = 0, in = 0;
      for(std::size_t f = 0; f < work.triangles.size() + skipped.size(); ++f)
        all.push_back(next < skipped.size() && skipped_at[next] == f ? skipped[next++] : work.triangles[in++]);
      work.triangles = std::move(all);
    }
  }
  if(work.points.size() >= invalid)
    return Error_code::ERROR_SIZE_LIMIT;

  // (d) Unreferenced points, last so that the copies of (f) are numbered after the kept points.
  if(options.drop_unreferenced_vertices) {
    std::vector<std::uint32_t> renumber(work.points.size(), invalid);
    for(const auto& t : work.triangles)
      for(std::uint32_t v : t)
        renumber[v] = 0;
    std::uint32_t next = 0;
    for(std::size_t v = 0; v < work.points.size(); ++v)
      if(renumber[v] != invalid) {
        work.points[next] = work.points[v];
        vertex_source[next] = vertex_source[v];
        renumber[v] = next++;
      }
    report.dropped_unreferenced_vertices = work.points.size() - next;
    work.points.resize(next);
    vertex_source.resize(next);
    for(auto& t : work.triangles)
      for(auto& v : t)
        v = renumber[v];
  }

  soup = std::move(work);
  report.vertex_source = std::move(vertex_source);
  // Nothing changed: the soup is the input, so is its report.
  report.after = report.is_unchanged() ? report.before : compute_topology_report(soup);
  report.topology_change = describe_topology_change(report.before, report.after);
  report.topology_changed = !report.topology_change.empty();
  return Error_code::OK;
}

} // namespace ReSy
