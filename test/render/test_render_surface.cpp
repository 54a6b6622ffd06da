// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/render/render_surface.h>

#include "hand_made.h"
#include "test_data.h"

#include "surface_of.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

namespace {

using ReSy::Color_rgba8;
using ReSy::Image;

/// a UV sphere whose triangles are ordered counter-clockwise seen from outside
ReSy::Triangle_soup outward_sphere(int nu, int nv) { return ReSy_test::outward_uv_sphere(nu, nv); }

double signed_volume(const ReSy::Triangle_soup& soup)
{
  double v = 0.;
  for(const auto& t : soup.triangles) {
    const auto &a = soup.points[t[0]], &b = soup.points[t[1]], &c = soup.points[t[2]];
    v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return v / 6.;
}

ReSy::Triangle_soup all_reversed(ReSy::Triangle_soup soup)
{
  for(auto& t : soup.triangles)
    std::swap(t[1], t[2]);
  return soup;
}

bool is_background(const Color_rgba8& c) { return c[0] == 255 && c[1] == 255 && c[2] == 255; }
// The front colour is orange (red over blue), the back colour blue: shading scales both channels
// alike and the highlight adds the same amount to both, so the order survives.
bool is_warm(const Color_rgba8& c) { return !is_background(c) && c[0] > c[2] + 20; }
bool is_cool(const Color_rgba8& c) { return !is_background(c) && c[2] > c[0] + 20; }

struct Census
{
  std::size_t background = 0, warm = 0, cool = 0, seam = 0, boundary = 0, total = 0;
};

Census census(const Image& image, const ReSy::Render_options& options)
{
  Census n;
  for(int y = 0; y < image.height; ++y)
    for(int x = 0; x < image.width; ++x) {
      const Color_rgba8 c = image.at(x, y);
      ++n.total;
      n.background += is_background(c);
      n.seam += c == options.seam_color;
      n.boundary += c == options.boundary_color;
      if(c != options.seam_color && c != options.boundary_color) {
        n.warm += is_warm(c);
        n.cool += is_cool(c);
      }
    }
  return n;
}

Image render(const ReSy::Triangle_soup& soup, const ReSy::Section& section, const ReSy::Render_options& options,
             ReSy::Render_report* report = nullptr)
{
  Image image;
  REQUIRE(ReSy::render_surface(*ReSy_test::surface_of(soup), section, options, image, report) == ReSy::Error_code::OK);
  return image;
}

ReSy::Render_options small_options()
{
  ReSy::Render_options o;
  o.width = 240;
  o.height = 180;
  return o;
}

} // namespace

TEST_CASE("render_surface: the picture has the requested size", "[render]")
{
  const auto soup = ReSy_test::grid_surface("klein", 24, 12);
  const auto c_surface = ReSy_test::surface_of(soup);
  const ReSy::Surface& c = *c_surface;
  const ReSy::Section section = ReSy::display_section(c);
  for(const auto& [w, h] : {std::pair<int, int>{240, 180}, {1, 1}, {37, 301}}) {
    auto o = small_options();
    o.width = w;
    o.height = h;
    ReSy::Render_report report;
    const Image image = render(soup, section, o, &report);
    CHECK(image.width == w);
    CHECK(image.height == h);
    CHECK(image.pixels.size() == 4u * w * h);
    CHECK(report.width == w);
    CHECK(report.height == h);
    // The PNG on disk says the same (IHDR) and reads back to the same pixels.
    const std::string path = ReSy_test::temporary_path(".png");
    REQUIRE(ReSy::write_png(path, image) == ReSy::Error_code::OK);
    std::ifstream in(path, std::ios::binary);
    unsigned char header[24] = {};
    in.read(reinterpret_cast<char*>(header), 24);
    CHECK(header[1] == 'P');
    CHECK(header[2] == 'N');
    CHECK(header[3] == 'G');
    CHECK(((header[16] << 24) | (header[17] << 16) | (header[18] << 8) | header[19]) == w);
    CHECK(((header[20] << 24) | (header[21] << 16) | (header[22] << 8) | header[23]) == h);
    Image back;
    REQUIRE(ReSy::read_png(path, back) == ReSy::Error_code::OK);
    CHECK(back.width == w);
    CHECK(back.height == h);
    CHECK(back.pixels == image.pixels);
  }
}

TEST_CASE("render_surface: the surface covers a plausible share of the picture", "[render]")
{
  for(const char* kind : {"klein", "mobius", "torus"}) {
    INFO(kind);
    const auto soup = ReSy_test::grid_surface(kind, 32, 12);
    const auto c_surface = ReSy_test::surface_of(soup);
    const ReSy::Surface& c = *c_surface;
    ReSy::Render_report report;
    const Image image = render(soup, ReSy::display_section(c), small_options(), &report);
    const Census n = census(image, small_options());
    const double covered = 1. - static_cast<double>(n.background) / n.total;
    CHECK(covered > 0.05);
    CHECK(covered < 0.9);
    CHECK(std::abs(report.covered_fraction - covered) < 0.05);
    CHECK(report.visible_triangles > 0);
    CHECK(report.visible_triangles < report.triangles); // a closed or curled surface hides some of itself
  }
  // The fit is tight: the picture touches the margin band on at least one side pair.
  const auto soup = outward_sphere(32, 16);
  auto o = small_options();
  o.width = o.height = 200;
  const Image image = render(soup, ReSy::Section(soup.triangles.size()), o);
  int top = o.height, bottom = -1;
  for(int y = 0; y < image.height; ++y)
    for(int x = 0; x < image.width; ++x)
      if(!is_background(image.at(x, y))) {
        top = std::min(top, y);
        bottom = std::max(bottom, y);
      }
  CHECK(top >= 6);
  CHECK(top <= 12); // 4% margin of 200 = 8 pixels
  CHECK(bottom >= 187);
  CHECK(bottom <= 193);
}

TEST_CASE("render_surface: seam pixels appear exactly when seams are drawn", "[render][nonorientable]")
{
  const auto soup = ReSy_test::grid_surface("klein", 32, 16);
  const auto c_surface = ReSy_test::surface_of(soup);
  const ReSy::Surface& c = *c_surface;
  const ReSy::Section section = ReSy::display_section(c);
  REQUIRE(section.number_of_seam_edges(c.connectivity()) > 0); // a Klein bottle has no seam-free section
  auto o = small_options();
  o.draw_seams = true;
  ReSy::Render_report report;
  const Census with = census(render(soup, section, o, &report), o);
  CHECK(with.seam > 20);
  CHECK(report.seam_edges == section.number_of_seam_edges(c.connectivity()));
  o.draw_seams = false;
  const Census without = census(render(soup, section, o), o);
  CHECK(without.seam == 0);
  // Boundary lines on a closed surface: none; on the Möbius band: present.
  o.draw_boundary = true;
  CHECK(census(render(soup, section, o), o).boundary == 0);
  const auto band = ReSy_test::grid_surface("mobius", 32, 6);
  const auto bc_surface = ReSy_test::surface_of(band);
  const ReSy::Surface& bc = *bc_surface;
  CHECK(census(render(band, ReSy::display_section(bc), o), o).boundary > 20);
}

TEST_CASE("render_surface: one-sided surfaces show both side colours under every section", "[render][nonorientable]")
{
  const auto o = small_options();
  for(const char* kind : {"klein", "mobius"})
    for(std::uint32_t seed = 0; seed < 3; ++seed) {
      INFO(kind << " seed " << seed);
      const auto soup = ReSy_test::randomly_reversed(ReSy_test::grid_surface(kind, 32, 12), 0.3, seed);
      const auto c_surface = ReSy_test::surface_of(soup);
      const ReSy::Surface& c = *c_surface;
      // The display section, and the section as stored (random flips: many seams).
      for(const ReSy::Section& section : {ReSy::display_section(c), ReSy::Section(soup.triangles.size())}) {
        const Census n = census(render(soup, section, o), o);
        const std::size_t covered = n.total - n.background;
        CHECK(n.warm > covered / 50);
        CHECK(n.cool > covered / 50);
      }
    }
}

TEST_CASE("render_surface: a closed oriented sphere seen from outside shows only the front colour", "[render]")
{
  const auto soup = outward_sphere(40, 20);
  REQUIRE(signed_volume(soup) > 0.); // outward as stored
  auto o = small_options();
  for(const auto& [az, el] : {std::pair<double, double>{30., 25.}, {200., -60.}, {0., 90.}}) {
    INFO("view " << az << "," << el);
    o.view.azimuth_degrees = az;
    o.view.elevation_degrees = el;
    const Census stored = census(render(soup, ReSy::Section(soup.triangles.size()), o), o);
    CHECK(stored.warm > (stored.total - stored.background) * 9 / 10);
    CHECK(stored.cool == 0);
    // Stored inside out: the display section turns it outside out again, the stored one does not.
    const auto inverted = all_reversed(soup);
    const auto ci_surface = ReSy_test::surface_of(inverted);
    const Census shown = census(render(inverted, ReSy::display_section(*ci_surface), o), o);
    CHECK(shown.cool == 0);
    CHECK(shown.warm == stored.warm);
    const Census inside_out = census(render(inverted, ReSy::Section(inverted.triangles.size()), o), o);
    CHECK(inside_out.warm == 0);
    CHECK(inside_out.cool > (inside_out.total - inside_out.background) * 9 / 10);
    CHECK(inside_out.background == stored.background);
  }
}

TEST_CASE("render_surface: storing every triangle reversed swaps the two side colours", "[render][nonorientable]")
{
  for(const char* kind : {"klein", "mobius"}) {
    INFO(kind);
    const auto soup = ReSy_test::grid_surface(kind, 36, 12);
    const auto reversed = all_reversed(soup);
    auto o = small_options();
    o.draw_seams = true;
    o.draw_boundary = true;
    const Image a = render(soup, ReSy::Section(soup.triangles.size()), o);
    const Census n = census(a, o);
    REQUIRE(n.warm > 0);
    REQUIRE(n.cool > 0);
    // Same picture with the colours exchanged, pixel for pixel.
    auto swapped = o;
    std::swap(swapped.front_color, swapped.back_color);
    const Image b = render(reversed, ReSy::Section(reversed.triangles.size()), swapped);
    CHECK(a.pixels == b.pixels);
    // Not a tautology: without exchanging the colours the pictures differ.
    const Image c = render(reversed, ReSy::Section(reversed.triangles.size()), o);
    CHECK(a.pixels != c.pixels);
  }
}

TEST_CASE("render_surface: the picture depends only on the chosen copies, not on the stored orders",
          "[render][nonorientable]")
{
  // Random flips of the stored orders, compensated by the section, give the same chosen copies.
  const auto soup = ReSy_test::grid_surface("klein", 36, 12);
  const auto flipped = ReSy_test::randomly_reversed(soup, 0.5, 7);
  ReSy::Section compensating(flipped.triangles.size());
  for(std::uint32_t f = 0; f < soup.triangles.size(); ++f)
    compensating.set_reversed(f, soup.triangles[f] != flipped.triangles[f]);
  auto o = small_options();
  o.draw_seams = true;
  const Image a = render(soup, ReSy::Section(soup.triangles.size()), o);
  const Image b = render(flipped, compensating, o);
  CHECK(a.pixels == b.pixels);
}

TEST_CASE("render_surface: shading does not depend on where the seam is", "[render][nonorientable]")
{
  // math.md section 9: moving the seam must not move anything but the side colours. With both
  // sides the same colour and no lines, two sections with different seams give one picture; a
  // normal averaged across the seam would leave a dark pinch line along it instead.
  const auto soup = ReSy_test::grid_surface("klein", 40, 16);
  const auto c_surface = ReSy_test::surface_of(soup);
  const ReSy::Surface& c = *c_surface;
  auto o = small_options();
  o.front_color = o.back_color = {180, 180, 180, 255};
  const ReSy::Section display = ReSy::display_section(c);
  ReSy::Section moved = display;
  for(std::uint32_t f = 0; f < soup.triangles.size(); f += 3)
    moved.flip(f);
  REQUIRE(moved.number_of_seam_edges(c.connectivity()) > 2 * display.number_of_seam_edges(c.connectivity()));
  for(bool smooth : {true, false}) {
    o.smooth_shading = smooth;
    CHECK(render(soup, display, o).pixels == render(soup, moved, o).pixels);
  }
}

TEST_CASE("render_surface: output is deterministic and independent of the thread count", "[render]")
{
  const auto soup = ReSy_test::grid_surface("klein", 48, 16);
  const auto c_surface = ReSy_test::surface_of(soup);
  const ReSy::Surface& c = *c_surface;
  const ReSy::Section section = ReSy::display_section(c);
  auto o = small_options();
  o.draw_seams = true;
  o.threads = 1;
  const Image a = render(soup, section, o);
  const Image b = render(soup, section, o);
  o.threads = 3;
  const Image d = render(soup, section, o);
  CHECK(a.pixels == b.pixels);
  CHECK(a.pixels == d.pixels);
  // Same bytes on disk.
  const std::string p = ReSy_test::temporary_path(".png"), q = ReSy_test::temporary_path(".png");
  REQUIRE(ReSy::write_png(p, a) == ReSy::Error_code::OK);
  REQUIRE(ReSy::write_png(q, d) == ReSy::Error_code::OK);
  std::ifstream fp(p, std::ios::binary), fq(q, std::ios::binary);
  const std::string bp((std::istreambuf_iterator<char>(fp)), std::istreambuf_iterator<char>());
  const std::string bq((std::istreambuf_iterator<char>(fq)), std::istreambuf_iterator<char>());
  CHECK(!bp.empty());
  CHECK(bp == bq);
}

TEST_CASE("render_surface: bad arguments give errors, not pictures", "[render][robustness]")
{
  const auto soup = ReSy_test::grid_surface("mobius", 16, 4);
  const ReSy::Section section(soup.triangles.size());
  Image image;
  const auto expect = [&](const ReSy::Triangle_soup& s, const ReSy::Section& sec, const ReSy::Render_options& o,
                          ReSy::Error_code code) {
    image = Image();
    // The surface value refuses bad soups (make_surface), the renderer bad options.
    std::shared_ptr<const ReSy::Surface> surface;
    ReSy::Error_code got = ReSy::make_surface(s, surface);
    if(got == ReSy::Error_code::OK)
      got = ReSy::render_surface(*surface, sec, o, image);
    CHECK(got == code);
    CHECK(image.empty());
  };
  auto o = small_options();
  o.width = 0;
  expect(soup, section, o, ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  o = small_options();
  o.height = 16385;
  expect(soup, section, o, ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  o = small_options();
  o.supersampling = 0;
  expect(soup, section, o, ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  o = small_options();
  o.view.elevation_degrees = std::nan("");
  expect(soup, section, o, ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  o = small_options();
  expect(soup, ReSy::Section(soup.triangles.size() + 1), o, ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  expect(ReSy::Triangle_soup(), ReSy::Section(), o, ReSy::Error_code::ERROR_EMPTY_MESH);
  auto bad = soup;
  bad.points[bad.triangles[5][1]][2] = std::nan("");
  expect(bad, section, o, ReSy::Error_code::ERROR_NON_FINITE_COORDINATE);
  bad = soup;
  bad.triangles[3][0] = static_cast<std::uint32_t>(bad.points.size());
  expect(bad, section, o, ReSy::Error_code::ERROR_INDEX_OUT_OF_RANGE);
  bad = soup;
  for(auto& t : bad.triangles)
    t[1] = t[0]; // every triangle has a repeated vertex
  expect(bad, section, o, ReSy::Error_code::ERROR_EMPTY_MESH);

  // Unwritable paths and broken images.
  const Image ok = render(soup, section, small_options());
  CHECK(ReSy::write_png("/nonexistent-directory/picture.png", ok) == ReSy::Error_code::ERROR_CANNOT_WRITE_FILE);
  CHECK(ReSy::write_png(ReSy_test::temporary_path(".png"), Image()) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  Image broken = ok;
  broken.pixels.pop_back();
  CHECK(ReSy::write_png(ReSy_test::temporary_path(".png"), broken) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  Image read;
  CHECK(ReSy::read_png("/nonexistent-directory/picture.png", read) == ReSy::Error_code::ERROR_CANNOT_OPEN_FILE);
  const std::string not_png = ReSy_test::temporary_path(".png");
  std::ofstream(not_png) << "this is not a PNG file";
  CHECK(ReSy::read_png(not_png, read) == ReSy::Error_code::ERROR_MALFORMED_FILE);
}

TEST_CASE("render_surface: degenerate geometry still gives a picture", "[render][robustness]")
{
  // All points on one line: every triangle is seen edge-on or is a segment; nothing crashes.
  ReSy::Triangle_soup line;
  line.points = {{0., 0., 0.}, {1., 0., 0.}, {2., 0., 0.}, {3., 0., 0.}};
  line.triangles = {{0, 1, 2}, {1, 2, 3}};
  Image image;
  CHECK(ReSy::render_surface(*ReSy_test::surface_of(line), ReSy::Section(2), small_options(), image) ==
        ReSy::Error_code::OK);
  CHECK(image.width == small_options().width);
  // One point repeated: a zero-size bounding box.
  ReSy::Triangle_soup point;
  point.points = {{1., 1., 1.}, {1., 1., 1.}, {1., 1., 1.}};
  point.triangles = {{0, 1, 2}};
  CHECK(ReSy::render_surface(*ReSy_test::surface_of(point), ReSy::Section(1), small_options(), image) ==
        ReSy::Error_code::OK);
}

TEST_CASE("render_surface: the same picture at every scale from 1e-200 to 1e200", "[render][robustness][scale]")
{
  // Depth keys are floats and products of coordinates overflow in stored units: the camera works in
  // camera units (the scene scaled by a power of two), so scaling a mesh changes nothing. Before, a
  // closed outward sphere showed back-side patches near 1e39, nothing at 1e-200 and a false NaN error
  // at 1e200.
  const auto sphere = outward_sphere(24, 12);
  const auto o = small_options();
  ReSy::Render_report reference;
  const Image expected = render(sphere, ReSy::display_section(*ReSy_test::surface_of(sphere)), o, &reference);
  CHECK(reference.front_fraction == 1.);
  for(double factor : {1e-200, 1e-150, 1e-60, 1e39, 1e60, 1e150, 1e200}) {
    INFO("scaled by " << factor);
    auto soup = sphere;
    for(auto& p : soup.points)
      for(double& x : p)
        x *= factor;
    ReSy::Render_report report;
    const Image image = render(soup, ReSy::display_section(*ReSy_test::surface_of(soup)), o, &report);
    CHECK(report.front_fraction == 1.);
    CHECK(std::abs(report.covered_fraction - reference.covered_fraction) < 1e-3);
    std::size_t different = 0;
    for(std::size_t i = 0; i < image.pixels.size(); ++i)
      different += image.pixels[i] != expected.pixels[i];
    CHECK(different <= image.pixels.size() / 1000); // rounding of the scaled coordinates may move an edge pixel
  }
}

TEST_CASE("Surface_renderer: sample colours replace the side colours where their alpha is set", "[render]")
{
  const auto soup = ReSy_test::grid_surface("klein", 24, 12);
  const auto surface = ReSy_test::surface_of(soup);
  const ReSy::Section section = ReSy::display_section(*surface);
  auto o = small_options();
  o.ambient = 1.; // the lit colour is the base colour itself
  o.specular = 0.;
  o.supersampling = 1;
  ReSy::Surface_renderer renderer(*surface, section, o);
  REQUIRE(renderer.rasterize() == ReSy::Error_code::OK);
  const ReSy::Surface_frame& frame = renderer.frame();
  // the left half of the raster gets a texture colour, the right half keeps the side colours
  std::vector<Color_rgba8> colors(frame.keys.size(), Color_rgba8{0, 0, 0, 0});
  for(int y = 0; y < frame.height(); ++y)
    for(int x = 0; x < frame.width() / 2; ++x)
      colors[frame.index(x, y)] = {10, 200, 30, 255};
  renderer.set_sample_colors(colors);
  Image image;
  REQUIRE(renderer.finish(image) == ReSy::Error_code::OK);
  std::size_t textured = 0, sides = 0, other = 0;
  for(int y = 0; y < image.height; ++y)
    for(int x = 0; x < image.width; ++x) {
      const Color_rgba8 c = image.at(x, y);
      if(is_background(c))
        continue;
      if(x < image.width / 2)
        (c == Color_rgba8{10, 200, 30, 255} ? textured : other) += 1;
      else
        (c == o.front_color || c == o.back_color ? sides : other) += 1;
    }
  CHECK(textured > 100);
  CHECK(sides > 100);
  CHECK(other == 0);
  // a vector of the wrong size is ignored
  ReSy::Surface_renderer plain(*surface, section, o);
  REQUIRE(plain.rasterize() == ReSy::Error_code::OK);
  plain.set_sample_colors(std::vector<Color_rgba8>(3, Color_rgba8{10, 200, 30, 255}));
  Image untextured;
  REQUIRE(plain.finish(untextured) == ReSy::Error_code::OK);
  CHECK(untextured.pixels == render(soup, section, o).pixels);
}
