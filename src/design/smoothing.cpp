// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/design/smoothing.h>

#include <ReSy/surface/Section.h>
#include <ReSy/surface/Surface.h>

#include "design/placement.h"
#include "internal/geometry.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <chrono>
#include <cmath>

namespace ReSy {

namespace {

using internal::Vec3;
using Sparse = Eigen::SparseMatrix<double>;

struct Laplace_operator
{
  Sparse laplacian;     // negative semi-definite
  Eigen::VectorXd mass; // positive
};

void assemble(const Surface& surface, const std::vector<Point_3d>& p, Smoothing_weights weights, Laplace_operator& op)
{
  const std::size_t V = p.size();
  std::vector<Eigen::Triplet<double>> triplets;
  op.mass = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(V));
  const Soup_connectivity& connectivity = surface.connectivity();
  auto add = [&](std::uint32_t i, std::uint32_t j, double w) {
    triplets.emplace_back(i, j, w);
    triplets.emplace_back(j, i, w);
    triplets.emplace_back(i, i, -w);
    triplets.emplace_back(j, j, -w);
  };
  if(weights == Smoothing_weights::UNIFORM) {
    for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
      const auto ab = connectivity.edge_vertices(e);
      add(ab.first, ab.second, 1.);
      op.mass[ab.first] = op.mass[ab.second] = 1.;
    }
  } else
    for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f) {
      if(connectivity.is_degenerate_indexing(f))
        continue;
      const auto& t = surface.triangles()[f];
      const double area = 0.5 * internal::norm(internal::triangle_normal(p[t[0]], p[t[1]], p[t[2]]));
      for(int k = 0; k < 3; ++k) {
        const std::uint32_t o = t[k], i = t[(k + 1) % 3], j = t[(k + 2) % 3];
        const Vec3 u = internal::sub(p[i], p[o]), v = internal::sub(p[j], p[o]);
        const double s = internal::norm(internal::cross(u, v)); // unsigned: no orientation enters
        if(s > 0.)
          add(i, j, 0.5 * internal::dot(u, v) / s);
        op.mass[o] += area / 3.;
      }
    }
  for(std::size_t v = 0; v < V; ++v)
    if(!(op.mass[static_cast<Eigen::Index>(v)] > 0.))
      op.mass[static_cast<Eigen::Index>(v)] = 1.; // an unused or flat-degenerate vertex keeps its place
  op.laplacian.resize(static_cast<Eigen::Index>(V), static_cast<Eigen::Index>(V));
  op.laplacian.setFromTriplets(triplets.begin(), triplets.end());
}

// One unit normal per vertex from its oriented fan (its sign is arbitrary: only n nᵀ is used).
std::vector<Vec3> fan_normals(const Surface& surface, const std::vector<Point_3d>& p)
{
  std::vector<Vec3> normal(p.size(), Vec3{0., 0., 0.});
  std::vector<Surface::Oriented_corner> fan;
  for(std::uint32_t v = 0; v < p.size(); ++v) {
    if(surface.lifts_begin(v) == surface.lifts_end(v))
      continue;
    bool closed = false;
    surface.oriented_fan(*surface.lifts_begin(v), fan, closed);
    for(const auto& c : fan) {
      const auto& t = surface.triangles()[c.corner / 3];
      const Vec3 n = internal::triangle_normal(p[t[0]], p[t[1]], p[t[2]]);
      normal[v] = internal::add(normal[v], c.reversed ? internal::scale(n, -1.) : n);
    }
    internal::normalize(normal[v]);
  }
  return normal;
}

