// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/topology/edit_singularities.h>

#include "internal/Union_find.h"
#include "topology/face_charts.h"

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

constexpr double two_pi = 6.28318530717958647692;

double wrap_angle(double a) { return a - two_pi * std::round(a / two_pi); }

/// Sparse SPD solve of a scalar problem on the free vertices; false if it fails.
bool solve_scalar(const std::vector<Eigen::Triplet<double>>& triplets, Eigen::Index size, const Eigen::VectorXd& rhs,
                  Eigen::VectorXd& x)
{
  Eigen::SparseMatrix<double> A(size, size);
  A.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
  if(ldlt.info() != Eigen::Success)
    return false;
  x = ldlt.solve(rhs);
  return ldlt.info() == Eigen::Success && x.allFinite();
}

/*
 * Re-solves the field on the interior of a disk region R so that its triangles get the index
 * numerators `wanted` (0 everywhere for a cancellation), keeping every other value.
 *
 * A linear (Dirichlet) re-solve of the representatives would keep the zeros of a field that is
 * already nearly harmonic, such as a smoothest field, so the directions are solved as lifted
 * angles instead (the angle form of math.md §1.1/§2.1). R is a disk, so its vertex frames can be
 * given signs σ_v that make every edge orientation-preserving (σ flips across `edge_flips`); with
 * b_v = σ_v·arg(u_v), the field layer's Δ of edge e = (i, j) is σ_j·(b_j − b_i − c_e) mod 2π, c_e =
 * σ_j·N·κ_e. Writing b_j − b_i − c_e = 2π p_e + d_e with |d_e| < π, the numerator of a triangle is
 * (N K_f − Σ ε c_e)/2π − Σ ε p_e (ε the boundary orientation of the triangle in R), so the index
 * changes only through the integer jumps p_e. The jumps are changed along a spanning tree of the
 * dual graph of R (edges with a free end), which moves every unit of index to where it is wanted
 * (Stokes: the total is kept); then the angles b minimize Σ w_e (b_j − b_i − c_e − 2π p_e)² with
 * the values outside the interior fixed — a lifted harmonic angle field, without zeros as long as
 * every |d_e| stays below π. The moduli are the harmonic interpolation of the fixed ones; with an
 * `exact_face` the moduli at its corners are set so that its interpolant vanishes at `exact_b`.
 */
