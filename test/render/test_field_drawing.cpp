// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/render/field_drawing.h>
#include <ReSy/shapes/generate_shape.h>

#include "test_data.h"

#include "surface_of.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

namespace {

/// the same N directions everywhere: angle `base + 2 pi j / N` in the xy plane (for flat meshes)
class Constant_directions : public ReSy::Tangent_directions
{
public:
  Constant_directions(int n, double base)
    : m_n(n)
    , m_base(base)
  {}
  int symmetry() const override { return m_n; }
  bool directions(std::uint32_t, const std::array<double, 3>&, std::vector<ReSy::Point_3d>& out) const override
  {
    out.clear();
    for(int j = 0; j < m_n; ++j) {
      const double a = m_base + 2 * std::acos(-1.) * j / m_n;
      out.push_back({std::cos(a), std::sin(a), 0.});
    }
    return true;
  }

private:
  int m_n;
  double m_base;
};

ReSy::Render_options top_view(int size)
{
  ReSy::Render_options o;
  o.width = o.height = size;
  o.view.azimuth_degrees = 0.;
  o.view.elevation_degrees = 90.;
  o.view.orthographic = true;
  return o;
}

double distance(const ReSy::Point_3d& a, const ReSy::Point_3d& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

} // namespace

TEST_CASE("Surface_tracer: straight lines on a flat mesh, whatever the stored orders", "[render]")
{
  for(std::uint32_t seed : {0u, 3u}) {
    const auto soup = ReSy_test::randomly_reversed(ReSy_test::grid_surface("disk", 13, 9), 0.5, seed);
    const auto c_surface = ReSy_test::surface_of(soup);
    const ReSy::Surface& c = *c_surface;
    const ReSy::Surface_tracer tracer(c);
    // Start in the triangle containing (0.1, 0.2) and walk along a slanted line across many triangles.
    ReSy::Surface_point p;
    bool found = false;
    for(std::uint32_t f = 0; f < soup.triangles.size() && !found; ++f) {
      p.face = f;
      const auto& t = soup.triangles[f];
      const auto &a = soup.points[t[0]], &b = soup.points[t[1]], &d = soup.points[t[2]];
      const double det = (b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]);
      const double l1 = ((0.1 - a[0]) * (d[1] - a[1]) - (0.2 - a[1]) * (d[0] - a[0])) / det;
      const double l2 = ((b[0] - a[0]) * (0.2 - a[1]) - (b[1] - a[1]) * (0.1 - a[0])) / det;
      if(l1 >= 0 && l2 >= 0 && l1 + l2 <= 1) {
        p.barycentric = {1 - l1 - l2, l1, l2};
        found = true;
      }
    }
    REQUIRE(found);
    const ReSy::Point_3d start = tracer.position(p);
    ReSy::Point_3d direction{0.8, 0.6, 0.};
    REQUIRE(tracer.move(p, direction, 0.9));
    const ReSy::Point_3d end = tracer.position(p);
    CHECK(end[0] == Approx(0.1 + 0.72).margin(1e-9));
    CHECK(end[1] == Approx(0.2 + 0.54).margin(1e-9));
    CHECK(distance(start, end) == Approx(0.9).margin(1e-9));
    CHECK(direction[0] == Approx(0.8).margin(1e-9));
    // Walking on to the boundary stops there.
    CHECK_FALSE(tracer.move(p, direction, 5.));
    const ReSy::Point_3d stop = tracer.position(p);
    CHECK((std::abs(stop[0] - 1.) < 1e-9 || std::abs(stop[1] - 1.) < 1e-9));
  }
}

