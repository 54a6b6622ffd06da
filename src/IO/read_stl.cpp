// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "IO/read_support.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace ReSy {
namespace internal {

namespace {

constexpr std::size_t stl_header_size = 84; // 80 bytes of text and the triangle count
constexpr std::size_t stl_record_size = 50; // normal, 3 corners, attribute word

/*
 * STL stores corners, not indices: corners with equal coordinates become one vertex, in the order of
 * first appearance. Equal means equal as numbers, so 0.0 and -0.0 are one coordinate (a writer that
 * prints "-0" for some corners must not cut a closed surface open). An open-addressing table of point
 * numbers keyed by the coordinate bits after -0.0 is turned into 0.0 (coordinates are finite: NaN
 * never reaches the table, `Soup_builder::add_point` refuses it).
 */
class Corner_table
{
public:
  explicit Corner_table(std::size_t expected) { rehash(capacity_for(expected)); }

  /// the vertex with these coordinates, added to the builder when new
  std::uint32_t find_or_add(const double xyz[3], Soup_builder& builder, Triangle_soup& soup, std::size_t line)
  {
    std::uint64_t bits[3];
    key(xyz, bits);
    std::size_t slot = hash(bits) & m_mask;
    for(;;) {
      const std::uint32_t v = m_slots[slot];
      if(v == empty)
        break;
      const Point_3d& p = soup.points[v];
      if(p[0] == xyz[0] && p[1] == xyz[1] && p[2] == xyz[2])
        return v;
      slot = (slot + 1) & m_mask;
    }
    const auto v = static_cast<std::uint32_t>(builder.number_of_points());
    builder.add_point(xyz[0], xyz[1], xyz[2], line);
    m_slots[slot] = v;
    if(2 * (++m_size) > m_slots.size())
      grow(soup);
    return v;
  }

private:
  static constexpr std::uint32_t empty = 0xffffffffu;

  /// the bits of the coordinates with -0.0 replaced by 0.0: equal numbers give equal keys
  static void key(const double xyz[3], std::uint64_t bits[3])
  {
    const double canonical[3] = {xyz[0] == 0. ? 0. : xyz[0], xyz[1] == 0. ? 0. : xyz[1], xyz[2] == 0. ? 0. : xyz[2]};
    std::memcpy(bits, canonical, sizeof canonical);
  }

  static std::size_t capacity_for(std::size_t n)
  {
    std::size_t c = 16;
    while(c < 2 * n + 2)
      c *= 2;
    return c;
  }

  // coordinates from floats have 29 zero low bits: every input bit must reach the low (slot) bits
  static std::uint64_t mix(std::uint64_t h)
  {
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ull;
    h ^= h >> 33;
    return h;
  }
  static std::size_t hash(const std::uint64_t bits[3])
  {
    return static_cast<std::size_t>(mix(bits[0] ^ mix(bits[1] ^ mix(bits[2] + 0x9e3779b97f4a7c15ull))));
  }

  void rehash(std::size_t capacity)
  {
    m_slots.assign(capacity, empty);
    m_mask = capacity - 1;
  }

  void grow(const Triangle_soup& soup)
  {
    rehash(m_slots.size() * 2);
    for(std::uint32_t v = 0; v < soup.points.size(); ++v) {
      std::uint64_t bits[3];
      key(soup.points[v].data(), bits);
      std::size_t slot = hash(bits) & m_mask;
      while(m_slots[slot] != empty)
        slot = (slot + 1) & m_mask;
      m_slots[slot] = v;
    }
  }