// The seam term G at positions p (same units as L p).
std::vector<Vec3> seam_force(const Surface& surface, const Section& section, const std::vector<Point_3d>& p,
                             const Laplace_operator& op, const Smoothing_options& options)
{
  std::vector<Vec3> g(p.size(), Vec3{0., 0., 0.});
  const Soup_connectivity& connectivity = surface.connectivity();
  if(options.seam_term == Seam_term::REFLECT) {
    const std::vector<Vec3> normal = fan_normals(surface, p);
    for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
      if(!section.is_seam_edge(connectivity, e))
        continue;
      const auto [i, j] = connectivity.edge_vertices(e);
      const double w = op.laplacian.coeff(i, j);
      for(auto [a, b] : {std::pair{i, j}, std::pair{j, i}}) {
        const double along = internal::dot(normal[a], internal::sub(p[b], p[a]));
        g[a] = internal::add(g[a], internal::scale(normal[a], -2. * options.seam_weight * w * along));
      }
    }
  } else if(options.seam_term == Seam_term::PRESSURE)
    for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f) {
      if(connectivity.is_degenerate_indexing(f))
        continue;
      const auto& t = surface.triangles()[f];
      Vec3 n = internal::scale(internal::triangle_normal(p[t[0]], p[t[1]], p[t[2]]), options.seam_weight / 6.);
      if(section.is_reversed(f))
        n = internal::scale(n, -1.);
      for(auto v : t)
        g[v] = internal::add(g[v], n);
    }
  return g;
}

double total_area(const Surface& surface, const std::vector<Point_3d>& p, Point_3d& centroid)
{
  double area = 0.;
  centroid = {0., 0., 0.};
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f) {
    const auto& t = surface.triangles()[f];
    const double a = 0.5 * internal::norm(internal::triangle_normal(p[t[0]], p[t[1]], p[t[2]]));
    area += a;
    centroid =
        internal::add(centroid, internal::scale(internal::add(internal::add(p[t[0]], p[t[1]]), p[t[2]]), a / 3.));
  }
  if(area > 0.)
    centroid = internal::scale(centroid, 1. / area);
  return area;
}

// One implicit step from p; false when the factorization fails.
bool step(const Surface& surface, const Section& section, const Smoothing_options& options, double initial_area,
          std::vector<Point_3d>& p)
{
  Laplace_operator op;
  assemble(surface, p, options.weights, op);
  const Sparse a = Sparse(op.mass.asDiagonal()) - options.tau * op.laplacian;
  Eigen::SimplicialLDLT<Sparse> solver(a);
  if(solver.info() != Eigen::Success)
    return false;
  const std::vector<Vec3> g = seam_force(surface, section, p, op, options);
  const auto V = static_cast<Eigen::Index>(p.size());
  Eigen::MatrixXd rhs(V, 3);
  for(Eigen::Index v = 0; v < V; ++v)
    for(int d = 0; d < 3; ++d)
      rhs(v, d) = op.mass[v] * p[static_cast<std::size_t>(v)][d] + options.tau * g[static_cast<std::size_t>(v)][d];
  const Eigen::MatrixXd x = solver.solve(rhs);
  if(solver.info() != Eigen::Success || !x.allFinite())
    return false;
  std::vector<std::uint8_t> used(p.size(), 0);
  for(const auto& t : surface.triangles())
    for(auto v : t)
      used[v] = 1;
  for(Eigen::Index v = 0; v < V; ++v)
    if(used[static_cast<std::size_t>(v)])
      p[static_cast<std::size_t>(v)] = {x(v, 0), x(v, 1), x(v, 2)};
  if(options.preserve_area && initial_area > 0.) {
    Point_3d c;
    const double area = total_area(surface, p, c);
    if(area > 0.) {
      const double s = std::sqrt(initial_area / area);
      for(std::size_t v = 0; v < p.size(); ++v)
        if(used[v])
          p[v] = internal::add(c, internal::scale(internal::sub(p[v], c), s));
    }
  }
  return true;
}

std::vector<Point_3d> to_stored(const Surface& surface, const std::vector<Point_3d>& p)
{
  std::vector<Point_3d> out(p.size());
  for(std::size_t v = 0; v < p.size(); ++v)
    for(int d = 0; d < 3; ++d)
      out[v][d] = std::ldexp(p[v][d], surface.scale_exponent());
  return out;
}

