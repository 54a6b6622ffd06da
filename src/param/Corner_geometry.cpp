// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/param/Corner_geometry.h>

#include "internal/geometry.h"
#include "param/param_charts.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ReSy {

namespace {

// e1 along c0 -> c1, n from the stored order, e2 = n x e1 (Field_surface's convention); a
// degenerate triangle keeps whatever normalizes.
void face_frame(const std::array<Point_3d, 3>& c, Point_3d& e1, Point_3d& e2)
{
  using namespace internal;
  e1 = sub(c[1], c[0]);
  if(!normalize(e1))
    e1 = {1., 0., 0.};
  Vec3 n = triangle_normal(c[0], c[1], c[2]);
  if(!normalize(n)) {
    // any unit vector orthogonal to e1
    n = std::abs(e1[0]) < 0.9 ? Vec3{1., 0., 0.} : Vec3{0., 1., 0.};
    n = sub(n, scale(e1, dot(n, e1)));
    normalize(n);
  }
  e2 = cross(n, e1);
}

} // namespace

Corner_geometry corner_geometry(const Surface& surface)
{
  Corner_geometry geometry;
  geometry.corners.resize(surface.number_of_faces());
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f)
    for(int k = 0; k < 3; ++k)
      geometry.corners[f][k] = surface.points()[surface.triangles()[f][k]];
  return geometry;
}

Error_code check_corner_geometry(const Surface& surface, const Corner_geometry& geometry, double relative_tolerance,
                                 Error_detail* detail)
{
  if(geometry.corners.size() != surface.number_of_faces())
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the corner geometry has " + std::to_string(geometry.corners.size()) +
                              " triangles, the surface " + std::to_string(surface.number_of_faces()));
  for(std::uint32_t f = 0; f < geometry.corners.size(); ++f)
    for(const auto& p : geometry.corners[f])
      for(double x : p)
        if(!std::isfinite(x))
          return internal::fail(Error_code::ERROR_NON_FINITE_COORDINATE, detail,
                                "triangle " + std::to_string(f) + " has a non-finite corner coordinate");
  const Soup_connectivity& connectivity = surface.connectivity();
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
    if(connectivity.edge_degree(e) != 2)
      continue;
    double length[2];
    for(int i = 0; i < 2; ++i) {
      const std::uint32_t side = connectivity.sides_begin(e)[i];
      const auto& c = geometry.corners[side / 3];
      length[i] = internal::distance(c[side % 3], c[(side % 3 + 1) % 3]);
    }
    if(std::abs(length[0] - length[1]) > relative_tolerance * std::max(length[0], length[1]))
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "edge " + std::to_string(e) + " has length " + std::to_string(length[0]) +
                                " in one triangle and " + std::to_string(length[1]) + " in the other");
  }
  return Error_code::OK;
}

Vector_3d face_frame_direction(const Corner_geometry& geometry, std::uint32_t f, double angle)
{
  Point_3d e1, e2;
  face_frame(geometry.corners[f], e1, e2);
  return internal::add(internal::scale(e1, std::cos(angle)), internal::scale(e2, std::sin(angle)));
}

namespace internal {

Param_charts::Param_charts(const Surface& surface, const Corner_geometry& geometry)
{
  const std::uint32_t F = static_cast<std::uint32_t>(surface.number_of_faces());
  m_corner.resize(3 * F);
  m_area.resize(F);
  m_angle.resize(3 * F);
  m_edge_direction.resize(3 * F);
  m_frame.resize(2 * F);
  for(std::uint32_t f = 0; f < F; ++f) {
    const auto& c = geometry.corners[f];
    face_frame(c, m_frame[2 * f], m_frame[2 * f + 1]);
    for(int k = 0; k < 3; ++k) {
      const Vec3 d = sub(c[k], c[0]);
      m_corner[3 * f + k] =
          k == 0 ? Chart_point{0., 0.} : Chart_point{dot(d, m_frame[2 * f]), dot(d, m_frame[2 * f + 1])};
    }
    m_area[f] = 0.5 * norm(triangle_normal(c[0], c[1], c[2]));
    for(int k = 0; k < 3; ++k) {
      const Vec3 a = sub(c[(k + 1) % 3], c[k]), b = sub(c[(k + 2) % 3], c[k]);
      m_angle[3 * f + k] = std::atan2(norm(cross(a, b)), dot(a, b));
      const auto& t = surface.triangles()[f];
      const bool forward = t[k] < t[(k + 1) % 3];
      const Chart_point& p = m_corner[3 * f + k];
      const Chart_point& q = m_corner[3 * f + (k + 1) % 3];
      std::complex<double> z(q[0] - p[0], q[1] - p[1]);
      if(!forward)
        z = -z;
      const double r = std::abs(z);
      m_edge_direction[3 * f + k] = r > 0. ? z / r : std::complex<double>(1., 0.);
    }
  }
}

} // namespace internal
} // namespace ReSy
