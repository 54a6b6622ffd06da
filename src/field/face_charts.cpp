// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "field/face_charts.h"

#include "internal/geometry.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>

namespace ReSy {
namespace internal {

namespace {

Point_2d unit_2(const Point_2d& a)
{
  const double n = std::hypot(a[0], a[1]);
  return n > 0. ? Point_2d{a[0] / n, a[1] / n} : Point_2d{1., 0.};
}

} // namespace

int orientation_2(const Point_2d& p, const Point_2d& q, const Point_2d& r)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const CGAL::Orientation o = CGAL::orientation(K::Point_2(p[0], p[1]), K::Point_2(q[0], q[1]), K::Point_2(r[0], r[1]));
  return o == CGAL::LEFT_TURN ? 1 : (o == CGAL::RIGHT_TURN ? -1 : 0);
}

void face_frame(const Point_3d& p0, const Point_3d& p1, const Point_3d& p2, Vector_3d& e1, Vector_3d& e2)
{
  const Vector_3d u = sub(p1, p0), w = sub(p2, p0);
  Vector_3d n = cross(u, w);
  e1 = u;
  if(!normalize(e1)) {
    e1 = w;
    if(!normalize(e1))
      e1 = {1., 0., 0.};
  }
  if(!normalize(n)) {
    // A collinear triangle has no plane: take any normal perpendicular to e1.
    n = cross(e1, std::abs(e1[0]) < 0.9 ? Vector_3d{1., 0., 0.} : Vector_3d{0., 1., 0.});
    normalize(n);
  }
  e2 = cross(n, e1);
}

std::array<Point_2d, 3> chart_corners(const Point_3d& p0, const Point_3d& p1, const Point_3d& p2, const Vector_3d& e1,
                                      const Vector_3d& e2)
{
  const Vector_3d d1 = sub(p1, p0), d2 = sub(p2, p0);
  return {{Point_2d{0., 0.}, Point_2d{dot(d1, e1), dot(d1, e2)}, Point_2d{dot(d2, e1), dot(d2, e2)}}};
}

std::array<Point_2d, 3> barycentric_gradients(const std::array<Point_2d, 3>& q)
{
  const double total = twice_signed_area(q);
  std::array<Point_2d, 3> g{};
  if(!(std::abs(total) > 0.))
    return g;
  for(int k = 0; k < 3; ++k) {
    const Point_2d& a = q[(k + 1) % 3];
    const Point_2d& c = q[(k + 2) % 3];
    g[k] = {(a[1] - c[1]) / total, (c[0] - a[0]) / total};
  }
  return g;
}

namespace {

std::vector<std::uint32_t> opposite_sides(const Soup_connectivity& connectivity, std::uint32_t F)
{
  std::vector<std::uint32_t> opposite(3 * static_cast<std::size_t>(F));
  for(std::uint32_t side = 0; side < 3 * F; ++side)
    opposite[side] = connectivity.opposite_side(side);
  return opposite;
}

} // namespace

Face_charts::Face_charts(const Surface& surface)
  : m_surface(&surface)
{
  const Triangle_soup& soup = surface.soup();
  const std::uint32_t F = static_cast<std::uint32_t>(soup.triangles.size());
  m_opposite = opposite_sides(surface.connectivity(), F);
  m_corner.resize(2 * F);
  m_proper.resize(F);
  for(std::uint32_t f = 0; f < F; ++f) {
    const auto& t = soup.triangles[f];
    const Point_3d &p0 = soup.points[t[0]], &p1 = soup.points[t[1]], &p2 = soup.points[t[2]];
    Vector_3d e1, e2;
    face_frame(p0, p1, p2, e1, e2);
    const auto q = chart_corners(p0, p1, p2, e1, e2);
    m_corner[2 * f] = q[1];
    m_corner[2 * f + 1] = q[2];
    m_proper[f] = orientation_2(q[0], q[1], q[2]) > 0 ? 1 : 0;
  }
}

Face_charts::Face_charts(const Field_surface& surface)
  : m_surface(&surface.surface())
  , m_field_surface(&surface)
{
  const Triangle_soup& soup = surface.soup();
  const std::uint32_t F = static_cast<std::uint32_t>(soup.triangles.size());
  m_opposite = opposite_sides(surface.surface().connectivity(), F);
  m_corner.resize(2 * F);
  m_proper.resize(F);
  for(std::uint32_t f = 0; f < F; ++f) {
    const auto& t = soup.triangles[f];
    const auto q =
        chart_corners(soup.points[t[0]], soup.points[t[1]], soup.points[t[2]], surface.face_e1(f), surface.face_e2(f));
    m_corner[2 * f] = q[1];
    m_corner[2 * f + 1] = q[2];
    m_proper[f] = orientation_2(q[0], q[1], q[2]) > 0 ? 1 : 0;
  }
}

void Face_charts::frame(std::uint32_t f, Vector_3d& e1, Vector_3d& e2) const
{
  if(m_field_surface != nullptr) {
    e1 = m_field_surface->face_e1(f);
    e2 = m_field_surface->face_e2(f);
    return;
  }
  const Triangle_soup& soup = m_surface->soup();
  const auto& t = soup.triangles[f];
  face_frame(soup.points[t[0]], soup.points[t[1]], soup.points[t[2]], e1, e2);
}

bool Face_charts::is_seam_side(std::uint32_t side) const
{
  const Soup_connectivity& connectivity = m_surface->connectivity();
  return m_opposite[side] != invalid && connectivity.is_seam_as_stored(connectivity.edge_of_side(side));
}

Point_2d Face_charts::to_chart(std::uint32_t f, const std::array<double, 3>& b) const
{
  const Point_2d a = corner(f, 0), c1 = corner(f, 1), c2 = corner(f, 2);
  return {b[0] * a[0] + b[1] * c1[0] + b[2] * c2[0], b[0] * a[1] + b[1] * c1[1] + b[2] * c2[1]};
}

std::array<double, 3> Face_charts::to_barycentric(std::uint32_t f, const Point_2d& x) const
{
  const std::array<Point_2d, 3> chart = corners(f);
  const Point_2d* q[3] = {&chart[0], &chart[1], &chart[2]};
  auto area = [](const Point_2d& a, const Point_2d& b, const Point_2d& c) {
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  };
  const double total = area(*q[0], *q[1], *q[2]);
  if(!(std::abs(total) > 0.))
    return {{1. / 3, 1. / 3, 1. / 3}};
  std::array<double, 3> b{};
  for(int k = 0; k < 3; ++k)
    b[k] = area(x, *q[(k + 1) % 3], *q[(k + 2) % 3]) / total;
  // b0 from the others keeps the sum exactly 1 up to one rounding.
  b[0] = 1. - b[1] - b[2];
  return b;
}

Vector_3d Face_charts::to_3d(std::uint32_t f, const Point_2d& d) const
{
  Vector_3d e1, e2;
  frame(f, e1, e2);
  return {d[0] * e1[0] + d[1] * e2[0], d[0] * e1[1] + d[1] * e2[1], d[0] * e1[2] + d[1] * e2[2]};
}

Point_2d Face_charts::to_2d(std::uint32_t f, const Vector_3d& d) const
{
  Vector_3d e1, e2;
  frame(f, e1, e2);
  return {dot(d, e1), dot(d, e2)};
}

Point_2d Face_charts::hinge(std::uint32_t side, std::uint32_t other, const Point_2d& d) const
{
  const std::uint32_t f = side / 3, k = side % 3;
  const std::uint32_t g = other / 3, kk = other % 3;
  const Triangle_soup& soup = m_surface->soup();
  const std::uint32_t a = soup.triangles[f][k];
  // In g, the edge runs a -> b either along its side (same direction: a seam) or against it.
  const bool same = soup.triangles[g][kk] == a;
  const Point_2d ga = corner(g, static_cast<int>(same ? kk : (kk + 1) % 3));
  const Point_2d gb = corner(g, static_cast<int>(same ? (kk + 1) % 3 : kk));
  const Point_2d gc = corner(g, static_cast<int>((kk + 2) % 3));
  const Point_2d fa = corner(f, static_cast<int>(k)), fb = corner(f, static_cast<int>((k + 1) % 3));
  const Point_2d ef = unit_2({fb[0] - fa[0], fb[1] - fa[1]});
  // f's chart is counter-clockwise, so the right-hand perpendicular of v_k -> v_{k+1} leaves f.
  const Point_2d out_f{ef[1], -ef[0]};
  const Point_2d eg = unit_2({gb[0] - ga[0], gb[1] - ga[1]});
  Point_2d in_g{-eg[1], eg[0]};
  if(in_g[0] * (gc[0] - ga[0]) + in_g[1] * (gc[1] - ga[1]) < 0.)
    in_g = {-in_g[0], -in_g[1]};
  const double along = d[0] * ef[0] + d[1] * ef[1];
  const double across_edge = d[0] * out_f[0] + d[1] * out_f[1];
  return {along * eg[0] + across_edge * in_g[0], along * eg[1] + across_edge * in_g[1]};
}

std::array<double, 3> Face_charts::across(std::uint32_t side, std::uint32_t other, double s) const
{
  const std::uint32_t f = side / 3, k = side % 3;
  const std::uint32_t g = other / 3, kk = other % 3;
  const Triangle_soup& soup = m_surface->soup();
  const bool same = soup.triangles[g][kk] == soup.triangles[f][k];
  std::array<double, 3> b{0., 0., 0.};
  b[same ? kk : (kk + 1) % 3] = 1. - s;
  b[same ? (kk + 1) % 3 : kk] = s;
  return b;
}

} // namespace internal
} // namespace ReSy
