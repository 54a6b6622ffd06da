// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/remesh/read_param_obj.h>

#include <ReSy/remesh/extract_grid_mesh.h>

#include "param_test_support.h"
#include "remesh_test_support.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

namespace {

// writes `m` with write_param_obj, reads it back and rebuilds the map
remesh_test::Mapped round_trip(const remesh_test::Mapped& m)
{
  const std::string path = ReSy_test::temporary_path(".obj");
  REQUIRE(ReSy::write_param_obj(path, *m.surface, m.map) == ReSy::Error_code::OK);
  ReSy::Param_obj obj;
  ReSy::Error_detail detail;
  const ReSy::Error_code code = ReSy::read_param_obj(path, obj, &detail);
  INFO(detail.message << " (line " << detail.line << ")");
  REQUIRE(code == ReSy::Error_code::OK);
  std::filesystem::remove(path);
  CHECK(obj.n == m.map.n);
  CHECK(obj.scale == Approx(m.map.scale).epsilon(1e-12));
  CHECK(obj.soup.points == m.surface->points());
  CHECK(obj.soup.triangles == m.surface->triangles());
  remesh_test::Mapped back;
  REQUIRE(ReSy::make_surface(obj.soup, back.surface, ReSy::Surface_requirements::manifold()) == ReSy::Error_code::OK);
  back.geometry = ReSy::corner_geometry(*back.surface);
  REQUIRE(ReSy::seamless_map_from_corners(*back.surface, obj.n, obj.scale, obj.section, obj.corner_uv, back.map,
                                          &detail) == ReSy::Error_code::OK);
  return back;
}

} // namespace

TEST_CASE("read_param_obj: the map of resy param reads back exactly (N = 4 and 6) and extracts the same mesh",
          "[unit][remesh][nonorientable]")
{
  for(int n : {4, 6}) {
    INFO("N = " << n);
    const remesh_test::Mapped m = remesh_test::map_shape(
        ReSy_test::randomly_reversed(param_test::shape("klein-figure8", n == 4 ? 14 : 32), 0.45, 4), n);
    const remesh_test::Mapped back = round_trip(m);
    CHECK(back.map.is_seamless());
    CHECK(back.map.corner_numerator == m.map.corner_numerator);
    for(std::uint32_t f = 0; f < m.surface->number_of_faces(); ++f)
      CHECK(back.map.cut.section.is_reversed(f) == m.map.cut.section.is_reversed(f));
    // the transitions found from the values are the param layer's own
    std::size_t same = 0;
    for(std::size_t e = 0; e < m.map.transition.size(); ++e)
      same += back.map.transition[e].linear == m.map.transition[e].linear &&
              back.map.transition[e].translation == m.map.transition[e].translation;
    CHECK(same == m.map.transition.size());
    CHECK(back.map.report.flipped_triangles == m.map.report.flipped_triangles);
    CHECK(back.map.report.grid_cells == m.map.report.grid_cells);
    CHECK(back.map.report.uv_area_exact == m.map.report.uv_area_exact);
    CHECK(back.map.report.reflection_transitions == m.map.report.reflection_transitions);
    if(m.map.report.flipped_triangles == 0) {
      ReSy::Grid_mesh_report a, b;
      remesh_test::extract(m, a);
      remesh_test::extract(back, b);
      CHECK(remesh_test::counts_of(a) == remesh_test::counts_of(b));
      // the cones found from the angle sums are the param layer's cones
      CHECK(b.cones.size() == a.cones.size());
    }
  }
}

TEST_CASE("seamless_map_from_corners: values off the 2^-20 grid or without an exact transition are refused",
          "[unit][remesh]")
{
  const remesh_test::Mapped m = remesh_test::map_quotient(param_test::flat_klein(8, 6, 5.3, 3.7, 0.5, 0.45, 10), 1.);
  std::vector<std::array<double, 2>> uv = m.map.corner_uv;
  ReSy::Seamless_map map;
  ReSy::Error_detail detail;
  REQUIRE(ReSy::seamless_map_from_corners(*m.surface, 4, 1., m.map.cut.section, uv, map, &detail) ==
          ReSy::Error_code::OK);
  CHECK(map.is_seamless());
  uv[5][0] += 0.1;
  CHECK(ReSy::seamless_map_from_corners(*m.surface, 4, 1., m.map.cut.section, uv, map, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("2^-20") != std::string::npos);
  uv = m.map.corner_uv;
  uv[5][0] += 1. / 1024;
  CHECK(ReSy::seamless_map_from_corners(*m.surface, 4, 1., m.map.cut.section, uv, map, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("no exact transition") != std::string::npos);
  CHECK(!map.is_seamless());
  CHECK(ReSy::seamless_map_from_corners(*m.surface, 5, 1., m.map.cut.section, m.map.corner_uv, map) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  uv.pop_back();
  CHECK(ReSy::seamless_map_from_corners(*m.surface, 4, 1., m.map.cut.section, uv, map) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
}

TEST_CASE("read_param_obj: malformed files", "[unit][remesh]")
{
  auto read = [](const std::string& text, std::size_t& line) {
    const std::string path = ReSy_test::temporary_path(".obj");
    std::ofstream(path) << text;
    ReSy::Param_obj obj;
    ReSy::Error_detail detail;
    const ReSy::Error_code code = ReSy::read_param_obj(path, obj, &detail);
    line = detail.line;
    std::filesystem::remove(path);
    return code;
  };
  const std::string header = "# resy param: seamless integer-grid map, N = 4, scale 1\n# section 0\n";
  const std::string body = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n";
  std::size_t line = 0;
  CHECK(read(header + body + "f 1/1 2/2 3/3\n", line) == ReSy::Error_code::OK);
  CHECK(read(body + "f 1/1 2/2 3/3\n", line) == ReSy::Error_code::ERROR_MALFORMED_FILE);
  CHECK(read("# resy param: seamless integer-grid map, N = 4, scale 1\n# section 01\n" + body + "f 1/1 2/2 3/3\n",
             line) == ReSy::Error_code::ERROR_MALFORMED_FILE);
  CHECK(read(header + body + "f 1 2 3\n", line) == ReSy::Error_code::ERROR_MALFORMED_FILE);
  CHECK(line == 9);
  CHECK(read(header + body + "f 1/1 2/2 3/3 1/1\n", line) == ReSy::Error_code::ERROR_MALFORMED_FILE);
  CHECK(read(header + body + "f 1/1 2/2 3/9\n", line) == ReSy::Error_code::ERROR_INDEX_OUT_OF_RANGE);
  CHECK(read(header + "v 0 0 x\n", line) == ReSy::Error_code::ERROR_MALFORMED_FILE);
  CHECK(read(header + "# section 2\n", line) == ReSy::Error_code::ERROR_MALFORMED_FILE);
  ReSy::Param_obj obj;
  CHECK(ReSy::read_param_obj("/nonexistent/p.obj", obj) == ReSy::Error_code::ERROR_CANNOT_OPEN_FILE);
}
