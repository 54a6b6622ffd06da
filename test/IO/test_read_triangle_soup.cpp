// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "io_test_support.h"

#include <ReSy/IO/read_triangle_soup.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

using ReSy::Error_code;
using ReSy::Mesh_format;
using ReSy::Triangle_soup;
using ReSy_test_io::put;
using ReSy_test_io::read_bytes;

namespace {

using Polygon = std::vector<std::uint32_t>;

/*
 * Checks that the triangles of `triangles` tile `polygon` with the polygon's orientation: every
 * polygon edge is used exactly once and in the polygon's direction, every other edge (a diagonal)
 * exactly twice in opposite directions, and there are n - 2 triangles.
 */
void require_orientation_kept(const Polygon& polygon, const std::vector<ReSy::Triangle_indices>& triangles)
{
  const std::size_t n = polygon.size();
  REQUIRE(triangles.size() == n - 2);
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for(const auto& t : triangles)
    for(int k = 0; k < 3; ++k)
      ++directed[{t[k], t[(k + 1) % 3]}];
  for(std::size_t i = 0; i < n; ++i) {
    const std::uint32_t a = polygon[i], b = polygon[(i + 1) % n];
    CHECK(directed[{a, b}] == 1);
    CHECK(directed[{b, a}] == 0);
    directed.erase({a, b});
    directed.erase({b, a});
  }
  for(const auto& [edge, count] : directed) {
    if(count == 0)
      continue;
    CHECK(count == 1);
    const auto it = directed.find({edge.second, edge.first});
    REQUIRE(it != directed.end());
    CHECK(it->second == 1);
  }
}

/// z component of the normal (b - a) x (c - a)
double normal_z(const Triangle_soup& soup, const ReSy::Triangle_indices& t)
{
  const auto& a = soup.points[t[0]];
  const auto& b = soup.points[t[1]];
  const auto& c = soup.points[t[2]];
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

/// a polygon file in `format` (".off" or ".obj") with the given points and one polygon
std::string polygon_file(const std::string& suffix, const std::vector<std::array<double, 3>>& points,
                         const Polygon& polygon)
{
  std::string s;
  char buffer[128];
  if(suffix == ".off") {
    s = "OFF\n" + std::to_string(points.size()) + " 1 0\n";
    for(const auto& p : points) {
      std::snprintf(buffer, sizeof buffer, "%.17g %.17g %.17g\n", p[0], p[1], p[2]);
      s += buffer;
    }
    s += std::to_string(polygon.size());
    for(std::uint32_t v : polygon)
      s += " " + std::to_string(v);
    s += "\n";
  } else {
    for(const auto& p : points) {
      std::snprintf(buffer, sizeof buffer, "v %.17g %.17g %.17g\n", p[0], p[1], p[2]);
      s += buffer;
    }
    s += "f";
    for(std::uint32_t v : polygon)
      s += " " + std::to_string(v + 1);
    s += "\n";
  }
  return s;
}

} // namespace

TEST_CASE("format_from_extension: decided by the last extension, case-insensitive", "[unit]")
{
  CHECK(ReSy::format_from_extension("a/b/mesh.off") == Mesh_format::OFF);
  CHECK(ReSy::format_from_extension("MESH.OFF") == Mesh_format::OFF);
  CHECK(ReSy::format_from_extension("x.Obj") == Mesh_format::OBJ);
  CHECK(ReSy::format_from_extension("x.ply") == Mesh_format::PLY_ASCII);
  CHECK(ReSy::format_from_extension("x.STL") == Mesh_format::STL_ASCII);
  CHECK(ReSy::format_from_extension("x.off.gz") == Mesh_format::UNKNOWN);
  CHECK(ReSy::format_from_extension("dir.off/mesh") == Mesh_format::UNKNOWN);
  CHECK(ReSy::format_from_extension("off") == Mesh_format::UNKNOWN);
  CHECK(ReSy::format_from_extension("") == Mesh_format::UNKNOWN);
}

TEST_CASE("format_name: distinct short names", "[unit]")
{
  const Mesh_format all[] = {Mesh_format::UNKNOWN,
                             Mesh_format::OFF,
                             Mesh_format::OBJ,
                             Mesh_format::PLY_ASCII,
                             Mesh_format::PLY_BINARY_LITTLE_ENDIAN,
                             Mesh_format::PLY_BINARY_BIG_ENDIAN,
                             Mesh_format::STL_ASCII,
                             Mesh_format::STL_BINARY};
  std::vector<std::string> names;
  for(Mesh_format f : all)
    names.emplace_back(ReSy::format_name(f));
  CHECK(ReSy::format_name(Mesh_format::PLY_BINARY_LITTLE_ENDIAN) == std::string("ply-binary-le"));
  CHECK(ReSy::format_name(Mesh_format::OFF) == std::string("off"));
  std::sort(names.begin(), names.end());
  CHECK(std::adjacent_find(names.begin(), names.end()) == names.end());
}

TEST_CASE("read_triangle_soup: OFF with comments, colours, normals and CRLF line ends", "[unit]")
{
  const std::string off = "# leading comment\r\n"
                          "CNOFF   # colours and normals\r\n"
                          "\r\n"
                          "4 2 5\r\n"
                          "0 0 0   0 0 1   255 0 0 255\r\n"
                          "# a comment between vertices\r\n"
                          "1.5 0 0 0 0 1 0.1 0.2 0.3\r\n"
                          "  1.5   2e0 -0    0 0 1  0 0 0 0 \r\n"
                          "+0 2 0 0 0 1 1 1 1 1\r\n"
                          "3 0 1 2  255 255 0\r\n"
                          "\r\n"
                          "3 0 2 3 # a comment after a face\r\n";
  const auto r = read_bytes(off, ".off");
  REQUIRE(r.code == Error_code::OK);
  CHECK(r.report.format == Mesh_format::OFF);
  REQUIRE(r.soup.points.size() == 4);
  CHECK(r.soup.points[1] == ReSy::Point_3d{1.5, 0, 0});
  CHECK(r.soup.points[2] == ReSy::Point_3d{1.5, 2, 0});
  CHECK(std::signbit(r.soup.points[2][2])); // "-0" stays -0
  CHECK(r.soup.points[3] == ReSy::Point_3d{0, 2, 0});
  REQUIRE(r.soup.triangles.size() == 2);
  CHECK(r.soup.triangles[0] == ReSy::Triangle_indices{0, 1, 2});
  CHECK(r.soup.triangles[1] == ReSy::Triangle_indices{0, 2, 3});
  CHECK(r.report.polygons == 2);
  CHECK(r.report.triangulated_polygons == 0);

  // counts on the keyword line, and the STOFF variant
  const auto r2 = read_bytes("STOFF 3 1\n0 0 0 0.5 0.5\n1 0 0 1 0\n0 1 0 0 1\n3 2 1 0\n", ".off");
  REQUIRE(r2.code == Error_code::OK);
  CHECK(r2.soup.triangles == std::vector<ReSy::Triangle_indices>{{2, 1, 0}});
}

TEST_CASE("read_triangle_soup: OBJ reference forms, negative indices and ignored records", "[unit]")
{
  const std::string obj = "# comment\n"
                          "mtllib x.mtl\n"
                          "o thing\n"
                          "v 0 0 0\n"
                          "v 1 0 0 1.0\n"         // w coordinate
                          "v 1 1 0 0.5 0.5 0.5\n" // vertex colour
                          "vt 0 0\nvn 0 0 1\nvp 0.5\n"
                          "g group\nusemtl m\ns off\n"
                          "f 1/1/1 2/1/1 3/1/1\n" // v/vt/vn
                          "f 1//1 3//1 -2\n"      // v//vn, relative
                          "v\t0 1 0\n"
                          "f -4/1 -2/1 -1/1\n" // v/vt relative to the 4 vertices read
                          "l 1 2\np 1\n"
                          "f 4 3 1 # trailing comment\n";
  const auto r = read_bytes(obj, ".obj");
  REQUIRE(r.code == Error_code::OK);
  CHECK(r.report.format == Mesh_format::OBJ);
  REQUIRE(r.soup.points.size() == 4);
  CHECK(r.soup.points[1] == ReSy::Point_3d{1, 0, 0});
  // with 3 vertices read, -2 is vertex 2 (1-based); with 4 read, -4 is vertex 1
  CHECK(r.soup.triangles == std::vector<ReSy::Triangle_indices>{{0, 1, 2}, {0, 2, 1}, {0, 2, 3}, {3, 2, 0}});
}

TEST_CASE("read_triangle_soup: OBJ relative indices count back from the vertices read so far", "[unit]")
{
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\n"
                          "f -3 -2 -1\n"
                          "v 0 1 0\n"
                          "f -4 -2 -1\n"
                          "f 1/5/7 3/6/8 4/7/9\n"
                          "f 2//3 3//3 4//3\n";
  const auto r = read_bytes(obj, ".obj");
  REQUIRE(r.code == Error_code::OK);
  CHECK(r.soup.triangles == std::vector<ReSy::Triangle_indices>{{0, 1, 2}, {0, 2, 3}, {0, 2, 3}, {1, 2, 3}});
}

TEST_CASE("read_triangle_soup: OBJ faces may refer to vertices defined later", "[unit]")
{
  const std::string obj = "f 1 2 3 4\n"
                          "v 0 0 0\nv 1 0 0\nv 1 1 0\n"
                          "f 1 3 2\n"
                          "v 0 3 0\n";
  const auto r = read_bytes(obj, ".obj");
  REQUIRE(r.code == Error_code::OK);
  // quad 0 1 2 3: the diagonal 0-2 (length sqrt 2) is shorter than 1-3 (sqrt 10); order kept
  CHECK(r.soup.triangles == std::vector<ReSy::Triangle_indices>{{0, 1, 2}, {0, 2, 3}, {0, 2, 1}});
}

TEST_CASE("read_triangle_soup: a quad is split along its shorter diagonal keeping its orientation", "[unit]")
{
  // convex quads in the plane z = 0, stored counter-clockwise: every triangle must be too
  // kites: |02| = 2 < |13| = 6, and |13| = 2 < |02| = 6
  const std::vector<std::array<double, 3>> short_02 = {{0, 0, 0}, {1, -3, 0}, {2, 0, 0}, {1, 3, 0}};
  const std::vector<std::array<double, 3>> short_13 = {{0, 0, 0}, {3, -1, 0}, {6, 0, 0}, {3, 1, 0}};
  for(const std::string suffix : {".off", ".obj"}) {
    for(const auto* points : {&short_02, &short_13}) {
      // every rotation and the reversed order of the quad
      for(int reversed = 0; reversed < 2; ++reversed)
        for(std::uint32_t rotation = 0; rotation < 4; ++rotation) {
          Polygon quad;
          for(std::uint32_t i = 0; i < 4; ++i)
            quad.push_back(reversed ? (4 + rotation - i) % 4 : (rotation + i) % 4);
          const auto r = read_bytes(polygon_file(suffix, *points, quad), suffix);
          REQUIRE(r.code == Error_code::OK);
          CHECK(r.report.triangulated_polygons == 1);
          CHECK(r.report.polygons == 1);
          require_orientation_kept(quad, r.soup.triangles);
          // the diagonal is the shorter one: both triangles contain its two ends
          const std::uint32_t d0 = points == &short_02 ? 0 : 1, d1 = d0 + 2;
          for(const auto& t : r.soup.triangles) {
            CHECK(std::count(t.begin(), t.end(), d0) == 1);
            CHECK(std::count(t.begin(), t.end(), d1) == 1);
            CHECK((normal_z(r.soup, t) > 0) == (reversed == 0));
          }
        }
    }
  }
}

TEST_CASE("read_triangle_soup: larger polygons are fanned keeping their orientation", "[unit]")
{
  for(std::uint32_t n = 5; n <= 12; ++n) {
    std::vector<std::array<double, 3>> points;
    for(std::uint32_t i = 0; i < n; ++i) {
      const double a = 2 * 3.14159265358979 * i / n;
      points.push_back({std::cos(a), std::sin(a), 0.25});
    }
    for(const std::string suffix : {".off", ".obj"}) {
      for(int reversed = 0; reversed < 2; ++reversed) {
        Polygon polygon;
        for(std::uint32_t i = 0; i < n; ++i)
          polygon.push_back(reversed ? (n + 2 - i) % n : (2 + i) % n);
        const auto r = read_bytes(polygon_file(suffix, points, polygon), suffix);
        REQUIRE(r.code == Error_code::OK);
        CHECK(r.report.triangulated_polygons == 1);
        require_orientation_kept(polygon, r.soup.triangles);
        for(const auto& t : r.soup.triangles) {
          CHECK(t[0] == polygon[0]); // a fan from the first vertex
          CHECK((normal_z(r.soup, t) > 0) == (reversed == 0));
        }
      }
    }
  }
}

namespace {

struct Ply_spec
{
  std::string encoding = "ascii"; // or binary_little_endian, binary_big_endian
  bool extras = false;            // extra properties and elements, vcglib-style and worse
  bool faces_first = false;
  std::string coordinate_type = "float";
  std::string count_type = "uchar";
  std::string index_type = "int";
  std::string list_name = "vertex_indices";
};

template <class T>
void put_value(std::string& out, const Ply_spec& spec, T value)
{
  if(spec.encoding == "ascii") {
    char buffer[64];
    if constexpr(std::is_floating_point_v<T>)
      std::snprintf(buffer, sizeof buffer, "%.17g ", static_cast<double>(value));
    else
      std::snprintf(buffer, sizeof buffer, "%lld ", static_cast<long long>(value));
    out += buffer;
  } else
    put(out, value, spec.encoding == "binary_big_endian");
}

void put_typed(std::string& out, const Ply_spec& spec, const std::string& type, double value)
{
  if(type == "float")
    put_value(out, spec, static_cast<float>(value));
  else if(type == "double")
    put_value(out, spec, value);
  else if(type == "uchar" || type == "uint8")
    put_value(out, spec, static_cast<std::uint8_t>(value));
  else if(type == "char" || type == "int8")
    put_value(out, spec, static_cast<std::int8_t>(value));
  else if(type == "ushort")
    put_value(out, spec, static_cast<std::uint16_t>(value));
  else if(type == "short")
    put_value(out, spec, static_cast<std::int16_t>(value));
  else if(type == "uint" || type == "uint32")
    put_value(out, spec, static_cast<std::uint32_t>(value));
  else if(type == "int" || type == "int32")
    put_value(out, spec, static_cast<std::int32_t>(value));
  else
    throw std::logic_error("type " + type);
}

void end_record(std::string& out, const Ply_spec& spec)
{
  if(spec.encoding == "ascii")
    out += "\n";
}

std::string make_ply(const std::vector<std::array<double, 3>>& points, const std::vector<Polygon>& polygons,
                     const Ply_spec& spec)
{
  std::string vertex_header = "element vertex " + std::to_string(points.size()) + "\n";
  if(spec.extras)
    vertex_header += "property uchar quality\n";
  vertex_header += "property " + spec.coordinate_type + " x\nproperty " + spec.coordinate_type + " y\n";
  if(spec.extras)
    vertex_header += "property list uchar float texture\n";
  vertex_header += "property " + spec.coordinate_type + " z\n";
  if(spec.extras)
    vertex_header += "property int flags\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                     "property uchar alpha\n";
  std::string face_header = "element face " + std::to_string(polygons.size()) + "\n";
  if(spec.extras)
    face_header += "property short intensity\n";
  face_header += "property list " + spec.count_type + " " + spec.index_type + " " + spec.list_name + "\n";
  if(spec.extras)
    face_header += "property int flags\nproperty list uint double corner_uv\n";
  const std::string edge_header = "element edge 2\nproperty int vertex1\nproperty int vertex2\nproperty uchar red\n";
  const std::string tail_header = "element nothing 1000000\n" // no properties: nothing stored
                                  "element material 1\nproperty list ushort uchar name\n";

  std::string vertices, faces, edges, tail;
  for(std::size_t i = 0; i < points.size(); ++i) {
    if(spec.extras)
      put_typed(vertices, spec, "uchar", 200);
    put_typed(vertices, spec, spec.coordinate_type, points[i][0]);
    put_typed(vertices, spec, spec.coordinate_type, points[i][1]);
    if(spec.extras) {
      put_typed(vertices, spec, "uchar", 2);
      put_typed(vertices, spec, "float", 0.25);
      put_typed(vertices, spec, "float", -7.5);
    }
    put_typed(vertices, spec, spec.coordinate_type, points[i][2]);
    if(spec.extras)
      for(double v : {-1.0, 255.0, 0.0, 128.0, 255.0})
        put_typed(vertices, spec, v < 0 ? "int" : "uchar", v);
    end_record(vertices, spec);
  }
  for(const Polygon& p : polygons) {
    if(spec.extras)
      put_typed(faces, spec, "short", -300);
    put_typed(faces, spec, spec.count_type, static_cast<double>(p.size()));
    for(std::uint32_t v : p)
      put_typed(faces, spec, spec.index_type, v);
    if(spec.extras) {
      put_typed(faces, spec, "int", 12345);
      put_typed(faces, spec, "uint", 2);
      put_typed(faces, spec, "double", 0.5);
      put_typed(faces, spec, "double", 1e300);
    }
    end_record(faces, spec);
  }
  for(int e = 0; e < 2; ++e) {
    put_typed(edges, spec, "int", e);
    put_typed(edges, spec, "int", e + 1);
    put_typed(edges, spec, "uchar", 7);
    end_record(edges, spec);
  }
  put_typed(tail, spec, "ushort", 3);
  for(char c : std::string("abc"))
    put_typed(tail, spec, "uchar", c);
  end_record(tail, spec);

  std::string header = "ply\nformat " + spec.encoding + " 1.0\ncomment a test file\nobj_info nothing\n";
  std::string body;
  if(spec.faces_first) {
    header += face_header + (spec.extras ? edge_header : "") + vertex_header;
    body = faces + (spec.extras ? edges : "") + vertices;
  } else {
    header += vertex_header + (spec.extras ? edge_header : "") + face_header;
    body = vertices + (spec.extras ? edges : "") + faces;
  }
  if(spec.extras) {
    header += tail_header;
    body += tail;
  }
  return header + "end_header\n" + body;
}

const std::vector<std::array<double, 3>> ply_points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0.5}, {-2.5, 0.125, 3}};
const std::vector<Polygon> ply_polygons = {{0, 1, 2}, {0, 2, 3}, {4, 3, 2, 1, 0}, {1, 0, 4}};
const std::vector<ReSy::Triangle_indices> ply_triangles = {{0, 1, 2}, {0, 2, 3}, {4, 3, 2},
                                                           {4, 2, 1}, {4, 1, 0}, {1, 0, 4}};

} // namespace

