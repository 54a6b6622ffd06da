// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/repair/repair_triangle_soup.h>

#include "internal/Union_find.h"
#include "internal/exact_predicates.h"
#include "repair/repair_steps.h"
#include <ReSy/surface/Soup_connectivity.h>
#include <ReSy/surface/Surface.h>
#include <ReSy/surface/Topology_report.h>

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
std::vector<double> face_angles_around_edge(const Triangle_soup& soup, const Soup_connectivity& connectivity,
                                            std::uint32_t e)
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

/// Which sides of step (e) are glued: pairs of manifold edges, the pairs chosen around each
/// non-manifold edge (closest to flat), or all sides of a non-manifold edge kept whole.
struct Gluing
{
  std::vector<std::uint32_t> glued;                      // side -> side glued to it
  std::vector<std::vector<std::uint32_t>> kept_together; // sides of non-manifold edges kept whole
  std::vector<std::uint8_t> on_split_edge;               // per vertex
  bool any_split = false;
};

Gluing plan_gluing(const Triangle_soup& work, Repair_report& report, const Repair_options& options)
{
  Gluing g;
  g.glued.assign(3 * work.triangles.size(), invalid);
  g.on_split_edge.assign(work.points.size(), 0);
  const Soup_connectivity connectivity(work);
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
    const std::uint32_t degree = connectivity.edge_degree(e);
    const std::uint32_t* sides = connectivity.sides_begin(e);
    if(degree == 2) {
      g.glued[sides[0]] = sides[1];
      g.glued[sides[1]] = sides[0];
    } else if(degree >= 3) {
      if(!options.split_nonmanifold_edges) {
        g.kept_together.emplace_back(sides, sides + degree);
        continue;
      }
      const std::vector<int> partner = internal::pair_faces_around_edge(face_angles_around_edge(work, connectivity, e));
      std::size_t groups = 0;
      for(std::uint32_t i = 0; i < degree; ++i) {
        if(partner[i] < 0) {
          ++groups;
          ++report.unpaired_sides;
        } else {
          g.glued[sides[i]] = sides[partner[i]];
          groups += static_cast<std::uint32_t>(partner[i]) > i;
        }
      }
      ++report.split_nonmanifold_edges;
      report.added_edges += groups - 1;
      const auto [u, w] = connectivity.edge_vertices(e);
      g.on_split_edge[u] = g.on_split_edge[w] = 1;
      g.any_split = true;
    }
  }
  return g;
}

/// The soup whose vertices are the corner classes of the gluing (step f): the first fan of a vertex
/// (in corner order) keeps its index, the others get copies appended after the points.
struct Fan_split
{
  Triangle_soup result;
  std::vector<std::uint32_t> source;
  std::vector<std::uint32_t> copies_of;
};

Fan_split split_fans(const Triangle_soup& work, const std::vector<Triangle_indices>& input, const Gluing& g,
                     const std::vector<std::uint32_t>& vertex_source, const Repair_options& options)
{
  const std::size_t F = input.size(), V = work.points.size();
  internal::Union_find corners(3 * F);
  auto glue_sides = [&](std::uint32_t s, std::uint32_t t) {
    const std::uint32_t fs = s / 3, ft = t / 3;
    const std::uint32_t tail = input[fs][s % 3], head = input[fs][(s % 3 + 1) % 3];
    corners.unite(3 * fs + s % 3, corner_of(input, ft, tail));
    corners.unite(3 * fs + (s % 3 + 1) % 3, corner_of(input, ft, head));
  };
  for(std::uint32_t s = 0; s < 3 * F; ++s)
    if(g.glued[s] != invalid && s < g.glued[s])
      glue_sides(s, g.glued[s]);
  for(const auto& sides : g.kept_together)
    for(std::size_t i = 1; i < sides.size(); ++i)
      glue_sides(sides[0], sides[i]);
  std::vector<std::uint32_t> corner_class;
  const std::size_t classes = corners.compact(corner_class);

  std::vector<std::uint32_t> class_vertex(classes, invalid);
  std::vector<std::uint8_t> taken(V, 0);
  Fan_split out{
      Triangle_soup{std::vector<Point_3d>(work.points.begin(), work.points.begin() + static_cast<std::ptrdiff_t>(V)),
                    input},
      std::vector<std::uint32_t>(vertex_source.begin(), vertex_source.begin() + static_cast<std::ptrdiff_t>(V)),
      std::vector<std::uint32_t>(V, 0)};
  for(std::uint32_t c = 0; c < 3 * F; ++c) {
    std::uint32_t& id = class_vertex[corner_class[c]];
    const std::uint32_t v = input[c / 3][c % 3];
    if(id == invalid) {
      if(!taken[v] || (!options.split_nonmanifold_vertices && !g.on_split_edge[v])) {
        id = v;
        taken[v] = 1;
      } else {
        id = static_cast<std::uint32_t>(out.result.points.size());
        out.result.points.push_back(work.points[v]);
        out.source.push_back(vertex_source[v]);
        ++out.copies_of[v];
      }
    }
    out.result.triangles[c / 3][c % 3] = id;
  }
  return out;
}

