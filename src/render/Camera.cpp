// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/render/Camera.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace ReSy {

namespace {

Point_3d sub(const Point_3d& a, const Point_3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Point_3d& a, const Point_3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Point_3d cross(const Point_3d& a, const Point_3d& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Point_3d normalized(const Point_3d& a)
{
  const double n = std::sqrt(dot(a, a));
  return n > 0. ? Point_3d{a[0] / n, a[1] / n, a[2] / n} : a;
}

} // namespace

Camera::Projection Camera::project(const Point_3d& p) const
{
  const Point_3d d = sub(to_camera_units(p), eye);
  const double x = dot(d, right), y = dot(d, up), z = dot(d, forward);
  const double u = orthographic ? x : x / z, v = orthographic ? y : y / z;
  return {0.5 * width + scale * (u - plane_center_u), 0.5 * height - scale * (v - plane_center_v), z};
}

void Camera::ray(double x, double y, Point_3d& origin, Point_3d& direction) const
{
  const double u = (x - 0.5 * width) / scale + plane_center_u, v = (0.5 * height - y) / scale + plane_center_v;
  if(orthographic) {
    origin = {eye[0] + u * right[0] + v * up[0], eye[1] + u * right[1] + v * up[1], eye[2] + u * right[2] + v * up[2]};
    direction = forward;
  } else {
    origin = eye;
    direction = normalized({forward[0] + u * right[0] + v * up[0], forward[1] + u * right[1] + v * up[1],
                            forward[2] + u * right[2] + v * up[2]});
  }
  origin = {to_world_length(origin[0]), to_world_length(origin[1]), to_world_length(origin[2])};
}

Camera Camera::scaled(int factor) const
{
  Camera c = *this;
  c.width = width * factor;
  c.height = height * factor;
  c.scale = scale * factor;
  return c;
}

Camera fit_camera(const Triangle_soup& soup, int width, int height, const View_options& view)
{
  Camera camera;
  camera.width = width;
  camera.height = height;
  camera.orthographic = view.orthographic;

  // Only points used by a triangle count: stray unreferenced points must not shrink the picture.
  std::vector<std::uint8_t> used(soup.points.size(), 0);
  for(const auto& t : soup.triangles)
    for(const auto v : t)
      if(v < used.size())
        used[v] = 1;
  const double inf = std::numeric_limits<double>::infinity();
  Point_3d lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  for(std::size_t i = 0; i < soup.points.size(); ++i)
    if(used[i])
      for(int c = 0; c < 3; ++c) {
        lo[c] = std::min(lo[c], soup.points[i][c]);
        hi[c] = std::max(hi[c], soup.points[i][c]);
      }
  if(!(lo[0] <= hi[0]))
    lo = hi = {0., 0., 0.};
  // Camera units: the largest extent (or coordinate) brought into [1, 2) by a power of two, as the
  // surface's normalized points; every computation below is in these units.
  double largest = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  if(!(largest > 0.) || !std::isfinite(largest))
    largest = std::max(
        {std::abs(lo[0]), std::abs(lo[1]), std::abs(lo[2]), std::abs(hi[0]), std::abs(hi[1]), std::abs(hi[2])});
  camera.unit_exponent = largest > 0. && std::isfinite(largest) ? std::ilogb(largest) : 0;
  lo = camera.to_camera_units(lo);
  hi = camera.to_camera_units(hi);
  const Point_3d center{0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
  double radius = 0.5 * std::sqrt(dot(sub(hi, lo), sub(hi, lo)));
  if(!(radius > 0.) || !std::isfinite(radius))
    radius = 1.;

  const double pi = std::acos(-1.);
  const double az = view.azimuth_degrees * pi / 180., el = std::clamp(view.elevation_degrees, -90., 90.) * pi / 180.;
  const Point_3d to_eye{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  camera.forward = {-to_eye[0], -to_eye[1], -to_eye[2]};
  // Near the poles the world z axis is parallel to the view; use the azimuth direction as "up".
  Point_3d world_up{0., 0., 1.};
  if(std::abs(to_eye[2]) > 0.999)
    world_up = {-std::cos(az) * (to_eye[2] > 0 ? 1. : -1.), -std::sin(az) * (to_eye[2] > 0 ? 1. : -1.), 0.};
  camera.right = normalized(cross(camera.forward, world_up));
  camera.up = cross(camera.right, camera.forward);
  const double distance = 4. * radius;
  camera.eye = {center[0] + distance * to_eye[0], center[1] + distance * to_eye[1], center[2] + distance * to_eye[2]};

  // Fit in the image plane: the exact extent of the projected points.
  double umin = inf, umax = -inf, vmin = inf, vmax = -inf;
  for(std::size_t i = 0; i < soup.points.size(); ++i) {
    if(!used[i])
      continue;
    const Point_3d d = sub(camera.to_camera_units(soup.points[i]), camera.eye);
    const double x = dot(d, camera.right), y = dot(d, camera.up), z = dot(d, camera.forward);
    const double u = view.orthographic ? x : x / z, v = view.orthographic ? y : y / z;
    umin = std::min(umin, u);
    umax = std::max(umax, u);
    vmin = std::min(vmin, v);
    vmax = std::max(vmax, v);
  }
  if(!(umin <= umax))
    umin = umax = vmin = vmax = 0.;
  const double margin = std::clamp(view.margin, 0., 0.45);
  const double extent = view.orthographic ? radius : radius / distance;
  const double du = std::max(umax - umin, 1e-9 * extent), dv = std::max(vmax - vmin, 1e-9 * extent);
  camera.scale = std::min(width * (1. - 2. * margin) / du, height * (1. - 2. * margin) / dv);
  camera.plane_center_u = 0.5 * (umin + umax);
  camera.plane_center_v = 0.5 * (vmin + vmax);
  return camera;
}

} // namespace ReSy
