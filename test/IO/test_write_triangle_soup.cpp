// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "io_test_support.h"

#include <ReSy/IO/read_triangle_soup.h>
#include <ReSy/IO/write_triangle_soup.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using ReSy::Error_code;
using ReSy::Mesh_format;
using ReSy::Triangle_soup;

namespace {

/// doubles that are hard to print: random bit patterns, subnormals, extremes, signed zeros
Triangle_soup awkward_soup(std::size_t points, std::size_t triangles, std::uint32_t seed)
{
  std::mt19937_64 rng(seed);
  const double specials[] = {0.0,
                             -0.0,
                             1.0 / 3.0,
                             0.1,
                             std::numeric_limits<double>::max(),
                             -std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::min(),
                             std::numeric_limits<double>::denorm_min(),
                             -std::numeric_limits<double>::denorm_min(),
                             std::nextafter(1.0, 2.0),
                             123456789012345678.0,
                             9007199254740993.0};
  Triangle_soup soup;
  for(std::size_t i = 0; i < points; ++i) {
    ReSy::Point_3d p;
    for(double& x : p) {
      if(rng() % 4 == 0)
        x = specials[rng() % (sizeof specials / sizeof specials[0])];
      else
        do {
          const std::uint64_t bits = rng();
          std::memcpy(&x, &bits, sizeof x);
        } while(!std::isfinite(x));
    }
    soup.points.push_back(p);
  }
  // distinct corners in random orders; some points stay unused, which must survive too
  for(std::size_t t = 0; t < triangles; ++t) {
    std::uint32_t a, b, c;
    do {
      a = static_cast<std::uint32_t>(rng() % points);
      b = static_cast<std::uint32_t>(rng() % points);
      c = static_cast<std::uint32_t>(rng() % points);
    } while(a == b || b == c || a == c);
    soup.triangles.push_back({a, b, c});
  }
  return soup;
}

} // namespace

TEST_CASE("write_triangle_soup: every format round-trips bit-exactly", "[unit]")
{
  const Triangle_soup soup = awkward_soup(500, 700, 7);
  struct Case
  {
    const char* suffix;
    bool binary;
    int precision;
    Mesh_format format;
  };
  const Case cases[] = {
      {".off", false, 17, Mesh_format::OFF},       {".obj", false, 17, Mesh_format::OBJ},
      {".ply", false, 17, Mesh_format::PLY_ASCII}, {".ply", true, 17, Mesh_format::PLY_BINARY_LITTLE_ENDIAN},
      {".off", false, 0, Mesh_format::OFF},        {".obj", false, 0, Mesh_format::OBJ},
      {".PLY", false, 0, Mesh_format::PLY_ASCII},  {".off", false, 40, Mesh_format::OFF}};
  for(const Case& c : cases) {
    INFO(c.suffix << " binary " << c.binary << " precision " << c.precision);
    ReSy::Write_options options;
    options.binary = c.binary;
    options.precision = c.precision;
    const std::string path = ReSy_test::temporary_path(c.suffix);
    REQUIRE(ReSy::write_triangle_soup(path, soup, options) == Error_code::OK);
    Triangle_soup back;
    ReSy::Read_report report;
    REQUIRE(ReSy::read_triangle_soup(path, back, report) == Error_code::OK);
    CHECK(report.format == c.format);
    CHECK(ReSy_test_io::identical(back, soup));
    CHECK(report.triangulated_polygons == 0);
    CHECK(report.polygons == soup.triangles.size());
    std::remove(path.c_str());
  }
}

TEST_CASE("write_triangle_soup: a non-orientable surface keeps its stored vertex orders", "[unit][nonorientable]")
{
  // a Moebius band with a quarter of its triangles reversed: no reader or writer may "fix" them
  const Triangle_soup soup = ReSy_test::randomly_reversed(ReSy_test::grid_surface("mobius", 12, 3), 0.25, 3);
  for(const char* suffix : {".off", ".obj", ".ply"}) {
    const std::string path = ReSy_test::temporary_path(suffix);
    REQUIRE(ReSy::write_triangle_soup(path, soup) == Error_code::OK);
    Triangle_soup back;
    ReSy::Read_report report;
    REQUIRE(ReSy::read_triangle_soup(path, back, report) == Error_code::OK);
    CHECK(back.triangles == soup.triangles);
    CHECK(ReSy_test_io::euler_characteristic(back) == 0);
    std::remove(path.c_str());
  }
}

TEST_CASE("write_triangle_soup: the files follow the formats", "[unit]")
{
  Triangle_soup soup;
  soup.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0.5}};
  soup.triangles = {{2, 1, 0}};
  const std::string off = ReSy_test::temporary_path(".off");
  REQUIRE(ReSy::write_triangle_soup(off, soup) == Error_code::OK);
  CHECK(ReSy_test_io::file_bytes(off) == "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0.5\n3 2 1 0\n");
  const std::string obj = ReSy_test::temporary_path(".obj");
  REQUIRE(ReSy::write_triangle_soup(obj, soup) == Error_code::OK);
  CHECK(ReSy_test_io::file_bytes(obj) == "# written by ReSy\nv 0 0 0\nv 1 0 0\nv 0 1 0.5\nf 3 2 1\n");
  ReSy::Write_options binary;
  binary.binary = true;
  const std::string ply = ReSy_test::temporary_path(".ply");
  REQUIRE(ReSy::write_triangle_soup(ply, soup, binary) == Error_code::OK);
  const std::string bytes = ReSy_test_io::file_bytes(ply);
  const std::string header_end = "end_header\n";
  const std::size_t body = bytes.find(header_end) + header_end.size();
  REQUIRE(bytes.size() == body + 3 * 24 + 13); // doubles, then uchar count and three uints
  CHECK(bytes.compare(0, 33, "ply\nformat binary_little_endian 1") == 0);
  // 1.0 is 3ff0000000000000: little-endian, its last byte comes last
  CHECK(static_cast<unsigned char>(bytes[body + 24 + 7]) == 0x3f);
  CHECK(static_cast<unsigned char>(bytes[body + 24 + 6]) == 0xf0);
  CHECK(bytes[body + 72] == 3);
  CHECK(bytes[body + 73] == 2);
  for(const auto& p : {off, obj, ply})
    std::remove(p.c_str());
}