  std::vector<std::uint32_t> m_slots;
  std::size_t m_mask = 0;
  std::size_t m_size = 0;
};

std::uint32_t load_u32_le(const unsigned char* p)
{
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

float load_float_le(const unsigned char* p)
{
  const std::uint32_t bits = load_u32_le(p);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

// returns the number of corners read
std::size_t read_binary_stl(const unsigned char* data, std::size_t size, Soup_builder& builder, Triangle_soup& soup)
{
  if(size < stl_header_size)
    throw_read_failure(Error_code::ERROR_TRUNCATED_FILE, 0,
                       "binary STL of " + std::to_string(size) + " bytes, shorter than its 84-byte header");
  const std::uint64_t n = load_u32_le(data + 80);
  if(n > builder.max_faces())
    throw_read_failure(Error_code::ERROR_SIZE_LIMIT, 0,
                       "the header announces " + std::to_string(n) +
                           " triangles, more than Read_options::max_faces = " + std::to_string(builder.max_faces()));
  if(n > (size - stl_header_size) / stl_record_size)
    throw_read_failure(Error_code::ERROR_TRUNCATED_FILE, 0,
                       "the header announces " + std::to_string(n) + " triangles but the file holds " +
                           std::to_string((size - stl_header_size) / stl_record_size));
  builder.reserve(0, n);
  Corner_table table(n); // closed meshes have about n / 2 vertices; the table grows if needed
  for(std::uint64_t t = 0; t < n; ++t) {
    const unsigned char* record = data + stl_header_size + t * stl_record_size + 12; // skip the normal
    std::uint32_t corners[3];
    for(int c = 0; c < 3; ++c) {
      const double xyz[3] = {load_float_le(record + 12 * c), load_float_le(record + 12 * c + 4),
                             load_float_le(record + 12 * c + 8)};
      corners[c] = table.find_or_add(xyz, builder, soup, 0);
    }
    builder.add_polygon(corners, 3, 0);
  }
  // a count smaller than the records present (or bytes after the last one): ignored, but said
  const std::size_t trailing = size - stl_header_size - static_cast<std::size_t>(n) * stl_record_size;
  builder.report().ignored_trailing_bytes = trailing;
  builder.report().ignored_trailing_records = trailing / stl_record_size;
  return static_cast<std::size_t>(3 * n);
}

// `word` is lower-case ASCII letters; setting bit 5 lower-cases a letter and maps no non-letter onto one
template <std::size_t N>
bool equals_ignoring_case(const char* first, const char* last, const char (&word)[N])
{
  if(static_cast<std::size_t>(last - first) != N - 1)
    return false;
  for(std::size_t i = 0; i + 1 < N; ++i)
    if((first[i] | 0x20) != word[i])
      return false;
  return true;
}

std::size_t read_ascii_stl(const char* data, std::size_t size, Soup_builder& builder, Triangle_soup& soup)
{
  std::size_t corners = 0;
  Text_cursor cursor(data, data + size, false);
  const char* first = nullptr;
  const char* last = nullptr;
  Corner_table table(size / 200); // a facet takes about 250 bytes of text
  std::vector<std::uint32_t> polygon;

  auto expect = [&](const auto& word) {
    if(!cursor.token(first, last))
      throw_read_failure(Error_code::ERROR_TRUNCATED_FILE, cursor.line(),
                         std::string("the file ends where '") + word + "' is expected");
    if(!equals_ignoring_case(first, last, word))
      throw_read_failure(Error_code::ERROR_MALFORMED_FILE, cursor.line(),
                         std::string("expected '") + word + "', found " + quoted(first, last));
  };

  expect("solid");
  cursor.skip_line(); // the solid's name
  bool inside_solid = true;
  for(;;) {
    if(!cursor.token(first, last)) {
      // a missing "endsolid" loses nothing; a file cut inside a facet fails below
      break;
    }
    const std::size_t line = cursor.line();
    if(equals_ignoring_case(first, last, "endsolid")) {
      if(!inside_solid)
        throw_read_failure(Error_code::ERROR_MALFORMED_FILE, line, "'endsolid' without 'solid'");
      inside_solid = false;
      cursor.skip_line();
      continue;
    }
    if(equals_ignoring_case(first, last, "solid")) { // files that concatenate several solids
      inside_solid = true;
      cursor.skip_line();
      continue;
    }
    if(!inside_solid || !equals_ignoring_case(first, last, "facet"))
      throw_read_failure(Error_code::ERROR_MALFORMED_FILE, line,
                         "expected 'facet' or 'endsolid', found " + quoted(first, last));
    // the normal is ignored (writers put "nan" there for degenerate facets), only its shape is checked
    expect("normal");
    for(int k = 0; k < 3; ++k)
      if(!cursor.token(first, last))
        throw_read_failure(Error_code::ERROR_TRUNCATED_FILE, cursor.line(), "the file ends inside a facet");
    expect("outer");
    expect("loop");
    polygon.clear();
    for(;;) {
      if(!cursor.token(first, last))
        throw_read_failure(Error_code::ERROR_TRUNCATED_FILE, cursor.line(), "the file ends inside a facet");
      if(equals_ignoring_case(first, last, "endloop"))
        break;
      if(!equals_ignoring_case(first, last, "vertex"))
        throw_read_failure(Error_code::ERROR_MALFORMED_FILE, cursor.line(),
                           "expected 'vertex' or 'endloop', found " + quoted(first, last));
      double xyz[3];
      for(int k = 0; k < 3; ++k) {
        if(!cursor.token(first, last))
          throw_read_failure(Error_code::ERROR_TRUNCATED_FILE, cursor.line(), "the file ends inside a facet");
        switch(parse_double(first, last, xyz[k])) {
        case Number_status::OK: break;
        case Number_status::NON_FINITE:
          throw_read_failure(Error_code::ERROR_NON_FINITE_COORDINATE, cursor.line(),
                             "corner coordinate " + quoted(first, last));
        default:
          throw_read_failure(Error_code::ERROR_MALFORMED_FILE, cursor.line(),
                             "malformed coordinate " + quoted(first, last));
        }
      }
      polygon.push_back(table.find_or_add(xyz, builder, soup, cursor.line()));
      ++corners;
    }
    expect("endfacet");
    builder.add_polygon(polygon.data(), polygon.size(), line);
  }
  return corners;
}

} // namespace

void read_stl(const char* data, std::size_t size, Soup_builder& builder, bool allow_ascii, Mesh_format& format)
{
  Triangle_soup& soup = builder.soup();
  const auto* bytes = reinterpret_cast<const unsigned char*>(data);
  bool binary = !allow_ascii;
  if(!binary) {
    // the size rule decides first: many binary files begin with "solid" too
    if(size >= stl_header_size &&
       size == stl_header_size + stl_record_size * static_cast<std::uint64_t>(load_u32_le(bytes + 80)))
      binary = true;
    else {
      // text may begin with a UTF-8 byte-order mark (binary files were recognized by their size)
      const std::size_t mark = byte_order_mark_size(data, size);
      std::size_t i = mark;
      while(i < size && std::isspace(static_cast<unsigned char>(data[i])))
        ++i;
      const bool starts_with_solid = size - i >= 5 && equals_ignoring_case(data + i, data + i + 5, "solid");
      // a binary file that starts with "solid" but has the wrong size: text has no NUL bytes
      const bool has_nul = size > 0 && std::memchr(data, 0, std::min<std::size_t>(size, 1024)) != nullptr;
      binary = !starts_with_solid || (size >= stl_header_size && has_nul);
      if(!starts_with_solid && size < stl_header_size && !has_nul)
        throw_read_failure(Error_code::ERROR_MALFORMED_FILE, 0,
                           "neither ASCII STL (no 'solid') nor binary STL (shorter than 84 bytes)");
      if(!binary && mark > 0) {
        builder.report().byte_order_mark = true;
        data += mark;
        size -= mark;
      }
    }
  }
  format = binary ? Mesh_format::STL_BINARY : Mesh_format::STL_ASCII;
  const std::size_t corners =
      binary ? read_binary_stl(bytes, size, builder, soup) : read_ascii_stl(data, size, builder, soup);
  builder.report().stl_merged_points = corners - soup.points.size();
}

} // namespace internal
} // namespace ReSy
