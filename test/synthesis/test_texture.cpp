// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/synthesis/texture.h>

#include <ReSy/field/solve_reflection_field.h>

#include "synthesis_test_support.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace {

using synthesis_test::mapped;
using synthesis_test::shape;

} // namespace

TEST_CASE("measure_pattern_jumps: built-in patterns and symmetrized tiles do not jump across any cut edge",
          "[unit][synthesis][nonorientable]")
{
  struct Case
  {
    const char* shape;
    int resolution, n;
  };
  for(const Case& c :
      {Case{"klein-figure8", 14, 4}, Case{"klein-figure8", 14, 6}, Case{"torus", 12, 4}, Case{"boy", 12, 4}})
  {
    INFO(c.shape << " N = " << c.n);
    const auto m = mapped(ReSy_test::randomly_reversed(shape(c.shape, c.resolution), 0.45, 2), c.n);
    std::vector<ReSy::Lattice_pattern> patterns;
    for(const char* name : {"grid", "checker", "hex", "weave", "pseudo"}) {
      ReSy::Lattice_pattern p;
      if(ReSy::make_pattern(name, c.n, ReSy::Pattern_options(), p) == ReSy::Error_code::OK)
        patterns.push_back(p);
    }
    ReSy::Lattice_pattern tile;
    REQUIRE(ReSy::make_tile_pattern(synthesis_test::random_image(32, 32, 4), c.n, false, ReSy::Pattern_options(),
                                    tile) == ReSy::Error_code::OK);
    patterns.push_back(tile);
    for(const auto& p : patterns) {
      INFO(p.name());
      ReSy::Pattern_jump_report report;
      REQUIRE(ReSy::measure_pattern_jumps(m.base(), m.uv, p, 10, report) == ReSy::Error_code::OK);
      CHECK(report.cut_edges > 0);
      CHECK(report.max_color_jump <= 1e-12);
      CHECK(report.max_height_jump <= 1e-12);
      CHECK(report.max_color_jump_uncut <= 1e-12);
      WARN(c.shape << " N=" << c.n << " " << p.name() << ": max colour jump " << report.max_color_jump << ", height "
                   << report.max_height_jump << " over " << report.cut_edges << " cut edges");
    }
  }
}

