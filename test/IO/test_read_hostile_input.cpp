// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "io_test_support.h"

#include <ReSy/IO/read_triangle_soup.h>
#include <ReSy/IO/write_triangle_soup.h>

#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

using ReSy::Error_code;
using ReSy::Mesh_format;
using ReSy_test_io::put;
using ReSy_test_io::read_bytes;

namespace {

struct Hostile_case
{
  const char* what;
  const char* suffix;
  std::string bytes;
  Error_code expected;
  std::size_t line = 0; // checked when not 0
};

void check_rejected(const Hostile_case& c, const ReSy::Read_options& options = ReSy::Read_options())
{
  INFO(c.what << " (" << c.suffix << ")");
  const auto r = read_bytes(c.bytes, c.suffix, options);
  INFO("message: " << r.report.error.message << " line " << r.report.error.line);
  CHECK(ReSy::get_error_name(r.code) == std::string(ReSy::get_error_name(c.expected)));
  if(r.code == Error_code::OK)
    return;
  CHECK(r.soup.points.empty());
  CHECK(r.soup.triangles.empty());
  CHECK(!r.report.error.message.empty());
  CHECK(r.report.error.message.find('\n') == std::string::npos);
  CHECK(r.report.polygons == 0);
  if(c.line != 0)
    CHECK(r.report.error.line == c.line);
}

const std::string off_vertices = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n";

std::string off_with_face(const std::string& face) { return off_vertices + face + "\n"; }
std::string off_with_vertex(const std::string& coordinate)
{
  return "OFF\n3 1 0\n0 0 0\n1 " + coordinate + " 0\n0 1 0\n3 0 1 2\n";
}

const std::string obj_vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

std::string ply_ascii(const std::string& elements, const std::string& body)
{
  return "ply\nformat ascii 1.0\n" + elements + "end_header\n" + body;
}
const std::string ply_xyz = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
const std::string ply_faces = "element face 1\nproperty list uchar int vertex_indices\n";
const std::string ply_xyz_body = "0 0 0\n1 0 0\n0 1 0\n";

std::string ply_binary_header(const std::string& elements)
{
  return "ply\nformat binary_little_endian 1.0\n" + elements + "end_header\n";
}

std::string ply_binary_triangle(float y1, std::int32_t i0, std::int32_t i1, std::int32_t i2)
{
  std::string s = ply_binary_header(ply_xyz + ply_faces);
  for(float v : {0.f, 0.f, 0.f, 1.f, y1, 0.f, 0.f, 1.f, 0.f})
    put(s, v);
  put(s, std::uint8_t(3));
  for(std::int32_t i : {i0, i1, i2})
    put(s, i);
  return s;
}

std::string stl_facet(const std::string& v0, const std::string& v1, const std::string& v2)
{
  return "facet normal 0 0 1\nouter loop\nvertex " + v0 + "\nvertex " + v1 + "\nvertex " + v2 + "\nendloop\nendfacet\n";
}

std::string stl_binary(std::uint32_t announced, const std::vector<float>& corners)
{
  std::string s(80, ' ');
  put(s, announced);
  for(std::size_t i = 0; i + 9 <= corners.size(); i += 9) {
    for(int k = 0; k < 3; ++k)
      put(s, 0.f);
    for(std::size_t k = 0; k < 9; ++k)
      put(s, corners[i + k]);
    put(s, std::uint16_t(0));
  }
  return s;
}

} // namespace

TEST_CASE("read_triangle_soup: missing, unreadable and unknown files", "[unit]")
{
  ReSy::Triangle_soup soup;
  ReSy::Read_report report;
  CHECK(ReSy::read_triangle_soup("/nonexistent/dir/mesh.off", soup, report) == Error_code::ERROR_CANNOT_OPEN_FILE);
  CHECK(!report.error.message.empty());
  const std::string directory = ReSy_test::temporary_path(".off");
  std::filesystem::create_directories(directory);
  CHECK(ReSy::read_triangle_soup(directory, soup, report) == Error_code::ERROR_CANNOT_OPEN_FILE);
  std::filesystem::remove(directory);
  CHECK(read_bytes(off_with_face("3 0 1 2"), ".xyz").code == Error_code::ERROR_UNKNOWN_FORMAT);
  CHECK(read_bytes(off_with_face("3 0 1 2"), "").code == Error_code::ERROR_UNKNOWN_FORMAT);
}

