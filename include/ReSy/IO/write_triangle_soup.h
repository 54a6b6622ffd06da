// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_IO_WRITE_TRIANGLE_SOUP_H
#define RESY_IO_WRITE_TRIANGLE_SOUP_H

#include <ReSy/Error_code.h>
#include <ReSy/IO/read_triangle_soup.h>
#include <ReSy/Triangle_soup.h>

#include <string>

namespace ReSy {

/// Knobs of `write_triangle_soup()`.
struct Write_options
{
  bool binary = false;   ///< PLY only: write binary little-endian instead of ASCII
  /// significant digits of coordinates in text formats (17 round-trips a double; larger values act
  /// as 17); 0 or less writes the shortest text that reads back to the same double
  int precision = 17;
};

/*!
 * \ingroup PkgReSyFunctions
 * writes `soup` to `path` as OFF, OBJ or PLY (chosen by the extension), keeping every triangle's
 * vertex order and every vertex index. STL is not written: it cannot keep the indices.
 * \returns `Error_code::OK`, `ERROR_UNKNOWN_FORMAT` (also for `.stl`), `ERROR_CANNOT_WRITE_FILE`
 * (a partly written file is removed), or, before anything is written, `ERROR_NON_FINITE_COORDINATE`
 * or `ERROR_INDEX_OUT_OF_RANGE` for a soup that the readers would reject
 */
Error_code write_triangle_soup(const std::string& path,
                               const Triangle_soup& soup,
                               const Write_options& options = Write_options());

} // namespace ReSy

#endif // RESY_IO_WRITE_TRIANGLE_SOUP_H