TEST_CASE("read_triangle_soup: PLY in every encoding and layout gives the same soup", "[unit]")
{
  for(const std::string encoding : {"ascii", "binary_little_endian", "binary_big_endian"})
    for(int extras = 0; extras < 2; ++extras)
      for(int faces_first = 0; faces_first < 2; ++faces_first)
        for(const std::string coordinate_type : {"float", "double"}) {
          Ply_spec spec;
          spec.encoding = encoding;
          spec.extras = extras != 0;
          spec.faces_first = faces_first != 0;
          spec.coordinate_type = coordinate_type;
          INFO(encoding << " extras " << extras << " faces first " << faces_first << " " << coordinate_type);
          const auto r = read_bytes(make_ply(ply_points, ply_polygons, spec), ".ply");
          INFO(r.report.error.message);
          REQUIRE(r.code == Error_code::OK);
          CHECK(r.report.format == (encoding == "ascii"                  ? Mesh_format::PLY_ASCII
                                    : encoding == "binary_little_endian" ? Mesh_format::PLY_BINARY_LITTLE_ENDIAN
                                                                         : Mesh_format::PLY_BINARY_BIG_ENDIAN));
          CHECK(r.soup.points == std::vector<ReSy::Point_3d>(ply_points.begin(), ply_points.end()));
          CHECK(r.soup.triangles == ply_triangles);
          CHECK(r.report.polygons == 4);
          CHECK(r.report.triangulated_polygons == 1);
        }
}

