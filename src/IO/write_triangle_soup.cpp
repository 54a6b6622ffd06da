// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/IO/write_triangle_soup.h>

#include <ReSy/Atomic_file.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ostream>
#include <string>
#include <vector>

namespace ReSy {

namespace {

// Formats into a buffer and hands it to fwrite (or a stream) in large blocks: one call per number
// would dominate.
class Output_file
{
public:
  explicit Output_file(std::FILE* file)
    : m_file(file)
  {
    m_buffer.resize(1 << 20);
  }
  explicit Output_file(std::ostream& stream)
    : m_stream(&stream)
  {
    m_buffer.resize(1 << 20);
  }
  ~Output_file()
  {
    if(m_file != nullptr)
      std::fclose(m_file);
  }
  Output_file(const Output_file&) = delete;
  Output_file& operator=(const Output_file&) = delete;

  void write(const char* s, std::size_t n)
  {
    if(m_size + n > m_buffer.size()) {
      flush();
      if(n > m_buffer.size()) {
        put(s, n);
        return;
      }
    }
    std::memcpy(m_buffer.data() + m_size, s, n);
    m_size += n;
  }
  void write(const char* s) { write(s, std::strlen(s)); }
  void write(const std::string& s) { write(s.data(), s.size()); }
  void write_char(char c)
  {
    if(m_size == m_buffer.size())
      flush();
    m_buffer[m_size++] = c;
  }

  /// `precision` <= 0: the shortest text that reads back to the same double
  void write_double(double value, int precision)
  {
    room(64);
    char* first = m_buffer.data() + m_size;
    char* last = m_buffer.data() + m_buffer.size();
    const auto result = precision <= 0 ? std::to_chars(first, last, value)
                                       : std::to_chars(first, last, value, std::chars_format::general, precision);
    m_size = static_cast<std::size_t>(result.ptr - m_buffer.data());
  }

  void write_unsigned(std::uint64_t value)
  {
    room(24);
    const auto result = std::to_chars(m_buffer.data() + m_size, m_buffer.data() + m_buffer.size(), value);
    m_size = static_cast<std::size_t>(result.ptr - m_buffer.data());
  }

  // little-endian whatever the host, byte by byte
  void write_le(std::uint64_t bits, int bytes)
  {
    room(8);
    for(int i = 0; i < bytes; ++i)
      m_buffer[m_size++] = static_cast<char>((bits >> (8 * i)) & 0xff);
  }

  /// flushes and closes (a file; a stream is flushed); false if anything failed
  bool close()
  {
    flush();
    bool closed = true;
    if(m_file != nullptr) {
      closed = std::fclose(m_file) == 0;
      m_file = nullptr;
    } else {
      m_stream->flush();
      closed = static_cast<bool>(*m_stream);
    }
    return m_ok && closed;
  }

private:
  void room(std::size_t n)
  {
    if(m_size + n > m_buffer.size())
      flush();
  }
  void flush()
  {
    if(m_size > 0)
      put(m_buffer.data(), m_size);
    m_size = 0;
  }
  void put(const char* s, std::size_t n)
  {
    if(!m_ok)
      return; // after the first failure (a full disk) nothing more is tried
    if(m_file != nullptr)
      m_ok = std::fwrite(s, 1, n, m_file) == n;
    else
      m_ok = static_cast<bool>(m_stream->write(s, static_cast<std::streamsize>(n)));
  }

