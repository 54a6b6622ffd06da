// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "design/placement.h"

#include "design/design_graph.h"
#include "internal/geometry.h"

#include <ReSy/surface/Soup_connectivity.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <limits>

namespace ReSy {
namespace design_internal {

Point_3d Similarity::apply(const Point_3d& x) const
{
  Point_3d y;
  for(int r = 0; r < 3; ++r)
    y[r] = scale * (rotation[3 * r] * x[0] + rotation[3 * r + 1] * x[1] + rotation[3 * r + 2] * x[2]) + translation[r];
  return y;
}

void polygon_plane(const std::vector<Point_3d>& polygon, Point_3d& centroid, Point_3d& area_vector)
{
  centroid = {0., 0., 0.};
  for(const auto& p : polygon)
    centroid = internal::add(centroid, p);
  centroid = internal::scale(centroid, 1. / static_cast<double>(polygon.size()));
  area_vector = {0., 0., 0.};
  for(std::size_t i = 0; i < polygon.size(); ++i)
    area_vector = internal::add(
        area_vector, internal::scale(internal::cross(internal::sub(polygon[i], centroid),
                                                     internal::sub(polygon[(i + 1) % polygon.size()], centroid)),
                                     0.5));
}

Boundary_fit fit_boundary(const std::vector<Point_3d>& part, const std::vector<Point_3d>& loop, int direction)
{
  const std::size_t m = loop.size();
  Eigen::Vector3d cx = Eigen::Vector3d::Zero(), cy = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> x(m), y(m);
  for(std::size_t i = 0; i < m; ++i) {
    x[i] = Eigen::Vector3d(part[i][0], part[i][1], part[i][2]);
    y[i] = Eigen::Vector3d(loop[i][0], loop[i][1], loop[i][2]);
    cx += x[i];
    cy += y[i];
  }
  cx /= static_cast<double>(m);
  cy /= static_cast<double>(m);
  double sx = 0., sy = 0.;
  for(std::size_t i = 0; i < m; ++i) {
    x[i] -= cx;
    y[i] -= cy;
    sx += x[i].squaredNorm();
    sy += y[i].squaredNorm();
  }
  Boundary_fit best;
  double best_residual = std::numeric_limits<double>::infinity();
  for(int d : {1, -1}) {
    if(direction != 0 && d != direction)
      continue;
    for(std::size_t s = 0; s < m; ++s) {
      Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
      for(std::size_t i = 0; i < m; ++i) {
        const std::size_t j = d > 0 ? (s + i) % m : (s + m - i) % m;
        h += y[i] * x[j].transpose();
      }
      // Horn's quaternion form: the largest eigenvalue of N is max over rotations of sum y . R x.
      const Eigen::Matrix3d S = h.transpose(); // S(a, b) = sum x_a y_b
      Eigen::Matrix4d n;
      n << S(0, 0) + S(1, 1) + S(2, 2), S(1, 2) - S(2, 1), S(2, 0) - S(0, 2), S(0, 1) - S(1, 0), S(1, 2) - S(2, 1),
          S(0, 0) - S(1, 1) - S(2, 2), S(0, 1) + S(1, 0), S(2, 0) + S(0, 2), S(2, 0) - S(0, 2), S(0, 1) + S(1, 0),
          -S(0, 0) + S(1, 1) - S(2, 2), S(1, 2) + S(2, 1), S(0, 1) - S(1, 0), S(2, 0) + S(0, 2), S(1, 2) + S(2, 1),
          -S(0, 0) - S(1, 1) + S(2, 2);
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(n);
      const double trace = eigen.eigenvalues()[3];
      const double residual = sx > 0. ? sy - trace * trace / sx : sy;
      if(residual < best_residual) {
        best_residual = residual;
        const Eigen::Vector4d q = eigen.eigenvectors().col(3);
        const Eigen::Matrix3d r = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
        const double c = sx > 0. ? trace / sx : 1.;
        const Eigen::Vector3d t = cy - c * r * cx;
        for(int a = 0; a < 3; ++a)
          for(int b = 0; b < 3; ++b)
            best.transform.rotation[3 * a + b] = r(a, b);
        best.transform.scale = c;
        best.transform.translation = {t[0], t[1], t[2]};
        best.shift = s;
        best.direction = d;
      }
    }
  }
  best.rms = std::sqrt(std::max(0., best_residual) / static_cast<double>(m));
  return best;
}

std::size_t new_pairs_outside(const std::vector<Face_pair>& before, const std::vector<Face_pair>& after,
                              const std::vector<std::uint8_t>& allowed)
{
  std::size_t n = 0;
  for(const auto& q : after)
    if((!allowed[q.first] || !allowed[q.second]) && !std::binary_search(before.begin(), before.end(), q))
      ++n;
  return n;
}

Relax_result relax_vertices(Triangle_soup& soup, const std::vector<std::uint8_t>& movable, int iterations, double step,
                            const std::vector<std::uint8_t>* allowed, int max_halvings)
{
  Relax_result result;
  const Soup_connectivity connectivity(soup);
  const Vertex_graph graph(connectivity, soup.points.size());
  std::vector<std::uint8_t> moved_faces(soup.triangles.size(), 0);
  for(std::size_t f = 0; f < soup.triangles.size(); ++f)
    for(auto v : soup.triangles[f])
      if(movable[v])
        moved_faces[f] = 1;
  std::vector<Face_pair> before, after;
  if(allowed)
    find_intersecting_pairs(soup.points, soup.triangles, before, &moved_faces);
  for(int it = 0; it < iterations; ++it) {
    std::vector<Point_3d> target = soup.points;
    for(std::uint32_t v = 0; v < soup.points.size(); ++v) {
      if(!movable[v] || graph.degree(v) == 0)
        continue;
      Point_3d mean{0., 0., 0.};
      for(std::uint32_t k = 0; k < graph.degree(v); ++k)
        mean = internal::add(mean, soup.points[graph.neighbor(v, k)]);
      mean = internal::scale(mean, 1. / graph.degree(v));
      target[v] = internal::lerp(soup.points[v], mean, step);
    }
    if(!allowed) {
      soup.points = std::move(target);
      ++result.iterations;
      continue;
    }
    bool accepted = false;
    for(int h = 0; h <= max_halvings && !accepted; ++h) {
      find_intersecting_pairs(target, soup.triangles, after, &moved_faces);
      if(new_pairs_outside(before, after, *allowed) == 0) {
        accepted = true;
        break;
      }
      ++result.halvings;
      for(std::uint32_t v = 0; v < soup.points.size(); ++v)
        if(movable[v])
          target[v] = internal::lerp(soup.points[v], target[v], 0.5);
    }
    if(!accepted) {
      ++result.rejected;
      break;
    }
    soup.points = std::move(target);
    before.swap(after);
    ++result.iterations;
  }
  return result;
}

} // namespace design_internal
} // namespace ReSy
