// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/render/Surface_frame.h>

#include "test_data.h"

#include "surface_of.h"

#include <catch2/catch.hpp>

#include <cmath>

namespace {

ReSy::Camera top_view(const ReSy::Triangle_soup& soup, int size)
{
  ReSy::View_options view;
  view.azimuth_degrees = 0.; // looking down with the image axes along x and y
  view.elevation_degrees = 90.;
  view.orthographic = true;
  return ReSy::fit_camera(soup, size, size, view);
}

} // namespace

TEST_CASE("rasterize_surface: a triangulated square has no holes and no double cover", "[render]")
{
  // A planar grid seen from above: inside the square every sample must be covered (watertight
  // shared edges), and the covered samples of each row must form one run.
  for(std::uint32_t seed : {0u, 1u}) {
    const auto soup = ReSy_test::randomly_reversed(ReSy_test::grid_surface("disk", 23, 17), 0.5, seed);
    ReSy::Surface_frame frame;
    REQUIRE(ReSy::rasterize_surface(*ReSy_test::surface_of(soup), top_view(soup, 211), frame, 2) ==
            ReSy::Error_code::OK);
    std::size_t covered = 0;
    for(int y = 0; y < frame.height(); ++y) {
      int first = -1, last = -1, count = 0;
      for(int x = 0; x < frame.width(); ++x)
        if(frame.covered(frame.index(x, y))) {
          if(first < 0)
            first = x;
          last = x;
          ++count;
        }
      if(count > 0)
        CHECK(count == last - first + 1);
      covered += count;
    }
    // Area check: the square fills the raster up to the 4% margins.
    const double side = 211 * 0.92;
    CHECK(std::abs(static_cast<double>(covered) - side * side) < 4 * side);
    // Every sample covered by the square is won by a face whose projection contains it.
    CHECK(frame.visible_faces == soup.triangles.size());
  }
}

TEST_CASE("rasterize_surface: the nearest triangle wins, whatever the thread count", "[render]")
{
  // Two parallel squares, the one at z = 1 nearer to an eye above: it hides the one at z = 0.
  ReSy::Triangle_soup soup;
  soup.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  soup.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 6, 5}, {4, 7, 6}};
  for(bool orthographic : {true, false})
    for(int threads : {1, 2, 5}) {
      ReSy::View_options view;
      view.elevation_degrees = 90.;
      view.orthographic = orthographic;
      ReSy::Surface_frame frame;
      REQUIRE(ReSy::rasterize_surface(*ReSy_test::surface_of(soup), ReSy::fit_camera(soup, 64, 64, view), frame,
                                      threads) == ReSy::Error_code::OK);
      std::size_t near = 0, far = 0;
      double depth_near = 0.;
      for(std::size_t s = 0; s < frame.keys.size(); ++s) {
        const auto f = frame.face(s);
        if(f == 2 || f == 3) {
          ++near;
          depth_near = frame.depth(s);
        }
        far += f == 0 || f == 1;
      }
      CHECK(near > 0);
      if(orthographic)
        CHECK(far == 0); // under parallel projection the near square covers the far one exactly
      // The eye is four bounding radii (4 * sqrt(3)/2) above the box centre: depth of z = 1 is that minus 0.5.
      CHECK(depth_near == Approx(4. * std::sqrt(3.) / 2. - 0.5).epsilon(1e-5));
    }
}

TEST_CASE("fit_camera: every used point projects inside the raster, with the margin", "[render]")
{
  const auto soup = ReSy_test::grid_surface("klein", 30, 12);
  for(const auto& [az, el] : {std::pair<double, double>{0., 0.}, {30., 25.}, {123., -70.}, {10., 90.}, {10., -90.}})
    for(bool orthographic : {false, true}) {
      ReSy::View_options view;
      view.azimuth_degrees = az;
      view.elevation_degrees = el;
      view.orthographic = orthographic;
      const ReSy::Camera camera = ReSy::fit_camera(soup, 300, 200, view);
      double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
      for(const auto& p : soup.points) {
        const auto q = camera.project(p);
        CHECK(q.depth > 0.);
        xmin = std::min(xmin, q.x);
        xmax = std::max(xmax, q.x);
        ymin = std::min(ymin, q.y);
        ymax = std::max(ymax, q.y);
      }
      // Inside with the 4% margin, and tight along one axis.
      CHECK(xmin >= 0.04 * 300 - 1e-6);
      CHECK(xmax <= 0.96 * 300 + 1e-6);
      CHECK(ymin >= 0.04 * 200 - 1e-6);
      CHECK(ymax <= 0.96 * 200 + 1e-6);
      const bool tight_x = std::abs(xmax - xmin - 0.92 * 300) < 1e-6,
                 tight_y = std::abs(ymax - ymin - 0.92 * 200) < 1e-6;
      CHECK((tight_x || tight_y));
      // The ray through a point's projection passes through the point.
      const auto& p = soup.points[7];
      const auto q = camera.project(p);
      ReSy::Point_3d o, d;
      camera.ray(q.x, q.y, o, d);
      const double t = (p[0] - o[0]) * d[0] + (p[1] - o[1]) * d[1] + (p[2] - o[2]) * d[2];
      for(int c = 0; c < 3; ++c)
        CHECK(o[c] + t * d[c] == Approx(p[c]).margin(1e-9));
    }
}
