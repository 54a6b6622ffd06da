// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_IO_INTERNAL_READ_SUPPORT_H
#define RESY_IO_INTERNAL_READ_SUPPORT_H

// Shared machinery of the soup readers: failures, a bounds-checked text cursor, number parsing and
// the builder that validates and triangulates polygons. Not API.

#include <ReSy/Error_code.h>
#include <ReSy/IO/read_triangle_soup.h>
#include <ReSy/Triangle_soup.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ReSy {
namespace internal {

/// thrown by the format readers and caught by `read_triangle_soup_from_buffer()`; a parser that
/// can fail at any token is much shorter with one early exit than with a code on every return
struct Read_failure
{
  Error_code code;
  std::size_t line; // 1-based for text formats, 0 otherwise
  std::string message;
};

[[noreturn]] void throw_read_failure(Error_code code, std::size_t line, std::string message);

/// the number of bytes of a UTF-8 byte-order mark at the start of [data, data + size) (0 or 3);
/// throws `ERROR_MALFORMED_FILE` for a UTF-16 mark, which no ReSy text format allows
std::size_t byte_order_mark_size(const char* data, std::size_t size);

/// `'token'` for a message: at most 40 characters, control and non-ASCII bytes shown as '?'
std::string quoted(const char* first, const char* last);

enum class Number_status
{
  OK,
  MALFORMED,
  NON_FINITE,  ///< NaN, infinity, or a finite text whose value overflows a double
  OUT_OF_RANGE ///< an integer that does not fit
};

/// parses the whole of [first, last) as a decimal floating-point number (optional sign; "nan"/"inf"
/// give `NON_FINITE`; values below the smallest subnormal round to zero, as strtod does)
Number_status parse_double(const char* first, const char* last, double& value);

/// parses the whole of [first, last) as a decimal integer without sign
inline Number_status parse_unsigned(const char* first, const char* last, std::uint64_t& value)
{
  if(first == last)
    return Number_status::MALFORMED;
  std::uint64_t v = 0;
  for(const char* p = first; p != last; ++p) {
    const unsigned d = static_cast<unsigned char>(*p) - unsigned('0');
    if(d > 9)
      return Number_status::MALFORMED;
    if(v > (UINT64_MAX - d) / 10) {
      // keep scanning so that "123x" with many digits is still called malformed
      for(++p; p != last; ++p)
        if(static_cast<unsigned>(static_cast<unsigned char>(*p) - unsigned('0')) > 9)
          return Number_status::MALFORMED;
      return Number_status::OUT_OF_RANGE;
    }
    v = v * 10 + d;
  }
  value = v;
  return Number_status::OK;
}

/// parses the whole of [first, last) as a decimal integer with optional sign; `negative` tells the
/// sign apart from the magnitude so that "-0" and huge negative values can be reported as such
inline Number_status parse_signed(const char* first, const char* last, bool& negative, std::uint64_t& magnitude)
{
  negative = false;
  if(first != last && (*first == '-' || *first == '+')) {
    negative = *first == '-';
    ++first;
  }
  return parse_unsigned(first, last, magnitude);
}

/// character classes of the text formats
enum Char_class : unsigned char
{
  CHAR_TOKEN = 0,
  CHAR_BLANK = 1,  // space, tab, vertical tab, form feed
  CHAR_EOL = 2,    // '\n' or '\r' (a "\r\n" pair counts as one line end)
  CHAR_COMMENT = 3 // '#', only where the format has comments
};

struct Char_table
{
  std::array<unsigned char, 256> classes{};
  constexpr explicit Char_table(bool hash_comments)
  {
    classes[static_cast<unsigned char>(' ')] = CHAR_BLANK;
    classes[static_cast<unsigned char>('\t')] = CHAR_BLANK;
    classes[static_cast<unsigned char>('\v')] = CHAR_BLANK;
    classes[static_cast<unsigned char>('\f')] = CHAR_BLANK;
    classes[static_cast<unsigned char>('\n')] = CHAR_EOL;
    classes[static_cast<unsigned char>('\r')] = CHAR_EOL;
    if(hash_comments)
      classes[static_cast<unsigned char>('#')] = CHAR_COMMENT;
  }
};

/// A forward cursor over a text buffer that never reads outside [first, last) and counts lines.
class Text_cursor
{
public:
  /// `first_line` is the number of the line at `first` (PLY bodies start after the header)
  Text_cursor(const char* first, const char* last, bool hash_comments, std::size_t first_line = 1)
    : m_p(first)
    , m_end(last)
    , m_classes(hash_comments ? s_with_comments.classes.data() : s_without_comments.classes.data())
    , m_line(first_line)
  {}

  bool at_end() const { return m_p == m_end; }
  std::size_t line() const { return m_line; }
  const char* position() const { return m_p; }
  std::size_t remaining() const { return static_cast<std::size_t>(m_end - m_p); }

  /// skips blanks and a comment, staying on the current line
  void skip_blanks()
  {
    while(m_p != m_end) {
      const unsigned char k = char_class(*m_p);
      if(k == CHAR_BLANK)
        ++m_p;
      else if(k == CHAR_COMMENT) {
        while(m_p != m_end && char_class(*m_p) != CHAR_EOL)
          ++m_p;
      } else
        return;
    }
  }

