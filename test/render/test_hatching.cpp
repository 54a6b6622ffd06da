// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/render/hatching.h>

#include "hand_made.h"
#include "test_data.h"

#include "surface_of.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace {

/// a UV sphere with outward triangles
ReSy::Triangle_soup sphere(int nu, int nv) { return ReSy_test::outward_uv_sphere(nu, nv); }

/// east and north on the unit sphere (a cross field singular at the poles), in each face's plane
class Latitude_longitude : public ReSy::Tangent_directions
{
public:
  explicit Latitude_longitude(const ReSy::Triangle_soup& soup)
    : m_soup(soup)
  {}
  int symmetry() const override { return 4; }
  bool directions(std::uint32_t f, const std::array<double, 3>& b, std::vector<ReSy::Point_3d>& out) const override
  {
    ReSy::Point_3d c{0., 0., 0.};
    for(int k = 0; k < 3; ++k)
      for(int d = 0; d < 3; ++d)
        c[d] += b[k] * m_soup.points[m_soup.triangles[f][k]][d];
    const double r = std::hypot(c[0], c[1]);
    if(r < 1e-3)
      return false;
    const ReSy::Point_3d east{-c[1] / r, c[0] / r, 0.};
    const ReSy::Point_3d north{-c[0] * c[2] / r, -c[1] * c[2] / r, r};
    out = {east, north, {-east[0], -east[1], 0.}, {-north[0], -north[1], -north[2]}};
    return true;
  }

private:
  const ReSy::Triangle_soup& m_soup;
};

std::size_t open_curves(const std::vector<ReSy::Surface_curve>& curves)
{
  std::size_t n = 0;
  for(const auto& c : curves) {
    const auto& a = c.front();
    const auto& b = c.back();
    n += std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 1e-12;
  }
  return n;
}

} // namespace

TEST_CASE("silhouette_curves: the silhouette of a sphere is its apparent contour", "[render]")
{
  const auto soup = sphere(48, 24);
  ReSy::Render_options o;
  o.width = o.height = 200;
  o.view.elevation_degrees = 90.;
  o.view.orthographic = true;
  for(std::uint32_t seed : {0u, 5u}) {
    // Stored orders at random: the silhouette is a property of the geometry alone.
    const auto soup_r = ReSy_test::randomly_reversed(soup, seed ? 0.5 : 0., seed);
    const auto c_surface = ReSy_test::surface_of(soup_r);
    const ReSy::Surface& c = *c_surface;
    const ReSy::Section section(soup_r.triangles.size());
    ReSy::Surface_renderer renderer(c, section, o);
    REQUIRE(renderer.rasterize() == ReSy::Error_code::OK);
    const auto curves = ReSy::silhouette_curves(renderer);
    REQUIRE(curves.size() == 1);
    CHECK(open_curves(curves) == 0);
    // Seen from above in parallel projection: the equator (up to the interpolation of normals).
    for(const auto& p : curves.front()) {
      CHECK(std::abs(p[2]) < 0.05);
      CHECK(std::hypot(p[0], p[1]) > 0.99);
    }
    // All of it is visible.
    const auto visible = ReSy::visible_parts(renderer, curves);
    CHECK(visible.size() == 1);
  }
}

