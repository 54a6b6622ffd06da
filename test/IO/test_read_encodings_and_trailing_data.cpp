// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Byte-order marks, signed zeros and data beyond the declared counts (issue 20, item 2).
#include "io_test_support.h"

#include <ReSy/IO/read_triangle_soup.h>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

using ReSy::Error_code;
using ReSy::Mesh_format;
using ReSy_test_io::put;
using ReSy_test_io::read_bytes;

namespace {

const std::string bom = "\xEF\xBB\xBF";

// a tetrahedron stored consistently (every edge traversed once each way)
const std::vector<std::array<double, 3>> tetra_points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const std::vector<std::array<std::uint32_t, 3>> tetra_faces = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};

std::string tetra_off() { return "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n"; }

std::string tetra_obj() { return "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n"; }

std::string ply_header(const std::string& encoding)
{
  return "ply\nformat " + encoding +
         " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 4\nproperty list uchar int vertex_indices\nend_header\n";
}

std::string tetra_ply_ascii()
{
  return ply_header("ascii") + "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
}

std::string tetra_ply_binary()
{
  std::string s = ply_header("binary_little_endian");
  for(const auto& p : tetra_points)
    for(double x : p)
      put(s, static_cast<float>(x));
  for(const auto& f : tetra_faces) {
    put(s, static_cast<std::uint8_t>(3));
    for(auto v : f)
      put(s, static_cast<std::int32_t>(v));
  }
  return s;
}

/// the corners of the tetrahedron, with `signs` choosing -0.0 for the zero coordinates of some corners
std::vector<std::array<std::array<float, 3>, 3>> tetra_corners(bool negative_zeros)
{
  std::vector<std::array<std::array<float, 3>, 3>> corners;
  int count = 0;
  for(const auto& f : tetra_faces) {
    std::array<std::array<float, 3>, 3> t{};
    for(int c = 0; c < 3; ++c)
      for(int k = 0; k < 3; ++k) {
        float x = static_cast<float>(tetra_points[f[c]][k]);
        // every other zero of the file becomes -0.0: each vertex appears with both signs
        if(negative_zeros && x == 0.f && (count++ % 2 == 1))
          x = -0.f;
        t[c][k] = x;
      }
    corners.push_back(t);
  }
  return corners;
}

std::string stl_ascii(const std::vector<std::array<std::array<float, 3>, 3>>& triangles)
{
  std::string s = "solid tetra\n";
  char buffer[160];
  for(const auto& t : triangles) {
    s += "facet normal 0 0 0\nouter loop\n";
    for(const auto& c : t) {
      // "%g" of -0.0f prints "-0"
      std::snprintf(buffer, sizeof buffer, "vertex %g %g %g\n", static_cast<double>(c[0]), static_cast<double>(c[1]),
                    static_cast<double>(c[2]));
      s += buffer;
    }
    s += "endloop\nendfacet\n";
  }
  return s + "endsolid tetra\n";
}

std::string stl_binary(const std::string& header80, const std::vector<std::array<std::array<float, 3>, 3>>& triangles,
                       std::uint32_t declared)
{
  std::string s = header80;
  s.resize(80, ' ');
  put(s, declared);
  for(const auto& t : triangles) {
    for(int k = 0; k < 3; ++k)
      put(s, 0.0f);
    for(const auto& c : t)
      for(float x : c)
        put(s, x);
    put(s, static_cast<std::uint16_t>(0));
  }
  return s;
}

/// every undirected edge of the soup has exactly two triangles (a closed surface)
bool is_closed(const ReSy::Triangle_soup& soup)
{
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> count;
  for(const auto& t : soup.triangles)
    for(int k = 0; k < 3; ++k) {
      const auto a = t[k], b = t[(k + 1) % 3];
      ++count[a < b ? std::make_pair(a, b) : std::make_pair(b, a)];
    }
  for(const auto& entry : count)
    if(entry.second != 2)
      return false;
  return !count.empty();
}

} // namespace

TEST_CASE("read_triangle_soup: a UTF-8 byte-order mark is skipped in every text format", "[unit]")
{
  const std::vector<std::pair<std::string, std::string>> files = {{tetra_off(), ".off"},
                                                                  {tetra_obj(), ".obj"},
                                                                  {tetra_ply_ascii(), ".ply"},
                                                                  {tetra_ply_binary(), ".ply"},
                                                                  {stl_ascii(tetra_corners(false)), ".stl"}};
  for(const auto& [bytes, suffix] : files) {
    INFO(suffix << " " << bytes.substr(0, 30));
    const auto plain = read_bytes(bytes, suffix);
    REQUIRE(plain.code == Error_code::OK);
    CHECK_FALSE(plain.report.byte_order_mark);
    const auto marked = read_bytes(bom + bytes, suffix);
    INFO(marked.report.error.message);
    REQUIRE(marked.code == Error_code::OK);
    CHECK(marked.report.format == plain.report.format);
    CHECK(marked.report.byte_order_mark);
    // the same vertices, the same indices: nothing shifted, nothing dropped
    CHECK(ReSy_test_io::identical(marked.soup, plain.soup));
    CHECK(marked.soup.points.size() == 4);
    CHECK(ReSy_test_io::euler_characteristic(marked.soup) == 2);
  }
}

