// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/field_io.h>

#include <ReSy/Atomic_file.h>

#include "internal/geometry.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>

namespace ReSy {

namespace {

/// Splits a stream into lines of whitespace-separated tokens, dropping `#` comments and blank lines.
class Token_lines
{
public:
  explicit Token_lines(std::istream& in)
    : m_in(in)
  {}
  bool next(std::vector<std::string>& tokens)
  {
    std::string line;
    while(std::getline(m_in, line)) {
      ++m_line;
      if(m_line == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) // a UTF-8 byte-order mark
        line.erase(0, 3);
      if(const auto hash = line.find('#'); hash != std::string::npos)
        line.erase(hash);
      std::istringstream words(line);
      tokens.clear();
      for(std::string w; words >> w;)
        tokens.push_back(w);
      if(!tokens.empty())
        return true;
    }
    return false;
  }
  std::size_t line() const { return m_line; }
  /// true when the last line ran into the end of the file without a newline (a cut-off file)
  bool last_line_cut() const { return m_in.eof(); }

private:
  std::istream& m_in;
  std::size_t m_line = 0;
};

bool parse_double(const std::string& s, double& x)
{
  if(s.empty())
    return false;
  char* end = nullptr;
  errno = 0;
  x = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno != ERANGE;
}

bool parse_long(const std::string& s, long& x)
{
  if(s.empty())
    return false;
  char* end = nullptr;
  errno = 0;
  x = std::strtol(s.c_str(), &end, 10);
  return end == s.c_str() + s.size() && errno != ERANGE;
}

std::string fingerprint_text(std::uint64_t h)
{
  static const char digits[] = "0123456789abcdef";
  std::string s(16, '0');
  for(int i = 15; i >= 0; --i, h >>= 4)
    s[static_cast<std::size_t>(i)] = digits[h & 15];
  return s;
}

bool parse_fingerprint(const std::string& s, std::uint64_t& h)
{
  if(s.size() != 16)
    return false;
  h = 0;
  for(char c : s) {
    const int d = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
    if(d < 0)
      return false;
    h = h << 4 | static_cast<std::uint64_t>(d);
  }
  return true;
}

Error_code fail(Error_detail& report, std::size_t line, Error_code code, const std::string& message)
{
  report.line = line;
  report.message = message;
  return code;
}

} // namespace

// ---- field files -------------------------------------------------------------------------------

std::uint64_t triangle_soup_fingerprint(const Triangle_soup& soup)
{
  std::uint64_t h = 0xcbf29ce484222325ull; // FNV-1a, 64 bits
  auto bytes = [&h](std::uint64_t value, int count) {
    for(int i = 0; i < count; ++i, value >>= 8) {
      h ^= value & 0xffu;
      h *= 0x100000001b3ull;
    }
  };
  bytes(soup.points.size(), 8);
  bytes(soup.triangles.size(), 8);
  for(const Triangle_indices& t : soup.triangles)
    for(std::uint32_t v : t)
      bytes(v, 4);
  return h;
}

Error_code write_reflection_field(std::ostream& out, const Reflection_field& field,
                                  const Singularity_report* singularities)
{
  if(field.is_empty())
    return Error_code::ERROR_INVALID_ARGUMENT;
  const Field_surface& surface = field.surface();
  out << "RESY_FIELD 2\n";
  out << "# N-ReSy field: one power representative u = z^N per vertex, in the vertex frame, then the\n";
  out << "# first of the N directions as a 3D unit vector. See doc/field_file_format.md.\n";
  out << "symmetry " << field.symmetry() << "\n";
  out << "frame " << Reflection_field::frame_convention << "\n";
  out << "vertices " << field.number_of_vertices() << "\n";
  out << "faces " << surface.number_of_faces() << "\n";
  out << "fingerprint " << fingerprint_text(triangle_soup_fingerprint(surface.soup())) << "\n";
  out << "values\n";
  for(std::uint32_t v = 0; v < field.number_of_vertices(); ++v) {
    const std::complex<double> u = field.representative(v);
    out << std::setprecision(17) << u.real() << ' ' << u.imag();
    Vector_3d d{0., 0., 0.};
    if(surface.is_used_vertex(v))
      d = surface.vertex_direction(v, field.first_direction_angle(v));
    out << std::setprecision(9) << ' ' << d[0] << ' ' << d[1] << ' ' << d[2] << '\n';
  }
  if(singularities) {
    out << "singularities " << singularities->singularities.size() << "\n";
    out << "# face index_numerator b0 b1 b2 x y z\n";
    for(const Singularity& s : singularities->singularities)
      out << s.face << ' ' << s.index_numerator << std::setprecision(9) << ' ' << s.barycentric[0] << ' '
          << s.barycentric[1] << ' ' << s.barycentric[2] << ' ' << s.position[0] << ' ' << s.position[1] << ' '
          << s.position[2] << '\n';
  }
  out << "end\n";
  return out ? Error_code::OK : Error_code::ERROR_CANNOT_WRITE_FILE;
}

Error_code write_reflection_field(const std::string& path, const Reflection_field& field,
                                  const Singularity_report* singularities)
{
  if(field.is_empty())
    return Error_code::ERROR_INVALID_ARGUMENT;
  Atomic_file file(path); // a failed write leaves the previous file, never a truncated one
  std::ofstream out(file.temporary_path());
  if(!out)
    return Error_code::ERROR_CANNOT_WRITE_FILE;
  const Error_code code = write_reflection_field(out, field, singularities);
  out.close();
  if(code != Error_code::OK)
    return code;
  return out ? file.commit() : Error_code::ERROR_CANNOT_WRITE_FILE;
}

Error_code read_reflection_field(std::istream& in, const std::shared_ptr<const Field_surface>& surface,
                                 Reflection_field& field, Error_detail& report, Field_file_info* info)
{
  report = Error_detail();
  if(!surface)
    return fail(report, 0, Error_code::ERROR_INVALID_ARGUMENT, "no surface to read the field for");
  Token_lines lines(in);
  std::vector<std::string> t;
  if(!lines.next(t) || t.size() != 2 || t[0] != "RESY_FIELD")
    return fail(report, lines.line(), Error_code::ERROR_MALFORMED_FILE, "expected the header 'RESY_FIELD 2'");
  if(t[1] != "1" && t[1] != "2")
    return fail(report, lines.line(), Error_code::ERROR_MALFORMED_FILE, "unsupported field format version " + t[1]);
  Field_file_info found;
  found.version = t[1] == "1" ? 1 : 2;
  long n = 0, vertices = -1, faces = -1;
  std::string frame;
  for(;;) {
    if(!lines.next(t))
      return fail(report, lines.line(), Error_code::ERROR_TRUNCATED_FILE, "the file ends before 'values'");
    if(t.size() == 1 && t[0] == "values")
      break;
    if(t.size() != 2)
      return fail(report, lines.line(), Error_code::ERROR_MALFORMED_FILE, "expected 'key value' or 'values'");
    if(t[0] == "frame") {
      frame = t[1];
      continue;
    }
    if(t[0] == "fingerprint") {
      if(!parse_fingerprint(t[1], found.fingerprint))
        return fail(report, lines.line(), Error_code::ERROR_MALFORMED_FILE,
                    "the fingerprint '" + t[1] + "' is not 16 lower-case hexadecimal digits");
      found.has_fingerprint = true;
      continue;
    }
    long value = 0;
    if(!parse_long(t[1], value))
      return fail(report, lines.line(), Error_code::ERROR_MALFORMED_FILE, "'" + t[1] + "' is not an integer");
    if(t[0] == "symmetry")
      n = value;
    else if(t[0] == "vertices")
      vertices = value;
    else if(t[0] == "faces")
      faces = value;
    else
      return fail(report, lines.line(), Error_code::ERROR_MALFORMED_FILE, "unknown key '" + t[0] + "'");
  }
  if(n < 1 || n > 360)
    return fail(report, lines.line(), Error_code::ERROR_MALFORMED_FILE, "missing or invalid 'symmetry' (1..360)");
  if(frame != Reflection_field::frame_convention)
    return fail(report, lines.line(), Error_code::ERROR_INVALID_ARGUMENT,
                "frame convention '" + frame + "' is not '" + Reflection_field::frame_convention + "'");
  if(vertices != static_cast<long>(surface->number_of_vertices()) ||
     faces != static_cast<long>(surface->number_of_faces()))
    return fail(report, lines.line(), Error_code::ERROR_INVALID_ARGUMENT,
                "the field is for a mesh with " + std::to_string(vertices) + " vertices and " + std::to_string(faces) +
                    " faces, not " + std::to_string(surface->number_of_vertices()) + " and " +
                    std::to_string(surface->number_of_faces()));
  if(found.version >= 2 && !found.has_fingerprint)
    return fail(report, lines.line(), Error_code::ERROR_MALFORMED_FILE, "a version-2 field file needs a 'fingerprint'");
  if(found.has_fingerprint) {
    const std::uint64_t here = triangle_soup_fingerprint(surface->soup());
    if(here != found.fingerprint)
      return fail(report, lines.line(), Error_code::ERROR_INVALID_ARGUMENT,
                  "the field belongs to other stored triangles: the counts match (" + std::to_string(vertices) +
                      " vertices, " + std::to_string(faces) +
                      " faces) but the fingerprint of the triangles and their vertex "
                      "orders is " +
                      fingerprint_text(found.fingerprint) + " in the file and " + fingerprint_text(here) +
                      " for this mesh (was the mesh re-saved, oriented or repaired after the field was computed?)");
  }
  std::vector<std::complex<double>> values(static_cast<std::size_t>(vertices));
  for(long v = 0; v < vertices; ++v) {
    if(!lines.next(t))
      return fail(report, lines.line(), Error_code::ERROR_TRUNCATED_FILE,
                  "the file ends after " + std::to_string(v) + " of " + std::to_string(vertices) + " values");
    if(t.size() != 2 && t.size() != 5)
      return fail(report, lines.line(),
                  lines.last_line_cut() ? Error_code::ERROR_TRUNCATED_FILE : Error_code::ERROR_MALFORMED_FILE,
                  "expected 're im' or 're im dx dy dz'");
    double x[5] = {0., 0., 0., 0., 0.};
    for(std::size_t k = 0; k < t.size(); ++k) {
      if(!parse_double(t[k], x[k]))
        return fail(report, lines.line(),
                    lines.last_line_cut() ? Error_code::ERROR_TRUNCATED_FILE : Error_code::ERROR_MALFORMED_FILE,
                    "'" + t[k] + "' is not a number");
      if(!std::isfinite(x[k]))
        return fail(report, lines.line(), Error_code::ERROR_NON_FINITE_COORDINATE, "non-finite value");
    }
    values[static_cast<std::size_t>(v)] = {x[0], x[1]};
  }
  // Optional trailer: the singularities (recomputed by readers, so only checked for shape) and 'end'.
  while(lines.next(t)) {
    if(t.size() == 1 && t[0] == "end")
      break;
    long count = 0;
    if(t.size() != 2 || t[0] != "singularities" || !parse_long(t[1], count) || count < 0)
      return fail(report, lines.line(), Error_code::ERROR_MALFORMED_FILE, "expected 'singularities K' or 'end'");
    for(long s = 0; s < count; ++s) {
      if(!lines.next(t))
        return fail(report, lines.line(), Error_code::ERROR_TRUNCATED_FILE, "the singularity list is cut short");
      if(t.size() != 8)
        return fail(report, lines.line(), Error_code::ERROR_MALFORMED_FILE, "expected 'face k b0 b1 b2 x y z'");
    }
  }
  field = Reflection_field(surface, static_cast<int>(n), std::move(values));
  if(info)
    *info = found;
  return Error_code::OK;
}

Error_code read_reflection_field(const std::string& path, const std::shared_ptr<const Field_surface>& surface,
                                 Reflection_field& field, Error_detail& report, Field_file_info* info)
{
  std::ifstream in(path);
  if(!in) {
    report = Error_detail();
    report.message = "cannot open the file";
    return Error_code::ERROR_CANNOT_OPEN_FILE;
  }
  return read_reflection_field(in, surface, field, report, info);
}

// ---- constraint files ----------------------------------------------------------------------------

namespace {

#define RESY_FIELD_IO_TRY(expression)                                                                                  \
  do {                                                                                                                 \
    if(const Error_code resy_code = (expression); resy_code != Error_code::OK)                                         \
      return resy_code;                                                                                                \
  } while(false)

/// one line of a constraint file: its tokens, the next one to read, and the error report
struct Constraint_line
{
  const std::vector<std::string>& t;
  std::size_t line;
  Error_detail& report;
  std::size_t at = 0;

