// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "topology/face_charts.h"

#include <cmath>

namespace ReSy {
namespace internal {

namespace {

double dot3(const Vector_3d& a, const Vector_3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vector_3d sub3(const Point_3d& a, const Point_3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

Point_2d unit_2(const Point_2d& a)
{
  const double n = std::hypot(a[0], a[1]);
  return n > 0. ? Point_2d{a[0] / n, a[1] / n} : Point_2d{1., 0.};
}

} // namespace

Face_charts::Face_charts(const Field_surface& surface) : m_surface(&surface)
{
  const auto& soup = surface.soup();
  const std::uint32_t F = static_cast<std::uint32_t>(surface.number_of_faces());
  m_corner.resize(3 * F);
  m_proper.resize(F);
  for(std::uint32_t f = 0; f < F; ++f) {
    const auto& t = soup.triangles[f];
    const Point_3d& p0 = soup.points[t[0]];
    for(int k = 0; k < 3; ++k) {
      const Vector_3d d = sub3(soup.points[t[k]], p0);
      m_corner[3 * f + k] = k == 0 ? Point_2d{0., 0.} : Point_2d{dot3(d, surface.face_e1(f)), dot3(d, surface.face_e2(f))};
    }
    m_proper[f] = orientation_2(m_corner[3 * f], m_corner[3 * f + 1], m_corner[3 * f + 2]) > 0 ? 1 : 0;
  }
  // Pair the (at most two) sides of every edge.
  const std::size_t E = surface.number_of_edges();
  std::vector<std::uint32_t> first(E, invalid);
  m_opposite.assign(3 * F, invalid);
  m_seam.assign(3 * F, 0);
  for(std::uint32_t side = 0; side < 3 * F; ++side) {
    const std::uint32_t e = surface.edge_of_side(side);
    if(first[e] == invalid) {
      first[e] = side;
      continue;
    }
    const std::uint32_t other = first[e];
    m_opposite[side] = other;
    m_opposite[other] = side;
    const bool same = soup.triangles[side / 3][side % 3] == soup.triangles[other / 3][other % 3];
    m_seam[side] = m_seam[other] = same ? 1 : 0;
  }
}

Point_2d Face_charts::to_chart(std::uint32_t f, const std::array<double, 3>& b) const
{
  const Point_2d& a = corner(f, 0);
  const Point_2d& c1 = corner(f, 1);
  const Point_2d& c2 = corner(f, 2);
  return {b[0] * a[0] + b[1] * c1[0] + b[2] * c2[0], b[0] * a[1] + b[1] * c1[1] + b[2] * c2[1]};
}

std::array<double, 3> Face_charts::to_barycentric(std::uint32_t f, const Point_2d& x) const
{
  const Point_2d* q[3] = {&corner(f, 0), &corner(f, 1), &corner(f, 2)};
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

std::array<Point_2d, 3> Face_charts::barycentric_gradients(std::uint32_t f) const
{
  const Point_2d* q[3] = {&corner(f, 0), &corner(f, 1), &corner(f, 2)};
  const double total = (q[1]->at(0) - q[0]->at(0)) * (q[2]->at(1) - q[0]->at(1)) -
                       (q[1]->at(1) - q[0]->at(1)) * (q[2]->at(0) - q[0]->at(0));
  std::array<Point_2d, 3> g{};
  if(!(std::abs(total) > 0.))
    return g;
  for(int k = 0; k < 3; ++k) {
    const Point_2d& a = *q[(k + 1) % 3];
    const Point_2d& c = *q[(k + 2) % 3];
    g[k] = {(a[1] - c[1]) / total, (c[0] - a[0]) / total};
  }
  return g;
}

Point_3d Face_charts::point(std::uint32_t f, const std::array<double, 3>& b) const
{
  const auto& soup = m_surface->soup();
  const auto& t = soup.triangles[f];
  Point_3d p{0., 0., 0.};
  for(int k = 0; k < 3; ++k)
    for(int d = 0; d < 3; ++d)
      p[d] += b[k] * soup.points[t[k]][d];
  return p;
}

Vector_3d Face_charts::to_3d(std::uint32_t f, const Point_2d& d) const
{
  const Vector_3d& e1 = m_surface->face_e1(f);
  const Vector_3d& e2 = m_surface->face_e2(f);
  return {d[0] * e1[0] + d[1] * e2[0], d[0] * e1[1] + d[1] * e2[1], d[0] * e1[2] + d[1] * e2[2]};
}

Point_2d Face_charts::to_2d(std::uint32_t f, const Vector_3d& d) const
{
  return {dot3(d, m_surface->face_e1(f)), dot3(d, m_surface->face_e2(f))};
}

Point_2d Face_charts::hinge(std::uint32_t side, const Point_2d& d) const
{
  const std::uint32_t f = side / 3, k = side % 3;
  const std::uint32_t other = m_opposite[side];
  const std::uint32_t g = other / 3, kk = other % 3;
  const auto& soup = m_surface->soup();
  const std::uint32_t a = soup.triangles[f][k];
  // In g, the edge runs a -> b either along its side (same direction: a seam) or against it.
  const bool same = soup.triangles[g][kk] == a;
  const Point_2d& ga = corner(g, static_cast<int>(same ? kk : (kk + 1) % 3));
  const Point_2d& gb = corner(g, static_cast<int>(same ? (kk + 1) % 3 : kk));
  const Point_2d& gc = corner(g, static_cast<int>((kk + 2) % 3));
  const Point_2d ef = unit_2({corner(f, static_cast<int>((k + 1) % 3))[0] - corner(f, static_cast<int>(k))[0],
                              corner(f, static_cast<int>((k + 1) % 3))[1] - corner(f, static_cast<int>(k))[1]});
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

std::array<double, 3> Face_charts::across(std::uint32_t side, double s) const
{
  const std::uint32_t f = side / 3, k = side % 3;
  const std::uint32_t other = m_opposite[side];
  const std::uint32_t g = other / 3, kk = other % 3;
  const auto& soup = m_surface->soup();
  const bool same = soup.triangles[g][kk] == soup.triangles[f][k];
  std::array<double, 3> b{0., 0., 0.};
  b[same ? kk : (kk + 1) % 3] = 1. - s;
  b[same ? (kk + 1) % 3 : kk] = s;
  return b;
}

} // namespace internal
} // namespace ReSy