TEST_CASE("read_triangle_soup: PLY list length and index types", "[unit]")
{
  for(const std::string encoding : {"ascii", "binary_little_endian", "binary_big_endian"})
    for(const std::string count_type : {"uchar", "char", "ushort", "short", "uint", "int", "uint8", "int32"})
      for(const std::string index_type : {"int", "uint", "short", "ushort", "uchar", "char", "uint32"})
        for(const std::string list_name : {"vertex_indices", "vertex_index"}) {
          Ply_spec spec;
          spec.encoding = encoding;
          spec.count_type = count_type;
          spec.index_type = index_type;
          spec.list_name = list_name;
          INFO(encoding << " list " << count_type << " " << index_type << " " << list_name);
          const auto r = read_bytes(make_ply(ply_points, ply_polygons, spec), ".ply");
          INFO(r.report.error.message);
          REQUIRE(r.code == Error_code::OK);
          CHECK(r.soup.triangles == ply_triangles);
        }
}

TEST_CASE("read_triangle_soup: big-endian PLY written byte by byte", "[unit]")
{
  // independent of the helpers above: the bytes of 1.0f are 3f 80 00 00 in big-endian order
  std::string ply = "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const unsigned char body[] = {0,    0,    0, 0, 0,    0,    0, 0, 0,    0, 0, 0,     // (0, 0, 0)
                                0x3f, 0x80, 0, 0, 0,    0,    0, 0, 0xc0, 0, 0, 0,     // (1, 0, -2)
                                0,    0,    0, 0, 0x40, 0x40, 0, 0, 0,    0, 0, 0,     // (0, 3, 0)
                                3,    0,    0, 0, 2,    0,    0, 0, 1,    0, 0, 0, 0}; // 3: 2 1 0
  ply.append(reinterpret_cast<const char*>(body), sizeof body);
  const auto r = read_bytes(ply, ".ply");
  REQUIRE(r.code == Error_code::OK);
  CHECK(r.report.format == Mesh_format::PLY_BINARY_BIG_ENDIAN);
  CHECK(r.soup.points == std::vector<ReSy::Point_3d>{{0, 0, 0}, {1, 0, -2}, {0, 3, 0}});
  CHECK(r.soup.triangles == std::vector<ReSy::Triangle_indices>{{2, 1, 0}});
}

