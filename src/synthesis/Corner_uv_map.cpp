// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/synthesis/Corner_uv_map.h>

#include "internal/geometry.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

namespace ReSy {

namespace {

std::int64_t floor_div(std::int64_t p, std::int64_t q) { return p >= 0 ? p / q : -((-p + q - 1) / q); }

using Lattice = std::array<std::int64_t, 2>;
__extension__ typedef __int128 Int128;

Lattice apply_matrix(const std::array<int, 4>& m, const Lattice& x)
{
  return {m[0] * x[0] + m[1] * x[1], m[2] * x[0] + m[3] * x[1]};
}

/// the exact orientation of three lattice points (the lattice basis of N = 6 has positive
/// determinant √3/2, so orientation in lattice coordinates is orientation in the plane)
int orientation(const Lattice& a, const Lattice& b, const Lattice& c)
{
  const Int128 d = static_cast<Int128>(b[0] - a[0]) * (c[1] - a[1]) - static_cast<Int128>(b[1] - a[1]) * (c[0] - a[0]);
  return d > 0 ? 1 : (d < 0 ? -1 : 0);
}

} // namespace

std::array<double, 2> Corner_uv_map::corner_lattice(std::uint32_t c) const
{
  return {std::ldexp(static_cast<double>(corner_numerator[c][0]), -quantization_bits),
          std::ldexp(static_cast<double>(corner_numerator[c][1]), -quantization_bits)};
}

std::array<std::array<double, 2>, 3> Corner_uv_map::reduced_face_lattice(std::uint32_t f) const
{
  const std::int64_t unit = std::int64_t(1) << quantization_bits;
  const Lattice& x0 = corner_numerator[3 * f];
  const Lattice shift{floor_div(x0[0], unit) * unit, floor_div(x0[1], unit) * unit};
  std::array<std::array<double, 2>, 3> out;
  for(int k = 0; k < 3; ++k)
    for(int d = 0; d < 2; ++d)
      out[k][d] = std::ldexp(static_cast<double>(corner_numerator[3 * f + k][d] - shift[d]), -quantization_bits);
  return out;
}

std::array<double, 2> lattice_to_plane(const std::array<double, 2>& x, int n)
{
  if(n == 6)
    return {x[0] + 0.5 * x[1], 0.5 * std::sqrt(3.) * x[1]};
  return x;
}

Corner_uv_map corner_uv_map(const Seamless_map& map)
{
  Corner_uv_map out;
  out.n = map.n;
  out.quantization_bits = Seamless_map::quantization_bits;
  out.section = map.cut.section;
  out.corner_numerator = map.corner_numerator;
  return out;
}

Error_code check_corner_uv_map(const Surface& surface, const Corner_uv_map& map, Uv_map_check& check,
                               Error_detail* detail)
{
  check = Uv_map_check();
  const std::size_t F = surface.number_of_faces();
  if(map.n != 4 && map.n != 6)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the map has N = " + std::to_string(map.n) + " (4 or 6 expected)");
  if(map.corner_numerator.size() != 3 * F || map.section.size() != F)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the map has " + std::to_string(map.corner_numerator.size() / 3) + " faces, the surface " +
                              std::to_string(F));
  if(map.quantization_bits < 0 || map.quantization_bits > 40)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "quantization bits out of [0, 40]");
  if(const Error_code code = surface.check(Surface_requirements::manifold(), detail); code != Error_code::OK)
    return code;
  // Values must stay far from overflow in the products below (|L| ≤ 1 entrywise, sums of two).
  for(const auto& x : map.corner_numerator)
    if(std::llabs(x[0]) > (std::int64_t(1) << 60) || std::llabs(x[1]) > (std::int64_t(1) << 60))
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "a corner value is too large");
  const Soup_connectivity& connectivity = surface.connectivity();
  const std::int64_t unit = std::int64_t(1) << map.quantization_bits;
  check.seamless = true;
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
    if(connectivity.edge_degree(e) != 2)
      continue;
    ++check.interior_edges;
    const std::uint32_t s = connectivity.sides_begin(e)[0], o = connectivity.sides_begin(e)[1];
    // corners of f and g at the two ends of the edge (the edge's first and second vertex)
    const std::uint32_t a = connectivity.edge_vertices(e).first;
    auto corner_at = [&](std::uint32_t side, std::uint32_t vertex) {
      const std::uint32_t tail = side, head = 3 * (side / 3) + (side % 3 + 1) % 3;
      return surface.corner_vertex(tail) == vertex ? tail : head;
    };
    const std::uint32_t b = connectivity.edge_vertices(e).second;
    const Lattice& fa = map.corner_numerator[corner_at(s, a)];
    const Lattice& fb = map.corner_numerator[corner_at(s, b)];
    const Lattice& ga = map.corner_numerator[corner_at(o, a)];
    const Lattice& gb = map.corner_numerator[corner_at(o, b)];
    const bool seam = map.section.is_seam_edge(connectivity, e);
    check.seam_edges += seam ? 1 : 0;
    const Lattice df{fb[0] - fa[0], fb[1] - fa[1]}, dg{gb[0] - ga[0], gb[1] - ga[1]};
    if((df[0] == 0 && df[1] == 0) || (dg[0] == 0 && dg[1] == 0))
      ++check.degenerate_edges;
    bool found = false, identity = false, reflects = false;
    for(int l = 0; l < 2 && !found; ++l) {
      if((l == 1) != seam)
        continue; // the transition must reflect exactly on the seam
      for(int m = 0; m < map.n && !found; ++m) {
        const std::array<int, 4> L = transition_matrix(Dihedral_element{m, l}, map.n);
        const Lattice ldf = apply_matrix(L, df);
        if(ldf != dg)
          continue;
        const Lattice la = apply_matrix(L, fa);
        const Lattice t{ga[0] - la[0], ga[1] - la[1]};
        if(t[0] % unit != 0 || t[1] % unit != 0)
          continue;
        found = true;
        identity = m == 0 && l == 0 && t[0] == 0 && t[1] == 0;
        reflects = l == 1;
      }
    }
    if(!found) {
      if(check.seamless)
        check.first_bad_edge = e;
      check.seamless = false;
      continue;
    }
    check.cut_edges += identity ? 0 : 1;
    check.reflection_transitions += reflects ? 1 : 0;
  }
  for(std::uint32_t f = 0; f < F; ++f) {
    const bool r = map.section.is_reversed(f);
    const Lattice& x0 = map.corner_numerator[3 * f];
    const Lattice& x1 = map.corner_numerator[r ? 3 * f + 2 : 3 * f + 1];
    const Lattice& x2 = map.corner_numerator[r ? 3 * f + 1 : 3 * f + 2];
    check.flipped_triangles += orientation(x0, x1, x2) < 0 ? 1 : 0;
  }
  return Error_code::OK;
}