  std::FILE* m_file = nullptr;
  std::ostream* m_stream = nullptr;
  std::vector<char> m_buffer;
  std::size_t m_size = 0;
  bool m_ok = true;
};

void write_point_text(Output_file& out, const Point_3d& p, int precision)
{
  out.write_double(p[0], precision);
  out.write_char(' ');
  out.write_double(p[1], precision);
  out.write_char(' ');
  out.write_double(p[2], precision);
  out.write_char('\n');
}

void write_triangle_text(Output_file& out, const Triangle_indices& t, std::uint64_t offset)
{
  out.write_unsigned(t[0] + offset);
  out.write_char(' ');
  out.write_unsigned(t[1] + offset);
  out.write_char(' ');
  out.write_unsigned(t[2] + offset);
  out.write_char('\n');
}

void write_off(Output_file& out, const Triangle_soup& soup, int precision)
{
  out.write("OFF\n");
  out.write(std::to_string(soup.points.size()) + " " + std::to_string(soup.triangles.size()) + " 0\n");
  for(const Point_3d& p : soup.points)
    write_point_text(out, p, precision);
  for(const Triangle_indices& t : soup.triangles) {
    out.write("3 ");
    write_triangle_text(out, t, 0);
  }
}

void write_obj(Output_file& out, const Triangle_soup& soup, int precision)
{
  out.write("# written by ReSy\n");
  for(const Point_3d& p : soup.points) {
    out.write("v ");
    write_point_text(out, p, precision);
  }
  for(const Triangle_indices& t : soup.triangles) {
    out.write("f ");
    write_triangle_text(out, t, 1);
  }
}

void write_ply(Output_file& out, const Triangle_soup& soup, int precision, bool binary)
{
  out.write("ply\n");
  out.write(binary ? "format binary_little_endian 1.0\n" : "format ascii 1.0\n");
  out.write("comment written by ReSy\n");
  out.write("element vertex " + std::to_string(soup.points.size()) + "\n");
  out.write("property double x\nproperty double y\nproperty double z\n");
  out.write("element face " + std::to_string(soup.triangles.size()) + "\n");
  out.write("property list uchar uint vertex_indices\nend_header\n");
  if(!binary) {
    for(const Point_3d& p : soup.points)
      write_point_text(out, p, precision);
    for(const Triangle_indices& t : soup.triangles) {
      out.write("3 ");
      write_triangle_text(out, t, 0);
    }
    return;
  }
  for(const Point_3d& p : soup.points)
    for(int k = 0; k < 3; ++k) {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &p[k], sizeof bits);
      out.write_le(bits, 8);
    }
  for(const Triangle_indices& t : soup.triangles) {
    out.write_char(3);
    for(int k = 0; k < 3; ++k)
      out.write_le(t[k], 4);
  }
}

// a soup the readers would reject is not written at all
Error_code check_writable(const Triangle_soup& soup)
{
  for(const Point_3d& p : soup.points)
    if(!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])))
      return Error_code::ERROR_NON_FINITE_COORDINATE;
  const std::size_t n = soup.points.size();
  for(const Triangle_indices& t : soup.triangles)
    if(t[0] >= n || t[1] >= n || t[2] >= n)
      return Error_code::ERROR_INDEX_OUT_OF_RANGE;
  return Error_code::OK;
}

bool write_format(Output_file& out, Mesh_format format, const Triangle_soup& soup, const Write_options& options)
{
  const int precision = std::min(options.precision, 17);
  if(format == Mesh_format::OFF)
    write_off(out, soup, precision);
  else if(format == Mesh_format::OBJ)
    write_obj(out, soup, precision);
  else
    write_ply(out, soup, precision, options.binary || format == Mesh_format::PLY_BINARY_LITTLE_ENDIAN);
  return out.close();
}

} // namespace

Error_code write_triangle_soup(const std::string& path, const Triangle_soup& soup, const Write_options& options)
{
  const Mesh_format format = format_from_extension(path);
  if(format != Mesh_format::OFF && format != Mesh_format::OBJ && format != Mesh_format::PLY_ASCII)
    return Error_code::ERROR_UNKNOWN_FORMAT;
  if(const Error_code code = check_writable(soup); code != Error_code::OK)
    return code;
  // written beside the destination and renamed over it: a failure leaves the old file (or none)
  Atomic_file file(path);
  std::FILE* handle = std::fopen(file.temporary_path().c_str(), "wb");
  if(handle == nullptr)
    return Error_code::ERROR_CANNOT_WRITE_FILE;
  Output_file out(handle);
  if(!write_format(out, format, soup, options))
    return Error_code::ERROR_CANNOT_WRITE_FILE; // the temporary file is removed by `file`
  return file.commit();
}

Error_code write_triangle_soup(std::ostream& stream, Mesh_format format, const Triangle_soup& soup,
                               const Write_options& options)
{
  if(format != Mesh_format::OFF && format != Mesh_format::OBJ && format != Mesh_format::PLY_ASCII &&
     format != Mesh_format::PLY_BINARY_LITTLE_ENDIAN)
    return Error_code::ERROR_UNKNOWN_FORMAT;
  if(const Error_code code = check_writable(soup); code != Error_code::OK)
    return code;
  Output_file out(stream);
  return write_format(out, format, soup, options) ? Error_code::OK : Error_code::ERROR_CANNOT_WRITE_FILE;
}

} // namespace ReSy
