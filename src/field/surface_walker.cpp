// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "field/surface_walker.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ReSy {
namespace internal {

namespace {

/*
 * The exit of the ray x -> y = x + remaining·v from the counter-clockwise chart triangle q. The
 * decisions are exact orientation tests on the chart coordinates: y is inside when it is left of
 * (or on) every side, and the ray leaves through the side whose tail is strictly right of the ray
 * and whose head is left of or on it (the one right-to-left side of the counter-clockwise cycle;
 * a vertex on the ray counts as left, which breaks ties consistently). The entry side (where x
 * lies) is skipped when the motion enters the triangle there, and is the exit when the motion
 * points back out. Where the crossing lies is then computed from the barycentric coordinate that
 * vanishes on the exit side (well conditioned even for a ray along the side, where intersecting
 * the two lines is not).
 */
Walk_exit find_exit(const std::array<Point_2d, 3>& q, const std::array<Point_2d, 3>& gradient,
                    const std::array<double, 3>& b, const Point_2d& x, const Point_2d& v, double remaining, int entry)
{
  Walk_exit exit;
  const Point_2d y = add_scaled(x, remaining, v);
  // The distance to side k along the ray, from the barycentric coordinate that vanishes there.
  auto distance_to = [&](int k) {
    const int j = (k + 2) % 3;
    const double rate = dot_2(gradient[j], v);
    if(!(b[j] > 0.))
      return 0.;
    return rate < 0. ? -b[j] / rate : std::numeric_limits<double>::infinity();
  };
  auto place = [&](int k) {
    exit.side = k;
    exit.t = std::clamp(distance_to(k), 0., remaining);
    const double bk = std::max(0., b[k] + exit.t * dot_2(gradient[k], v));
    const double bk1 = std::max(0., b[(k + 1) % 3] + exit.t * dot_2(gradient[(k + 1) % 3], v));
    exit.s = bk + bk1 > 0. ? bk1 / (bk + bk1) : 0.5;
    exit.s = std::clamp(exit.s, walker_vertex_margin, 1. - walker_vertex_margin);
  };
  if(entry >= 0) {
    const Point_2d& a = q[entry];
    const Point_2d& c = q[(entry + 1) % 3];
    if(orientation_2(a, c, add_scaled(a, 1., v)) < 0) {
      // The field points back across the edge just crossed: leave through it where x is.
      place(entry);
      exit.t = 0.;
      return exit;
    }
  }
  bool inside = true;
  for(int k = 0; k < 3 && inside; ++k)
    if(k != entry && orientation_2(q[k], q[(k + 1) % 3], y) < 0)
      inside = false;
  if(inside)
    return exit;
  int o[3];
  for(int k = 0; k < 3; ++k)
    o[k] = orientation_2(x, y, q[k]);
  int chosen = -1;
  double best = std::numeric_limits<double>::infinity();
  for(int k = 0; k < 3; ++k)
    if(k != entry && o[k] < 0 && o[(k + 1) % 3] >= 0) {
      // Only rounding of x off its side can make two sides qualify: take the nearer crossing.
      place(k);
      if(exit.t < best) {
        best = exit.t;
        chosen = k;
      }
    }
  if(chosen < 0 || distance_to(chosen) >= remaining) {
    // The ray runs along a side line (its distance to that side is ill-conditioned, and no side
    // or only that one qualified): leave where a barycentric coordinate vanishes first, or stay.
    chosen = -1;
    best = remaining;
    for(int k = 0; k < 3; ++k) {
      if(k == entry)
        continue;
      const double t = distance_to(k);
      if(t < best) {
        best = t;
        chosen = k;
      }
    }
    if(chosen < 0)
      return Walk_exit();
  }
  place(chosen);
  return exit;
}

} // namespace

std::array<double, 3> clamp_barycentric(std::array<double, 3> b)
{
  double sum = 0.;
  for(double& x : b) {
    x = std::max(0., x);
    sum += x;
  }
  if(sum > 0.)
    for(double& x : b)
      x /= sum;
  else
    b = {{1. / 3, 1. / 3, 1. / 3}};
  return b;
}

bool normalize_2(Point_2d& a)
{
  const double n = std::hypot(a[0], a[1]);
  if(!(n > 0.) || !std::isfinite(n))
    return false;
  a = {a[0] / n, a[1] / n};
  return true;
}

Walker_position Surface_walker::position(std::uint32_t face, const std::array<double, 3>& b) const
{
  Walker_position p;
  p.face = face;
  p.barycentric = b;
  p.x = m_charts->to_chart(face, b);
  return p;
}

Walk_exit Surface_walker::exit(const Walker_position& p, const Point_2d& v, double distance) const
{
  const Face_charts& charts = *m_charts;
  Walk_exit exit = find_exit(charts.corners(p.face), charts.barycentric_gradients(p.face),
                             charts.to_barycentric(p.face, p.x), p.x, v, distance, p.entry);
  if(exit.side < 0)
    return exit;
  const int k = exit.side;
  exit.on_edge[k] = 1. - exit.s;
  exit.on_edge[(k + 1) % 3] = exit.s;
  exit.crossing = charts.to_chart(p.face, exit.on_edge);
  // The arc length is what the polyline really covers (the crossing is clamped off the vertices).
  exit.travelled = std::min(distance, std::hypot(exit.crossing[0] - p.x[0], exit.crossing[1] - p.x[1]));
  return exit;
}

void Surface_walker::advance(Walker_position& p, const Point_2d& v, double distance) const
{
  p.x = add_scaled(p.x, distance, v);
  p.barycentric = clamp_barycentric(m_charts->to_barycentric(p.face, p.x));
}

Walk_event Surface_walker::cross(Walker_position& p, const Walk_exit& exit, Point_2d& d) const
{
  const Face_charts& charts = *m_charts;
  const std::uint32_t side = 3 * p.face + static_cast<std::uint32_t>(exit.side);
  const std::uint32_t other = charts.opposite_side(side);
  if(other == Face_charts::invalid) {
    p.barycentric = exit.on_edge;
    p.x = exit.crossing;
    return Walk_event::BOUNDARY;
  }
  Point_2d carried = charts.hinge(side, other, d);
  if(!normalize_2(carried))
    return Walk_event::STUCK;
  d = carried;
  p.barycentric = charts.across(side, other, exit.s);
  p.face = other / 3;
  p.entry = static_cast<int>(other % 3);
  p.x = charts.to_chart(p.face, p.barycentric);
  return Walk_event::MOVED;
}

Walk_event Surface_walker::move(Walker_position& p, Point_2d& d, double distance, int max_crossings) const
{
  if(!m_charts->is_proper(p.face))
    return Walk_event::DEGENERATE_FACE;
  double remaining = distance;
  for(int crossings = 0;; ++crossings) {
    const Walk_exit exit = this->exit(p, d, remaining);
    if(exit.side < 0) {
      advance(p, d, remaining);
      break;
    }
    if(crossings >= max_crossings)
      return Walk_event::STUCK;
    remaining -= exit.travelled;
    if(const Walk_event event = cross(p, exit, d); event != Walk_event::MOVED)
      return event;
    if(!m_charts->is_proper(p.face))
      return Walk_event::DEGENERATE_FACE;
    if(remaining <= 0.)
      break;
  }
  settle(p);
  return Walk_event::MOVED;
}

} // namespace internal
} // namespace ReSy