// ---- reading the OBJ of write_param_obj() -----------------------------------------------------

namespace {

struct Obj_failure
{
  Error_code code;
  std::size_t line;
  std::string message;
};

[[noreturn]] void refuse(Error_code code, std::size_t line, const std::string& message)
{
  throw Obj_failure{code, line, message};
}

double number(const std::string& token, std::size_t line)
{
  if(token.empty() || token.size() > 64)
    refuse(Error_code::ERROR_MALFORMED_FILE, line, "malformed number");
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(token.c_str(), &end);
  if(end != token.c_str() + token.size())
    refuse(Error_code::ERROR_MALFORMED_FILE, line, "malformed number '" + token.substr(0, 40) + "'");
  if(!std::isfinite(v) || errno == ERANGE)
    refuse(Error_code::ERROR_NON_FINITE_COORDINATE, line, "non-finite number '" + token.substr(0, 40) + "'");
  return v;
}

std::uint64_t index(const std::string& token, std::size_t line)
{
  if(token.empty() || token.size() > 18 || token.find_first_not_of("0123456789") != std::string::npos)
    refuse(Error_code::ERROR_MALFORMED_FILE, line, "malformed index '" + token.substr(0, 40) + "'");
  return std::strtoull(token.c_str(), nullptr, 10);
}

/// the lattice numerators of a `vt` value (N = 4: exact dyadic; N = 6: recovered and checked)
Lattice lattice_of(double x, double y, int n, std::size_t line)
{
  const double unit = std::ldexp(1., Seamless_map::quantization_bits);
  const double limit = std::ldexp(1., 52);
  double a = x, b = y;
  if(n == 6) {
    b = 2. * y / std::sqrt(3.);
    a = x - 0.5 * b;
  }
  const double na = std::round(a * unit), nb = std::round(b * unit);
  if(!(std::fabs(na) < limit && std::fabs(nb) < limit))
    refuse(Error_code::ERROR_MALFORMED_FILE, line, "vt value too large for the lattice");
  const Lattice out{static_cast<std::int64_t>(na), static_cast<std::int64_t>(nb)};
  if(n == 4) {
    if(na != a * unit || nb != b * unit)
      refuse(Error_code::ERROR_MALFORMED_FILE, line, "vt is not a multiple of 2^-20 (not written by resy param)");
  } else {
    const std::array<double, 2> p = lattice_to_plane(
        {std::ldexp(static_cast<double>(out[0]), -20), std::ldexp(static_cast<double>(out[1]), -20)}, 6);
    const double tolerance = 1e-9 * std::max(1., std::max(std::fabs(x), std::fabs(y)));
    if(std::fabs(p[0] - x) > tolerance || std::fabs(p[1] - y) > tolerance)
      refuse(Error_code::ERROR_MALFORMED_FILE, line,
             "vt is not a lattice value of Z[w] times 2^-20 (not written by resy param)");
  }
  return out;
}

void parse_header(const std::string& text, std::size_t line, Param_obj_info& info)
{
  const std::string key = "# resy param: seamless integer-grid map, N = ";
  if(text.compare(0, key.size(), key) != 0)
    refuse(Error_code::ERROR_MALFORMED_FILE, line,
           "not a map written by resy param (first line must start with '" + key + "')");
  std::istringstream in(text.substr(key.size()));
  std::string n_text, comma_scale, scale_text;
  in >> n_text >> comma_scale >> scale_text;
  if(n_text != "4," && n_text != "6,")
    refuse(Error_code::ERROR_MALFORMED_FILE, line, "N must be 4 or 6");
  if(comma_scale != "scale")
    refuse(Error_code::ERROR_MALFORMED_FILE, line, "missing scale");
  info.n = n_text[0] - '0';
  info.scale = number(scale_text, line);
}

void read_stream(std::istream& in, Triangle_soup& soup, Corner_uv_map& map, Param_obj_info& info)
{
  constexpr std::size_t max_elements = std::size_t(1) << 28;
  std::string text, section_bits;
  std::size_t line = 0;
  bool header = false;
  while(std::getline(in, text)) {
    ++line;
    if(!text.empty() && text.back() == '\r')
      text.pop_back();
    if(text.size() > 4096)
      refuse(Error_code::ERROR_MALFORMED_FILE, line, "line too long");
    if(!header) {
      parse_header(text, line, info);
      map.n = info.n;
      header = true;
      continue;
    }
    if(text.compare(0, 10, "# section ") == 0) {
      const std::string bits = text.substr(10);
      if(bits.empty() || bits.find_first_not_of("01") != std::string::npos)
        refuse(Error_code::ERROR_MALFORMED_FILE, line, "malformed section bits");
      section_bits += bits;
      if(section_bits.size() > max_elements)
        refuse(Error_code::ERROR_SIZE_LIMIT, line, "too many section bits");
      continue;
    }
    if(text.empty() || text[0] == '#')
      continue;
    std::istringstream tokens(text);
    std::string kind, t[3];
    tokens >> kind >> t[0] >> t[1];
    if(kind == "v") {
      tokens >> t[2];
      soup.points.push_back({number(t[0], line), number(t[1], line), number(t[2], line)});
      if(soup.points.size() > max_elements)
        refuse(Error_code::ERROR_SIZE_LIMIT, line, "too many vertices");
    } else if(kind == "vt") {
      map.corner_numerator.push_back(lattice_of(number(t[0], line), number(t[1], line), map.n, line));
      if(map.corner_numerator.size() > 3 * max_elements)
        refuse(Error_code::ERROR_SIZE_LIMIT, line, "too many texture coordinates");
    } else if(kind == "f") {
      tokens >> t[2];
      Triangle_indices tri{};
      const std::size_t f = soup.triangles.size();
      for(int k = 0; k < 3; ++k) {
        const std::size_t slash = t[k].find('/');
        if(slash == std::string::npos)
          refuse(Error_code::ERROR_MALFORMED_FILE, line, "a face corner without texture index");
        const std::uint64_t v = index(t[k].substr(0, slash), line), vt = index(t[k].substr(slash + 1), line);
        if(v == 0 || v > soup.points.size())
          refuse(Error_code::ERROR_INDEX_OUT_OF_RANGE, line, "vertex index out of range");
        if(vt != 3 * f + k + 1)
          refuse(Error_code::ERROR_MALFORMED_FILE, line,
                 "texture index is not the corner 3f+k+1 (not written by resy param)");
        tri[k] = static_cast<std::uint32_t>(v - 1);
      }
      std::string extra;
      if(tokens >> extra)
        refuse(Error_code::ERROR_MALFORMED_FILE, line, "only triangles are expected");
      soup.triangles.push_back(tri);
      if(soup.triangles.size() > max_elements)
        refuse(Error_code::ERROR_SIZE_LIMIT, line, "too many faces");
    } else {
      refuse(Error_code::ERROR_MALFORMED_FILE, line, "unexpected record '" + kind.substr(0, 20) + "'");
    }
  }
  if(!header)
    refuse(Error_code::ERROR_MALFORMED_FILE, 0, "empty file");
  const std::size_t F = soup.triangles.size();
  if(map.corner_numerator.size() != 3 * F)
    refuse(Error_code::ERROR_MALFORMED_FILE, 0,
           "expected one vt per corner (" + std::to_string(3 * F) + "), found " +
               std::to_string(map.corner_numerator.size()));
  if(section_bits.size() != F)
    refuse(Error_code::ERROR_MALFORMED_FILE, 0,
           "expected one section bit per face (" + std::to_string(F) + "), found " +
               std::to_string(section_bits.size()));
  map.section = Section(F);
  for(std::uint32_t f = 0; f < F; ++f)
    map.section.set_reversed(f, section_bits[f] == '1');
}

} // namespace

Error_code read_param_obj(const std::string& path, Triangle_soup& soup, Corner_uv_map& map, Param_obj_info& info,
                          Error_detail* detail)
{
  soup = Triangle_soup();
  map = Corner_uv_map();
  info = Param_obj_info();
  std::ifstream in(path, std::ios::binary);
  if(!in)
    return internal::fail(Error_code::ERROR_CANNOT_OPEN_FILE, detail, "cannot open the file");
  try {
    read_stream(in, soup, map, info);
  } catch(const Obj_failure& failure) {
    soup = Triangle_soup();
    map = Corner_uv_map();
    return internal::fail(failure.code, detail, failure.message, failure.line);
  }
  map.quantization_bits = Seamless_map::quantization_bits;
  info.vertices = soup.points.size();
  info.faces = soup.triangles.size();
  return Error_code::OK;
}

} // namespace ReSy