Error_code resolve_region(const Reflection_field& field, const Singularity_report& singularities,
                          const std::vector<std::uint8_t>& in, const std::vector<std::uint32_t>& region_faces,
                          const std::unordered_map<std::uint32_t, int>& wanted, std::uint32_t exact_face,
                          const std::array<double, 3>& exact_b, Laplacian_weights weights, std::vector<std::uint8_t>& free,
                          Reflection_field& out, std::string& why)
{
  const Field_surface& surface = field.surface();
  const auto& triangles = surface.soup().triangles;
  const int n = field.symmetry();
  const std::uint32_t V = static_cast<std::uint32_t>(surface.number_of_vertices());
  free = interior_vertices(surface, in);
  // Edges of R and the signs σ by breadth-first search over them.
  std::vector<std::uint32_t> edges;
  {
    std::unordered_map<std::uint32_t, int> seen;
    for(std::uint32_t f : region_faces)
      for(std::uint32_t k = 0; k < 3; ++k)
        if(seen.emplace(surface.edge_of_side(3 * f + k), 0).second)
          edges.push_back(surface.edge_of_side(3 * f + k));
  }
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> incident;
  for(std::uint32_t e : edges)
    for(int end = 0; end < 2; ++end)
      incident[surface.edge_vertices(e)[end]].push_back(e);
  std::vector<int> sigma(V, 0);
  {
    const std::uint32_t root = triangles[region_faces.front()][0];
    sigma[root] = 1;
    std::vector<std::uint32_t> stack{root};
    while(!stack.empty()) {
      const std::uint32_t v = stack.back();
      stack.pop_back();
      for(std::uint32_t e : incident[v]) {
        const auto& ends = surface.edge_vertices(e);
        const std::uint32_t w = ends[0] == v ? ends[1] : ends[0];
        const int s = surface.edge_flips(e) ? -sigma[v] : sigma[v];
        if(sigma[w] == 0) {
          sigma[w] = s;
          stack.push_back(w);
        } else if(sigma[w] != s) {
          why = "the frames of the region cannot be made consistent (not a disk?)";
          return Error_code::OK;
        }
      }
    }
  }
  // Lifted angles and the jumps of the current field.
  std::vector<double> b(V, 0.);
  for(const auto& [v, list] : incident)
    b[v] = sigma[v] * std::arg(field.representative(v));
  std::unordered_map<std::uint32_t, double> connection; // c_e
  std::unordered_map<std::uint32_t, long> jump;         // p_e
  for(std::uint32_t e : edges) {
    const auto [i, j] = surface.edge_vertices(e);
    const double c = sigma[j] * n * surface.edge_transport_angle(e);
    connection[e] = c;
    const double x = b[j] - b[i] - c;
    jump[e] = std::lround((x - wrap_angle(x)) / two_pi);
  }
  // The index to move: current minus wanted numerator, per triangle of R.
  std::unordered_map<std::uint32_t, long> excess;
  long total = 0;
  for(std::uint32_t f : region_faces) {
    const auto it = wanted.find(f);
    const long x = singularities.face_numerators[f] - (it == wanted.end() ? 0 : it->second);
    excess[f] = x;
    total += x;
  }
  if(total != 0) {
    why = "the wanted indices do not sum to those of the region";
    return Error_code::OK;
  }
  // ε_fe: +1 if triangle f, oriented as R (τ_f), runs edge e from its smaller to its larger end.
  // τ_f follows from σ: σ_v = τ_f · corner_orientation(v in f) for every corner.
  auto epsilon = [&](std::uint32_t f, std::uint32_t k) {
    const int tau = sigma[triangles[f][0]] * surface.corner_orientation(3 * f);
    const std::uint32_t e = surface.edge_of_side(3 * f + k);
    const bool forward = triangles[f][k] == surface.edge_vertices(e)[0];
    return tau * (forward ? 1 : -1);
  };
  // Dual spanning forest through edges with a free end; leaves pass their excess to their parents.
  {
    std::unordered_map<std::uint32_t, std::pair<std::uint32_t, std::uint32_t>> parent; // face -> (parent, own side)
    std::unordered_map<std::uint32_t, char> visited;
    std::vector<std::uint32_t> order;
    for(std::uint32_t root : region_faces) {
      if(visited.count(root))
        continue;
      visited[root] = 1;
      const std::size_t first = order.size();
      order.push_back(root);
      for(std::size_t q = first; q < order.size(); ++q) {
        const std::uint32_t f = order[q];
        for(std::uint32_t k = 0; k < 3; ++k) {
          const std::uint32_t e = surface.edge_of_side(3 * f + k);
          const auto& ends = surface.edge_vertices(e);
          if(!free[ends[0]] && !free[ends[1]])
            continue; // its jump is fixed by the kept values
          for(auto it = surface.fan_begin(ends[0]); it != surface.fan_end(ends[0]); ++it) {
            const std::uint32_t g = Field_surface::corner_face(*it);
            if(g == f || !in[g] || visited.count(g))
              continue;
            for(std::uint32_t m = 0; m < 3; ++m)
              if(surface.edge_of_side(3 * g + m) == e) {
                visited[g] = 1;
                parent[g] = {f, 3 * g + m};
                order.push_back(g);
              }
          }
        }
      }
      for(std::size_t q = order.size() - 1; q > first; --q) {
        const std::uint32_t f = order[q];
        const auto [up, side] = parent[f];
        // With only the parent edge left, Σ_e ε δp_e = excess_f gives δp = ε·excess (ε = ±1);
        // the parent runs that edge the other way and inherits the excess.
        jump[surface.edge_of_side(side)] += epsilon(f, side % 3) * excess[f];
        excess[up] += excess[f];
        excess[f] = 0;
      }
      if(excess[root] != 0) {
        why = "part of the region is cut off by kept values and holds index";
        return Error_code::OK;
      }
    }
  }
  // Lifted harmonic angles and harmonic moduli on the free vertices.
  std::vector<std::uint32_t> id(V, invalid);
  std::uint32_t count = 0;
  for(const auto& [v, list] : incident)
    if(free[v])
      id[v] = count++;
  if(count == 0) {
    why = "the region has no interior vertex";
    return Error_code::OK;
  }
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::VectorXd rhs_angle = Eigen::VectorXd::Zero(count), rhs_modulus = Eigen::VectorXd::Zero(count);
  for(std::uint32_t e : edges) {
    const auto [i, j] = surface.edge_vertices(e);
    if(!free[i] && !free[j])
      continue;
    const double w = edge_weight(surface, e, weights);
    const double g = connection[e] + two_pi * static_cast<double>(jump[e]); // b_j − b_i ≈ g
    for(const std::uint32_t x : {i, j}) {
      if(!free[x])
        continue;
      const std::uint32_t y = x == i ? j : i;
      triplets.emplace_back(id[x], id[x], w);
      rhs_angle[id[x]] += w * (x == j ? g : -g);
      if(free[y])
        triplets.emplace_back(id[x], id[y], -w);
      else {
        rhs_angle[id[x]] += w * b[y];
        rhs_modulus[id[x]] += w * std::abs(field.representative(y));
      }
    }
  }
  Eigen::VectorXd angle, modulus;
  if(!solve_scalar(triplets, count, rhs_angle, angle) || !solve_scalar(triplets, count, rhs_modulus, modulus))
    return Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
  std::vector<std::complex<double>> values = field.representatives();
  for(std::uint32_t v = 0; v < V; ++v)
    if(id[v] != invalid)
      values[v] = std::polar(std::max(modulus[id[v]], 1e-300), sigma[v] * angle[id[v]]);
  if(exact_face != invalid) {
    // Moduli λ_k/b_k at the corners, Σ λ_k e^{iα_k} = 0 (α_k the face-frame angles): the
    // interpolant then vanishes at exact_b.
    const auto& t = triangles[exact_face];
    std::complex<double> unit_in_face[3];
    for(int k = 0; k < 3; ++k) {
      const std::uint32_t c = 3 * exact_face + static_cast<std::uint32_t>(k);
      const std::complex<double> u = values[t[k]] / std::abs(values[t[k]]);
      unit_in_face[k] = power_of_angle(surface.vertex_to_face_angle(c), n) * (surface.corner_orientation(c) > 0 ? u : std::conj(u));
    }
    // λ ∝ the cofactors of [cos α; sin α; 1].
    double lambda[3];
    for(int k = 0; k < 3; ++k) {
      const std::complex<double>& p = unit_in_face[(k + 1) % 3];
      const std::complex<double>& q = unit_in_face[(k + 2) % 3];
      lambda[k] = p.real() * q.imag() - p.imag() * q.real();
    }
    const double sum = lambda[0] + lambda[1] + lambda[2];
    if(!(std::abs(sum) > 0.)) {
      why = "the target triangle does not wind";
      return Error_code::OK;
    }
    double mean = 0.;
    for(int k = 0; k < 3; ++k) {
      lambda[k] /= sum;
      if(!(lambda[k] > 0.)) {
        why = "the directions at the target triangle do not surround a zero";
        return Error_code::OK;
      }
      mean += std::abs(values[t[k]]) / 3.;
    }
    double scale = 0.;
    for(int k = 0; k < 3; ++k)
      scale += lambda[k] / exact_b[k] / 3.;
    for(int k = 0; k < 3; ++k)
      values[t[k]] *= (mean / scale) * (lambda[k] / exact_b[k]) / std::abs(values[t[k]]);
  }
  out = Reflection_field(field.surface_pointer(), n, std::move(values));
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
    std::vector<std::uint8_t> free;
    Reflection_field candidate;
    std::string why;
    if(const Error_code e = resolve_region(field, context.singularities, in, report.region_faces, {}, invalid, {}, options.weights,
                                           free, candidate, why);
       e != Error_code::OK)
      return e;
    report.free_vertices = static_cast<std::size_t>(std::count(free.begin(), free.end(), 1));
    auto clean = [&](const Reflection_field& x) {
      if(x.is_empty())
        return false;
      Singularity_report after;
      compute_singularities(x, after);
      for(std::uint32_t f : report.region_faces)
        if(after.face_numerators[f] != 0)
          return false;
      return true;
    };
    if(!clean(candidate)) {
      // Where the lifted angles turn too fast (by more than π/N across an edge), the linear
      // harmonic extension of the representatives sometimes does better (noise clusters).
      std::vector<std::complex<double>> values = field.representatives();
      if(const Error_code e = solve_dirichlet(field.surface(), field.symmetry(), options.weights, free, values);
         e != Error_code::OK)
        return e;
      candidate = Reflection_field(field.surface_pointer(), field.symmetry(), std::move(values));
      if(!clean(candidate)) {
        report.reason = why.empty() ? "singular triangles remained in the region after " + std::to_string(options.max_rings) + " rings"
                                    : why + " (" + std::to_string(report.rings) + " rings)";
        return Error_code::OK;
      }
    }
    result = std::move(candidate);
    report.reason = "cancelled in a disk of " + std::to_string(report.region_faces.size()) + " triangles (" +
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
  report.reason = "a singularity other than the moved one remained in the region after " +
                  std::to_string(options.max_rings) + " rings";
  const std::unordered_map<std::uint32_t, int> wanted{{target_face, s.index_numerator}};
  const Error_code code = grow_and_try(
    context, path, {s.face}, options, false, report, [&](const std::vector<std::uint8_t>& in, bool& done) {
      const std::vector<std::uint8_t> interior = interior_vertices(surface, in);
      for(std::uint32_t v : surface.soup().triangles[target_face])
        if(!interior[v])
          return Error_code::OK; // the exact zero needs free corners: grow
      std::vector<std::uint8_t> free;
      Reflection_field candidate;
      std::string why;
      if(const Error_code e = resolve_region(field, context.singularities, in, report.region_faces, wanted, target_face,
                                             target_b, options.weights, free, candidate, why);
         e != Error_code::OK)
        return e;
      report.free_vertices = static_cast<std::size_t>(std::count(free.begin(), free.end(), 1));
      if(candidate.is_empty()) {
        report.reason = why + " (" + std::to_string(report.rings) + " rings)";
        return Error_code::OK;
      }
      Singularity_report after;
      compute_singularities(candidate, after);
      for(std::uint32_t f : report.region_faces)
        if(after.face_numerators[f] != (f == target_face ? s.index_numerator : 0))
          return Error_code::OK;
      result = std::move(candidate);
      report.reason = "moved the singularity to triangle " + std::to_string(target_face) + " in a disk of " +
                      std::to_string(report.region_faces.size()) + " triangles (" + std::to_string(report.rings) + " rings)";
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
