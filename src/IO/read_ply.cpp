// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "IO/read_support.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace ReSy {
namespace internal {

namespace {

enum class Ply_scalar : unsigned char
{
  INT8,
  UINT8,
  INT16,
  UINT16,
  INT32,
  UINT32,
  INT64,
  UINT64,
  FLOAT32,
  FLOAT64
};

std::size_t size_of(Ply_scalar t)
{
  switch(t) {
  case Ply_scalar::INT8:
  case Ply_scalar::UINT8: return 1;
  case Ply_scalar::INT16:
  case Ply_scalar::UINT16: return 2;
  case Ply_scalar::INT32:
  case Ply_scalar::UINT32:
  case Ply_scalar::FLOAT32: return 4;
  default: return 8;
  }
}

bool is_integral(Ply_scalar t) { return t != Ply_scalar::FLOAT32 && t != Ply_scalar::FLOAT64; }

bool parse_type(std::string_view name, Ply_scalar& type)
{
  struct Entry
  {
    const char* name;
    Ply_scalar type;
  };
  // the PLY names and the sized aliases of later writers; int64/uint64 are a common extension
  static const Entry entries[] = {
      {"char", Ply_scalar::INT8},       {"int8", Ply_scalar::INT8},       {"uchar", Ply_scalar::UINT8},
      {"uint8", Ply_scalar::UINT8},     {"short", Ply_scalar::INT16},     {"int16", Ply_scalar::INT16},
      {"ushort", Ply_scalar::UINT16},   {"uint16", Ply_scalar::UINT16},   {"int", Ply_scalar::INT32},
      {"int32", Ply_scalar::INT32},     {"uint", Ply_scalar::UINT32},     {"uint32", Ply_scalar::UINT32},
      {"float", Ply_scalar::FLOAT32},   {"float32", Ply_scalar::FLOAT32}, {"double", Ply_scalar::FLOAT64},
      {"float64", Ply_scalar::FLOAT64}, {"int64", Ply_scalar::INT64},     {"uint64", Ply_scalar::UINT64}};
  for(const Entry& e : entries)
    if(name == e.name) {
      type = e.type;
      return true;
    }
  return false;
}

struct Ply_property
{
  std::string name;
  bool is_list = false;
  Ply_scalar type = Ply_scalar::FLOAT32; // the scalar type, or the item type of a list
  Ply_scalar count_type = Ply_scalar::UINT8;
};

struct Ply_element
{
  std::string name;
  std::uint64_t count = 0;
  std::size_t line = 0;
  std::vector<Ply_property> properties;
};

enum class Ply_encoding
{
  ASCII,
  LITTLE,
  BIG
};

bool host_is_little_endian()
{
  const std::uint16_t one = 1;
  unsigned char first_byte = 0;
  std::memcpy(&first_byte, &one, 1);
  return first_byte == 1;
}

template <class T>
T load(const unsigned char* p, bool swap)
{
  unsigned char bytes[sizeof(T)];
  if(swap)
    for(std::size_t i = 0; i < sizeof(T); ++i)
      bytes[i] = p[sizeof(T) - 1 - i];
  else
    std::memcpy(bytes, p, sizeof(T));
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

double load_as_double(Ply_scalar t, const unsigned char* p, bool swap)
{
  switch(t) {
  case Ply_scalar::INT8: return load<std::int8_t>(p, swap);
  case Ply_scalar::UINT8: return load<std::uint8_t>(p, swap);
  case Ply_scalar::INT16: return load<std::int16_t>(p, swap);
  case Ply_scalar::UINT16: return load<std::uint16_t>(p, swap);
  case Ply_scalar::INT32: return load<std::int32_t>(p, swap);
  case Ply_scalar::UINT32: return load<std::uint32_t>(p, swap);
  case Ply_scalar::INT64: return static_cast<double>(load<std::int64_t>(p, swap));
  case Ply_scalar::UINT64: return static_cast<double>(load<std::uint64_t>(p, swap));
  case Ply_scalar::FLOAT32: return load<float>(p, swap);
  case Ply_scalar::FLOAT64: return load<double>(p, swap);
  }
  return 0;
}

// integral types only (checked in the header); the sign is kept apart from the magnitude
void load_integer(Ply_scalar t, const unsigned char* p, bool swap, bool& negative, std::uint64_t& magnitude)
{
  std::int64_t s = 0;
  negative = false;
  switch(t) {
  case Ply_scalar::INT8: s = load<std::int8_t>(p, swap); break;
  case Ply_scalar::INT16: s = load<std::int16_t>(p, swap); break;
  case Ply_scalar::INT32: s = load<std::int32_t>(p, swap); break;
  case Ply_scalar::INT64: s = load<std::int64_t>(p, swap); break;
  case Ply_scalar::UINT8: magnitude = load<std::uint8_t>(p, swap); return;
  case Ply_scalar::UINT16: magnitude = load<std::uint16_t>(p, swap); return;
  case Ply_scalar::UINT32: magnitude = load<std::uint32_t>(p, swap); return;
  case Ply_scalar::UINT64: magnitude = load<std::uint64_t>(p, swap); return;
  default: magnitude = 0; return;
  }
  negative = s < 0;
  // -(s + 1) + 1 avoids overflowing on the most negative value
  magnitude = negative ? static_cast<std::uint64_t>(-(s + 1)) + 1 : static_cast<std::uint64_t>(s);
}

std::vector<std::string_view> split_blanks(const char* first, const char* last)
{
  std::vector<std::string_view> tokens;
  const char* p = first;
  while(p != last) {
    while(p != last && (*p == ' ' || *p == '\t'))
      ++p;
    const char* q = p;
    while(q != last && *q != ' ' && *q != '\t')
      ++q;
    if(q != p)
      tokens.emplace_back(p, static_cast<std::size_t>(q - p));
    p = q;
  }
  return tokens;
}

std::string quoted_view(std::string_view s) { return quoted(s.data(), s.data() + s.size()); }

struct Ply_header
{
  Ply_encoding encoding = Ply_encoding::ASCII;
  std::vector<Ply_element> elements;
  std::size_t body_offset = 0;
  std::size_t body_line = 0; // line number of the first body line (ASCII)
};

Ply_header read_header(const char* data, std::size_t size)
{
  Ply_header header;
  const char* p = data;
  const char* const end = data + size;
  std::size_t line = 0;
  bool has_format = false;
  // lines end with '\n'; a '\r' before it is dropped, so that "\r\n" files are read too
  bool terminated = false; // whether the last line read ends with '\n' (else the file ends inside it)
  auto next_line = [&](const char*& first, const char*& last) {
    if(p == end)
      return false;
    first = p;
    while(p != end && *p != '\n')
      ++p;
    last = p;
    terminated = p != end;
    if(terminated)
      ++p;
    if(last != first && last[-1] == '\r')
      --last;
    ++line;
    return true;
  };
  auto malformed = [&](const std::string& message) {
    throw_read_failure(Error_code::ERROR_MALFORMED_FILE, line, message);
  };

  const char* first = nullptr;
  const char* last = nullptr;
  if(!next_line(first, last) || split_blanks(first, last) != std::vector<std::string_view>{"ply"})
    malformed("missing 'ply' magic line");
  for(;;) {
    if(!terminated || !next_line(first, last) || !terminated)
      throw_read_failure(Error_code::ERROR_TRUNCATED_FILE, line, "the file ends inside the PLY header");
    const std::vector<std::string_view> t = split_blanks(first, last);
    if(t.empty())
      continue;
    if(t[0] == "comment" || t[0] == "obj_info")
      continue;
    if(t[0] == "end_header") {
      if(t.size() != 1)
        malformed("unexpected text after end_header");
      break;
    }
    if(t[0] == "format") {
      if(has_format || t.size() < 2 || t.size() > 3)
        malformed("malformed PLY format line");
      if(t[1] == "ascii")
        header.encoding = Ply_encoding::ASCII;
      else if(t[1] == "binary_little_endian")
        header.encoding = Ply_encoding::LITTLE;
      else if(t[1] == "binary_big_endian")
        header.encoding = Ply_encoding::BIG;
      else
        malformed("unknown PLY format " + quoted_view(t[1]));
      has_format = true;
    } else if(t[0] == "element") {
      if(t.size() != 3)
        malformed("malformed element line");
      Ply_element element;
      element.name = std::string(t[1]);
      element.line = line;
      switch(parse_unsigned(t[2].data(), t[2].data() + t[2].size(), element.count)) {
      case Number_status::OK: break;
      case Number_status::OUT_OF_RANGE:
        throw_read_failure(Error_code::ERROR_SIZE_LIMIT, line, "element count " + quoted_view(t[2]) + " is too large");
      default: malformed("malformed element count " + quoted_view(t[2]));
      }
      for(const Ply_element& e : header.elements)
        if(e.name == element.name)
          malformed("element " + quoted_view(t[1]) + " is declared twice");
      header.elements.push_back(std::move(element));
    } else if(t[0] == "property") {
      if(header.elements.empty())
        malformed("property before any element");
      Ply_property property;
      if(t.size() == 5 && t[1] == "list") {
        property.is_list = true;
        if(!parse_type(t[2], property.count_type) || !parse_type(t[3], property.type))
          malformed("unknown property type in " + quoted(first, last));
        if(!is_integral(property.count_type))
          malformed("list length type must be an integer type");
        property.name = std::string(t[4]);
      } else if(t.size() == 3) {
        if(!parse_type(t[1], property.type))
          malformed("unknown property type " + quoted_view(t[1]));
        property.name = std::string(t[2]);
      } else
        malformed("malformed property line");
      header.elements.back().properties.push_back(std::move(property));
    } else
      malformed("unknown PLY header line " + quoted(first, last));
  }
  if(!has_format)
    malformed("PLY header without a format line");
  header.body_offset = static_cast<std::size_t>(p - data);
  header.body_line = line + 1;
  return header;
}

// Where the soup's data are in the elements.
struct Ply_layout
{
  const Ply_element* vertex = nullptr;
  const Ply_element* face = nullptr;
  std::size_t coordinate[3] = {0, 0, 0}; // property numbers of x, y, z
  std::size_t indices = 0;               // property number of the vertex index list
};

Ply_layout find_layout(const Ply_header& header, const Soup_builder& builder)
{
  Ply_layout layout;
  for(const Ply_element& e : header.elements) {
    if(e.name == "vertex")
      layout.vertex = &e;
    else if(e.name == "face")
      layout.face = &e;
  }
  if(layout.vertex != nullptr) {
    const Ply_element& e = *layout.vertex;
    const char* const names[3] = {"x", "y", "z"};
    for(int k = 0; k < 3; ++k) {
      auto it = std::find_if(e.properties.begin(), e.properties.end(),
                             [&](const Ply_property& p) { return p.name == names[k]; });
      if(it == e.properties.end() || it->is_list)
        throw_read_failure(Error_code::ERROR_MALFORMED_FILE, e.line,
                           std::string("the vertex element has no scalar property ") + names[k]);
      layout.coordinate[k] = static_cast<std::size_t>(it - e.properties.begin());
    }
    if(e.count > builder.max_vertices())
      throw_read_failure(
          Error_code::ERROR_SIZE_LIMIT, e.line,
          "the header announces " + std::to_string(e.count) +
              " vertices, more than Read_options::max_vertices = " + std::to_string(builder.max_vertices()));
  }
  if(layout.face != nullptr) {
    const Ply_element& e = *layout.face;
    auto it = std::find_if(e.properties.begin(), e.properties.end(), [](const Ply_property& p) {
      return p.name == "vertex_indices" || p.name == "vertex_index";
    });
    if(it == e.properties.end() || !it->is_list)
      throw_read_failure(Error_code::ERROR_MALFORMED_FILE, e.line, "the face element has no vertex_indices list");
    if(!is_integral(it->type))
      throw_read_failure(Error_code::ERROR_MALFORMED_FILE, e.line, "vertex indices must have an integer type");
    layout.indices = static_cast<std::size_t>(it - e.properties.begin());
    if(e.count > builder.max_faces())
      throw_read_failure(Error_code::ERROR_SIZE_LIMIT, e.line,
                         "the header announces " + std::to_string(e.count) +
                             " faces, more than Read_options::max_faces = " + std::to_string(builder.max_faces()));
  }
  return layout;
}

[[noreturn]] void fail_index(std::uint64_t face, bool negative, std::uint64_t magnitude, std::uint64_t vertices,
                             std::size_t line)
{
  throw_read_failure(Error_code::ERROR_INDEX_OUT_OF_RANGE, line,
                     "face " + std::to_string(face) + " refers to vertex " + (negative ? "-" : "") +
                         std::to_string(magnitude) + " but there are " + std::to_string(vertices) + " vertices");
}

[[noreturn]] void fail_inside(Error_code code, const Ply_element& e, std::uint64_t i, std::size_t line,
                              const std::string& what)
{
  throw_read_failure(
      code, line, what + " in element '" + e.name + "' (" + std::to_string(i) + " of " + std::to_string(e.count) + ")");
}

void read_binary_body(const Ply_header& header, const Ply_layout& layout, const unsigned char* p,
                      const unsigned char* end, Soup_builder& builder)
{
  const bool swap = (header.encoding == Ply_encoding::LITTLE) != host_is_little_endian();
  const std::uint64_t number_of_vertices = layout.vertex != nullptr ? layout.vertex->count : 0;

  // every instance takes at least its scalars and list lengths: a header that announces more than
  // the file holds is caught here, before anything is allocated
  std::uint64_t remaining = static_cast<std::uint64_t>(end - p);
  for(const Ply_element& e : header.elements) {
    std::uint64_t minimum = 0;
    for(const Ply_property& prop : e.properties)
      minimum += size_of(prop.is_list ? prop.count_type : prop.type);
    if(minimum == 0)
      continue;
    if(e.count > remaining / minimum)
      throw_read_failure(Error_code::ERROR_TRUNCATED_FILE, 0,
                         "element '" + e.name + "' announces " + std::to_string(e.count) + " instances of at least " +
                             std::to_string(minimum) + " bytes, but only " + std::to_string(remaining) +
                             " bytes remain");
    remaining -= e.count * minimum;
  }
  std::uint64_t triangles = 0;
  if(layout.face != nullptr) {
    const Ply_property& list = layout.face->properties[layout.indices];
    triangles = std::min<std::uint64_t>(layout.face->count, static_cast<std::uint64_t>(end - p) /
                                                                (size_of(list.count_type) + 3 * size_of(list.type)));
  }
  builder.reserve(number_of_vertices, triangles);

  std::vector<std::uint32_t> polygon;
  for(const Ply_element& e : header.elements) {
    if(e.properties.empty())
      continue;
    const bool is_vertex = &e == layout.vertex;
    const bool is_face = &e == layout.face;
    const std::size_t number_of_properties = e.properties.size();
    for(std::uint64_t i = 0; i < e.count; ++i) {
      double xyz[3] = {0, 0, 0};
      for(std::size_t k = 0; k < number_of_properties; ++k) {
        const Ply_property& prop = e.properties[k];
        if(!prop.is_list) {
          const std::size_t s = size_of(prop.type);
          if(static_cast<std::size_t>(end - p) < s)
            fail_inside(Error_code::ERROR_TRUNCATED_FILE, e, i, 0, "the file ends");
          if(is_vertex)
            for(int c = 0; c < 3; ++c)
              if(layout.coordinate[c] == k)
                xyz[c] = load_as_double(prop.type, p, swap);
          p += s;
          continue;
        }
        const std::size_t count_size = size_of(prop.count_type), item_size = size_of(prop.type);
        if(static_cast<std::size_t>(end - p) < count_size)
          fail_inside(Error_code::ERROR_TRUNCATED_FILE, e, i, 0, "the file ends");
        bool negative = false;
        std::uint64_t count = 0;
        load_integer(prop.count_type, p, swap, negative, count);
        p += count_size;
        if(negative)
          fail_inside(Error_code::ERROR_MALFORMED_FILE, e, i, 0, "negative list length");
        if(count > static_cast<std::size_t>(end - p) / item_size)
          fail_inside(Error_code::ERROR_TRUNCATED_FILE, e, i, 0, "the file ends inside a list");
        if(is_face && k == layout.indices) {
          polygon.clear();
          for(std::uint64_t j = 0; j < count; ++j) {
            std::uint64_t index = 0;
            load_integer(prop.type, p + j * item_size, swap, negative, index);
            if((negative && index != 0) || index >= number_of_vertices)
              fail_index(i, negative, index, number_of_vertices, 0);
            polygon.push_back(static_cast<std::uint32_t>(index));
          }
        }
        p += count * item_size;
      }
      if(is_vertex)
        builder.add_point(xyz[0], xyz[1], xyz[2], 0);
      else if(is_face)
        builder.add_polygon(polygon.data(), polygon.size(), 0);
    }
  }
  builder.report().ignored_trailing_bytes = static_cast<std::size_t>(end - p);
}

void read_ascii_body(const Ply_header& header, const Ply_layout& layout, const char* first, const char* last,
                     Soup_builder& builder)
{
  Text_cursor cursor(first, last, false, header.body_line);
  const std::uint64_t number_of_vertices = layout.vertex != nullptr ? layout.vertex->count : 0;
  const std::size_t size = static_cast<std::size_t>(last - first);
  // a vertex takes at least two bytes per property, a triangle "3 0 1 2\n" eight
  std::uint64_t points = 0, triangles = 0;
  if(layout.vertex != nullptr)
    points = std::min<std::uint64_t>(number_of_vertices, size / (2 * layout.vertex->properties.size()) + 1);
  if(layout.face != nullptr)
    triangles = std::min<std::uint64_t>(layout.face->count, size / 8 + 1);
  builder.reserve(points, triangles);

  std::vector<std::uint32_t> polygon;
  const char* t_first = nullptr;
  const char* t_last = nullptr;
  for(const Ply_element& e : header.elements) {
    if(e.properties.empty())
      continue;
    const bool is_vertex = &e == layout.vertex;
    const bool is_face = &e == layout.face;
    for(std::uint64_t i = 0; i < e.count; ++i) {
      double xyz[3] = {0, 0, 0};
      std::size_t line = 0;
      for(std::size_t k = 0; k < e.properties.size(); ++k) {
        const Ply_property& prop = e.properties[k];
        if(!cursor.token(t_first, t_last))
          fail_inside(Error_code::ERROR_TRUNCATED_FILE, e, i, cursor.line(), "the file ends");
        if(k == 0)
          line = cursor.line();
        if(!prop.is_list) {
          if(is_vertex)
            for(int c = 0; c < 3; ++c)
              if(layout.coordinate[c] == k) {
                const Number_status status = parse_double(t_first, t_last, xyz[c]);
                if(status == Number_status::NON_FINITE)
                  fail_inside(Error_code::ERROR_NON_FINITE_COORDINATE, e, i, cursor.line(),
                              "coordinate " + quoted(t_first, t_last));
                if(status != Number_status::OK)
                  fail_inside(Error_code::ERROR_MALFORMED_FILE, e, i, cursor.line(),
                              "malformed coordinate " + quoted(t_first, t_last));
              }
          continue;
        }
        std::uint64_t count = 0;
        if(parse_unsigned(t_first, t_last, count) != Number_status::OK)
          fail_inside(Error_code::ERROR_MALFORMED_FILE, e, i, cursor.line(),
                      "malformed list length " + quoted(t_first, t_last));
        const bool wanted = is_face && k == layout.indices;
        if(wanted)
          polygon.clear();
        // each item takes at least one byte, so the loop ends at the end of the buffer
        for(std::uint64_t j = 0; j < count; ++j) {
          if(!cursor.token(t_first, t_last))
            fail_inside(Error_code::ERROR_TRUNCATED_FILE, e, i, cursor.line(), "the file ends inside a list");
          if(!wanted)
            continue;
          bool negative = false;
          std::uint64_t index = 0;
          const Number_status status = parse_signed(t_first, t_last, negative, index);
          if(status == Number_status::MALFORMED)
            fail_inside(Error_code::ERROR_MALFORMED_FILE, e, i, cursor.line(),
                        "malformed vertex index " + quoted(t_first, t_last));
          if(status == Number_status::OUT_OF_RANGE || (negative && index != 0) || index >= number_of_vertices)
            fail_index(i, negative, index, number_of_vertices, cursor.line());
          polygon.push_back(static_cast<std::uint32_t>(index));
        }
      }
      if(is_vertex)
        builder.add_point(xyz[0], xyz[1], xyz[2], line);
      else if(is_face)
        builder.add_polygon(polygon.data(), polygon.size(), line);
    }
  }
  cursor.skip_line(); // the rest of the last record's line
  builder.count_trailing_lines(cursor);
}

} // namespace

void read_ply(const char* data, std::size_t size, Soup_builder& builder, Mesh_format& format)
{
  const Ply_header header = read_header(data, size);
  format = header.encoding == Ply_encoding::ASCII    ? Mesh_format::PLY_ASCII
           : header.encoding == Ply_encoding::LITTLE ? Mesh_format::PLY_BINARY_LITTLE_ENDIAN
                                                     : Mesh_format::PLY_BINARY_BIG_ENDIAN;
  const Ply_layout layout = find_layout(header, builder);
  // faces may come before vertices; their quads are split once the coordinates are known
  builder.set_deferral_allowed(true);
  if(header.encoding == Ply_encoding::ASCII)
    read_ascii_body(header, layout, data + header.body_offset, data + size, builder);
  else {
    const auto* bytes = reinterpret_cast<const unsigned char*>(data);
    read_binary_body(header, layout, bytes + header.body_offset, bytes + size, builder);
  }
}

} // namespace internal
} // namespace ReSy
