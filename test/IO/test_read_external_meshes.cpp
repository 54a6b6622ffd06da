// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Files written by other programs (see ../shared/data/SOURCES.md): the counts listed there, and
// the Euler characteristic of the topology they were published with.
#include "io_test_support.h"

#include <ReSy/IO/read_triangle_soup.h>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>

using ReSy::Error_code;
using ReSy::Mesh_format;

namespace {

struct Expected
{
  std::size_t vertices;
  std::size_t polygons;
  std::size_t triangles;
  std::size_t triangulated;
  long euler_characteristic;
  Mesh_format format;
};

void check_external(const std::string& path, const Expected& e)
{
  ReSy::Triangle_soup soup;
  ReSy::Read_report report;
  const Error_code code = ReSy::read_triangle_soup(path, soup, report);
  INFO(path << ": " << report.error.message);
  REQUIRE(code == Error_code::OK);
  CHECK(report.format == e.format);
  CHECK(soup.points.size() == e.vertices);
  CHECK(report.polygons == e.polygons);
  CHECK(report.triangulated_polygons == e.triangulated);
  CHECK(soup.triangles.size() == e.triangles);
  // triangulating polygons adds as many edges as faces, so chi is that of the polygon mesh
  CHECK(ReSy_test_io::euler_characteristic(soup) == e.euler_characteristic);
}

} // namespace

TEST_CASE("read_triangle_soup: vcglib_moebius.ply, binary with vertex flags and RGBA", "[external][nonorientable]")
{
  RESY_REQUIRE_EXTERNAL_MESH(path, "vcglib_moebius.ply");
  check_external(path, {80, 80, 80, 0, 0, Mesh_format::PLY_BINARY_LITTLE_ENDIAN});
}

TEST_CASE("read_triangle_soup: vcglib_moebius_big.ply", "[external][nonorientable]")
{
  RESY_REQUIRE_EXTERNAL_MESH(path, "vcglib_moebius_big.ply");
  check_external(path, {320, 480, 480, 0, 0, Mesh_format::PLY_BINARY_LITTLE_ENDIAN});
}

TEST_CASE("read_triangle_soup: vcglib_kleine_nonmanifold.ply", "[external]")
{
  RESY_REQUIRE_EXTERNAL_MESH(path, "vcglib_kleine_nonmanifold.ply");
  check_external(path, {255, 520, 520, 0, -1, Mesh_format::PLY_BINARY_LITTLE_ENDIAN});
}

TEST_CASE("read_triangle_soup: mesh_handler_klein_bottle_unwelded.obj, quads as stored", "[external]")
{
  RESY_REQUIRE_EXTERNAL_MESH(path, "mesh_handler_klein_bottle_unwelded.obj");
  check_external(path, {1225, 1156, 2312, 1156, 1, Mesh_format::OBJ}); // a disc until welded
}

TEST_CASE("read_triangle_soup: mesh_handler_klein_bottle_welded.off", "[external][nonorientable]")
{
  RESY_REQUIRE_EXTERNAL_MESH(path, "mesh_handler_klein_bottle_welded.off");
  check_external(path, {1156, 1156, 2312, 1156, 0, Mesh_format::OFF});
}

TEST_CASE("read_triangle_soup: geomview_moebius_welded.off", "[external][nonorientable]")
{
  RESY_REQUIRE_EXTERNAL_MESH(path, "geomview_moebius_welded.off");
  check_external(path, {110, 200, 200, 0, 0, Mesh_format::OFF});
}

TEST_CASE("read_triangle_soup: open3d_mobius_twists1.ply, ASCII", "[external][nonorientable]")
{
  RESY_REQUIRE_EXTERNAL_MESH(path, "open3d_mobius_twists1.ply");
  check_external(path, {1050, 1960, 1960, 0, 0, Mesh_format::PLY_ASCII});
}

TEST_CASE("read_triangle_soup: open3d_mobius_twists2.ply, ASCII", "[external]")
{
  RESY_REQUIRE_EXTERNAL_MESH(path, "open3d_mobius_twists2.ply");
  check_external(path, {1050, 1960, 1960, 0, 0, Mesh_format::PLY_ASCII});
}

TEST_CASE("read_triangle_soup: toggle_klein_open_tube.obj, quads with texture and normal indices", "[external]")
{
  RESY_REQUIRE_EXTERNAL_MESH(path, "toggle_klein_open_tube.obj");
  check_external(path, {6272, 6144, 12288, 6144, 0, Mesh_format::OBJ});
}

TEST_CASE("external meshes: required in CI, optional elsewhere", "[external]")
{
  // .ci/run sets RESY_REQUIRE_EXTERNAL_DATA=1: then a missing shared mesh fails its test instead of
  // skipping it. Checked here on the switch itself (the macro's FAIL branch depends only on it).
  const char* saved = std::getenv("RESY_REQUIRE_EXTERNAL_DATA");
  const std::string previous = saved ? saved : "";
  ::setenv("RESY_REQUIRE_EXTERNAL_DATA", "1", 1);
  CHECK(ReSy_test::external_data_required());
  ::setenv("RESY_REQUIRE_EXTERNAL_DATA", "0", 1);
  CHECK_FALSE(ReSy_test::external_data_required());
  ::unsetenv("RESY_REQUIRE_EXTERNAL_DATA");
  CHECK_FALSE(ReSy_test::external_data_required());
  CHECK_FALSE(ReSy_test::external_mesh("no-such-mesh-anywhere.off").has_value());
  if(saved)
    ::setenv("RESY_REQUIRE_EXTERNAL_DATA", previous.c_str(), 1);
}
