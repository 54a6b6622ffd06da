// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "IO/read_support.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace ReSy {
namespace internal {

namespace {

// [ST][C][N][4][n]OFF as in Geomview; only 3D variants are read, their extra columns ignored
void check_off_keyword(const char* first, const char* last, std::size_t line)
{
  const std::string keyword(first, last);
  const std::size_t length = keyword.size();
  if(length < 3 || keyword.compare(length - 3, 3, "OFF") != 0)
    throw_read_failure(Error_code::ERROR_MALFORMED_FILE, line,
                       "missing OFF header (found " + quoted(first, last) + ")");
  std::string prefix = keyword.substr(0, length - 3);
  auto take = [&prefix](const char* part) {
    const std::string p(part);
    if(prefix.compare(0, p.size(), p) == 0)
      prefix.erase(0, p.size());
  };
  take("ST");
  take("C");
  take("N");
  if(prefix == "4" || prefix == "n" || prefix == "4n")
    throw_read_failure(Error_code::ERROR_MALFORMED_FILE, line,
                       "only 3-dimensional OFF is supported, not " + quoted(first, last));
  if(!prefix.empty())
    throw_read_failure(Error_code::ERROR_MALFORMED_FILE, line, "unknown OFF header " + quoted(first, last));
}

std::uint64_t parse_count(const char* first, const char* last, const char* what, std::size_t line)
{
  std::uint64_t value = 0;
  switch(parse_unsigned(first, last, value)) {
  case Number_status::OK: return value;
  case Number_status::OUT_OF_RANGE:
    throw_read_failure(Error_code::ERROR_SIZE_LIMIT, line,
                       std::string("the ") + what + " " + quoted(first, last) + " is too large");
  default:
    throw_read_failure(Error_code::ERROR_MALFORMED_FILE, line,
                       std::string("malformed ") + what + " " + quoted(first, last));
  }
}

/// The first record line with more values than its record uses (colours, normals, or, in a file with
/// several records on a line, the next records): named when the file then ends too early.
struct Crowded_line
{
  std::size_t line = 0;
  std::size_t values = 0;