TEST_CASE("measure_pattern_jumps: the measure sees a map that is not seamless", "[unit][synthesis]")
{
  const auto m = mapped(shape("klein-figure8", 12), 4);
  ReSy::Corner_uv_map broken = m.uv;
  for(int k = 0; k < 3; ++k)
    broken.corner_numerator[30 + k][0] += std::int64_t(1) << 18; // a quarter cell in one face
  ReSy::Lattice_pattern p;
  REQUIRE(ReSy::make_pattern("grid", 4, ReSy::Pattern_options(), p) == ReSy::Error_code::OK);
  ReSy::Pattern_jump_report report;
  REQUIRE(ReSy::measure_pattern_jumps(m.base(), broken, p, 9, report) == ReSy::Error_code::OK);
  CHECK(report.max_color_jump > 0.01);
  ReSy::Lattice_pattern six;
  REQUIRE(ReSy::make_pattern("grid", 6, ReSy::Pattern_options(), six) == ReSy::Error_code::OK);
  CHECK(ReSy::measure_pattern_jumps(m.base(), m.uv, six, 9, report) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
}

TEST_CASE("render_texture: the pattern colours the picture - the renderer shows the map's seam",
          "[unit][synthesis][nonorientable]")
{
  const auto m = mapped(shape("klein-figure8", 12), 4);
  ReSy::Lattice_pattern p;
  ReSy::Pattern_options colors;
  colors.ink = {0, 0, 255, 255};
  colors.paper = {0, 255, 0, 255};
  REQUIRE(ReSy::make_pattern("checker", 4, colors, p) == ReSy::Error_code::OK);
  ReSy::Texture_options options;
  options.render.width = options.render.height = 160;
  options.render.draw_seams = false;
  options.render.specular = 0.;
  options.render.supersampling = 1; // no mixing with the background at the silhouette
  ReSy::Image image;
  ReSy::Texture_report report;
  REQUIRE(ReSy::render_texture(m.base(), m.uv, p, options, image, &report) == ReSy::Error_code::OK);
  CHECK(report.textured_samples > 0);
  CHECK(report.render.seam_edges == m.map.report.seam_edges);
  // pattern colours have no red; the side colours (orange and blue) have
  std::size_t covered = 0, red = 0;
  for(int y = 0; y < image.height; ++y)
    for(int x = 0; x < image.width; ++x) {
      const auto c = image.at(x, y);
      if(c == ReSy::Color_rgba8{255, 255, 255, 255})
        continue;
      ++covered;
      red += c[0] > 10 ? 1 : 0;
    }
  CHECK(covered > 1000);
  CHECK(red == 0);
}

TEST_CASE("write_textured_obj: an OBJ with one vt per corner - its material and tile", "[unit][synthesis]")
{
  const auto m = mapped(shape("klein-figure8", 8), 6);
  ReSy::Lattice_pattern p;
  REQUIRE(ReSy::make_pattern("hex", 6, ReSy::Pattern_options(), p) == ReSy::Error_code::OK);
  const std::string path = ReSy_test::temporary_path(".obj");
  ReSy::Textured_obj_files files;
  REQUIRE(ReSy::write_textured_obj(path, m.base(), m.uv, p, 64, &files) == ReSy::Error_code::OK);
  std::ifstream in(path);
  std::string line;
  std::size_t v = 0, vt = 0, f = 0;
  bool mtllib = false;
  while(std::getline(in, line)) {
    v += line.rfind("v ", 0) == 0;
    vt += line.rfind("vt ", 0) == 0;
    f += line.rfind("f ", 0) == 0;
    mtllib = mtllib || line.rfind("mtllib ", 0) == 0;
  }
  CHECK(v == m.base().number_of_vertices());
  CHECK(vt == 3 * m.base().number_of_faces());
  CHECK(f == m.base().number_of_faces());
  CHECK(mtllib);
  ReSy::Image tile;
  REQUIRE(ReSy::read_png(files.texture, tile) == ReSy::Error_code::OK);
  CHECK(tile.width == 64);
  std::ifstream mtl(files.mtl);
  std::stringstream text;
  text << mtl.rdbuf();
  CHECK(text.str().find("map_Kd") != std::string::npos);
  CHECK(ReSy::write_textured_obj(path + ".png", m.base(), m.uv, p, 64) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  for(const auto& file : {files.obj, files.mtl, files.texture})
    std::remove(file.c_str());
}

TEST_CASE("render_texture: the picture does not depend on the stored orders of the triangles",
          "[unit][synthesis][nonorientable]")
{
  const auto soup = shape("klein-figure8", 12);
  std::shared_ptr<const ReSy::Field_surface> first;
  REQUIRE(ReSy::make_field_surface(soup, first) == ReSy::Error_code::OK);
  ReSy::Field_options field_options;
  ReSy::Reflection_field field;
  ReSy::Field_report field_report;
  REQUIRE(ReSy::compute_smoothest_field(first, field_options, field, field_report) == ReSy::Error_code::OK);
  ReSy::Lattice_pattern p;
  REQUIRE(ReSy::make_pattern("weave", 4, ReSy::Pattern_options(), p) == ReSy::Error_code::OK);
  ReSy::Texture_options options;
  options.render.width = options.render.height = 200;
  options.render.draw_seams = false; // the seam moves with the section; the pattern does not
  std::vector<ReSy::Image> images;
  for(std::uint32_t seed : {0u, 5u}) {
    std::shared_ptr<const ReSy::Field_surface> surface;
    REQUIRE(ReSy::make_field_surface(seed == 0 ? soup : ReSy_test::randomly_reversed(soup, 0.5, seed), surface) ==
            ReSy::Error_code::OK);
    const auto m = mapped(surface, synthesis_test::transferred(field, surface));
    ReSy::Image image;
    REQUIRE(ReSy::render_texture(m.base(), m.uv, p, options, image) == ReSy::Error_code::OK);
    images.push_back(image);
  }
  int worst = 0;
  for(std::size_t i = 0; i < images[0].pixels.size(); ++i)
    worst = std::max(worst, std::abs(images[0].pixels[i] - images[1].pixels[i]));
  CHECK(worst <= 1); // 8-bit rounding of equal colours computed from equivalent uv
}