TEST_CASE("read_triangle_soup: UTF-16 text is refused with a message that says so", "[unit]")
{
  for(const char* mark : {"\xFF\xFE", "\xFE\xFF"})
    for(const char* suffix : {".off", ".obj", ".ply", ".stl"}) {
      INFO(suffix);
      const auto r = read_bytes(std::string(mark) + "O", suffix);
      CHECK(r.code == Error_code::ERROR_MALFORMED_FILE);
      CHECK(r.report.error.message.find("UTF-16") != std::string::npos);
    }
}

TEST_CASE("read_triangle_soup: a binary STL whose header starts with BOM bytes is still binary", "[unit]")
{
  const auto r = read_bytes(stl_binary(bom + "solid made by a writer", tetra_corners(false), 4), ".stl");
  INFO(r.report.error.message);
  REQUIRE(r.code == Error_code::OK);
  CHECK(r.report.format == Mesh_format::STL_BINARY);
  CHECK(r.soup.points.size() == 4);
  CHECK_FALSE(r.report.byte_order_mark);
}

TEST_CASE("read_triangle_soup: STL corners equal by value are one vertex, 0.0 and -0.0 included", "[unit]")
{
  // the tetrahedron with mixed signed zeros must stay one closed surface (chi 2), not fall apart
  const auto corners = tetra_corners(true);
  const std::vector<std::pair<std::string, Mesh_format>> files = {{stl_binary("", corners, 4), Mesh_format::STL_BINARY},
                                                                  {stl_ascii(corners), Mesh_format::STL_ASCII}};
  for(const auto& [bytes, format] : files) {
    INFO(ReSy::format_name(format));
    const auto r = read_bytes(bytes, ".stl");
    INFO(r.report.error.message);
    REQUIRE(r.code == Error_code::OK);
    CHECK(r.report.format == format);
    CHECK(r.soup.points.size() == 4);
    CHECK(r.report.stl_merged_points == 8);
    CHECK(is_closed(r.soup));
    CHECK(ReSy_test_io::euler_characteristic(r.soup) == 2);
  }
}

TEST_CASE("read_triangle_soup: records beyond the declared counts are ignored and counted", "[unit]")
{
  const auto plain = read_bytes(tetra_off(), ".off");
  REQUIRE(plain.code == Error_code::OK);
  CHECK(plain.report.ignored_trailing_records == 0);

  SECTION("OFF: two more face lines than the header announces")
  {
    const auto r = read_bytes(tetra_off() + "# a comment is no record\n3 0 1 2\n\n3 1 2 3\n", ".off");
    REQUIRE(r.code == Error_code::OK);
    CHECK(ReSy_test_io::identical(r.soup, plain.soup));
    CHECK(r.report.ignored_trailing_records == 2);
  }
  SECTION("OFF: blank lines and comments after the faces are not records")
  {
    const auto r = read_bytes(tetra_off() + "\n\n# end\n   \n", ".off");
    REQUIRE(r.code == Error_code::OK);
    CHECK(r.report.ignored_trailing_records == 0);
  }
  SECTION("binary STL: two more records than the count, then 7 stray bytes")
  {
    auto corners = tetra_corners(false);
    const std::size_t declared = corners.size();
    corners.push_back(corners[0]);
    corners.push_back(corners[1]);
    const auto r = read_bytes(stl_binary("", corners, static_cast<std::uint32_t>(declared)) + "1234567", ".stl");
    INFO(r.report.error.message);
    REQUIRE(r.code == Error_code::OK);
    CHECK(r.report.format == Mesh_format::STL_BINARY);
    CHECK(r.soup.triangles.size() == declared);
    CHECK(r.report.ignored_trailing_records == 2);
    CHECK(r.report.ignored_trailing_bytes == 2 * 50 + 7);
  }
  SECTION("PLY: lines after the last element (ASCII), bytes after it (binary)")
  {
    const auto ascii = read_bytes(tetra_ply_ascii() + "3 0 1 2\n", ".ply");
    REQUIRE(ascii.code == Error_code::OK);
    CHECK(ascii.report.ignored_trailing_records == 1);
    const auto binary = read_bytes(tetra_ply_binary() + std::string(13, '\0'), ".ply");
    REQUIRE(binary.code == Error_code::OK);
    CHECK(binary.report.ignored_trailing_bytes == 13);
    CHECK(ReSy_test_io::identical(ascii.soup, binary.soup));
  }
}

TEST_CASE("read_triangle_soup: OFF with its records on the header line is told so", "[unit]")
{
  // everything on one line: the old message said "the file ends after 0 of 4 vertices"
  const auto one_line = read_bytes("OFF 3 1 0 0 0 0 1 0 0 0 1 0 3 0 1 2\n", ".off");
  CHECK(one_line.code == Error_code::ERROR_MALFORMED_FILE);
  CHECK(one_line.report.error.message.find("own line") != std::string::npos);
  // the vertices on one line: the file ends early, and the message says why
  const auto vertex_line = read_bytes("OFF\n3 1 0\n0 0 0 1 0 0 0 1 0 3 0 1 2\n", ".off");
  CHECK(vertex_line.code == Error_code::ERROR_TRUNCATED_FILE);
  CHECK(vertex_line.report.error.message.find("own line") != std::string::npos);
  // the counts may still follow the keyword, and colours follow coordinates
  const auto ok = read_bytes("OFF 3 1 0\n0 0 0 1 1 1 1\n1 0 0\n0 1 0\n3 0 1 2 255 0 0\n", ".off");
  CHECK(ok.code == Error_code::OK);
}