TEST_CASE("write_triangle_soup: errors are reported and leave no file", "[unit]")
{
  Triangle_soup soup;
  soup.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  soup.triangles = {{0, 1, 2}};
  CHECK(ReSy::write_triangle_soup("/nonexistent/dir/out.off", soup) == Error_code::ERROR_CANNOT_WRITE_FILE);
  if(std::filesystem::exists("/dev/full")) {
    // the device accepts the open and fails the writes
    const std::string full = ReSy_test::temporary_path(".off");
    std::filesystem::create_symlink("/dev/full", full);
    CHECK(ReSy::write_triangle_soup(full, soup) == Error_code::ERROR_CANNOT_WRITE_FILE);
    std::filesystem::remove(full);
  }
  const std::string stl = ReSy_test::temporary_path(".stl");
  CHECK(ReSy::write_triangle_soup(stl, soup) == Error_code::ERROR_UNKNOWN_FORMAT);
  CHECK(!std::filesystem::exists(stl));
  const std::string none = ReSy_test::temporary_path(".txt");
  CHECK(ReSy::write_triangle_soup(none, soup) == Error_code::ERROR_UNKNOWN_FORMAT);

  Triangle_soup bad_index = soup;
  bad_index.triangles.push_back({0, 1, 3});
  const std::string path = ReSy_test::temporary_path(".off");
  CHECK(ReSy::write_triangle_soup(path, bad_index) == Error_code::ERROR_INDEX_OUT_OF_RANGE);
  CHECK(!std::filesystem::exists(path));
  Triangle_soup bad_point = soup;
  bad_point.points[1][2] = std::numeric_limits<double>::quiet_NaN();
  CHECK(ReSy::write_triangle_soup(path, bad_point) == Error_code::ERROR_NON_FINITE_COORDINATE);
  CHECK(!std::filesystem::exists(path));
}

namespace {

std::string fresh_folder()
{
  const std::string dir = ReSy_test::temporary_path("_dir");
  std::filesystem::create_directories(dir);
  return dir;
}

} // namespace

TEST_CASE("write_triangle_soup: a write beyond a file size limit fails and keeps the previous file", "[unit]")
{
  // about 200 kB of OFF text; the child may write 4 kB
  const ReSy::Triangle_soup soup = ReSy_test::grid_surface("torus", 60, 60);
  for(const std::string name : {"mesh.off", "mesh.obj", "mesh.ply"}) {
    INFO(name);
    const std::string dir = fresh_folder(), path = dir + "/" + name;
    std::ofstream(path, std::ios::binary) << "the previous file";
    const int result = ReSy_test::run_with_file_size_limit(
        4096, [&] { return static_cast<int>(ReSy::write_triangle_soup(path, soup)); });
    CHECK(result == static_cast<int>(Error_code::ERROR_CANNOT_WRITE_FILE));
    CHECK(ReSy_test_io::file_bytes(path) == "the previous file");
    CHECK(ReSy_test::folder_entries(dir) == std::vector<std::string>{name});
    // and with no previous file, nothing at all is left
    std::filesystem::remove(path);
    CHECK(ReSy_test::run_with_file_size_limit(4096, [&] {
            return static_cast<int>(ReSy::write_triangle_soup(path, soup));
          }) == static_cast<int>(Error_code::ERROR_CANNOT_WRITE_FILE));
    CHECK(ReSy_test::folder_entries(dir).empty());
    // without the limit the same write succeeds (the limit is what failed)
    CHECK(ReSy::write_triangle_soup(path, soup) == Error_code::OK);
  }
}

TEST_CASE("write_triangle_soup: a stream in a named format gives the bytes of the file", "[unit]")
{
  const ReSy::Triangle_soup soup = ReSy_test::grid_surface("mobius", 5, 3);
  for(const auto& [name, format] :
      std::vector<std::pair<std::string, ReSy::Mesh_format>>{{"a.off", ReSy::Mesh_format::OFF},
                                                             {"a.obj", ReSy::Mesh_format::OBJ},
                                                             {"a.ply", ReSy::Mesh_format::PLY_ASCII}})
  {
    INFO(name);
    const std::string path = fresh_folder() + "/" + name;
    REQUIRE(ReSy::write_triangle_soup(path, soup) == Error_code::OK);
    std::ostringstream stream;
    REQUIRE(ReSy::write_triangle_soup(stream, format, soup) == Error_code::OK);
    CHECK(stream.str() == ReSy_test_io::file_bytes(path));
  }
  std::ostringstream stream;
  CHECK(ReSy::write_triangle_soup(stream, ReSy::Mesh_format::STL_BINARY, soup) == Error_code::ERROR_UNKNOWN_FORMAT);
}
