// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "IO/read_support.h"

#include <ReSy/internal/triangulate_polygon.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <limits>
#include <string>
#include <system_error>
#include <utility>

namespace ReSy {
namespace internal {

void throw_read_failure(Error_code code, std::size_t line, std::string message)
{
  throw Read_failure{code, line, std::move(message)};
}

std::size_t byte_order_mark_size(const char* data, std::size_t size)
{
  const auto* b = reinterpret_cast<const unsigned char*>(data);
  if(size >= 3 && b[0] == 0xEF && b[1] == 0xBB && b[2] == 0xBF)
    return 3;
  if(size >= 2 && ((b[0] == 0xFF && b[1] == 0xFE) || (b[0] == 0xFE && b[1] == 0xFF)))
    throw_read_failure(Error_code::ERROR_MALFORMED_FILE, 1,
                       "the file is UTF-16 text (it starts with a UTF-16 byte-order mark); save it as UTF-8 or ASCII");
  return 0;
}

std::string quoted(const char* first, const char* last)
{
  constexpr std::ptrdiff_t shown = 40;
  std::string s = "'";
  for(const char* p = first; p != last && p - first < shown; ++p) {
    const unsigned char c = static_cast<unsigned char>(*p);
    s += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if(last - first > shown)
    s += "...";
  s += "'";
  return s;
}

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// from_chars leaves the value alone when it does not fit a double; decide from the decimal
// exponent of the leading digit whether the text overflowed (not finite) or underflowed (zero).
Number_status classify_out_of_range(const char* p, const char* last, double& value)
{
  const bool negative = p != last && *p == '-';
  if(negative)
    ++p;
  bool found = false;
  std::int64_t lead = 0;
  std::int64_t int_digits = 0;
  for(; p != last && is_digit(*p); ++p) {
    if(!found && *p != '0')
      found = true;
    if(found)
      ++int_digits;
  }
  if(found)
    lead = int_digits - 1;
  if(p != last && *p == '.') {
    std::int64_t zeros = 0;
    for(++p; p != last && is_digit(*p); ++p) {
      if(found)
        continue;
      if(*p == '0')
        ++zeros;
      else {
        found = true;
        lead = -(zeros + 1);
      }
    }
  }
  if(found && p != last && (*p == 'e' || *p == 'E')) {
    ++p;
    bool negative_exponent = false;
    if(p != last && (*p == '-' || *p == '+'))
      negative_exponent = *p++ == '-';
    std::int64_t exponent = 0;
    for(; p != last && is_digit(*p); ++p)
      exponent = std::min<std::int64_t>(exponent * 10 + (*p - '0'), 1000000000);
    lead += negative_exponent ? -exponent : exponent;
  }
  if(found && lead >= 0)
    return Number_status::NON_FINITE;
  value = negative ? -0.0 : 0.0;
  return Number_status::OK;
}

} // namespace

Number_status parse_double(const char* first, const char* last, double& value)
{
  const char* p = first;
  // from_chars rejects a leading '+', which text formats allow
  if(p != last && *p == '+') {
    ++p;
    if(p != last && (*p == '-' || *p == '+'))
      return Number_status::MALFORMED;
  }
  if(p == last)
    return Number_status::MALFORMED;
  double v = 0;
  const auto result = std::from_chars(p, last, v, std::chars_format::general);
  if(result.ptr != last)
    return Number_status::MALFORMED;
  if(result.ec == std::errc()) {
    if(!std::isfinite(v))
      return Number_status::NON_FINITE;
    value = v;
    return Number_status::OK;
  }
  if(result.ec == std::errc::result_out_of_range)
    return classify_out_of_range(p, last, value);
  return Number_status::MALFORMED;
}

Soup_builder::Soup_builder(Triangle_soup& soup, Read_report& report, const Read_options& options)
  : m_soup(soup)
  , m_report(report)
  , m_drop_degenerate(options.drop_degenerate_polygons)
  , m_keep_repeated_triangles(options.keep_repeated_vertex_triangles)
  , m_max_vertices(std::min<std::size_t>(options.max_vertices, std::numeric_limits<std::uint32_t>::max()))
  , m_max_faces(options.max_faces)
{}

void Soup_builder::reserve(std::size_t points, std::size_t triangles)
{
  m_soup.points.reserve(std::min(points, m_max_vertices));
  m_soup.triangles.reserve(triangles);
}

void Soup_builder::count_trailing_lines(Text_cursor& cursor)
{
  const char* first = nullptr;
  const char* last = nullptr;
  while(cursor.token(first, last)) {
    ++m_report.ignored_trailing_records;
    cursor.skip_line();
  }
}

void Soup_builder::fail_non_finite(std::size_t line) const
{
  throw_read_failure(Error_code::ERROR_NON_FINITE_COORDINATE, line,
                     "vertex " + std::to_string(m_soup.points.size()) + " has a NaN or infinite coordinate");
}

void Soup_builder::fail_too_many_points(std::size_t line) const
{
  throw_read_failure(Error_code::ERROR_SIZE_LIMIT, line,
                     "more than " + std::to_string(m_max_vertices) + " vertices (Read_options::max_vertices)");
}

void Soup_builder::add_polygon(const std::uint32_t* vertices, std::size_t n, std::size_t line)
{
  if(++m_polygons_seen > m_max_faces)
    throw_read_failure(Error_code::ERROR_SIZE_LIMIT, line,
                       "more than " + std::to_string(m_max_faces) + " polygons (Read_options::max_faces)");
  if(m_deferred_sizes.empty()) {
    const std::size_t known = m_soup.points.size();
    bool all_known = true;
    for(std::size_t i = 0; i < n; ++i)
      if(vertices[i] >= known) {
        all_known = false;
        break;
      }
    if(all_known || !m_deferral_allowed) {
      process(vertices, n, line, m_polygons_seen - 1);
      return;
    }
    m_first_deferred_polygon = m_polygons_seen - 1;
  }
  // once one polygon waits, all later ones wait too, so that the triangles keep the file's order
  m_deferred_indices.insert(m_deferred_indices.end(), vertices, vertices + n);
  m_deferred_sizes.push_back(n);
  m_deferred_lines.push_back(line);
}

void Soup_builder::process(const std::uint32_t* v, std::size_t n, std::size_t line, std::size_t ordinal)
{
  const std::size_t number_of_points = m_soup.points.size();
  for(std::size_t i = 0; i < n; ++i)
    if(v[i] >= number_of_points)
      throw_read_failure(Error_code::ERROR_INDEX_OUT_OF_RANGE, line,
                         "polygon " + std::to_string(ordinal) + " refers to vertex " + std::to_string(v[i]) +
                             " (0-based) but there are " + std::to_string(number_of_points) + " vertices");

  bool degenerate = n < 3;
  if(!degenerate && n <= 8) {
    for(std::size_t i = 0; i < n && !degenerate; ++i)
      for(std::size_t j = i + 1; j < n; ++j)
        if(v[i] == v[j]) {
          degenerate = true;
          break;
        }
  } else if(!degenerate) {
    m_scratch.assign(v, v + n);
    std::sort(m_scratch.begin(), m_scratch.end());
    degenerate = std::adjacent_find(m_scratch.begin(), m_scratch.end()) != m_scratch.end();
  }
  if(degenerate && n == 3 && m_keep_repeated_triangles) {
    ++m_report.repeated_vertex_triangles;
    degenerate = false;
  }
  if(degenerate) {
    if(m_drop_degenerate) {
      ++m_report.dropped_degenerate_polygons;
      return;
    }
    throw_read_failure(Error_code::ERROR_DEGENERATE_POLYGON, line,
                       n < 3 ? "polygon with " + std::to_string(n) + " vertices (at least 3 are needed)"
                             : std::string("polygon with a repeated vertex"));
  }

  ++m_report.polygons;
  auto& triangles = m_soup.triangles;
  if(n == 3) {
    triangles.push_back({v[0], v[1], v[2]});
    return;
  }
  ++m_report.triangulated_polygons;
  internal::append_triangulated(v, n, m_soup.points, triangles);
}

void Soup_builder::finish()
{
  std::size_t offset = 0;
  for(std::size_t k = 0; k < m_deferred_sizes.size(); ++k) {
    process(m_deferred_indices.data() + offset, m_deferred_sizes[k], m_deferred_lines[k], m_first_deferred_polygon + k);
    offset += m_deferred_sizes[k];
  }
  if(m_soup.triangles.empty())
    throw_read_failure(Error_code::ERROR_EMPTY_MESH, 0,
                       m_report.dropped_degenerate_polygons > 0
                           ? "every polygon of the file is degenerate and was dropped"
                           : "the file has no faces");
}

} // namespace internal
} // namespace ReSy