Smoothing_frame describe(const Surface& surface, const Section& section, const std::vector<Point_3d>& stored,
                         const Smoothing_options& options)
{
  Smoothing_frame frame;
  Point_3d c;
  frame.area = total_area(surface, stored, c);
  if(options.count_self_intersections || options.control) {
    std::vector<Face_pair> pairs;
    find_intersecting_pairs(stored, surface.triangles(), pairs);
    frame.self_intersecting_pairs = static_cast<long>(pairs.size());
    if(options.allowed.size() == surface.number_of_faces())
      frame.pairs_outside_allowed = static_cast<long>(count_pairs_outside(pairs, options.allowed));
  }
  if(options.measure_seam_distance) {
    Triangle_soup soup{stored, surface.triangles()};
    std::shared_ptr<const Surface> moved;
    if(make_surface(std::move(soup), moved) == Error_code::OK)
      frame.seam_distance = double_curve_seam_distance(*moved, section);
  }
  return frame;
}

} // namespace

Error_code smooth_surface(const Surface& surface, const Section& section, const Smoothing_options& options,
                          std::vector<std::vector<Point_3d>>& frames, Smoothing_report& report, Error_detail* detail)
{
  const auto start = std::chrono::steady_clock::now();
  if(options.frames < 0 || options.frames > 10000 || options.steps_per_frame < 1 || options.steps_per_frame > 1000 ||
     !(options.tau > 0.) || !std::isfinite(options.tau) || !std::isfinite(options.seam_weight) ||
     options.max_halvings < 0 || options.max_halvings > 60)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "frames in [0, 10000], steps in [1, 1000], tau > 0, halvings in [0, 60]");
  if(section.size() != surface.number_of_faces())
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the section does not have one bit per triangle");
  if(options.control && options.allowed.size() != surface.number_of_faces())
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "control needs one allowed flag per triangle");
  if(surface.number_of_faces() == 0)
    return internal::fail(Error_code::ERROR_EMPTY_MESH, detail, "nothing to smooth");

  std::vector<Point_3d> p = surface.normalized_points();
  Point_3d c;
  const double initial_area = total_area(surface, p, c);
  Smoothing_report r;
  std::vector<std::vector<Point_3d>> out;
  out.push_back(surface.points());
  r.frames.push_back(describe(surface, section, out.back(), options));
  std::vector<Face_pair> before, after;
  if(options.control)
    find_intersecting_pairs(surface.points(), surface.triangles(), before);
  bool stopped = false;
  for(int k = 1; k <= options.frames; ++k) {
    int halvings = 0;
    for(int s = 0; s < options.steps_per_frame && !stopped; ++s) {
      std::vector<Point_3d> q = p;
      if(!step(surface, section, options, initial_area, q))
        return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail,
                              "the smoothing system could not be factorized");
      if(options.control) {
        bool accepted = false;
        for(int h = 0; h <= options.max_halvings; ++h) {
          find_intersecting_pairs(to_stored(surface, q), surface.triangles(), after);
          if(design_internal::new_pairs_outside(before, after, options.allowed) == 0) {
            accepted = true;
            break;
          }
          ++halvings;
          for(std::size_t v = 0; v < q.size(); ++v)
            q[v] = internal::lerp(p[v], q[v], 0.5);
        }
        if(!accepted) {
          stopped = true;
          break;
        }
        before.swap(after);
      }
      p = std::move(q);
    }
    out.push_back(to_stored(surface, p));
    Smoothing_frame frame = describe(surface, section, out.back(), options);
    frame.halvings = halvings;
    frame.rejected = stopped;
    r.frames.push_back(frame);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  frames = std::move(out);
  report = std::move(r);
  return Error_code::OK;
}

} // namespace ReSy
