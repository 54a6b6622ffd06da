// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/IO/read_triangle_soup.h>

#include "IO/read_support.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <system_error>

namespace ReSy {

Mesh_format format_from_extension(const std::string& path)
{
  // only the last path component can carry the extension ("dir.off/mesh" has none)
  const std::size_t slash = path.find_last_of("/\\");
  const std::size_t dot = path.find_last_of('.');
  if(dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return Mesh_format::UNKNOWN;
  std::string extension = path.substr(dot + 1);
  for(char& c : extension)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if(extension == "off")
    return Mesh_format::OFF;
  if(extension == "obj")
    return Mesh_format::OBJ;
  if(extension == "ply")
    return Mesh_format::PLY_ASCII;
  if(extension == "stl")
    return Mesh_format::STL_ASCII;
  return Mesh_format::UNKNOWN;
}

const char* format_name(Mesh_format format)
{
  switch(format) {
  case Mesh_format::UNKNOWN: return "unknown";
  case Mesh_format::OFF: return "off";
  case Mesh_format::OBJ: return "obj";
  case Mesh_format::PLY_ASCII: return "ply-ascii";
  case Mesh_format::PLY_BINARY_LITTLE_ENDIAN: return "ply-binary-le";
  case Mesh_format::PLY_BINARY_BIG_ENDIAN: return "ply-binary-be";
  case Mesh_format::STL_ASCII: return "stl-ascii";
  case Mesh_format::STL_BINARY: return "stl-binary";
  }
  return "unknown";
}

namespace {

// on failure only the format and the reason remain: counts of a half-read file would mislead
Error_code fail(Error_code code, std::size_t line, std::string message, Triangle_soup& soup, Read_report& report)
{
  soup = Triangle_soup();
  const Mesh_format format = report.format;
  report = Read_report();
  report.format = format;
  report.error.line = line;
  report.error.message = std::move(message);
  return code;
}

} // namespace

Error_code read_triangle_soup_from_buffer(const char* data, std::size_t size, Mesh_format format, Triangle_soup& soup,
                                          Read_report& report, const Read_options& options)
{
  soup = Triangle_soup();
  report = Read_report();
  report.format = format;
  if(data == nullptr)
    size = 0;
  try {
    internal::Soup_builder builder(soup, report, options);
    switch(format) {
    case Mesh_format::OFF:
    case Mesh_format::OBJ:
    case Mesh_format::PLY_ASCII:
    case Mesh_format::PLY_BINARY_LITTLE_ENDIAN:
    case Mesh_format::PLY_BINARY_BIG_ENDIAN: {
      // text, or a text header: a UTF-8 byte-order mark is skipped (line numbers do not change)
      const std::size_t mark = internal::byte_order_mark_size(data, size);
      report.byte_order_mark = mark > 0;
      if(format == Mesh_format::OFF)
        internal::read_off(data + mark, size - mark, builder);
      else if(format == Mesh_format::OBJ)
        internal::read_obj(data + mark, size - mark, builder);
      else
        internal::read_ply(data + mark, size - mark, builder, report.format);
      break;
    }
    case Mesh_format::STL_ASCII:
    case Mesh_format::STL_BINARY:
      internal::read_stl(data, size, builder, format == Mesh_format::STL_ASCII, report.format);
      break;
    case Mesh_format::UNKNOWN:
    default: return fail(Error_code::ERROR_UNKNOWN_FORMAT, 0, "unknown mesh format", soup, report);
    }
    builder.finish();
  } catch(const internal::Read_failure& failure) {
    return fail(failure.code, failure.line, failure.message, soup, report);
  } catch(const std::bad_alloc&) {
    return fail(Error_code::ERROR_SIZE_LIMIT, 0, "out of memory while reading", soup, report);
  } catch(const std::length_error&) {
    return fail(Error_code::ERROR_SIZE_LIMIT, 0, "out of memory while reading", soup, report);
  }
  return Error_code::OK;
}

Error_code read_triangle_soup(const std::string& path, Triangle_soup& soup, Read_report& report,
                              const Read_options& options)
{
  soup = Triangle_soup();
  report = Read_report();
  const Mesh_format format = format_from_extension(path);
  if(format == Mesh_format::UNKNOWN)
    return fail(Error_code::ERROR_UNKNOWN_FORMAT, 0, "unknown file extension (use .off, .obj, .ply or .stl)", soup,
                report);

  // fopen accepts directories on Linux, and their "size" is meaningless
  std::error_code ec;
  if(!std::filesystem::is_regular_file(path, ec))
    return fail(Error_code::ERROR_CANNOT_OPEN_FILE, 0,
                std::filesystem::exists(path, ec) ? "not a regular file" : "no such file", soup, report);

  std::FILE* file = std::fopen(path.c_str(), "rb");
  if(file == nullptr)
    return fail(Error_code::ERROR_CANNOT_OPEN_FILE, 0, "cannot open the file for reading", soup, report);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> closer(file, &std::fclose);
  const auto file_size = std::filesystem::file_size(path, ec);
  if(ec)
    return fail(Error_code::ERROR_CANNOT_OPEN_FILE, 0, "cannot determine the file size", soup, report);

  // one read of the whole file; the parsers then work on memory only
  std::unique_ptr<char[]> buffer;
  const auto size = static_cast<std::size_t>(file_size);
  try {
    buffer.reset(new char[size == 0 ? 1 : size]);
  } catch(const std::bad_alloc&) {
    return fail(Error_code::ERROR_SIZE_LIMIT, 0, "the file does not fit in memory", soup, report);
  }
  if(size > 0 && std::fread(buffer.get(), 1, size, file) != size)
    return fail(Error_code::ERROR_CANNOT_OPEN_FILE, 0, "read error", soup, report);
  closer.reset();

  return read_triangle_soup_from_buffer(buffer.get(), size, format, soup, report, options);
}

} // namespace ReSy
