// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/remesh/read_param_obj.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <string>

namespace ReSy {

namespace {

// the whitespace-separated tokens after the first one
std::vector<std::string> tokens_after_first(const std::string& line)
{
  std::vector<std::string> out;
  std::size_t i = 0;
  bool first = true;
  while(i < line.size()) {
    while(i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
      ++i;
    std::size_t j = i;
    while(j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r')
      ++j;
    if(j > i) {
      if(!first)
        out.push_back(line.substr(i, j - i));
      first = false;
    }
    i = j;
  }
  return out;
}

bool parse_double(const std::string& s, double& x)
{
  const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

bool parse_index(const std::string& s, std::size_t& x)
{
  unsigned long long v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if(r.ec != std::errc() || r.ptr != s.data() + s.size() || v == 0 || v > (1ull << 32))
    return false;
  x = static_cast<std::size_t>(v - 1);
  return true;
}

// the header comment "# resy param: ... N = n, scale h"
bool parse_header(const std::string& line, Param_obj& obj)
{
  const std::size_t n_at = line.find("N = "), scale_at = line.find("scale ");
  if(line.rfind("# resy param:", 0) != 0 || n_at == std::string::npos || scale_at == std::string::npos)
    return false;
  const std::string n_text = line.substr(n_at + 4, line.find(',', n_at) - n_at - 4);
  const auto r = std::from_chars(n_text.data(), n_text.data() + n_text.size(), obj.n);
  return r.ec == std::errc() && parse_double(line.substr(scale_at + 6), obj.scale);
}

struct Reader
{
  explicit Reader(Param_obj& o)
    : obj(o)
  {}

  Param_obj& obj;
  bool header = false;
  std::vector<std::uint8_t> section_bits;
  std::vector<std::array<double, 2>> uv;
  std::vector<std::array<std::size_t, 3>> uv_index;

  // false on a malformed line (message in `problem`)
  bool line(const std::string& text, std::string& problem)
  {
    if(text.rfind("# resy param:", 0) == 0) {
      header = parse_header(text, obj);
      if(!header)
        problem = "cannot read N and the scale from the header";
      return header;
    }
    if(text.rfind("# section ", 0) == 0) {
      for(char c : text.substr(10))
        if(c == '0' || c == '1')
          section_bits.push_back(c == '1');
        else if(c != '\r' && c != ' ')
          return (problem = "a section bit is not 0 or 1", false);
      return true;
    }
    if(text.empty() || text[0] == '#')
      return true;
    const std::vector<std::string> t = tokens_after_first(text);
    if(text.rfind("v ", 0) == 0 || text.rfind("vt ", 0) == 0) {
      const bool is_uv = text[1] == 't';
      if(t.size() < (is_uv ? 2u : 3u))
        return (problem = "too few coordinates", false);
      double x[3] = {0., 0., 0.};
      for(int d = 0; d < (is_uv ? 2 : 3); ++d)
        if(!parse_double(t[d], x[d]))
          return (problem = "'" + t[d] + "' is not a number", false);
      if(is_uv)
        uv.push_back({x[0], x[1]});
      else
        obj.soup.points.push_back({x[0], x[1], x[2]});
      return true;
    }
    if(text.rfind("f ", 0) == 0) {
      if(t.size() != 3)
        return (problem = "a face of the map is a triangle", false);
      Triangle_indices tri{};
      std::array<std::size_t, 3> corner{};
      for(int k = 0; k < 3; ++k) {
        const std::size_t slash = t[k].find('/');
        std::size_t v = 0;
        if(slash == std::string::npos || !parse_index(t[k].substr(0, slash), v) ||
           !parse_index(t[k].substr(slash + 1, t[k].find('/', slash + 1) - slash - 1), corner[k]))
          return (problem = "'" + t[k] + "' is not a vertex/texture index pair", false);
        tri[k] = static_cast<std::uint32_t>(v);
      }
      obj.soup.triangles.push_back(tri);
      uv_index.push_back(corner);
      return true;
    }
    return true; // other OBJ statements (vn, o, g, s) carry nothing the map needs
  }
};

} // namespace

Error_code read_param_obj(const std::string& path, Param_obj& obj, Error_detail* detail)
{
  obj = Param_obj();
  std::ifstream in(path, std::ios::binary);
  if(!in)
    return internal::fail(Error_code::ERROR_CANNOT_OPEN_FILE, detail, "cannot open the file");
  Reader reader(obj);
  std::string text, problem;
  std::size_t line = 0;
  while(std::getline(in, text)) {
    ++line;
    if(!reader.line(text, problem))
      return internal::fail(Error_code::ERROR_MALFORMED_FILE, detail, problem, line);
  }
  if(!reader.header)
    return internal::fail(Error_code::ERROR_MALFORMED_FILE, detail,
                          "no '# resy param:' header: not written by resy param");
  const std::size_t F = obj.soup.triangles.size();
  if(reader.section_bits.size() != F)
    return internal::fail(Error_code::ERROR_MALFORMED_FILE, detail,
                          std::to_string(reader.section_bits.size()) + " section bits for " + std::to_string(F) +
                              " faces");
  obj.section = Section(F);
  obj.corner_uv.resize(3 * F);
  for(std::uint32_t f = 0; f < F; ++f) {
    obj.section.set_reversed(f, reader.section_bits[f] != 0);
    for(int k = 0; k < 3; ++k) {
      if(obj.soup.triangles[f][k] >= obj.soup.points.size() || reader.uv_index[f][k] >= reader.uv.size())
        return internal::fail(Error_code::ERROR_INDEX_OUT_OF_RANGE, detail,
                              "face " + std::to_string(f) + " refers to a missing v or vt");
      obj.corner_uv[3 * f + k] = reader.uv[reader.uv_index[f][k]];
    }
  }
  for(const auto& p : obj.soup.points)
    if(!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      return internal::fail(Error_code::ERROR_NON_FINITE_COORDINATE, detail, "a point is not finite");
  return Error_code::OK;
}

} // namespace ReSy