namespace {

std::string stl_ascii_facet(const std::vector<std::array<double, 3>>& corners, const char* normal = "0 0 1")
{
  std::string s = std::string("  facet normal ") + normal + "\n    outer loop\n";
  char buffer[128];
  for(const auto& c : corners) {
    std::snprintf(buffer, sizeof buffer, "      vertex %.17g %.17g %.17g\n", c[0], c[1], c[2]);
    s += buffer;
  }
  return s + "    endloop\n  endfacet\n";
}

std::string stl_binary(const std::string& header80, const std::vector<std::array<std::array<float, 3>, 3>>& triangles)
{
  std::string s = header80;
  s.resize(80, ' ');
  put(s, static_cast<std::uint32_t>(triangles.size()));
  for(const auto& t : triangles) {
    for(int k = 0; k < 3; ++k)
      put(s, 0.0f); // normal
    for(const auto& c : t)
      for(float x : c)
        put(s, x);
    put(s, static_cast<std::uint16_t>(0));
  }
  return s;
}

} // namespace

TEST_CASE("read_triangle_soup: ASCII STL identifies bit-identical corners", "[unit]")
{
  const std::string stl = "solid square\n" + stl_ascii_facet({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}) +
                          stl_ascii_facet({{0, 0, 0}, {1, 1, 0}, {0, 1, 0}}, "nan nan nan") + "endsolid square\n";
  const auto r = read_bytes(stl, ".stl");
  REQUIRE(r.code == Error_code::OK);
  CHECK(r.report.format == Mesh_format::STL_ASCII);
  CHECK(r.soup.points == std::vector<ReSy::Point_3d>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  CHECK(r.soup.triangles == std::vector<ReSy::Triangle_indices>{{0, 1, 2}, {0, 2, 3}});
  CHECK(r.report.stl_merged_points == 2);
  CHECK(ReSy_test_io::euler_characteristic(r.soup) == 1); // a disc

  // upper-case keywords and several solids in one file
  const std::string two = "SOLID a\n" + stl_ascii_facet({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}) + "ENDSOLID a\nsolid b\n" +
                          stl_ascii_facet({{1, 1, 0}, {1, 0, 0}, {2, 0, 0}}) + "endsolid b\n";
  const auto r2 = read_bytes(two, ".stl");
  REQUIRE(r2.code == Error_code::OK);
  CHECK(r2.soup.points.size() == 4);
  CHECK(r2.soup.triangles == std::vector<ReSy::Triangle_indices>{{0, 1, 2}, {2, 1, 3}});
}

TEST_CASE("read_triangle_soup: binary STL is recognized by its size even when it starts with solid", "[unit]")
{
  const std::vector<std::array<std::array<float, 3>, 3>> tris = {
      {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}}, {{{0, 0, 0}, {1, 1, 0}, {0, 1, 0}}}, {{{1, 0, 0}, {0, 0, 0}, {0, 0, 1}}}};
  for(const std::string header : {"solid binary but pretending", "made by a binary writer", ""}) {
    const auto r = read_bytes(stl_binary(header, tris), ".stl");
    INFO(header << ": " << r.report.error.message);
    REQUIRE(r.code == Error_code::OK);
    CHECK(r.report.format == Mesh_format::STL_BINARY);
    CHECK(r.soup.points == std::vector<ReSy::Point_3d>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}});
    CHECK(r.soup.triangles == std::vector<ReSy::Triangle_indices>{{0, 1, 2}, {0, 2, 3}, {1, 0, 4}});
    CHECK(r.report.stl_merged_points == 4);
  }
}