TEST_CASE("silhouette_curves: on a one-sided surface the silhouette depends on neither stored orders nor the seam",
          "[render][nonorientable]")
{
  // Corner normals must be oriented per triangle (math.md section 7.1). Normals averaged over the
  // stored orders would move the zero set when triangles are stored reversed or the seam moves.
  const auto points_of = [](const std::vector<ReSy::Surface_curve>& curves) {
    std::vector<ReSy::Point_3d> points;
    for(const auto& c : curves)
      points.insert(points.end(), c.begin(), c.end() - (c.size() > 1 && c.front() == c.back() ? 1 : 0));
    std::sort(points.begin(), points.end());
    return points;
  };
  const auto base = ReSy_test::grid_surface("klein", 48, 24);
  ReSy::Render_options o;
  o.width = o.height = 160;
  std::vector<ReSy::Point_3d> reference;
  for(std::uint32_t seed : {0u, 1u, 2u}) {
    const auto soup = seed == 0 ? base : ReSy_test::randomly_reversed(base, 0.4, seed);
    const auto c_surface = ReSy_test::surface_of(soup);
    const ReSy::Surface& c = *c_surface;
    for(const ReSy::Section& section : {ReSy::display_section(c), ReSy::Section(soup.triangles.size())}) {
      REQUIRE(section.number_of_seam_edges(c.connectivity()) > 0);
      ReSy::Surface_renderer renderer(c, section, o);
      REQUIRE(renderer.rasterize() == ReSy::Error_code::OK);
      const auto curves = ReSy::silhouette_curves(renderer);
      CHECK(!curves.empty());
      CHECK(open_curves(curves) == 0); // a zero set on a closed surface: closed curves
      const auto points = points_of(curves);
      if(reference.empty()) {
        reference = points;
        continue;
      }
      REQUIRE(points.size() == reference.size());
      double worst = 0.;
      for(std::size_t k = 0; k < points.size(); ++k)
        for(int d = 0; d < 3; ++d)
          worst = std::max(worst, std::abs(points[k][d] - reference[k][d]));
      CHECK(worst < 1e-9);
    }
  }
}

TEST_CASE("hatch_surface: more ink in shadow than in light, none on the background", "[render]")
{
  const auto soup = sphere(64, 32);
  const auto c_surface = ReSy_test::surface_of(soup);
  const ReSy::Surface& c = *c_surface;
  const ReSy::Section section(soup.triangles.size());
  ReSy::Render_options o;
  o.width = o.height = 240;
  o.view.elevation_degrees = 10.;
  ReSy::Surface_renderer renderer(c, section, o);
  REQUIRE(renderer.rasterize() == ReSy::Error_code::OK);
  const Latitude_longitude field(soup);
  ReSy::Hatching_options options;
  options.draw_silhouettes = false;
  ReSy::Vector_drawing drawing;
  ReSy::Hatching_report report;
  REQUIRE(ReSy::hatch_surface(renderer, field, options, drawing, &report) == ReSy::Error_code::OK);
  CHECK(report.hatch_lines > 20);
  CHECK(drawing.width == 240);
  const ReSy::Image image = ReSy::rasterize_drawing(drawing);
  // The light comes from the upper left: compare ink in the upper-left and lower-right quarters of the disc.
  const auto ink = [&](int x0, int y0) {
    double sum = 0.;
    for(int y = y0; y < y0 + 50; ++y)
      for(int x = x0; x < x0 + 50; ++x)
        sum += 255 - image.at(x, y)[0];
    return sum;
  };
  CHECK(ink(130, 130) > 1.5 * ink(60, 60));
  for(int x = 0; x < 240; ++x)
    CHECK(image.at(x, 2)[0] == 255); // the margin above the sphere stays blank
}

TEST_CASE("write_svg: one polyline per stroke; errors for bad input", "[render]")
{
  ReSy::Vector_drawing drawing;
  drawing.width = 64;
  drawing.height = 48;
  drawing.strokes.push_back({{{1., 2.}, {30.5, 40.26}, {60., 3.}}, {0, 0, 0, 255}, 1., false});
  drawing.strokes.push_back({{{5., 5.}, {10., 5.}}, {0, 160, 60, 255}, 2., false});
  const std::string path = ReSy_test::temporary_path(".svg");
  REQUIRE(ReSy::write_svg(path, drawing) == ReSy::Error_code::OK);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string svg = text.str();
  std::size_t polylines = 0;
  for(std::size_t at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1))
    ++polylines;
  CHECK(polylines == 2);
  CHECK(svg.find("width=\"64\"") != std::string::npos);
  CHECK(svg.find("30.5,40.3") != std::string::npos);
  CHECK(svg.find("#00a03c") != std::string::npos);
  CHECK(ReSy::write_svg("/nonexistent-directory/x.svg", drawing) == ReSy::Error_code::ERROR_CANNOT_WRITE_FILE);
  CHECK(ReSy::write_svg(path, ReSy::Vector_drawing()) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  // The preview draws the strokes where they are.
  const ReSy::Image image = ReSy::rasterize_drawing(drawing);
  CHECK(image.at(7, 5) == ReSy::Color_rgba8{0, 160, 60, 255});
  CHECK(image.at(7, 20)[0] == 255);
}