  /// counts what is left on the line after a record of `used` values (call before `skip_line()`)
  void check(Text_cursor& cursor, std::size_t line_number, std::size_t used)
  {
    if(line != 0)
      return;
    const char* first = nullptr;
    const char* last = nullptr;
    std::size_t extra = 0;
    while(cursor.token_on_line(first, last))
      ++extra;
    if(extra >= 3) { // fewer cannot hold another record
      line = line_number;
      values = used + extra;
    }
  }
  std::string hint() const
  {
    if(line == 0)
      return std::string();
    return " (line " + std::to_string(line) + " holds " + std::to_string(values) +
           " values: OFF needs each vertex and each face on its own line)";
  }
};

} // namespace

void read_off(const char* data, std::size_t size, Soup_builder& builder)
{
  Crowded_line crowded;
  Text_cursor cursor(data, data + size, true);
  const char* first = nullptr;
  const char* last = nullptr;
  if(!cursor.token(first, last))
    throw_read_failure(Error_code::ERROR_MALFORMED_FILE, cursor.line(), "empty file: missing OFF header");
  check_off_keyword(first, last, cursor.line());

  // the counts may follow the keyword on its line ("OFF 8 6 12")
  std::uint64_t counts[2] = {0, 0};
  const char* const what[2] = {"vertex count", "face count"};
  for(int k = 0; k < 2; ++k) {
    if(!cursor.token(first, last))
      throw_read_failure(Error_code::ERROR_TRUNCATED_FILE, cursor.line(),
                         "the file ends before the vertex and face counts");
    if(k == 0 && std::string(first, last) == "BINARY")
      throw_read_failure(Error_code::ERROR_MALFORMED_FILE, cursor.line(), "binary OFF is not supported");
    counts[k] = parse_count(first, last, what[k], cursor.line());
  }
  const std::size_t header_line = cursor.line();
  if(cursor.token_on_line(first, last)) { // the edge count, which nobody needs
    std::uint64_t edges = 0;
    if(parse_unsigned(first, last, edges) == Number_status::MALFORMED)
      throw_read_failure(Error_code::ERROR_MALFORMED_FILE, header_line, "malformed edge count " + quoted(first, last));
  }
  if(cursor.token_on_line(first, last)) {
    std::size_t more = 1;
    while(cursor.token_on_line(first, last))
      ++more;
    throw_read_failure(Error_code::ERROR_MALFORMED_FILE, header_line,
                       "the line of the counts holds " + std::to_string(more) +
                           " more values after the vertex, face and edge counts: OFF needs each vertex and each face "
                           "on its own line");
  }
  cursor.skip_line();

  const std::uint64_t number_of_vertices = counts[0], number_of_faces = counts[1];
  if(number_of_vertices > builder.max_vertices())
    throw_read_failure(
        Error_code::ERROR_SIZE_LIMIT, header_line,
        "the header announces " + std::to_string(number_of_vertices) +
            " vertices, more than Read_options::max_vertices = " + std::to_string(builder.max_vertices()));
  if(number_of_faces > builder.max_faces())
    throw_read_failure(Error_code::ERROR_SIZE_LIMIT, header_line,
                       "the header announces " + std::to_string(number_of_faces) +
                           " faces, more than Read_options::max_faces = " + std::to_string(builder.max_faces()));
  // "0 0 0\n" and "3 0 1 2\n" are the shortest records: never reserve more than the file can hold
  builder.reserve(std::min<std::uint64_t>(number_of_vertices, cursor.remaining() / 6 + 1),
                  std::min<std::uint64_t>(number_of_faces, cursor.remaining() / 8 + 1));

  for(std::uint64_t i = 0; i < number_of_vertices; ++i) {
    cursor.skip_whitespace();
    if(cursor.at_end())
      throw_read_failure(Error_code::ERROR_TRUNCATED_FILE, cursor.line(),
                         "the file ends after " + std::to_string(i) + " of " + std::to_string(number_of_vertices) +
                             " vertices" + crowded.hint());
    const std::size_t line = cursor.line();
    double xyz[3];
    for(int k = 0; k < 3; ++k) {
      if(!cursor.token_on_line(first, last))
        throw_read_failure(cursor.at_end() ? Error_code::ERROR_TRUNCATED_FILE : Error_code::ERROR_MALFORMED_FILE, line,
                           "vertex " + std::to_string(i) + " has fewer than 3 coordinates");
      switch(parse_double(first, last, xyz[k])) {
      case Number_status::OK: break;
      case Number_status::NON_FINITE:
        throw_read_failure(Error_code::ERROR_NON_FINITE_COORDINATE, line,
                           "vertex " + std::to_string(i) + " has the coordinate " + quoted(first, last));
      default:
        throw_read_failure(Error_code::ERROR_MALFORMED_FILE, line,
                           "malformed coordinate " + quoted(first, last) + " of vertex " + std::to_string(i));
      }
    }
    builder.add_point(xyz[0], xyz[1], xyz[2], line);
    crowded.check(cursor, line, 3);
    cursor.skip_line(); // colours, normals, texture coordinates
  }

  std::vector<std::uint32_t> polygon;
  for(std::uint64_t f = 0; f < number_of_faces; ++f) {
    cursor.skip_whitespace();
    if(cursor.at_end())
      throw_read_failure(Error_code::ERROR_TRUNCATED_FILE, cursor.line(),
                         "the file ends after " + std::to_string(f) + " of " + std::to_string(number_of_faces) +
                             " faces" + crowded.hint());
    const std::size_t line = cursor.line();
    cursor.token_on_line(first, last);
    std::uint64_t n = 0;
    const Number_status status = parse_unsigned(first, last, n);
    if(status != Number_status::OK)
      throw_read_failure(Error_code::ERROR_MALFORMED_FILE, line,
                         "malformed vertex count " + quoted(first, last) + " of face " + std::to_string(f));
    polygon.clear();
    for(std::uint64_t k = 0; k < n; ++k) {
      if(!cursor.token_on_line(first, last))
        throw_read_failure(cursor.at_end() ? Error_code::ERROR_TRUNCATED_FILE : Error_code::ERROR_MALFORMED_FILE, line,
                           "face " + std::to_string(f) + " announces " + std::to_string(n) + " vertices but lists " +
                               std::to_string(k));
      bool negative = false;
      std::uint64_t index = 0;
      const Number_status index_status = parse_signed(first, last, negative, index);
      if(index_status == Number_status::MALFORMED)
        throw_read_failure(Error_code::ERROR_MALFORMED_FILE, line,
                           "malformed vertex index " + quoted(first, last) + " in face " + std::to_string(f));
      if(index_status == Number_status::OUT_OF_RANGE || (negative && index != 0) || index >= number_of_vertices)
        throw_read_failure(Error_code::ERROR_INDEX_OUT_OF_RANGE, line,
                           "face " + std::to_string(f) + " refers to vertex " + quoted(first, last) +
                               " but there are " + std::to_string(number_of_vertices) + " vertices");
      polygon.push_back(static_cast<std::uint32_t>(index));
    }
    builder.add_polygon(polygon.data(), polygon.size(), line);
    crowded.check(cursor, line, 1 + static_cast<std::size_t>(n));
    cursor.skip_line(); // a face colour
  }
  builder.count_trailing_lines(cursor);
}

} // namespace internal
} // namespace ReSy