TEST_CASE("Surface_tracer: a geodesic around a polygonal cylinder closes after one perimeter", "[render]")
{
  // Unfolded, the cylinder is a flat strip: walking perpendicular to the axis for the polygon's
  // perimeter returns to the start, in the same direction, across every edge of the ring.
  const int n = 24;
  const auto soup = ReSy_test::randomly_reversed(ReSy_test::grid_surface("cylinder", n, 4), 0.5, 11);
  const auto c_surface = ReSy_test::surface_of(soup);
  const ReSy::Surface& c = *c_surface;
  const ReSy::Surface_tracer tracer(c);
  ReSy::Surface_point p{0, {0.6, 0.2, 0.2}};
  const ReSy::Point_3d start = tracer.position(p);
  // The ring direction at the start: perpendicular to the axis z, in the face plane.
  ReSy::Point_3d d = tracer.tangential(p.face, {-start[1], start[0], 0.});
  const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for(double& x : d)
    x /= l;
  const ReSy::Point_3d d0 = d;
  const double perimeter = n * 2 * std::sin(std::acos(-1.) / n);
  REQUIRE(tracer.move(p, d, perimeter));
  const ReSy::Point_3d end = tracer.position(p);
  CHECK(distance(start, end) < 1e-9);
  CHECK(d[0] * d0[0] + d[1] * d0[1] + d[2] * d0[2] == Approx(1.).margin(1e-9));
  // Half way it is on the opposite side of the axis.
  ReSy::Point_3d e = d0;
  ReSy::Surface_point q{0, {0.6, 0.2, 0.2}};
  REQUIRE(tracer.move(q, e, perimeter / 2));
  const ReSy::Point_3d half = tracer.position(q);
  CHECK(half[0] == Approx(-start[0]).margin(1e-9));
  CHECK(half[1] == Approx(-start[1]).margin(1e-9));
}

TEST_CASE("Surface_tracer: a path crosses manifold edges of a soup and stops at non-manifold ones", "[render]")
{
  // Three flat pages bound at the spine x = z = 0 (an edge of three triangles), one of them
  // split by a diagonal, and a triangle with a repeated vertex glued to the outer side x = 1.
  ReSy::Triangle_soup soup;
  soup.points = {{0., 0., 0.}, {0., 1., 0.}, {1., 0., 0.}, {1., 1., 0.}, {-1., 0., 0.}, {0., 0., 1.}};
  soup.triangles = {{0, 2, 3}, {0, 3, 1}, {0, 1, 4}, {0, 5, 1}, {2, 3, 3}};
  const auto surface = ReSy_test::surface_of(soup);
  REQUIRE(surface->number_of_nonmanifold_edges() == 1);
  const ReSy::Surface_tracer tracer(*surface);
  // From (0.8, 0.3) in the lower triangle towards -x: across the diagonal at (0.3, 0.3), then on
  // to the spine, where it stops.
  ReSy::Surface_point p{0, {0.2, 0.5, 0.3}};
  REQUIRE(distance(tracer.position(p), {0.8, 0.3, 0.}) < 1e-15);
  ReSy::Point_3d d{-1., 0., 0.};
  ReSy::Surface_point q = p;
  REQUIRE(tracer.move(q, d, 0.6));
  CHECK(q.face == 1);
  CHECK(distance(tracer.position(q), {0.2, 0.3, 0.}) < 1e-12);
  CHECK_FALSE(tracer.move(q, d, 1.));
  CHECK(q.face == 1);
  CHECK(distance(tracer.position(q), {0., 0.3, 0.}) < 1e-12);
  // Towards +x the path stops at the side x = 1: its neighbour there has a repeated vertex.
  ReSy::Point_3d e{1., 0., 0.};
  ReSy::Surface_point r = p;
  CHECK_FALSE(tracer.move(r, e, 1.));
  CHECK(distance(tracer.position(r), {1., 0.3, 0.}) < 1e-12);
}