  Error_code number(const char* what, double& x)
  {
    if(at >= t.size())
      return fail(report, line, Error_code::ERROR_MALFORMED_FILE, std::string("missing ") + what);
    if(!parse_double(t[at], x))
      return fail(report, line, Error_code::ERROR_MALFORMED_FILE,
                  std::string("expected a number for ") + what + ", got '" + t[at] + "'");
    if(!std::isfinite(x))
      return fail(report, line, Error_code::ERROR_NON_FINITE_COORDINATE, std::string(what) + " is not finite");
    ++at;
    return Error_code::OK;
  }
  Error_code integer(const char* what, long& x)
  {
    if(at >= t.size())
      return fail(report, line, Error_code::ERROR_MALFORMED_FILE, std::string("missing ") + what);
    if(!parse_long(t[at], x))
      return fail(report, line, Error_code::ERROR_MALFORMED_FILE,
                  std::string("expected an integer for ") + what + ", got '" + t[at] + "'");
    ++at;
    return Error_code::OK;
  }
  Error_code error(Error_code code, const std::string& message) { return fail(report, line, code, message); }
};

/// `face f b0 b1 b2`, `vertex v` or `point x y z` into `element.location`
Error_code read_location(Constraint_line& l, const Field_surface& surface, Design_element& element)
{
  if(l.at >= l.t.size())
    return l.error(Error_code::ERROR_MALFORMED_FILE, "missing location (face, vertex or point)");
  const std::string where = l.t[l.at++];
  if(where == "face") {
    long f = 0;
    RESY_FIELD_IO_TRY(l.integer("the face", f));
    if(f < 0 || f >= static_cast<long>(surface.number_of_faces()))
      return l.error(Error_code::ERROR_INDEX_OUT_OF_RANGE, "face " + std::to_string(f) +
                                                               " does not exist (the mesh has " +
                                                               std::to_string(surface.number_of_faces()) + ")");
    std::array<double, 3> b{};
    for(double& x : b)
      RESY_FIELD_IO_TRY(l.number("a barycentric coordinate", x));
    if(b[0] < 0 || b[1] < 0 || b[2] < 0 || !(b[0] + b[1] + b[2] > 0))
      return l.error(Error_code::ERROR_INVALID_ARGUMENT,
                     "barycentric coordinates must be non-negative with a positive sum");
    element.location = Surface_location::in_face(static_cast<std::uint32_t>(f), b);
  } else if(where == "vertex") {
    long v = 0;
    RESY_FIELD_IO_TRY(l.integer("the vertex", v));
    if(v < 0 || v >= static_cast<long>(surface.number_of_vertices()) ||
       !surface.is_used_vertex(static_cast<std::uint32_t>(v)))
      return l.error(Error_code::ERROR_INDEX_OUT_OF_RANGE,
                     "vertex " + std::to_string(v) + " is not a vertex of the mesh");
    element.location = Surface_location::at_vertex(static_cast<std::uint32_t>(v));
  } else if(where == "point") {
    Point_3d p{};
    for(double& x : p)
      RESY_FIELD_IO_TRY(l.number("a point coordinate", x));
    const std::uint32_t nearest = nearest_vertex(surface, p);
    if(nearest == Field_surface::invalid) // squared distances beyond the double range (or no vertex)
      return l.error(Error_code::ERROR_INVALID_ARGUMENT,
                     "no mesh vertex can be found nearest to the point: it is too far away from the mesh");
    element.location = Surface_location::at_vertex(nearest);
  } else
    return l.error(Error_code::ERROR_MALFORMED_FILE,
                   "unknown location '" + where + "' (expected face, vertex or point)");
  return Error_code::OK;
}

/// the options after the location (`direction`, `index`, `weight`, `rings`), checked for the element's kind
Error_code read_element_options(Constraint_line& l, Design_element& element)
{
  bool has_direction = false, has_index = false;
  while(l.at < l.t.size()) {
    const std::string key = l.t[l.at++];
    if(key == "direction") {
      for(double& x : element.direction)
        RESY_FIELD_IO_TRY(l.number("a direction component", x));
      has_direction = true;
    } else if(key == "index" && element.kind == Design_element_kind::SINGULAR) {
      long k = 0;
      RESY_FIELD_IO_TRY(l.integer("the index numerator k", k));
      if(k == 0 || k < -1000 || k > 1000)
        return l.error(Error_code::ERROR_INVALID_ARGUMENT, "the index numerator k must be nonzero (|k| <= 1000)");
      element.index_numerator = static_cast<int>(k);
      has_index = true;
    } else if(key == "weight") {
      RESY_FIELD_IO_TRY(l.number("the weight", element.weight));
      if(element.weight < 0)
        return l.error(Error_code::ERROR_INVALID_ARGUMENT, "the weight must be non-negative (0 = hard)");
    } else if(key == "rings") {
      long r = 0;
      RESY_FIELD_IO_TRY(l.integer("the number of rings", r));
      if(r < 0 || r > 16)
        return l.error(Error_code::ERROR_INVALID_ARGUMENT, "rings must be between 0 and 16");
      element.rings = static_cast<int>(r);
    } else
      return l.error(Error_code::ERROR_MALFORMED_FILE, "unknown option '" + key + "'");
  }
  if(element.kind == Design_element_kind::REGULAR && (!has_direction || !(internal::norm(element.direction) > 0.)))
    return l.error(Error_code::ERROR_INVALID_ARGUMENT, "a regular element needs 'direction dx dy dz' (nonzero)");
  if(element.kind == Design_element_kind::SINGULAR && !has_index)
    return l.error(Error_code::ERROR_MALFORMED_FILE, "a singular element needs 'index k'");
  return Error_code::OK;
}

} // namespace

Error_code read_design_elements(std::istream& in, const Field_surface& surface, std::vector<Design_element>& elements,
                                int& symmetry, Error_detail& report)
{
  report = Error_detail();
  elements.clear();
  symmetry = 0;
  Token_lines lines(in);
  std::vector<std::string> t;
  while(lines.next(t)) {
    Constraint_line l{t, lines.line(), report};
    const std::string keyword = t[l.at++];
    if(keyword == "symmetry") {
      long n = 0;
      RESY_FIELD_IO_TRY(l.integer("the symmetry order", n));
      if(n < 1 || n > 360)
        return l.error(Error_code::ERROR_INVALID_ARGUMENT, "the symmetry order must be between 1 and 360");
      if(l.at != t.size())
        return l.error(Error_code::ERROR_MALFORMED_FILE, "unexpected '" + t[l.at] + "'");
      symmetry = static_cast<int>(n);
      continue;
    }
    if(keyword != "regular" && keyword != "singular")
      return l.error(Error_code::ERROR_MALFORMED_FILE,
                     "unknown keyword '" + keyword + "' (expected 'regular', 'singular' or 'symmetry')");
    Design_element element;
    element.kind = keyword == "regular" ? Design_element_kind::REGULAR : Design_element_kind::SINGULAR;
    RESY_FIELD_IO_TRY(read_location(l, surface, element));
    RESY_FIELD_IO_TRY(read_element_options(l, element));
    elements.push_back(element);
  }
  return Error_code::OK;
}
#undef RESY_FIELD_IO_TRY

Error_code read_design_elements(const std::string& path, const Field_surface& surface,
                                std::vector<Design_element>& elements, int& symmetry, Error_detail& report)
{
  std::ifstream in(path);
  if(!in) {
    report = Error_detail();
    report.message = "cannot open the file";
    return Error_code::ERROR_CANNOT_OPEN_FILE;
  }
  return read_design_elements(in, surface, elements, symmetry, report);
}

Error_code write_design_elements(std::ostream& out, const std::vector<Design_element>& elements, int symmetry)
{
  out << "# ReSy design elements (doc/field_file_format.md)\n";
  if(symmetry > 0)
    out << "symmetry " << symmetry << "\n";
  out << std::setprecision(17);
  for(const Design_element& e : elements) {
    out << (e.kind == Design_element_kind::REGULAR ? "regular" : "singular");
    if(e.location.kind == Surface_location::Kind::FACE)
      out << " face " << e.location.index << ' ' << e.location.barycentric[0] << ' ' << e.location.barycentric[1] << ' '
          << e.location.barycentric[2];
    else
      out << " vertex " << e.location.index;
    if(e.kind == Design_element_kind::SINGULAR)
      out << " index " << e.index_numerator;
    if(e.kind == Design_element_kind::REGULAR || internal::norm(e.direction) > 0.)
      out << " direction " << e.direction[0] << ' ' << e.direction[1] << ' ' << e.direction[2];
    if(e.weight != 0.)
      out << " weight " << e.weight;
    if(e.rings >= 0)
      out << " rings " << e.rings;
    out << '\n';
  }
  return out ? Error_code::OK : Error_code::ERROR_CANNOT_WRITE_FILE;
}

// ---- glyphs ---------------------------------------------------------------------------------------

Error_code write_field_glyphs(const std::string& path, const Reflection_field& field, double length_fraction)
{
  if(field.is_empty())
    return Error_code::ERROR_INVALID_ARGUMENT;
  auto ends_with = [&](const char* suffix) {
    const std::string s(suffix);
    if(path.size() < s.size())
      return false;
    for(std::size_t k = 0; k < s.size(); ++k)
      if(std::tolower(static_cast<unsigned char>(path[path.size() - s.size() + k])) != s[k])
        return false;
    return true;
  };
  const bool obj = ends_with(".obj"), ply = ends_with(".ply");
  if(!obj && !ply)
    return Error_code::ERROR_UNKNOWN_FORMAT;
  const Field_surface& surface = field.surface();
  const double length = length_fraction * surface.mean_edge_length();
  std::vector<Point_3d> points;
  for(std::uint32_t v = 0; v < field.number_of_vertices(); ++v) {
    if(!surface.is_used_vertex(v) || field.representative(v) == std::complex<double>(0., 0.))
      continue;
    const Point_3d& p = surface.soup().points[v];
    for(const Vector_3d& d : field.member_directions(v)) {
      points.push_back(p);
      points.push_back(internal::add(p, internal::scale(d, length)));
    }
  }
  Atomic_file file(path);
  std::ofstream out(file.temporary_path());
  if(!out)
    return Error_code::ERROR_CANNOT_WRITE_FILE;
  out << std::setprecision(9);
  if(obj) {
    out << "# ReSy field glyphs: N segments per vertex, symmetry " << field.symmetry() << "\n";
    for(const Point_3d& p : points)
      out << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    for(std::size_t k = 0; k < points.size(); k += 2)
      out << "l " << k + 1 << ' ' << k + 2 << '\n';
  } else {
    out << "ply\nformat ascii 1.0\ncomment ReSy field glyphs, symmetry " << field.symmetry() << "\n";
    out << "element vertex " << points.size() << "\nproperty double x\nproperty double y\nproperty double z\n";
    out << "element edge " << points.size() / 2 << "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
    for(const Point_3d& p : points)
      out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    for(std::size_t k = 0; k < points.size(); k += 2)
      out << k << ' ' << k + 1 << '\n';
  }
  out.close();
  return out ? file.commit() : Error_code::ERROR_CANNOT_WRITE_FILE;
}

} // namespace ReSy