/// Two face groups of a split edge still sharing both endpoints would be one edge again (a soup
/// cannot store two edges between the same vertices). Cuts such a group off at one endpoint by
/// ungluing its faces' other sides there; returns whether anything was cut.
bool cut_doubled_edges(const Triangle_soup& result, Gluing& g, Repair_report& report)
{
  bool cut = false;
  const Soup_connectivity check(result);
  for(std::uint32_t e = 0; e < check.number_of_edges(); ++e) {
    if(check.edge_degree(e) < 3)
      continue;
    const std::uint32_t* sides = check.sides_begin(e);
    const std::uint32_t first_partner = g.glued[sides[0]]; // sides[0] and its partner stay
    const std::uint32_t endpoint = check.edge_vertices(e).first;
    for(std::uint32_t i = 1; i < check.edge_degree(e); ++i) {
      const std::uint32_t s = sides[i];
      if(s == first_partner)
        continue;
      // The side of the same face at the endpoint: the one whose head is the endpoint (the side
      // ending where s starts, or the one after s).
      const std::uint32_t f = s / 3, k = s % 3;
      const std::uint32_t other = result.triangles[f][k] == endpoint ? 3 * f + (k + 2) % 3 : 3 * f + (k + 1) % 3;
      if(g.glued[other] != invalid) {
        g.glued[g.glued[other]] = invalid;
        g.glued[other] = invalid;
        ++report.cut_edges;
        cut = true;
      }
    }
  }
  return cut;
}