TEST_CASE("read_triangle_soup: hostile OFF files get their error codes", "[unit][hostile]")
{
  const std::vector<Hostile_case> cases = {
      {"empty file", ".off", "", Error_code::ERROR_MALFORMED_FILE},
      {"no keyword", ".off", "3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", Error_code::ERROR_MALFORMED_FILE, 1},
      {"wrong keyword", ".off", "\n# c\nOFX\n3 1 0\n", Error_code::ERROR_MALFORMED_FILE, 3},
      {"4D OFF", ".off", "4OFF\n3 1 0\n", Error_code::ERROR_MALFORMED_FILE, 1},
      {"binary OFF", ".off", "OFF BINARY\n", Error_code::ERROR_MALFORMED_FILE, 1},
      {"no counts", ".off", "OFF\n", Error_code::ERROR_TRUNCATED_FILE},
      {"negative count", ".off", "OFF\n-3 1 0\n", Error_code::ERROR_MALFORMED_FILE, 2},
      {"malformed count", ".off", "OFF\n3 1x 0\n", Error_code::ERROR_MALFORMED_FILE, 2},
      {"malformed edge count", ".off", "OFF\n3 1 e\n0 0 0\n", Error_code::ERROR_MALFORMED_FILE, 2},
      {"hex coordinate", ".off", off_with_vertex("0x1"), Error_code::ERROR_MALFORMED_FILE, 4},
      {"cut exponent", ".off", off_with_vertex("1e"), Error_code::ERROR_MALFORMED_FILE, 4},
      {"double sign", ".off", off_with_vertex("+-1"), Error_code::ERROR_MALFORMED_FILE, 4},
      {"comma decimal", ".off", off_with_vertex("1,5"), Error_code::ERROR_MALFORMED_FILE, 4},
      {"two coordinates", ".off", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", Error_code::ERROR_MALFORMED_FILE, 4},
      {"nan", ".off", off_with_vertex("nan"), Error_code::ERROR_NON_FINITE_COORDINATE, 4},
      {"NaN", ".off", off_with_vertex("NaN"), Error_code::ERROR_NON_FINITE_COORDINATE, 4},
      {"inf", ".off", off_with_vertex("inf"), Error_code::ERROR_NON_FINITE_COORDINATE, 4},
      {"-Infinity", ".off", off_with_vertex("-Infinity"), Error_code::ERROR_NON_FINITE_COORDINATE, 4},
      {"overflow to infinity", ".off", off_with_vertex("1e400"), Error_code::ERROR_NON_FINITE_COORDINATE, 4},
      {"long overflow", ".off", off_with_vertex("-" + std::string(400, '9') + ".5"),
       Error_code::ERROR_NON_FINITE_COORDINATE, 4},
      {"fewer vertices", ".off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n", Error_code::ERROR_TRUNCATED_FILE},
      {"fewer faces", ".off", off_with_face("3 0 1 2").replace(4, 5, "3 2 0"), Error_code::ERROR_TRUNCATED_FILE},
      {"cut face", ".off", off_vertices + "3 0 1", Error_code::ERROR_TRUNCATED_FILE},
      {"short face line", ".off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n3 0 1 2\n",
       Error_code::ERROR_MALFORMED_FILE, 6},
      {"index = V", ".off", off_with_face("3 0 1 3"), Error_code::ERROR_INDEX_OUT_OF_RANGE, 6},
      {"negative index", ".off", off_with_face("3 0 -1 2"), Error_code::ERROR_INDEX_OUT_OF_RANGE, 6},
      {"huge index", ".off", off_with_face("3 0 1 99999999999999999999999"), Error_code::ERROR_INDEX_OUT_OF_RANGE, 6},
      {"fractional index", ".off", off_with_face("3 0 1 2.0"), Error_code::ERROR_MALFORMED_FILE, 6},
      {"repeated vertex", ".off", off_with_face("3 0 1 1"), Error_code::ERROR_DEGENERATE_POLYGON, 6},
      {"repeated in quad", ".off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 0\n",
       Error_code::ERROR_DEGENERATE_POLYGON, 7},
      {"two vertices", ".off", off_with_face("2 0 1"), Error_code::ERROR_DEGENERATE_POLYGON, 6},
      {"zero vertices", ".off", off_with_face("0"), Error_code::ERROR_DEGENERATE_POLYGON, 6},
      {"no faces", ".off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", Error_code::ERROR_EMPTY_MESH},
      {"nothing at all", ".off", "OFF\n0 0 0\n", Error_code::ERROR_EMPTY_MESH},
      {"10^12 vertices", ".off", "OFF\n1000000000000 1 0\n0 0 0\n", Error_code::ERROR_SIZE_LIMIT, 2},
      {"10^12 faces", ".off", "OFF\n3 1000000000000 0\n0 0 0\n", Error_code::ERROR_SIZE_LIMIT, 2},
      {"count beyond 64 bits", ".off", "OFF\n123456789012345678901234567890 1 0\n", Error_code::ERROR_SIZE_LIMIT, 2},
  };
  for(const auto& c : cases)
    check_rejected(c);
}

TEST_CASE("read_triangle_soup: hostile OBJ files get their error codes", "[unit][hostile]")
{
  const std::vector<Hostile_case> cases = {
      {"empty file", ".obj", "", Error_code::ERROR_EMPTY_MESH},
      {"vertices only", ".obj", obj_vertices, Error_code::ERROR_EMPTY_MESH},
      {"two coordinates", ".obj", "v 0 0 0\nv 1 0\n", Error_code::ERROR_MALFORMED_FILE, 2},
      {"malformed coordinate", ".obj", "v 0 0 0\nv 1 0 0.0.1\n", Error_code::ERROR_MALFORMED_FILE, 2},
      {"nan", ".obj", "v 0 0 0\nv nan 0 0\n", Error_code::ERROR_NON_FINITE_COORDINATE, 2},
      {"inf", ".obj", "v 0 inf 0\n", Error_code::ERROR_NON_FINITE_COORDINATE, 1},
      {"-Infinity", ".obj", "v 0 0 -Infinity\n", Error_code::ERROR_NON_FINITE_COORDINATE, 1},
      {"index 0", ".obj", obj_vertices + "f 1 2 0\n", Error_code::ERROR_INDEX_OUT_OF_RANGE, 4},
      {"index V + 1", ".obj", obj_vertices + "f 1 2 4\n", Error_code::ERROR_INDEX_OUT_OF_RANGE, 4},
      {"forward reference never met", ".obj", obj_vertices + "f 1 2 3\nf 1 2 5\nv 0 0 1\n",
       Error_code::ERROR_INDEX_OUT_OF_RANGE, 5},
      {"relative before the first", ".obj", obj_vertices + "f -4 -3 -2\n", Error_code::ERROR_INDEX_OUT_OF_RANGE, 4},
      {"huge index", ".obj", obj_vertices + "f 1 2 99999999999999999999999\n", Error_code::ERROR_INDEX_OUT_OF_RANGE, 4},
      {"huge relative index", ".obj", obj_vertices + "f 1 2 -99999999999999999999999\n",
       Error_code::ERROR_INDEX_OUT_OF_RANGE, 4},
      {"index beyond the bound", ".obj", obj_vertices + "f 1 2 4294967296\n", Error_code::ERROR_INDEX_OUT_OF_RANGE, 4},
      {"letter index", ".obj", obj_vertices + "f 1 2 x\n", Error_code::ERROR_MALFORMED_FILE, 4},
      {"malformed texture index", ".obj", obj_vertices + "f 1/x 2 3\n", Error_code::ERROR_MALFORMED_FILE, 4},
      {"three slashes", ".obj", obj_vertices + "f 1/1/1/1 2 3\n", Error_code::ERROR_MALFORMED_FILE, 4},
      {"fractional index", ".obj", obj_vertices + "f 1 2 3.0\n", Error_code::ERROR_MALFORMED_FILE, 4},
      {"two vertices", ".obj", obj_vertices + "f 1 2\n", Error_code::ERROR_DEGENERATE_POLYGON, 4},
      {"no vertices", ".obj", obj_vertices + "f\n", Error_code::ERROR_DEGENERATE_POLYGON, 4},
      {"repeated vertex", ".obj", obj_vertices + "f 1 2 -3\n", Error_code::ERROR_DEGENERATE_POLYGON, 4},
  };
  for(const auto& c : cases)
    check_rejected(c);
}

TEST_CASE("read_triangle_soup: hostile PLY files get their error codes", "[unit][hostile]")
{
  std::string huge_list = ply_binary_header(ply_xyz + ply_faces);
  for(int k = 0; k < 9; ++k)
    put(huge_list, 0.f);
  huge_list += "\xff";
  std::string negative_edge_list =
      ply_binary_header(ply_xyz + "element edge 1\nproperty list char int v\n" + ply_faces);
  for(int k = 0; k < 9; ++k)
    put(negative_edge_list, 0.f);
  put(negative_edge_list, std::int8_t(-1));
  put(negative_edge_list, std::uint8_t(3)); // a face, so that the sizes add up
  for(std::int32_t i : {0, 1, 2})
    put(negative_edge_list, i);
  std::string huge_uint_list = ply_binary_header(ply_xyz + "element face 1\nproperty list uint int vertex_indices\n");
  for(int k = 0; k < 9; ++k)
    put(huge_uint_list, 0.f);
  put(huge_uint_list, std::uint32_t(0xffffffffu));
  put(huge_uint_list, std::int32_t(0));

  const std::string cut_binary = ply_binary_triangle(0, 0, 1, 2);
  const std::vector<Hostile_case> cases = {
      {"not PLY", ".ply", "plx\nformat ascii 1.0\n", Error_code::ERROR_MALFORMED_FILE, 1},
      {"empty file", ".ply", "", Error_code::ERROR_MALFORMED_FILE},
      {"unknown format", ".ply", "ply\nformat binary 1.0\nend_header\n", Error_code::ERROR_MALFORMED_FILE, 2},
      {"no format", ".ply", "ply\n" + ply_xyz + "end_header\n", Error_code::ERROR_MALFORMED_FILE},
      {"unknown type", ".ply", ply_ascii("element vertex 3\nproperty flt x\n", ""), Error_code::ERROR_MALFORMED_FILE,
       4},
      {"property first", ".ply", ply_ascii("property float x\n", ""), Error_code::ERROR_MALFORMED_FILE, 3},
      {"unknown line", ".ply", ply_ascii("elephant 3\n", ""), Error_code::ERROR_MALFORMED_FILE, 3},
      {"no end_header", ".ply", "ply\nformat ascii 1.0\n" + ply_xyz, Error_code::ERROR_TRUNCATED_FILE},
      {"cut header", ".ply", "ply\nformat ascii 1.0\nelem", Error_code::ERROR_TRUNCATED_FILE},
      {"vertex without z", ".ply", ply_ascii("element vertex 3\nproperty float x\nproperty float y\n" + ply_faces, ""),
       Error_code::ERROR_MALFORMED_FILE},
      {"x is a list", ".ply",
       ply_ascii("element vertex 3\nproperty list uchar float x\nproperty float y\nproperty float z\n", ""),
       Error_code::ERROR_MALFORMED_FILE},
      {"face without indices", ".ply", ply_ascii(ply_xyz + "element face 1\nproperty list uchar int corners\n", ""),
       Error_code::ERROR_MALFORMED_FILE},
      {"scalar indices", ".ply", ply_ascii(ply_xyz + "element face 1\nproperty int vertex_indices\n", ""),
       Error_code::ERROR_MALFORMED_FILE},
      {"float indices", ".ply", ply_ascii(ply_xyz + "element face 1\nproperty list uchar float vertex_indices\n", ""),
       Error_code::ERROR_MALFORMED_FILE},
      {"float list length", ".ply", ply_ascii(ply_xyz + "element face 1\nproperty list float int vertex_indices\n", ""),
       Error_code::ERROR_MALFORMED_FILE},
      {"element twice", ".ply", ply_ascii(ply_xyz + ply_xyz, ""), Error_code::ERROR_MALFORMED_FILE},
      {"10^12 vertices", ".ply",
       ply_ascii("element vertex 1000000000000\nproperty float x\nproperty float y\n"
                 "property float z\n",
                 ""),
       Error_code::ERROR_SIZE_LIMIT},
      {"10^12 faces", ".ply",
       ply_ascii(ply_xyz + "element face 1000000000000\nproperty list uchar int vertex_indices\n", ""),
       Error_code::ERROR_SIZE_LIMIT},
      {"count beyond 64 bits", ".ply", ply_ascii("element vertex 99999999999999999999999\n", ""),
       Error_code::ERROR_SIZE_LIMIT, 3},
      {"negative count", ".ply", ply_ascii("element vertex -3\n", ""), Error_code::ERROR_MALFORMED_FILE, 3},
      {"ascii fewer vertices", ".ply", ply_ascii(ply_xyz + ply_faces, "0 0 0\n1 0 0\n"),
       Error_code::ERROR_TRUNCATED_FILE},
      {"ascii no face", ".ply", ply_ascii(ply_xyz + ply_faces, ply_xyz_body), Error_code::ERROR_TRUNCATED_FILE},
      {"ascii cut face", ".ply", ply_ascii(ply_xyz + ply_faces, ply_xyz_body + "3 0 1"),
       Error_code::ERROR_TRUNCATED_FILE},
      {"ascii nan", ".ply", ply_ascii(ply_xyz + ply_faces, "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"),
       Error_code::ERROR_NON_FINITE_COORDINATE, 11},
      {"ascii malformed", ".ply", ply_ascii(ply_xyz + ply_faces, "0 0 0\n1 0..1 0\n0 1 0\n3 0 1 2\n"),
       Error_code::ERROR_MALFORMED_FILE, 11},
      {"ascii index = V", ".ply", ply_ascii(ply_xyz + ply_faces, ply_xyz_body + "3 0 1 3\n"),
       Error_code::ERROR_INDEX_OUT_OF_RANGE, 13},
      {"ascii negative index", ".ply", ply_ascii(ply_xyz + ply_faces, ply_xyz_body + "3 0 -1 2\n"),
       Error_code::ERROR_INDEX_OUT_OF_RANGE, 13},
      {"ascii repeated vertex", ".ply", ply_ascii(ply_xyz + ply_faces, ply_xyz_body + "3 0 1 0\n"),
       Error_code::ERROR_DEGENERATE_POLYGON, 13},
      {"ascii two vertices", ".ply", ply_ascii(ply_xyz + ply_faces, ply_xyz_body + "2 0 1\n"),
       Error_code::ERROR_DEGENERATE_POLYGON, 13},
      {"ascii negative list length", ".ply", ply_ascii(ply_xyz + ply_faces, ply_xyz_body + "-3 0 1 2\n"),
       Error_code::ERROR_MALFORMED_FILE, 13},
      {"no face element", ".ply", ply_ascii(ply_xyz, ply_xyz_body), Error_code::ERROR_EMPTY_MESH},
      {"zero faces", ".ply",
       ply_ascii(ply_xyz + "element face 0\nproperty list uchar int vertex_indices\n", ply_xyz_body),
       Error_code::ERROR_EMPTY_MESH},
      {"faces without vertices", ".ply", ply_ascii(ply_faces, "3 0 1 2\n"), Error_code::ERROR_INDEX_OUT_OF_RANGE},
      {"binary cut", ".ply", cut_binary.substr(0, cut_binary.size() - 1), Error_code::ERROR_TRUNCATED_FILE},
      {"binary header only", ".ply", ply_binary_header(ply_xyz + ply_faces), Error_code::ERROR_TRUNCATED_FILE},
      {"binary nan", ".ply", ply_binary_triangle(std::numeric_limits<float>::quiet_NaN(), 0, 1, 2),
       Error_code::ERROR_NON_FINITE_COORDINATE},
      {"binary inf", ".ply", ply_binary_triangle(-std::numeric_limits<float>::infinity(), 0, 1, 2),
       Error_code::ERROR_NON_FINITE_COORDINATE},
      {"binary index -1", ".ply", ply_binary_triangle(0, 0, -1, 2), Error_code::ERROR_INDEX_OUT_OF_RANGE},
      {"binary index = V", ".ply", ply_binary_triangle(0, 0, 1, 3), Error_code::ERROR_INDEX_OUT_OF_RANGE},
      {"binary most negative index", ".ply", ply_binary_triangle(0, 0, std::numeric_limits<std::int32_t>::min(), 2),
       Error_code::ERROR_INDEX_OUT_OF_RANGE},
      {"binary repeated vertex", ".ply", ply_binary_triangle(0, 2, 1, 2), Error_code::ERROR_DEGENERATE_POLYGON},
      {"binary list longer than the file", ".ply", huge_list, Error_code::ERROR_TRUNCATED_FILE},
      {"binary uint list length 2^32 - 1", ".ply", huge_uint_list, Error_code::ERROR_TRUNCATED_FILE},
      {"binary negative list length", ".ply", negative_edge_list, Error_code::ERROR_MALFORMED_FILE},
      {"binary 10^7 vertices in 1 kB", ".ply",
       ply_binary_header("element vertex 10000000\nproperty float x\nproperty float y\nproperty float z\n" +
                         ply_faces) +
           std::string(1000, '\0'),
       Error_code::ERROR_TRUNCATED_FILE},
  };
  for(const auto& c : cases)
    check_rejected(c);
}

TEST_CASE("read_triangle_soup: hostile STL files get their error codes", "[unit][hostile]")
{
  const std::string a = "0 0 0", b = "1 0 0", c = "0 1 0";
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<Hostile_case> cases = {
      {"not STL", ".stl", "hello", Error_code::ERROR_MALFORMED_FILE},
      {"empty file", ".stl", "", Error_code::ERROR_MALFORMED_FILE},
      {"ascii cut facet", ".stl", "solid x\n" + stl_facet(a, b, c).substr(0, 40), Error_code::ERROR_TRUNCATED_FILE},
      {"ascii malformed coordinate", ".stl", "solid x\n" + stl_facet(a, "1 0 x", c) + "endsolid x\n",
       Error_code::ERROR_MALFORMED_FILE, 5},
      {"ascii nan", ".stl", "solid x\n" + stl_facet(a, b, "0 nan 0") + "endsolid x\n",
       Error_code::ERROR_NON_FINITE_COORDINATE, 6},
      {"ascii repeated corner", ".stl", "solid x\n" + stl_facet(a, b, a) + "endsolid x\n",
       Error_code::ERROR_DEGENERATE_POLYGON, 2},
      {"ascii no facet", ".stl", "solid x\nendsolid x\n", Error_code::ERROR_EMPTY_MESH},
      {"ascii no normal", ".stl", "solid x\nfacet outer loop\n", Error_code::ERROR_MALFORMED_FILE, 2},
      {"ascii garbage", ".stl", "solid x\n" + stl_facet(a, b, c) + "bogus\n", Error_code::ERROR_MALFORMED_FILE, 9},
      {"ascii two corners", ".stl",
       "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\n",
       Error_code::ERROR_DEGENERATE_POLYGON, 2},
      {"binary cut", ".stl", stl_binary(2, {0, 0, 0, 1, 0, 0, 0, 1, 0}), Error_code::ERROR_TRUNCATED_FILE},
      {"binary cut header", ".stl", std::string(40, '\0'), Error_code::ERROR_TRUNCATED_FILE},
      {"binary nan", ".stl", stl_binary(1, {0, 0, 0, 1, nan, 0, 0, 1, 0}), Error_code::ERROR_NON_FINITE_COORDINATE},
      {"binary repeated corner", ".stl", stl_binary(1, {0, 0, 0, 1, 0, 0, 0, 0, 0}),
       Error_code::ERROR_DEGENERATE_POLYGON},
      {"binary empty", ".stl", stl_binary(0, {}), Error_code::ERROR_EMPTY_MESH},
      {"binary 2^32 - 1 triangles", ".stl", stl_binary(0xffffffffu, {0, 0, 0, 1, 0, 0, 0, 1, 0}),
       Error_code::ERROR_SIZE_LIMIT},
  };
  for(const auto& hostile : cases)
    check_rejected(hostile);
}

TEST_CASE("read_triangle_soup: tiny values underflow to zero instead of failing", "[unit]")
{
  const auto r = read_bytes(off_with_vertex("1e-400"), ".off");
  REQUIRE(r.code == Error_code::OK);
  CHECK(r.soup.points[1][1] == 0.0);
  const auto r2 = read_bytes(off_with_vertex("-0.000" + std::string(400, '0') + "1"), ".off");
  REQUIRE(r2.code == Error_code::OK);
  CHECK(r2.soup.points[1][1] == 0.0);
  CHECK(std::signbit(r2.soup.points[1][1]));
  const auto r3 = read_bytes(off_with_vertex("4.9406564584124654e-324"), ".off"); // the smallest subnormal
  REQUIRE(r3.code == Error_code::OK);
  CHECK(r3.soup.points[1][1] == std::numeric_limits<double>::denorm_min());
}

TEST_CASE("read_triangle_soup: degenerate polygons are dropped and counted on request", "[unit]")
{
  ReSy::Read_options options;
  options.drop_degenerate_polygons = true;
  const std::string off = "OFF\n4 5 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 0 1\n2 0 1\n4 0 2 3 2\n4 0 1 2 3\n";
  const auto r = read_bytes(off, ".off", options);
  REQUIRE(r.code == Error_code::OK);
  CHECK(r.report.dropped_degenerate_polygons == 3);
  CHECK(r.report.polygons == 2);
  CHECK(r.soup.triangles.size() == 3);
  CHECK(r.soup.points.size() == 4); // the vertices of dropped polygons stay

  const auto obj = read_bytes(obj_vertices + "f 1 1 2\nf 1 2 3\nf 3\n", ".obj", options);
  REQUIRE(obj.code == Error_code::OK);
  CHECK(obj.report.dropped_degenerate_polygons == 2);
  CHECK(obj.soup.triangles == std::vector<ReSy::Triangle_indices>{{0, 1, 2}});

  const auto stl = read_bytes(stl_binary(2, {0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0}), ".stl", options);
  REQUIRE(stl.code == Error_code::OK);
  CHECK(stl.report.dropped_degenerate_polygons == 1);
  CHECK(stl.soup.triangles == std::vector<ReSy::Triangle_indices>{{0, 1, 2}});

  check_rejected({"only degenerate", ".off", off_with_face("3 0 1 1"), Error_code::ERROR_EMPTY_MESH}, options);
  // dropping never hides a bad index
  check_rejected({"bad index", ".off", off_with_face("3 0 1 7"), Error_code::ERROR_INDEX_OUT_OF_RANGE, 6}, options);
}

TEST_CASE("read_triangle_soup: the bounds of Read_options are enforced", "[unit]")
{
  ReSy::Read_options options;
  options.max_vertices = 3;
  options.max_faces = 1;
  const std::string ok = off_with_face("3 0 1 2");
  CHECK(read_bytes(ok, ".off", options).code == Error_code::OK);
  options.max_vertices = 2;
  check_rejected({"V > max", ".off", ok, Error_code::ERROR_SIZE_LIMIT, 2}, options);
  check_rejected({"OBJ V > max", ".obj", obj_vertices + "f 1 2 3\n", Error_code::ERROR_SIZE_LIMIT, 3}, options);
  options.max_vertices = 3;
  options.max_faces = 0;
  check_rejected({"F > max", ".off", ok, Error_code::ERROR_SIZE_LIMIT, 2}, options);
  check_rejected({"OBJ F > max", ".obj", obj_vertices + "f 1 2 3\n", Error_code::ERROR_SIZE_LIMIT, 4}, options);
  check_rejected({"STL F > max", ".stl", stl_binary(1, {0, 0, 0, 1, 0, 0, 0, 1, 0}), Error_code::ERROR_SIZE_LIMIT},
                 options);
}

namespace {

/// valid files of every flavour, the seeds of the robustness tests below
std::vector<std::pair<std::string, Mesh_format>> seed_files()
{
  std::vector<std::pair<std::string, Mesh_format>> seeds;
  const ReSy::Triangle_soup soup = ReSy_test::grid_surface("mobius", 4, 2);
  for(const char* suffix : {".off", ".obj", ".ply"}) {
    for(int binary = 0; binary < (std::string(suffix) == ".ply" ? 2 : 1); ++binary) {
      ReSy::Write_options options;
      options.binary = binary != 0;
      options.precision = 0;
      const std::string path = ReSy_test::temporary_path(suffix);
      REQUIRE(ReSy::write_triangle_soup(path, soup, options) == Error_code::OK);
      seeds.emplace_back(ReSy_test_io::file_bytes(path),
                         binary ? Mesh_format::PLY_BINARY_LITTLE_ENDIAN : ReSy::format_from_extension(path));
      std::remove(path.c_str());
    }
  }
  seeds.emplace_back("OFF\n4 2\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n3 3 2 1\n", Mesh_format::OFF);
  seeds.emplace_back(obj_vertices + "v 1 1 1\nf 1/1/1 2/2/2 3/3/3 -1/4/4\nf -2 -3 -4\n", Mesh_format::OBJ);
  seeds.emplace_back("solid s\n" + stl_facet("0 0 0", "1 0 0", "0 1 0") + stl_facet("0 0 0", "0 1 0", "0 0 1") +
                         "endsolid s\n",
                     Mesh_format::STL_ASCII);
  seeds.emplace_back(stl_binary(2, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1}), Mesh_format::STL_ASCII);
  // vcglib style: flags and colours on vertices, flags on faces, a quad
  std::string vcg =
      ply_binary_header("element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                        "property int flags\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                        "property uchar alpha\nelement face 1\nproperty list uchar int vertex_indices\n"
                        "property int flags\n");
  for(int v = 0; v < 4; ++v) {
    put(vcg, float(v & 1));
    put(vcg, float(v >> 1));
    put(vcg, 0.f);
    put(vcg, std::int32_t(0));
    for(int k = 0; k < 4; ++k)
      put(vcg, std::uint8_t(255));
  }
  put(vcg, std::uint8_t(4));
  for(std::int32_t i : {0, 1, 3, 2})
    put(vcg, i);
  put(vcg, std::int32_t(0));
  seeds.emplace_back(vcg, Mesh_format::PLY_BINARY_LITTLE_ENDIAN);
  return seeds;
}

/// the invariants every outcome must satisfy, whatever the input
void check_outcome(Error_code code, const ReSy::Triangle_soup& soup, const ReSy::Read_report& report)
{
  if(code == Error_code::OK) {
    REQUIRE(!soup.triangles.empty());
    for(const auto& t : soup.triangles) {
      REQUIRE(t[0] < soup.points.size());
      REQUIRE(t[1] < soup.points.size());
      REQUIRE(t[2] < soup.points.size());
      REQUIRE(t[0] != t[1]);
      REQUIRE(t[1] != t[2]);
      REQUIRE(t[0] != t[2]);
    }
    for(const auto& p : soup.points)
      REQUIRE((std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])));
  } else {
    REQUIRE(soup.points.empty());
    REQUIRE(soup.triangles.empty());
    REQUIRE(!report.error.message.empty());
    REQUIRE(report.error.message.find('\n') == std::string::npos);
  }
}

} // namespace