  /// true at the end of the buffer or of the current line (call after `skip_blanks()`)
  bool at_line_end() const { return m_p == m_end || char_class(*m_p) == CHAR_EOL; }

  /// moves to the start of the next line, discarding the rest of the current one
  void skip_line()
  {
    while(m_p != m_end && char_class(*m_p) != CHAR_EOL)
      ++m_p;
    consume_line_end();
  }

  /// skips blanks, comments and line ends
  void skip_whitespace()
  {
    for(;;) {
      skip_blanks();
      if(m_p == m_end || char_class(*m_p) != CHAR_EOL)
        return;
      consume_line_end();
    }
  }

  /// the next token on the current line, or an empty range at the end of the line
  bool token_on_line(const char*& first, const char*& last)
  {
    skip_blanks();
    first = m_p;
    while(m_p != m_end && char_class(*m_p) == CHAR_TOKEN)
      ++m_p;
    last = m_p;
    return first != last;
  }

  /// the next token, crossing lines; an empty range at the end of the buffer
  bool token(const char*& first, const char*& last)
  {
    skip_whitespace();
    return token_on_line(first, last);
  }

private:
  unsigned char char_class(char c) const { return m_classes[static_cast<unsigned char>(c)]; }
  void consume_line_end()
  {
    if(m_p == m_end)
      return;
    if(*m_p == '\r' && m_p + 1 != m_end && m_p[1] == '\n')
      ++m_p;
    ++m_p;
    ++m_line;
  }

  static constexpr Char_table s_with_comments{true};
  static constexpr Char_table s_without_comments{false};

  const char* m_p;
  const char* m_end;
  const unsigned char* m_classes;
  std::size_t m_line;
};

/*
 * Collects points and polygons into a soup: checks coordinates, counts and indices, rejects or drops
 * degenerate polygons, and triangulates larger ones without changing their vertex order.
 * Polygons whose vertices are not all known yet (OBJ forward references, PLY files that store faces
 * before vertices) are kept aside, in order, and processed by `finish()`.
 */
class Soup_builder
{
public:
  Soup_builder(Triangle_soup& soup, Read_report& report, const Read_options& options);

  /// counts what follows the declared records in a text body: the non-blank, non-comment lines
  void count_trailing_lines(Text_cursor& cursor);

  /// the bounds of the options, with vertices also limited to what 32-bit indices address
  std::size_t max_vertices() const { return m_max_vertices; }
  std::size_t max_faces() const { return m_max_faces; }

  /// when false, an index beyond the points read so far is an error at once (OFF, STL)
  void set_deferral_allowed(bool allowed) { m_deferral_allowed = allowed; }

  void reserve(std::size_t points, std::size_t triangles);

  std::size_t number_of_points() const { return m_soup.points.size(); }
  Triangle_soup& soup() { return m_soup; }
  Read_report& report() { return m_report; }

  void add_point(double x, double y, double z, std::size_t line)
  {
    if(!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z)))
      fail_non_finite(line);
    if(m_soup.points.size() == m_max_vertices)
      fail_too_many_points(line);
    m_soup.points.push_back({x, y, z});
  }

  /// a polygon of vertex indices (0-based) as stored; `line` is 0 for binary formats
  void add_polygon(const std::uint32_t* vertices, std::size_t n, std::size_t line);

  /// processes the polygons kept aside and checks that the soup has a triangle
  void finish();

private:
  // `ordinal` is the 0-based number of the polygon in the file, for messages
  void process(const std::uint32_t* vertices, std::size_t n, std::size_t line, std::size_t ordinal);
  [[noreturn]] void fail_non_finite(std::size_t line) const;
  [[noreturn]] void fail_too_many_points(std::size_t line) const;

  Triangle_soup& m_soup;
  Read_report& m_report;
  bool m_drop_degenerate;
  bool m_keep_repeated_triangles;
  std::size_t m_max_vertices;
  std::size_t m_max_faces;
  bool m_deferral_allowed = false;
  std::size_t m_polygons_seen = 0;
  // polygons kept aside: their indices back to back, their sizes and lines
  std::vector<std::uint32_t> m_deferred_indices;
  std::vector<std::size_t> m_deferred_sizes;
  std::vector<std::size_t> m_deferred_lines;
  std::size_t m_first_deferred_polygon = 0;
  std::vector<std::uint32_t> m_scratch;
};

// The format readers. Each throws `Read_failure` and leaves the result in the builder.
void read_off(const char* data, std::size_t size, Soup_builder& builder);
void read_obj(const char* data, std::size_t size, Soup_builder& builder);
/// reads the header and returns the flavour found there
void read_ply(const char* data, std::size_t size, Soup_builder& builder, Mesh_format& format);
/// `allow_ascii` false forces the binary layout; otherwise the content decides
void read_stl(const char* data, std::size_t size, Soup_builder& builder, bool allow_ascii, Mesh_format& format);

} // namespace internal
} // namespace ReSy

#endif // RESY_IO_INTERNAL_READ_SUPPORT_H
