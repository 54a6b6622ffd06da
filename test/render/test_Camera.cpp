// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// ReSy/render/Camera.h: the fitted camera sees the whole surface, its rays pass through the points
// it projects, and it is the same at every scale.
#include <ReSy/render/Camera.h>

#include <catch2/catch.hpp>

#include <cmath>

namespace {

/// the 8 corners of a box as 12 triangles (the camera only looks at the points)
ReSy::Triangle_soup box(double sx, double sy, double sz)
{
  ReSy::Triangle_soup soup;
  for(int i = 0; i < 8; ++i)
    soup.points.push_back({(i & 1) * sx, ((i >> 1) & 1) * sy, ((i >> 2) & 1) * sz});
  soup.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return soup;
}

double dot(const ReSy::Point_3d& a, const ReSy::Point_3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

ReSy::Point_3d cross(const ReSy::Point_3d& a, const ReSy::Point_3d& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

} // namespace

TEST_CASE("Camera: fit_camera frames every point inside the margin, with an orthonormal frame", "[render][unit]")
{
  for(bool orthographic : {false, true})
    for(double azimuth : {0., 30., 135., 300.}) {
      ReSy::View_options view;
      view.azimuth_degrees = azimuth;
      view.elevation_degrees = 25.;
      view.orthographic = orthographic;
      const ReSy::Triangle_soup soup = box(2., 1., 0.5);
      const ReSy::Camera camera = ReSy::fit_camera(soup, 400, 300, view);
      CHECK(std::abs(dot(camera.right, camera.right) - 1.) < 1e-12);
      CHECK(std::abs(dot(camera.up, camera.up) - 1.) < 1e-12);
      CHECK(std::abs(dot(camera.forward, camera.forward) - 1.) < 1e-12);
      CHECK(std::abs(dot(camera.right, camera.up)) < 1e-12);
      CHECK(std::abs(dot(camera.up, camera.forward)) < 1e-12);
      const ReSy::Point_3d r = cross(camera.forward, camera.up);
      for(int k = 0; k < 3; ++k)
        CHECK(std::abs(r[k] - camera.right[k]) < 1e-12);
      for(const auto& p : soup.points) {
        const auto q = camera.project(p);
        CHECK(q.x >= 0.);
        CHECK(q.x <= 400.);
        CHECK(q.y >= 0.);
        CHECK(q.y <= 300.);
        CHECK(q.depth > 0.);
      }
    }
}

TEST_CASE("Camera: the ray through a projected point passes through the point", "[render][unit]")
{
  for(bool orthographic : {false, true}) {
    ReSy::View_options view;
    view.orthographic = orthographic;
    const ReSy::Triangle_soup soup = box(1., 3., 2.);
    const ReSy::Camera camera = ReSy::fit_camera(soup, 320, 240, view);
    for(const auto& world : soup.points) {
      const ReSy::Point_3d& p = world; // project() and ray() work in world coordinates
      const auto q = camera.project(p);
      ReSy::Point_3d origin, direction;
      camera.ray(q.x, q.y, origin, direction);
      // the distance from p to the line origin + t direction
      const ReSy::Point_3d d{p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]};
      const ReSy::Point_3d c = cross(d, direction);
      CHECK(std::sqrt(dot(c, c) / dot(direction, direction)) < 1e-9 * std::sqrt(dot(d, d)));
    }
  }
}

TEST_CASE("Camera: scaled(k) multiplies distances in the picture by k", "[render][unit]")
{
  const ReSy::Triangle_soup soup = box(1., 1., 1.);
  const ReSy::Camera camera = ReSy::fit_camera(soup, 200, 150);
  const ReSy::Camera twice = camera.scaled(2);
  CHECK(twice.width == 400);
  CHECK(twice.height == 300);
  const auto a = camera.project(soup.points[0]);
  const auto b = camera.project(soup.points[7]);
  const auto a2 = twice.project(soup.points[0]);
  const auto b2 = twice.project(soup.points[7]);
  const double d1 = std::hypot(a.x - b.x, a.y - b.y), d2 = std::hypot(a2.x - b2.x, a2.y - b2.y);
  REQUIRE(d1 > 10.);
  CHECK(std::abs(d2 - 2. * d1) < 1e-9 * d1);
}

TEST_CASE("Camera: the picture of a surface is the same at every scale (1e-150 to 1e150)", "[render][unit][scale]")
{
  const ReSy::Triangle_soup soup = box(2., 1., 0.5);
  const ReSy::Camera reference = ReSy::fit_camera(soup, 400, 300);
  for(double scale : {1e-150, 1e-60, 3.7e-9, 1e40, 1e150}) {
    ReSy::Triangle_soup scaled = soup;
    for(auto& p : scaled.points)
      for(double& x : p)
        x *= scale;
    const ReSy::Camera camera = ReSy::fit_camera(scaled, 400, 300);
    for(std::size_t i = 0; i < soup.points.size(); ++i) {
      const auto q = reference.project(soup.points[i]);
      const auto s = camera.project(scaled.points[i]);
      CHECK(std::abs(q.x - s.x) < 1e-9 * 400);
      CHECK(std::abs(q.y - s.y) < 1e-9 * 300);
    }
  }
}
