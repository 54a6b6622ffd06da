// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/param/grid_lines.h>

#include "param_test_support.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace {

ReSy::Seamless_map klein_map(const param_test::Quotient_surface& q, std::shared_ptr<const ReSy::Surface>& surface)
{
  surface = param_test::surface_of(q);
  ReSy::Face_matchings m;
  REQUIRE(ReSy::compute_face_matchings(*surface, q.geometry, 4, q.face_values, m) == ReSy::Error_code::OK);
  ReSy::Param_options options;
  options.scale = 1.;
  ReSy::Seamless_map map;
  REQUIRE(ReSy::compute_seamless_map(*surface, q.geometry, m, options, map) == ReSy::Error_code::OK);
  REQUIRE(map.is_seamless());
  return map;
}

} // namespace

TEST_CASE("compute_grid_lines: on the flat Klein bottle 5.3 x 3.7 the grid lines have the lengths of a 5 x 4 grid",
          "[unit][param][nonorientable]")
{
  for(std::uint32_t seed : {10u, 11u}) {
    std::shared_ptr<const ReSy::Surface> surface;
    const param_test::Quotient_surface q = param_test::flat_klein(8, 6, 5.3, 3.7, 0.5, 0.45, seed);
    const ReSy::Seamless_map map = klein_map(q, surface);
    std::vector<ReSy::Grid_line_segment> segments;
    REQUIRE(ReSy::compute_grid_lines(*surface, q.geometry, map, segments) == ReSy::Error_code::OK);
    double length[2] = {0., 0.};
    for(const auto& s : segments) {
      REQUIRE(s.family < 2);
      length[s.family] += std::hypot(std::hypot(s.a[0] - s.b[0], s.a[1] - s.b[1]), s.a[2] - s.b[2]);
    }
    // the map is affine: 5 lines u = const across the height 3.7 and 4 lines v = const across the width
    // 5.3 of the fundamental domain (in some order: the combing may turn u into v)
    const double expected[2] = {5 * 3.7, 4 * 5.3};
    const bool direct = std::abs(length[0] - expected[0]) < 1e-6;
    CHECK(length[0] == Approx(direct ? expected[0] : expected[1]).epsilon(1e-9));
    CHECK(length[1] == Approx(direct ? expected[1] : expected[0]).epsilon(1e-9));
  }
}

TEST_CASE("write_param_obj: one vt per corner - equal to the map - written through a temporary file", "[unit][param]")
{
  std::shared_ptr<const ReSy::Surface> surface;
  const param_test::Quotient_surface q = param_test::flat_klein(8, 6, 5.3, 3.7, 0.5, 0.45, 10);
  const ReSy::Seamless_map map = klein_map(q, surface);
  const std::string path = ReSy_test::temporary_path(".obj");
  REQUIRE(ReSy::write_param_obj(path, *surface, map) == ReSy::Error_code::OK);
  std::ifstream in(path);
  std::string line;
  std::vector<std::array<double, 2>> vt;
  std::size_t v = 0, f = 0;
  while(std::getline(in, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if(tag == "v")
      ++v;
    if(tag == "vt") {
      std::array<double, 2> x{};
      s >> x[0] >> x[1];
      vt.push_back(x);
    }
    if(tag == "f") {
      std::string corner;
      for(int k = 0; k < 3; ++k) {
        s >> corner;
        CHECK(std::stoul(corner.substr(corner.find('/') + 1)) == 3 * f + k + 1);
      }
      ++f;
    }
  }
  CHECK(v == surface->number_of_vertices());
  CHECK(f == surface->number_of_faces());
  REQUIRE(vt.size() == 3 * f);
  for(std::size_t c = 0; c < vt.size(); ++c) {
    CHECK(vt[c][0] == map.corner_uv[c][0]);
    CHECK(vt[c][1] == map.corner_uv[c][1]);
  }
  std::remove(path.c_str());
  CHECK(ReSy::write_param_obj("/nonexistent-folder/x.obj", *surface, map) == ReSy::Error_code::ERROR_CANNOT_WRITE_FILE);
  CHECK(ReSy::write_param_obj(path, *surface, ReSy::Seamless_map()) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
}
