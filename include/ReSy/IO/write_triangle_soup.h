// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_IO_WRITE_TRIANGLE_SOUP_H
#define RESY_IO_WRITE_TRIANGLE_SOUP_H

#include <ReSy/Error_code.h>
#include <ReSy/IO/read_triangle_soup.h>
#include <ReSy/Triangle_soup.h>

#include <iosfwd>
#include <string>

namespace ReSy {

/// Knobs of `write_triangle_soup()`.
struct Write_options
{
  bool binary = false; ///< PLY only: write binary little-endian instead of ASCII
  /// significant digits of coordinates in text formats (17 round-trips a double; larger values act
  /// as 17); 0 or less writes the shortest text that reads back to the same double
  int precision = 17;
};

/*!
 * \ingroup PkgReSyFunctions
 * writes `soup` to `path` as OFF, OBJ or PLY (chosen by the extension), keeping every triangle's
 * vertex order and every vertex index. STL is not written: it cannot keep the indices. The file is
 * written beside `path` under a temporary name and renamed over it (`ReSy::Atomic_file`), so a
 * failure (a full disk, a size limit) leaves the previous file, or none, never a truncated one.
 * \returns `Error_code::OK`, `ERROR_UNKNOWN_FORMAT` (also for `.stl`), `ERROR_CANNOT_WRITE_FILE`
 * (nothing is left behind), or, before anything is written, `ERROR_NON_FINITE_COORDINATE`
 * or `ERROR_INDEX_OUT_OF_RANGE` for a soup that the readers would reject
 */
Error_code write_triangle_soup(const std::string& path, const Triangle_soup& soup,
                               const Write_options& options = Write_options());

/// the same to a stream (for example standard output) in the named `format`: `OFF`, `OBJ`,
/// `PLY_ASCII` (binary little-endian with `Write_options::binary`) or `PLY_BINARY_LITTLE_ENDIAN`;
/// other formats give `ERROR_UNKNOWN_FORMAT`. Binary PLY needs a stream opened in binary mode.
Error_code write_triangle_soup(std::ostream& out, Mesh_format format, const Triangle_soup& soup,
                               const Write_options& options = Write_options());

} // namespace ReSy

#endif // RESY_IO_WRITE_TRIANGLE_SOUP_H