TEST_CASE("Surface_tracer: paths do not depend on the stored vertex orders, across seams too",
          "[render][nonorientable]")
{
  for(const std::string name : {"klein-figure8", "boy", "torus"}) {
    ReSy::Triangle_soup soup;
    ReSy::Shape_info info;
    ReSy::Shape_options shape;
    shape.resolution = 24;
    REQUIRE(ReSy::generate_shape(name, soup, info, shape) == ReSy::Error_code::OK);
    const auto reversed_soup = ReSy_test::randomly_reversed(soup, 0.5, 5);
    const auto a_surface = ReSy_test::surface_of(soup), b_surface = ReSy_test::surface_of(reversed_soup);
    const ReSy::Surface_tracer a(*a_surface), b(*b_surface);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uniform(0., 1.);
    int compared = 0, moved = 0;
    for(int i = 0; i < 200; ++i) {
      const std::uint32_t f = static_cast<std::uint32_t>(rng() % soup.triangles.size());
      double x = uniform(rng), y = uniform(rng);
      if(x + y > 1.) {
        x = 1. - x;
        y = 1. - y;
      }
      ReSy::Surface_point p{f, {1. - x - y, x, y}};
      // The same point of the reversed copy: its barycentric coordinates follow the stored order.
      ReSy::Surface_point q{f, {0., 0., 0.}};
      for(int k = 0; k < 3; ++k)
        for(int m = 0; m < 3; ++m)
          if(reversed_soup.triangles[f][m] == soup.triangles[f][k])
            q.barycentric[m] = p.barycentric[k];
      REQUIRE(distance(a.position(p), b.position(q)) < 1e-14);
      ReSy::Point_3d d = a.tangential(f, {uniform(rng) - 0.5, uniform(rng) - 0.5, uniform(rng) - 0.5});
      ReSy::Point_3d e = d;
      const double length = 0.5 + 2. * uniform(rng);
      const bool ok_a = a.move(p, d, length), ok_b = b.move(q, e, length);
      INFO(name << " start " << i);
      CHECK(ok_a == ok_b);
      CHECK(distance(a.position(p), b.position(q)) < 1e-9);
      CHECK(distance(d, e) < 1e-9);
      ++compared;
      moved += ok_a ? 1 : 0;
    }
    CHECK(compared == 200);
    CHECK(moved > 150); // closed surfaces: only degenerate triangles or a crossing budget stop a path
  }
}

TEST_CASE("place_streamlines: a constant cross field gives evenly spaced straight lines", "[render]")
{
  const auto soup = ReSy_test::grid_surface("disk", 20, 20);
  const auto c_surface = ReSy_test::surface_of(soup);
  const ReSy::Surface& c = *c_surface;
  const ReSy::Section section(soup.triangles.size());
  const ReSy::Render_options o = top_view(200);
  ReSy::Surface_renderer renderer(c, section, o);
  REQUIRE(renderer.rasterize() == ReSy::Error_code::OK);
  const Constant_directions cross(4, 0.);
  ReSy::Screen_streamline_options placement;
  placement.separation = 10.;
  const auto lines = ReSy::place_streamlines(renderer, cross, placement);
  // The square spans 184 pixels: about 18 lines per family, two families.
  CHECK(lines.size() >= 30);
  CHECK(lines.size() <= 44);
  std::vector<double> horizontal_rows, vertical_columns;
  for(const auto& line : lines) {
    REQUIRE(line.pixels.size() >= 2);
    const auto& a = line.pixels.front();
    const auto& b = line.pixels.back();
    const double dx = std::abs(b[0] - a[0]), dy = std::abs(b[1] - a[1]);
    // Straight and axis-parallel: every point within half a pixel of the first one's row or column.
    const bool horizontal = dx > dy;
    for(const auto& q : line.pixels)
      CHECK(std::abs((horizontal ? q[1] - a[1] : q[0] - a[0])) < 0.5);
    CHECK(std::max(dx, dy) > 2 * placement.separation); // at least the minimum length
    (horizontal ? horizontal_rows : vertical_columns).push_back(horizontal ? a[1] : a[0]);
  }
  // Lines of one family keep at least d_test = d_sep / 2 apart (they run the full width, so no
  // two lines overlap along their length).
  for(auto* family : {&horizontal_rows, &vertical_columns}) {
    std::sort(family->begin(), family->end());
    CHECK(family->size() >= 12);
    for(std::size_t k = 1; k < family->size(); ++k)
      CHECK((*family)[k] - (*family)[k - 1] >= 0.5 * placement.separation - 1e-6);
  }
}

