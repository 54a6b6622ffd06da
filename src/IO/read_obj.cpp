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

// `v`, `v/vt`, `v//vn` or `v/vt/vn`; returns the 0-based position index. Negative indices count back
// from the last vertex read so far; positive ones may refer forward (resolved at the end).
std::uint32_t resolve_vertex_reference(const char* first, const char* last, std::size_t vertices_so_far,
                                       std::size_t max_vertices, std::size_t line)
{
  const char* slash = std::find(first, last, '/');
  bool negative = false;
  std::uint64_t magnitude = 0;
  const Number_status status = parse_signed(first, slash, negative, magnitude);
  if(status == Number_status::MALFORMED)
    throw_read_failure(Error_code::ERROR_MALFORMED_FILE, line, "malformed vertex reference " + quoted(first, last));

  // the texture and normal parts are ignored, but must be integers (or empty)
  const char* p = slash;
  for(int part = 0; part < 2 && p != last; ++part) {
    const char* q = std::find(p + 1, last, '/');
    bool ignored_sign = false;
    std::uint64_t ignored = 0;
    if(q != p + 1 && parse_signed(p + 1, q, ignored_sign, ignored) == Number_status::MALFORMED)
      throw_read_failure(Error_code::ERROR_MALFORMED_FILE, line, "malformed vertex reference " + quoted(first, last));
    p = q;
  }
  if(p != last)
    throw_read_failure(Error_code::ERROR_MALFORMED_FILE, line, "malformed vertex reference " + quoted(first, last));

  if(status == Number_status::OUT_OF_RANGE || magnitude == 0)
    throw_read_failure(Error_code::ERROR_INDEX_OUT_OF_RANGE, line,
                       "vertex reference " + quoted(first, last) +
                           (magnitude == 0 ? " (OBJ indices start at 1)" : " is too large"));
  if(negative) {
    if(magnitude > vertices_so_far)
      throw_read_failure(Error_code::ERROR_INDEX_OUT_OF_RANGE, line,
                         "relative vertex reference " + quoted(first, last) + " but only " +
                             std::to_string(vertices_so_far) + " vertices precede it");
    return static_cast<std::uint32_t>(vertices_so_far - magnitude);
  }
  if(magnitude > max_vertices)
    throw_read_failure(Error_code::ERROR_INDEX_OUT_OF_RANGE, line,
                       "vertex reference " + quoted(first, last) + " beyond Read_options::max_vertices");
  return static_cast<std::uint32_t>(magnitude - 1);
}

} // namespace

void read_obj(const char* data, std::size_t size, Soup_builder& builder)
{
  builder.set_deferral_allowed(true);
  Text_cursor cursor(data, data + size, true);
  const char* first = nullptr;
  const char* last = nullptr;
  std::vector<std::uint32_t> polygon;
  for(;;) {
    cursor.skip_whitespace();
    if(cursor.at_end())
      break;
    const std::size_t line = cursor.line();
    cursor.token_on_line(first, last);
    if(last - first != 1 || (*first != 'v' && *first != 'f')) { // vt, vn, g, usemtl, l, ...
      cursor.skip_line();
      continue;
    }
    if(*first == 'v') {
      double xyz[3];
      for(int k = 0; k < 3; ++k) {
        if(!cursor.token_on_line(first, last))
          throw_read_failure(Error_code::ERROR_MALFORMED_FILE, line, "vertex record with fewer than 3 coordinates");
        switch(parse_double(first, last, xyz[k])) {
        case Number_status::OK: break;
        case Number_status::NON_FINITE:
          throw_read_failure(Error_code::ERROR_NON_FINITE_COORDINATE, line,
                             "vertex " + std::to_string(builder.number_of_points() + 1) + " has the coordinate " +
                                 quoted(first, last));
        default:
          throw_read_failure(Error_code::ERROR_MALFORMED_FILE, line, "malformed coordinate " + quoted(first, last));
        }
      }
      builder.add_point(xyz[0], xyz[1], xyz[2], line);
    } else {
      polygon.clear();
      while(cursor.token_on_line(first, last))
        polygon.push_back(
            resolve_vertex_reference(first, last, builder.number_of_points(), builder.max_vertices(), line));
      builder.add_polygon(polygon.data(), polygon.size(), line);
    }
    cursor.skip_line(); // the w coordinate, vertex colours
  }
}

} // namespace internal
} // namespace ReSy