TEST_CASE("read_triangle_soup: STL compares corners by value, so 0.0 and -0.0 are one vertex", "[unit]")
{
  const auto r = read_bytes(
      stl_binary("", {{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}}, {{{-0.0f, 0, 0}, {0, 1, 0}, {1, 0, 0}}}}), ".stl");
  REQUIRE(r.code == Error_code::OK);
  CHECK(r.soup.points.size() == 3);
  CHECK(r.report.stl_merged_points == 3);
  CHECK(r.soup.triangles == std::vector<ReSy::Triangle_indices>{{0, 1, 2}, {0, 2, 1}});
  // the first appearance is stored
  CHECK_FALSE(std::signbit(r.soup.points[0][0]));
}

TEST_CASE("read_triangle_soup_from_buffer: the given flavour is only a hint for PLY and STL", "[unit]")
{
  Ply_spec spec;
  spec.encoding = "binary_big_endian";
  const std::string ply = make_ply(ply_points, ply_polygons, spec);
  Triangle_soup soup;
  ReSy::Read_report report;
  REQUIRE(ReSy::read_triangle_soup_from_buffer(ply.data(), ply.size(), Mesh_format::PLY_ASCII, soup, report) ==
          Error_code::OK);
  CHECK(report.format == Mesh_format::PLY_BINARY_BIG_ENDIAN);
  CHECK(soup.triangles == ply_triangles);

  const std::string stl = stl_binary("solid x", {{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}}});
  REQUIRE(ReSy::read_triangle_soup_from_buffer(stl.data(), stl.size(), Mesh_format::STL_ASCII, soup, report) ==
          Error_code::OK);
  CHECK(report.format == Mesh_format::STL_BINARY);
  CHECK(soup.triangles.size() == 1);
  REQUIRE(ReSy::read_triangle_soup_from_buffer(stl.data(), stl.size(), Mesh_format::STL_BINARY, soup, report) ==
          Error_code::OK);
  CHECK(ReSy::read_triangle_soup_from_buffer(stl.data(), stl.size(), Mesh_format::UNKNOWN, soup, report) ==
        Error_code::ERROR_UNKNOWN_FORMAT);
  CHECK(soup.points.empty());
}