TEST_CASE("compute_lic: the texture is smeared along the field", "[render]")
{
  const auto soup = ReSy_test::grid_surface("disk", 8, 8);
  const auto c_surface = ReSy_test::surface_of(soup);
  const ReSy::Surface& c = *c_surface;
  const ReSy::Section section(soup.triangles.size());
  ReSy::Render_options o = top_view(160);
  o.supersampling = 1;
  ReSy::Surface_renderer renderer(c, section, o);
  REQUIRE(renderer.rasterize() == ReSy::Error_code::OK);
  const auto roughness = [&](const std::vector<float>& I, int dx, int dy) {
    double sum = 0.;
    int count = 0;
    for(int y = 20; y < 140; ++y)
      for(int x = 20; x < 140; ++x) {
        sum += std::abs(I[renderer.frame().index(x + dx, y + dy)] - I[renderer.frame().index(x, y)]);
        ++count;
      }
    return sum / count;
  };
  const auto spread = [&](const std::vector<float>& I) {
    double m = 0., m2 = 0.;
    int count = 0;
    for(int y = 20; y < 140; ++y)
      for(int x = 20; x < 140; ++x) {
        const double v = I[renderer.frame().index(x, y)];
        m += v;
        m2 += v * v;
        ++count;
      }
    m /= count;
    return std::sqrt(m2 / count - m * m);
  };
  // Looking down with azimuth 0, world x runs down the picture and world y to the right. A line
  // field along world x: neighbours down the picture agree far more than neighbours across.
  std::vector<float> along_x;
  REQUIRE(ReSy::compute_lic(renderer, Constant_directions(2, 0.), ReSy::Lic_options(), along_x) ==
          ReSy::Error_code::OK);
  CHECK(roughness(along_x, 0, 1) * 3 < roughness(along_x, 1, 0));
  std::vector<float> along_y;
  REQUIRE(ReSy::compute_lic(renderer, Constant_directions(2, std::acos(-1.) / 2), ReSy::Lic_options(), along_y) ==
          ReSy::Error_code::OK);
  CHECK(roughness(along_y, 1, 0) * 3 < roughness(along_y, 0, 1));
  // The blend of the two families of a cross field keeps the contrast of one (the sqrt(F) fix).
  std::vector<float> cross;
  REQUIRE(ReSy::compute_lic(renderer, Constant_directions(4, 0.), ReSy::Lic_options(), cross) == ReSy::Error_code::OK);
  const double ratio = spread(cross) / spread(along_x);
  CHECK(ratio > 0.7);
  CHECK(ratio < 1.4);
  // Bad options are refused.
  ReSy::Lic_options bad;
  bad.kernel_length = 0.;
  CHECK(ReSy::compute_lic(renderer, Constant_directions(2, 0.), bad, cross) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
}

TEST_CASE("singularity_markers: colour by sign, size by magnitude, hidden ones not drawn", "[render]")
{
  const std::vector<ReSy::Marked_singularity> s = {{{0., 0., 0.}, 1}, {{1., 0., 0.}, -4}, {{2., 0., 0.}, 0}};
  const ReSy::Singularity_marker_options options;
  const auto markers = ReSy::singularity_markers(s, options);
  REQUIRE(markers.size() == 2); // index 0 is no singularity
  CHECK(markers[0].color == options.positive);
  CHECK(markers[1].color == options.negative);
  CHECK(markers[1].radius == Approx(2 * markers[0].radius));

  // On a closed sphere-like box seen from +z: a marker on the near face shows, one on the far face does not.
  ReSy::Triangle_soup cube;
  cube.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  cube.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                    {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  const auto c_surface = ReSy_test::surface_of(cube);
  const ReSy::Surface& c = *c_surface;
  const ReSy::Section section(cube.triangles.size());
  for(const double z : {1., 0.}) {
    ReSy::Surface_renderer renderer(c, section, top_view(120));
    REQUIRE(renderer.rasterize() == ReSy::Error_code::OK);
    for(const auto& m : ReSy::singularity_markers({{{0.5, 0.5, z}, 1}}, options))
      renderer.add_marker(m);
    ReSy::Image image;
    REQUIRE(renderer.finish(image) == ReSy::Error_code::OK);
    std::size_t red = 0;
    for(int y = 0; y < image.height; ++y)
      for(int x = 0; x < image.width; ++x)
        red += image.at(x, y) == options.positive;
    if(z == 1.)
      CHECK(red > 20);
    else
      CHECK(red == 0);
  }
}
