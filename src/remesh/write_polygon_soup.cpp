// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/remesh/Polygon_soup.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

namespace ReSy {

namespace {

// the text of the file, built in memory (a polygon mesh of the remesher is far smaller than the input)
class Text
{
public:
  explicit Text(int precision)
    : m_precision(std::min(precision, 17))
  {}
  void put(const char* s) { m_text += s; }
  void put(const std::string& s) { m_text += s; }
  void put(char c) { m_text += c; }
  void put_double(double x)
  {
    char buffer[64];
    const auto r = m_precision <= 0
                       ? std::to_chars(buffer, buffer + sizeof buffer, x)
                       : std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::general, m_precision);
    m_text.append(buffer, r.ptr);
  }
  void put_unsigned(std::uint64_t x)
  {
    char buffer[24];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, x);
    m_text.append(buffer, r.ptr);
  }
  void put_point(const Point_3d& p)
  {
    put_double(p[0]);
    put(' ');
    put_double(p[1]);
    put(' ');
    put_double(p[2]);
    put('\n');
  }
  // little-endian whatever the host
  void put_le(std::uint64_t bits, int bytes)
  {
    for(int i = 0; i < bytes; ++i)
      m_text += static_cast<char>((bits >> (8 * i)) & 0xff);
  }
  const std::string& str() const { return m_text; }

private:
  int m_precision;
  std::string m_text;
};

void put_polygon(Text& out, const std::vector<std::uint32_t>& polygon, std::uint64_t offset, bool with_count)
{
  if(with_count)
    out.put_unsigned(polygon.size());
  for(std::size_t k = 0; k < polygon.size(); ++k) {
    if(with_count || k > 0)
      out.put(' ');
    out.put_unsigned(polygon[k] + offset);
  }
  out.put('\n');
}

void format(Text& out, const Polygon_soup& soup, Mesh_format format, bool binary)
{
  if(format == Mesh_format::OFF) {
    out.put("OFF\n" + std::to_string(soup.points.size()) + " " + std::to_string(soup.polygons.size()) + " 0\n");
    for(const Point_3d& p : soup.points)
      out.put_point(p);
    for(const auto& polygon : soup.polygons)
      put_polygon(out, polygon, 0, true);
  } else if(format == Mesh_format::OBJ) {
    out.put("# written by ReSy (polygon soup: vertex cycles as stored)\n");
    for(const Point_3d& p : soup.points) {
      out.put("v ");
      out.put_point(p);
    }
    for(const auto& polygon : soup.polygons) {
      out.put("f ");
      put_polygon(out, polygon, 1, false);
    }
  } else {
    out.put(std::string("ply\n") + (binary ? "format binary_little_endian 1.0\n" : "format ascii 1.0\n"));
    out.put("comment written by ReSy\nelement vertex " + std::to_string(soup.points.size()) + "\n");
    out.put("property double x\nproperty double y\nproperty double z\n");
    out.put("element face " + std::to_string(soup.polygons.size()) + "\n");
    out.put("property list uchar uint vertex_indices\nend_header\n");
    if(!binary) {
      for(const Point_3d& p : soup.points)
        out.put_point(p);
      for(const auto& polygon : soup.polygons)
        put_polygon(out, polygon, 0, true);
      return;
    }
    for(const Point_3d& p : soup.points)
      for(int k = 0; k < 3; ++k) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &p[k], sizeof bits);
        out.put_le(bits, 8);
      }
    for(const auto& polygon : soup.polygons) {
      out.put_le(polygon.size(), 1);
      for(std::uint32_t v : polygon)
        out.put_le(v, 4);
    }
  }
}

} // namespace

Error_code write_polygon_soup(const std::string& path, const Polygon_soup& soup, const Write_options& options,
                              Error_detail* detail)
{
  const Mesh_format mesh_format = format_from_extension(path);
  if(mesh_format != Mesh_format::OFF && mesh_format != Mesh_format::OBJ && mesh_format != Mesh_format::PLY_ASCII)
    return internal::fail(Error_code::ERROR_UNKNOWN_FORMAT, detail, "polygon soups are written as .obj, .off or .ply");
  for(std::size_t v = 0; v < soup.points.size(); ++v)
    for(double x : soup.points[v])
      if(!std::isfinite(x))
        return internal::fail(Error_code::ERROR_NON_FINITE_COORDINATE, detail,
                              "point " + std::to_string(v) + " is not finite");
  for(std::size_t p = 0; p < soup.polygons.size(); ++p) {
    if(soup.polygons[p].size() < 3 || soup.polygons[p].size() > 255)
      return internal::fail(Error_code::ERROR_DEGENERATE_POLYGON, detail,
                            "polygon " + std::to_string(p) + " has " + std::to_string(soup.polygons[p].size()) +
                                " vertices");
    for(std::uint32_t v : soup.polygons[p])
      if(v >= soup.points.size())
        return internal::fail(Error_code::ERROR_INDEX_OUT_OF_RANGE, detail,
                              "polygon " + std::to_string(p) + " refers to vertex " + std::to_string(v));
  }
  Text text(options.precision);
  format(text, soup, mesh_format, options.binary);
  const std::string temporary = path + ".resy-tmp";
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if(file == nullptr)
    return internal::fail(Error_code::ERROR_CANNOT_WRITE_FILE, detail, "cannot open " + temporary + " for writing");
  const std::string& s = text.str();
  const bool written = std::fwrite(s.data(), 1, s.size(), file) == s.size();
  const bool closed = std::fclose(file) == 0;
  if(!written || !closed) {
    std::remove(temporary.c_str());
    return internal::fail(Error_code::ERROR_CANNOT_WRITE_FILE, detail, "writing " + temporary + " failed");
  }
  if(std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    return internal::fail(Error_code::ERROR_CANNOT_WRITE_FILE, detail, "cannot rename " + temporary + " to " + path);
  }
  return Error_code::OK;
}

} // namespace ReSy