/// Steps (e) and (f) on a soup without degenerate indexing: glue sides, take corner classes as
/// vertices. Appends point copies to `work.points` and their sources to `vertex_source`.
void split_nonmanifold(Triangle_soup& work, std::vector<std::uint32_t>& vertex_source, Repair_report& report,
                       const Repair_options& options)
{
  Gluing g = plan_gluing(work, report, options);
  const std::vector<Triangle_indices> input = work.triangles;
  for(;;) {
    Fan_split split = split_fans(work, input, g, vertex_source, options);
    if(g.any_split && cut_doubled_edges(split.result, g, report))
      continue;
    for(std::uint32_t v = 0; v < split.copies_of.size(); ++v)
      if(split.copies_of[v] > 0) {
        ++report.split_nonmanifold_vertices;
        report.added_vertices += split.copies_of[v];
      }
    work = std::move(split.result);
    vertex_source = std::move(split.source);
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
  auto name = [](Tristate t) {
    return t == Tristate::YES ? "orientable" : t == Tristate::NO ? "non-orientable" : "orientability unknown";
  };
  std::ostringstream s;
  if(before.classification != after.classification)
    s << before.classification << " -> " << after.classification;
  else if(before.euler_characteristic != after.euler_characteristic || before.orientable != after.orientable ||
          before.components != after.components || before.boundary_loops != after.boundary_loops)
    s << before.classification << ": chi " << before.euler_characteristic << " -> " << after.euler_characteristic
      << ", " << name(before.orientable) << " -> " << name(after.orientable) << ", " << before.components << " -> "
      << after.components << " components, " << before.boundary_loops << " -> " << after.boundary_loops
      << " boundary loops";
  return s.str();
}

namespace {

/// (a) Merges points; the merged soup keeps the first point of every class, in order.
Error_code merge_points(const Triangle_soup& soup, Triangle_soup& work, std::vector<std::uint32_t>& vertex_source,
                        Repair_report& report, const Repair_options& options)
{
  work.triangles = soup.triangles;
  if(!options.merge_duplicate_points) {
    work.points = soup.points;
    vertex_source.resize(soup.points.size());
    std::iota(vertex_source.begin(), vertex_source.end(), 0u);
    return Error_code::OK;
  }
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
  return Error_code::OK;
}

/// (b) and (c): degenerate, then duplicate triangles (same vertex set, the first is kept).
void drop_faces(const Triangle_soup& soup, Triangle_soup& work, Repair_report& report, const Repair_options& options)
{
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
  std::size_t out = 0;
  for(std::uint32_t f = 0; f < F; ++f)
    if(keep[f]) {
      work.triangles[out++] = work.triangles[f];
      report.face_source.push_back(f);
    }
  work.triangles.resize(out);
}

/// (e) and (f). With degenerate faces kept, those with a repeated index take no part and are put
/// back at their places afterwards.
void split_step(Triangle_soup& work, std::vector<std::uint32_t>& vertex_source, Repair_report& report,
                const Repair_options& options)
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
  if(skipped.empty())
    return;
  std::vector<Triangle_indices> all;
  all.reserve(work.triangles.size() + skipped.size());
  std::size_t next = 0, in = 0;
  for(std::size_t f = 0; f < work.triangles.size() + skipped.size(); ++f)
    all.push_back(next < skipped.size() && skipped_at[next] == f ? skipped[next++] : work.triangles[in++]);
  work.triangles = std::move(all);
}

/// (d) Unreferenced points, last so that the copies of (f) are numbered after the kept points.
void drop_unreferenced(Triangle_soup& work, std::vector<std::uint32_t>& vertex_source, Repair_report& report)
{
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

} // namespace

Error_code repair_triangle_soup(Triangle_soup& soup, Repair_report& report, const Repair_options& options)
{
  report = Repair_report();
  report.input_points = soup.points.size();
  report.input_triangles = soup.triangles.size();
  if(!std::isfinite(options.weld_tolerance) || options.weld_tolerance < 0.)
    return Error_code::ERROR_INVALID_ARGUMENT;
  // The soup is validated where every soup is, by make_surface(); unused points must be finite too,
  // since the repaired soup is written out with them.
  Surface_requirements requirements;
  requirements.allow_empty = false;
  std::shared_ptr<const Surface> surface;
  if(const Error_code code = make_surface(soup, surface, requirements); code != Error_code::OK)
    return code;
  for(const auto& p : soup.points)
    if(!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      return Error_code::ERROR_NON_FINITE_COORDINATE;
  report.before = compute_topology_report(*surface);
  surface.reset();

  Triangle_soup work;
  std::vector<std::uint32_t> vertex_source;
  if(const Error_code code = merge_points(soup, work, vertex_source, report, options); code != Error_code::OK)
    return code;
  drop_faces(soup, work, report, options);
  if(work.triangles.empty())
    return Error_code::ERROR_EMPTY_MESH;
  split_step(work, vertex_source, report, options);
  if(work.points.size() >= invalid)
    return Error_code::ERROR_SIZE_LIMIT;
  if(options.drop_unreferenced_vertices)
    drop_unreferenced(work, vertex_source, report);

  soup = std::move(work);
  report.vertex_source = std::move(vertex_source);
  // Nothing changed: the soup is the input, so is its report.
  report.after = report.is_unchanged() ? report.before : compute_topology_report(soup);
  report.topology_change = describe_topology_change(report.before, report.after);
  report.topology_changed = !report.topology_change.empty();
  return Error_code::OK;
}

} // namespace ReSy
