// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/topology/edit_singularities.h>

#include <ReSy/field/Design_element.h>
#include <ReSy/field/internal/field_constraints.h>
#include <ReSy/internal/Union_find.h>
#include <ReSy/topology/internal/face_charts.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <queue>
#include <unordered_map>

namespace ReSy {

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::uint32_t invalid = Field_surface::invalid;
/// the largest singular element the field layer builds (its `rings` limit)
constexpr int max_element_rings = 16;

Point_3d centroid(const Field_surface& surface, std::uint32_t f)
{
  const auto& t = surface.soup().triangles[f];
  Point_3d c{0., 0., 0.};
  for(int k = 0; k < 3; ++k)
    for(int d = 0; d < 3; ++d)
      c[d] += surface.soup().points[t[k]][d] / 3.;
  return c;
}

double distance_3(const Point_3d& a, const Point_3d& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/// Dijkstra on the dual graph (faces joined through interior edges, centroid distances) from
/// `source`; faces with `blocked[f]` are never entered. Stops at `target` (or at `limit`).
/// Returns the distances of settled faces and their predecessors.
void dual_distances(const internal::Face_charts& charts, const std::vector<Point_3d>& centroids, std::uint32_t source,
                    std::uint32_t target, const std::vector<std::uint8_t>& blocked, double limit,
                    std::unordered_map<std::uint32_t, double>& distance,
                    std::unordered_map<std::uint32_t, std::uint32_t>& previous)
{
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  distance.clear();
  previous.clear();
  distance[source] = 0.;
  queue.push({0., source});
  while(!queue.empty()) {
    const auto [d, f] = queue.top();
    queue.pop();
    if(d > distance[f])
      continue;
    if(f == target || d > limit)
      break;
    for(std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t other = charts.opposite_side(3 * f + k);
      if(other == invalid)
        continue;
      const std::uint32_t g = other / 3;
      if(blocked[g] && g != target)
        continue;
      const double nd = d + distance_3(centroids[f], centroids[g]);
      const auto it = distance.find(g);
      if(it == distance.end() || nd < it->second) {
        distance[g] = nd;
        previous[g] = f;
        queue.push({nd, g});
      }
    }
  }
}

/// the faces of the dual path from `source` to `target`, or empty if there is none
std::vector<std::uint32_t> dual_path(const internal::Face_charts& charts, const std::vector<Point_3d>& centroids,
                                     std::uint32_t source, std::uint32_t target, const std::vector<std::uint8_t>& blocked)
{
  std::unordered_map<std::uint32_t, double> distance;
  std::unordered_map<std::uint32_t, std::uint32_t> previous;
  dual_distances(charts, centroids, source, target, blocked, std::numeric_limits<double>::infinity(), distance, previous);
  std::vector<std::uint32_t> path;
  if(!distance.count(target))
    return path;
  for(std::uint32_t f = target;; f = previous[f]) {
    path.push_back(f);
    if(f == source)
      break;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

/// `faces` dilated by `rings` vertex rings (every face sharing a vertex with the set is added)
std::vector<std::uint8_t> dilate(const Field_surface& surface, const std::vector<std::uint32_t>& faces, int rings)
{
  std::vector<std::uint8_t> in(surface.number_of_faces(), 0);
  std::vector<std::uint32_t> current = faces;
  for(std::uint32_t f : faces)
    in[f] = 1;
  std::vector<std::uint8_t> seen_vertex(surface.number_of_vertices(), 0);
  for(int r = 0; r < rings; ++r) {
    std::vector<std::uint32_t> added;
    for(std::uint32_t f : current)
      for(std::uint32_t v : surface.soup().triangles[f]) {
        if(seen_vertex[v])
          continue;
        seen_vertex[v] = 1;
        for(auto it = surface.fan_begin(v); it != surface.fan_end(v); ++it) {
          const std::uint32_t g = Field_surface::corner_face(*it);
          if(!in[g]) {
            in[g] = 1;
            added.push_back(g);
          }
        }
      }
    current.insert(current.end(), added.begin(), added.end());
  }
  return in;
}

std::vector<std::uint32_t> members(const std::vector<std::uint8_t>& in)
{
  std::vector<std::uint32_t> out;
  for(std::uint32_t f = 0; f < in.size(); ++f)
    if(in[f])
      out.push_back(f);
  return out;
}

/// vertices whose whole star lies in the region and that are not on the surface boundary
std::vector<std::uint8_t> interior_vertices(const Field_surface& surface, const std::vector<std::uint8_t>& in)
{
  std::vector<std::uint8_t> interior(surface.number_of_vertices(), 0);
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v) {
    if(!surface.is_used_vertex(v) || surface.is_boundary_vertex(v))
      continue;
    bool all = true;
    for(auto it = surface.fan_begin(v); it != surface.fan_end(v) && all; ++it)
      all = in[Field_surface::corner_face(*it)] != 0;
    interior[v] = all ? 1 : 0;
  }
  return interior;
}

/*
 * The Dirichlet problem of the connection Laplacian: the free values minimize
 * Σ_e w_e |u_j − T_e(u_i)|² with the others fixed, i.e. L_FF x_F = −L_FC x_C in the real O(2)
 * form (math.md §1.3), which needs no orientation of the region.
 */
Error_code solve_dirichlet(const Field_surface& surface, int n, Laplacian_weights weights,
                           const std::vector<std::uint8_t>& is_free, std::vector<std::complex<double>>& values)
{
  const std::uint32_t V = static_cast<std::uint32_t>(surface.number_of_vertices());
  std::vector<std::uint32_t> id(V, invalid);
  std::uint32_t count = 0;
  for(std::uint32_t v = 0; v < V; ++v)
    if(is_free[v])
      id[v] = count++;
  if(count == 0)
    return Error_code::OK;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(2 * static_cast<Eigen::Index>(count));
  for(std::uint32_t e = 0; e < surface.number_of_edges(); ++e) {
    const auto [i, j] = surface.edge_vertices(e);
    const std::uint32_t fi = id[i], fj = id[j];
    if(fi == invalid && fj == invalid)
      continue;
    const double w = edge_weight(surface, e, weights);
    const auto Q = edge_transport_matrix(surface, e, n);
    for(const std::uint32_t f : {fi, fj})
      if(f != invalid) {
        triplets.emplace_back(2 * f, 2 * f, w);
        triplets.emplace_back(2 * f + 1, 2 * f + 1, w);
      }
    if(fi != invalid && fj != invalid) {
      for(int r = 0; r < 2; ++r)
        for(int s = 0; s < 2; ++s) {
          triplets.emplace_back(2 * fj + r, 2 * fi + s, -w * Q[2 * r + s]);
          triplets.emplace_back(2 * fi + s, 2 * fj + r, -w * Q[2 * r + s]);
        }
    } else if(fi != invalid) {
      const std::complex<double> x = values[j];
      for(int s = 0; s < 2; ++s)
        b[2 * fi + s] += w * (Q[s] * x.real() + Q[2 + s] * x.imag()); // + w Qᵀ x_j
    } else {
      const std::complex<double> x = values[i];
      for(int r = 0; r < 2; ++r)
        b[2 * fj + r] += w * (Q[2 * r] * x.real() + Q[2 * r + 1] * x.imag()); // + w Q x_i
    }
  }
  Eigen::SparseMatrix<double> A(2 * static_cast<Eigen::Index>(count), 2 * static_cast<Eigen::Index>(count));
  A.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
  if(ldlt.info() != Eigen::Success)
    return Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
  const Eigen::VectorXd x = ldlt.solve(b);
  if(ldlt.info() != Eigen::Success || !x.allFinite())
    return Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
  for(std::uint32_t v = 0; v < V; ++v)
    if(id[v] != invalid)
      values[v] = {x[2 * id[v]], x[2 * id[v] + 1]};
  return Error_code::OK;
}

/// the closest point of triangle `f` to `p`, as barycentric coordinates (Ericson's regions)
std::array<double, 3> closest_point(const Field_surface& surface, std::uint32_t f, const Point_3d& p, double& distance)
{
  const auto& t = surface.soup().triangles[f];
  const Point_3d& a = surface.soup().points[t[0]];
  const Point_3d& b = surface.soup().points[t[1]];
  const Point_3d& c = surface.soup().points[t[2]];
  auto sub = [](const Point_3d& x, const Point_3d& y) { return Point_3d{x[0] - y[0], x[1] - y[1], x[2] - y[2]}; };
  auto dot = [](const Point_3d& x, const Point_3d& y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
  const Point_3d ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  std::array<double, 3> w{1., 0., 0.};
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  const Point_3d bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  const Point_3d cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  const double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
  if(d1 <= 0. && d2 <= 0.)
    w = {1., 0., 0.};
  else if(d3 >= 0. && d4 <= d3)
    w = {0., 1., 0.};
  else if(d6 >= 0. && d5 <= d6)
    w = {0., 0., 1.};
  else if(vc <= 0. && d1 >= 0. && d3 <= 0.) {
    const double s = d1 / (d1 - d3);
    w = {1. - s, s, 0.};
  } else if(vb <= 0. && d2 >= 0. && d6 <= 0.) {
    const double s = d2 / (d2 - d6);
    w = {1. - s, 0., s};
  } else if(va <= 0. && (d4 - d3) >= 0. && (d5 - d6) >= 0.) {
    const double s = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    w = {0., 1. - s, s};
  } else {
    const double denominator = va + vb + vc;
    if(denominator > 0.)
      w = {va / denominator, vb / denominator, vc / denominator};
    else
      w = {1. / 3, 1. / 3, 1. / 3};
  }
  Point_3d q{0., 0., 0.};
  for(int d = 0; d < 3; ++d)
    q[d] = w[0] * a[d] + w[1] * b[d] + w[2] * c[d];
  distance = distance_3(p, q);
  return w;
}

std::string fraction(long k, int n) { return std::to_string(k) + "/" + std::to_string(n); }

/// The shared machinery of the edits: singular faces, charts, centroids.
struct Edit_context
{
  const Reflection_field* field;
  const Field_surface& surface;
  internal::Face_charts charts;
  Singularity_report singularities;
  std::vector<Point_3d> centroids;

  explicit Edit_context(const Reflection_field& f) : field(&f), surface(f.surface()), charts(f.surface())
  {
    compute_singularities(f, singularities);
    centroids.resize(surface.number_of_faces());
    for(std::uint32_t g = 0; g < surface.number_of_faces(); ++g)
      centroids[g] = centroid(surface, g);
  }
  /// switches to another field on the same surface
  void rebind(const Reflection_field& f)
  {
    field = &f;
    compute_singularities(f, singularities);
  }
};

/// Grows the region around `path` ring by ring and calls `attempt` on each region that is a disk
/// without foreign singularities (with `clusters`: foreign singularities are allowed when the
/// numerators in the region sum to zero); `attempt` sets `done` when the edit succeeded.
Error_code grow_and_try(const Edit_context& context, const std::vector<std::uint32_t>& path,
                        const std::vector<std::uint32_t>& own_faces, const Edit_options& options, bool clusters,
                        Edit_report& report, const std::function<Error_code(const std::vector<std::uint8_t>&, bool&)>& attempt)
{
  const auto& numerators = context.singularities.face_numerators;
  for(int rings = std::max(0, options.initial_rings); rings <= options.max_rings; ++rings) {
    report.rings = rings;
    const std::vector<std::uint8_t> in = dilate(context.surface, path, rings);
    report.region_faces = members(in);
    long sum = 0;
    std::uint32_t foreign = invalid;
    for(std::uint32_t f : report.region_faces) {
      sum += numerators[f];
      if(numerators[f] != 0 && foreign == invalid && std::find(own_faces.begin(), own_faces.end(), f) == own_faces.end())
        foreign = f;
    }
    if(foreign != invalid && !clusters) {
      report.reason = "another singularity (triangle " + std::to_string(foreign) + ", index " +
                      fraction(numerators[foreign], context.field->symmetry()) + ") lies within " + std::to_string(rings) +
                      " rings of the path; a region around the path would contain it";
      return Error_code::OK;
    }
    if(clusters && sum != 0) {
      report.reason = "the indices in the region of " + std::to_string(rings) + " rings do not sum to zero";
      continue;
    }
    const Region_topology topology = region_topology(context.surface, report.region_faces);
    if(!topology.is_disk()) {
      report.reason = "the region of " + std::to_string(rings) + " rings is not a disk (chi " +
                      std::to_string(topology.euler_characteristic) + ", " + std::to_string(topology.boundary_loops) +
                      " boundary loops" + (topology.manifold_boundary ? "" : ", pinched boundary") + ")";
      continue;
    }
    bool done = false;
    if(const Error_code code = attempt(in, done); code != Error_code::OK)
      return code;
    if(done) {
      report.success = true;
      return Error_code::OK;
    }
  }
  return Error_code::OK;
}

/// The cancellation of the singularities in faces `a` and `b` (opposite numerators) on the field
/// of `context`; `result` receives the new field on success.
Error_code cancel_in_context(const Edit_context& context, std::uint32_t a, std::uint32_t b, const Edit_options& options,
                             bool clusters, Reflection_field& result, Edit_report& report)
{
  const Reflection_field& field = *context.field;
  const int n = field.symmetry();
  std::vector<std::uint8_t> blocked(field.surface().number_of_faces(), 0);
  if(!clusters)
    for(const Singularity& s : context.singularities.singularities)
      blocked[s.face] = s.face != a && s.face != b;
  const std::vector<std::uint32_t> path = dual_path(context.charts, context.centroids, a, b, blocked);
  if(path.empty()) {
    report.reason = "no path of triangles joins the two singularities without passing another one";
    return Error_code::OK;
  }
  report.reason = "a singularity remained in the region after " + std::to_string(options.max_rings) + " rings";
  return grow_and_try(context, path, {a, b}, options, clusters, report, [&](const std::vector<std::uint8_t>& in, bool& done) {
    const std::vector<std::uint8_t> free = interior_vertices(field.surface(), in);
    std::vector<std::complex<double>> values = field.representatives();
    report.free_vertices = static_cast<std::size_t>(std::count(free.begin(), free.end(), 1));
    if(report.free_vertices == 0)
      return Error_code::OK;
    if(const Error_code e = solve_dirichlet(field.surface(), n, options.weights, free, values); e != Error_code::OK)
      return e;
    Reflection_field candidate(field.surface_pointer(), n, std::move(values));
    Singularity_report after;
    compute_singularities(candidate, after);
    for(std::uint32_t f : report.region_faces)
      if(after.face_numerators[f] != 0) {
        report.reason = "singular triangles remained in the region after " + std::to_string(options.max_rings) + " rings";
        return Error_code::OK;
      }
    result = std::move(candidate);
    report.reason = "cancelled the pair in a disk of " + std::to_string(report.region_faces.size()) + " triangles (" +
                    std::to_string(report.rings) + " rings)";
    done = true;
    return Error_code::OK;
  });
}

void finish(const Reflection_field& result, Edit_report& report, Clock::time_point start)
{
  Singularity_report after;
  compute_singularities(result, after);
  report.singularities_after = after.singularities.size();
  report.numerator_sum_after = after.numerator_sum;
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
}

} // namespace

Region_topology region_topology(const Field_surface& surface, const std::vector<std::uint32_t>& faces)
{
  Region_topology t;
  std::vector<std::uint32_t> list = faces;
  std::sort(list.begin(), list.end());
  list.erase(std::unique(list.begin(), list.end()), list.end());
  t.faces = list.size();
  std::unordered_map<std::uint32_t, int> edge_sides;
  std::unordered_map<std::uint32_t, std::uint32_t> vertex_id;
  for(std::uint32_t f : list) {
    for(std::uint32_t k = 0; k < 3; ++k) {
      ++edge_sides[surface.edge_of_side(3 * f + k)];
      vertex_id.emplace(surface.soup().triangles[f][k], static_cast<std::uint32_t>(vertex_id.size()));
    }
  }
  t.vertices = vertex_id.size();
  t.edges = edge_sides.size();
  t.euler_characteristic = static_cast<long>(t.vertices) - static_cast<long>(t.edges) + static_cast<long>(t.faces);
  // Components through edges: faces sharing an edge of the region.
  {
    std::unordered_map<std::uint32_t, std::uint32_t> face_id;
    for(std::uint32_t f : list)
      face_id.emplace(f, static_cast<std::uint32_t>(face_id.size()));
    internal::Union_find components(list.size());
    std::unordered_map<std::uint32_t, std::uint32_t> first_face_of_edge;
    for(std::uint32_t f : list)
      for(std::uint32_t k = 0; k < 3; ++k) {
        const std::uint32_t e = surface.edge_of_side(3 * f + k);
        const auto it = first_face_of_edge.find(e);
        if(it == first_face_of_edge.end())
          first_face_of_edge.emplace(e, f);
        else
          components.unite(face_id[it->second], face_id[f]);
      }
    std::vector<std::uint32_t> labels;
    t.components = list.empty() ? 0 : components.compact(labels);
  }
  // Boundary: edges with exactly one side in the region (an edge of the surface boundary too).
  std::unordered_map<std::uint32_t, int> boundary_degree;
  internal::Union_find loops(vertex_id.size());
  std::size_t boundary_edges = 0;
  for(const auto& [e, sides] : edge_sides)
    if(sides == 1) {
      ++boundary_edges;
      const auto& ends = surface.edge_vertices(e);
      ++boundary_degree[ends[0]];
      ++boundary_degree[ends[1]];
      loops.unite(vertex_id[ends[0]], vertex_id[ends[1]]);
    }
  for(const auto& [v, degree] : boundary_degree)
    if(degree != 2)
      t.manifold_boundary = false;
  if(boundary_edges > 0) {
    std::vector<std::uint32_t> labels;
    loops.compact(labels);
    std::vector<std::uint8_t> seen(vertex_id.size(), 0);
    for(const auto& [v, degree] : boundary_degree) {
      const std::uint32_t label = labels[vertex_id[v]];
      if(!seen[label]) {
        seen[label] = 1;
        ++t.boundary_loops;
      }
    }
  }
  return t;
}

Error_code cancel_singularity_pair(const Reflection_field& field, std::size_t first, std::size_t second,
                                   const Edit_options& options, Reflection_field& result, Edit_report& report)
{
  const auto start = Clock::now();
  report = Edit_report();
  if(field.is_empty())
    return Error_code::ERROR_INVALID_ARGUMENT;
  result = field;
  const Edit_context context(field);
  const auto& list = context.singularities.singularities;
  const int n = field.symmetry();
  report.singularities_before = report.singularities_after = list.size();
  report.numerator_sum_before = report.numerator_sum_after = context.singularities.numerator_sum;
  if(first >= list.size() || second >= list.size() || first == second) {
    report.reason = "the field has " + std::to_string(list.size()) + " singularities; give two different indices below that";
    return Error_code::ERROR_INVALID_ARGUMENT;
  }
  const Singularity& a = list[first];
  const Singularity& b = list[second];
  if(a.index_numerator + b.index_numerator != 0) {
    report.reason = "indices " + fraction(a.index_numerator, n) + " and " + fraction(b.index_numerator, n) +
                    " do not cancel (their sum must be 0)";
    return Error_code::ERROR_INVALID_ARGUMENT;
  }
  if(options.initial_rings < 0 || options.max_rings < options.initial_rings) {
    report.reason = "the rings must satisfy 0 <= initial_rings <= max_rings";
    return Error_code::ERROR_INVALID_ARGUMENT;
  }
  const Error_code code = cancel_in_context(context, a.face, b.face, options, false, result, report);
  finish(result, report, start);
  return code;
}

Error_code move_singularity(const Reflection_field& field, std::size_t index, const Point_3d& target,
                            const Edit_options& options, Reflection_field& result, Edit_report& report)
{
  const auto start = Clock::now();
  report = Edit_report();
  if(field.is_empty())
    return Error_code::ERROR_INVALID_ARGUMENT;
  result = field;
  const Edit_context context(field);
  const Field_surface& surface = field.surface();
  const auto& list = context.singularities.singularities;
  const int n = field.symmetry();
  report.singularities_before = report.singularities_after = list.size();
  report.numerator_sum_before = report.numerator_sum_after = context.singularities.numerator_sum;
  if(index >= list.size()) {
    report.reason = "the field has " + std::to_string(list.size()) + " singularities";
    return Error_code::ERROR_INVALID_ARGUMENT;
  }
  const Singularity& s = list[index];
  if(std::abs(s.index_numerator) != 1) {
    report.reason = "only singularities of index ±1/N can be moved (this one is " + fraction(s.index_numerator, n) + ")";
    return Error_code::ERROR_INVALID_ARGUMENT;
  }
  for(double x : target)
    if(!std::isfinite(x)) {
      report.reason = "the target is not a finite point";
      return Error_code::ERROR_INVALID_ARGUMENT;
    }
  if(options.initial_rings < 0 || options.max_rings < options.initial_rings) {
    report.reason = "the rings must satisfy 0 <= initial_rings <= max_rings";
    return Error_code::ERROR_INVALID_ARGUMENT;
  }
  // The target triangle: the surface point nearest to `target`.
  std::uint32_t target_face = 0;
  std::array<double, 3> target_b{1. / 3, 1. / 3, 1. / 3};
  double best = std::numeric_limits<double>::infinity();
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f) {
    double d = 0.;
    const auto w = closest_point(surface, f, target, d);
    if(d < best) {
      best = d;
      target_face = f;
      target_b = w;
    }
  }
  // Keep the zero strictly inside its triangle, where the index is that of the element.
  for(double& x : target_b)
    x = std::max(x, 1e-3);
  {
    const double sum = target_b[0] + target_b[1] + target_b[2];
    for(double& x : target_b)
      x /= sum;
  }
  report.target_face = target_face;
  const auto& numerators = context.singularities.face_numerators;
  if(target_face != s.face && numerators[target_face] != 0) {
    report.reason = "the target lies in another singular triangle (" + std::to_string(target_face) + ")";
    return Error_code::OK;
  }
  std::vector<std::uint8_t> blocked(surface.number_of_faces(), 0);
  for(const Singularity& other : list)
    blocked[other.face] = other.face != s.face;
  const std::vector<std::uint32_t> path = dual_path(context.charts, context.centroids, s.face, target_face, blocked);
  if(path.empty()) {
    report.reason = "no path of triangles joins the singularity to the target without passing another one";
    return Error_code::OK;
  }
  // The element must cover the old zero, so that no trace of it survives: its rings reach from
  // the target triangle to the old one.
  int element_rings = 0;
  {
    std::vector<int> hops(surface.number_of_vertices(), -1);
    std::vector<std::uint32_t> frontier;
    for(std::uint32_t v : surface.soup().triangles[target_face]) {
      hops[v] = 0;
      frontier.push_back(v);
    }
    const auto& old_corners = surface.soup().triangles[s.face];
    auto reached = [&] { return hops[old_corners[0]] >= 0 && hops[old_corners[1]] >= 0 && hops[old_corners[2]] >= 0; };
    while(!reached() && !frontier.empty() && element_rings <= max_element_rings) {
      std::vector<std::uint32_t> next;
      for(std::uint32_t v : frontier)
        for(auto it = surface.vertex_edges_begin(v); it != surface.vertex_edges_end(v); ++it) {
          const auto& ends = surface.edge_vertices(*it);
          const std::uint32_t w = ends[0] == v ? ends[1] : ends[0];
          if(hops[w] < 0) {
            hops[w] = element_rings + 1;
            next.push_back(w);
          }
        }
      frontier.swap(next);
      ++element_rings;
    }
    element_rings = std::max(1, element_rings);
    if(element_rings > max_element_rings) {
      report.reason = "the target is more than " + std::to_string(max_element_rings - 1) +
                      " edges from the singularity; move it in shorter steps";
      return Error_code::OK;
    }
  }
  // The element's phase: the rotation (of its reference direction) that best matches the old
  // directions on its support, weighted by the distance from the target.
  internal::Field_constraints element(surface.number_of_vertices());
  std::vector<std::uint32_t> element_support;
  {
    const Surface_location at = Surface_location::in_face(target_face, target_b);
    const Point_3d centre = location_point(surface, at);
    double best_mismatch = std::numeric_limits<double>::infinity();
    constexpr int candidates = 72;
    for(int c = 0; c < candidates; ++c) {
      Design_element e = Design_element::singular(at, s.index_numerator);
      e.rings = element_rings;
      e.direction = surface.face_direction(target_face, 2 * 3.14159265358979323846 * c / candidates);
      internal::Field_constraints trial(surface.number_of_vertices());
      std::vector<std::vector<std::uint32_t>> vertices;
      std::string message;
      if(internal::add_design_elements(surface, n, {e}, trial, vertices, &message) != Error_code::OK || vertices.empty())
        continue;
      double mismatch = 0.;
      for(std::uint32_t v : vertices[0]) {
        const std::complex<double> old = field.representative(v);
        const double modulus = std::abs(old);
        if(!(modulus > 0.))
          continue;
        mismatch += distance_3(surface.soup().points[v], centre) * std::norm(trial.hard_value[v] - old / modulus);
      }
      if(mismatch < best_mismatch) {
        best_mismatch = mismatch;
        element = trial;
        element_support = vertices[0];
      }
    }
    if(element_support.empty()) {
      report.reason = "no singular element could be built at the target";
      return Error_code::OK;
    }
  }
  // In the target triangle the exact linear element s·e^{ic}·w (or w̄), whose interpolant
  // vanishes exactly at the target, with the phase and scale of the element's values there.
  const auto& charts = context.charts;
  const auto& corners = surface.soup().triangles[target_face];
  std::complex<double> exact[3];
  {
    const auto xt = charts.to_chart(target_face, target_b);
    std::complex<double> model[3], match = 0.;
    double model_size = 0., element_size = 0.;
    for(int k = 0; k < 3; ++k) {
      const auto& q = charts.corner(target_face, k);
      const std::complex<double> w(q[0] - xt[0], q[1] - xt[1]);
      model[k] = s.index_numerator > 0 ? w : std::conj(w);
      const std::uint32_t c = 3 * target_face + static_cast<std::uint32_t>(k);
      const std::complex<double> u = element.is_hard[corners[k]] ? element.hard_value[corners[k]] : std::complex<double>(1., 0.);
      const std::complex<double> in_face =
        power_of_angle(surface.vertex_to_face_angle(c), n) * (surface.corner_orientation(c) > 0 ? u : std::conj(u));
      match += std::conj(model[k]) * in_face;
      model_size += std::abs(model[k]);
      element_size += std::abs(in_face);
    }
    const std::complex<double> phase = std::abs(match) > 0. ? match / std::abs(match) : std::complex<double>(1., 0.);
    const double scale = model_size > 0. ? element_size / model_size : 1.;
    for(int k = 0; k < 3; ++k) {
      const std::uint32_t c = 3 * target_face + static_cast<std::uint32_t>(k);
      const std::complex<double> u = scale * phase * model[k] / power_of_angle(surface.vertex_to_face_angle(c), n);
      exact[k] = surface.corner_orientation(c) > 0 ? u : std::conj(u);
    }
  }
  report.reason = "no region of up to " + std::to_string(element_rings + 1 + options.max_rings) +
                  " rings around the path held the element with only the moved singularity";
  Edit_options grown = options;
  grown.initial_rings = options.initial_rings + element_rings + 1;
  grown.max_rings = options.max_rings + element_rings + 1;
  const Error_code code = grow_and_try(
    context, path, {s.face}, grown, false, report, [&](const std::vector<std::uint8_t>& in, bool& done) {
      std::vector<std::uint8_t> free = interior_vertices(surface, in);
      for(std::uint32_t v : element_support)
        if(!free[v])
          return Error_code::OK; // the element needs a shell of free vertices around it: grow
      std::vector<std::complex<double>> values = field.representatives();
      for(std::uint32_t v : element_support) {
        values[v] = element.hard_value[v];
        free[v] = 0;
      }
      for(int k = 0; k < 3; ++k) {
        values[corners[k]] = exact[k];
        free[corners[k]] = 0;
      }
      report.free_vertices = static_cast<std::size_t>(std::count(free.begin(), free.end(), 1));
      if(const Error_code e = solve_dirichlet(surface, n, options.weights, free, values); e != Error_code::OK)
        return e;
      Reflection_field candidate(field.surface_pointer(), n, std::move(values));
      Singularity_report after;
      compute_singularities(candidate, after);
      for(std::uint32_t f : report.region_faces)
        if(after.face_numerators[f] != (f == target_face ? s.index_numerator : 0))
          return Error_code::OK;
      result = std::move(candidate);
      report.reason = "moved the singularity to triangle " + std::to_string(target_face) + " with an element of " +
                      std::to_string(element_rings) + " rings in a disk of " + std::to_string(report.region_faces.size()) +
                      " triangles (" + std::to_string(report.rings) + " rings around the path)";
      done = true;
      return Error_code::OK;
    });
  finish(result, report, start);
  return code;
}

Error_code reduce_singularities(const Reflection_field& field, const Reduction_options& options, Reflection_field& result,
                                Reduction_report& report)
{
  const auto start = Clock::now();
  report = Reduction_report();
  if(field.is_empty() || !(options.max_distance >= 0.) || !std::isfinite(options.max_distance) ||
     options.edit.initial_rings < 0 || options.edit.max_rings < options.edit.initial_rings)
    return Error_code::ERROR_INVALID_ARGUMENT;
  const Field_surface& surface = field.surface();
  report.max_distance = options.max_distance > 0. ? options.max_distance : 4. * surface.mean_edge_length();
  result = field;
  Edit_context context(result);
  report.singularities_before = context.singularities.singularities.size();
  report.numerator_sum_before = context.singularities.numerator_sum;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> refused; // face pairs, smaller first
  const std::vector<std::uint8_t> open(surface.number_of_faces(), 0);
  std::unordered_map<std::uint32_t, double> distance;
  std::unordered_map<std::uint32_t, std::uint32_t> previous;
  bool progress = true;
  while(progress && report.cancellations < options.max_cancellations) {
    progress = false;
    // Candidate pairs: opposite numerators within the distance along the dual graph.
    struct Pair
    {
      double distance;
      std::uint32_t a, b;
    };
    std::vector<Pair> pairs;
    const auto& numerators = context.singularities.face_numerators;
    for(const Singularity& s : context.singularities.singularities) {
      dual_distances(context.charts, context.centroids, s.face, invalid, open, report.max_distance, distance, previous);
      for(const auto& [g, d] : distance)
        if(d <= report.max_distance && g > s.face && numerators[g] == -s.index_numerator &&
           std::find(refused.begin(), refused.end(), std::make_pair(s.face, g)) == refused.end())
          pairs.push_back({d, s.face, g});
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
      return x.distance < y.distance || (x.distance == y.distance && std::make_pair(x.a, x.b) < std::make_pair(y.a, y.b));
    });
    for(const Pair& p : pairs) {
      if(report.cancellations >= options.max_cancellations)
        break;
      // An earlier cancellation of this pass may have changed them.
      const auto& now = context.singularities.face_numerators;
      if(now[p.a] == 0 || now[p.a] != -now[p.b])
        continue;
      Reflection_field next;
      Edit_report edit;
      // Noise comes in clusters: a region may hold several singularities if they sum to zero.
      if(const Error_code code = cancel_in_context(context, p.a, p.b, options.edit, true, next, edit); code != Error_code::OK)
        return code;
      if(edit.success) {
        result = std::move(next);
        context.rebind(result);
        ++report.cancellations;
        progress = true;
      } else {
        refused.emplace_back(p.a, p.b);
        ++report.refused_pairs;
      }
    }
  }
  report.singularities_after = context.singularities.singularities.size();
  report.numerator_sum_after = context.singularities.numerator_sum;
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return Error_code::OK;
}

} // namespace ReSy