TEST_CASE("read_triangle_soup_from_buffer: every prefix of a valid file is read or rejected cleanly", "[unit][hostile]")
{
  for(const auto& [bytes, format] : seed_files()) {
    INFO(ReSy::format_name(format));
    ReSy::Triangle_soup soup;
    ReSy::Read_report report;
    REQUIRE(ReSy::read_triangle_soup_from_buffer(bytes.data(), bytes.size(), format, soup, report) == Error_code::OK);
    for(std::size_t n = 0; n < bytes.size(); ++n) {
      // a copy of exactly n bytes, so that reading past it is caught by the sanitizers
      const std::vector<char> prefix(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n));
      const Error_code code = ReSy::read_triangle_soup_from_buffer(prefix.data(), n, format, soup, report);
      check_outcome(code, soup, report);
      const bool binary =
          format == Mesh_format::PLY_BINARY_LITTLE_ENDIAN || (format == Mesh_format::STL_ASCII && bytes[0] == ' ');
      if(binary && n >= (format == Mesh_format::STL_ASCII ? 84u : 3u)) {
        INFO("prefix of " << n << " bytes: " << report.error.message);
        CHECK(code == Error_code::ERROR_TRUNCATED_FILE);
      }
    }
  }
}

TEST_CASE("read_triangle_soup_from_buffer: random corruptions never break the invariants", "[unit][hostile]")
{
  std::mt19937 rng(20260101);
  const char* tokens[] = {"nan",
                          "-1",
                          "0",
                          "4294967296",
                          "99999999999999999999",
                          "1e999",
                          "#",
                          "/",
                          "//",
                          "\n",
                          "\r",
                          " ",
                          "\t",
                          "-",
                          "+",
                          ".",
                          "e",
                          "3",
                          "255",
                          "end_header\n",
                          "element face 5\n",
                          "property list uint int vertex_indices\n",
                          "facet",
                          "endloop",
                          "vertex",
                          "f",
                          "v"};
  for(const auto& [bytes, format] : seed_files()) {
    for(int trial = 0; trial < 1500; ++trial) {
      std::string mutated = bytes;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for(int e = 0; e < edits && !mutated.empty(); ++e) {
        const std::size_t at = rng() % mutated.size();
        switch(rng() % 5) {
        case 0: mutated[at] = static_cast<char>(rng() & 0xff); break;
        case 1: mutated[at] = static_cast<char>(mutated[at] ^ (1 << (rng() % 8))); break;
        case 2: mutated.erase(at, 1 + rng() % 8); break;
        case 3: mutated.insert(at, tokens[rng() % (sizeof tokens / sizeof tokens[0])]); break;
        default: mutated.insert(at, mutated.substr(rng() % mutated.size(), 1 + rng() % 16)); break;
        }
      }
      const std::vector<char> buffer(mutated.begin(), mutated.end());
      ReSy::Triangle_soup soup;
      ReSy::Read_report report;
      const Error_code code = ReSy::read_triangle_soup_from_buffer(buffer.data(), buffer.size(), format, soup, report);
      check_outcome(code, soup, report);
    }
  }
}
