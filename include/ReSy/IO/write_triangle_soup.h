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
  int precision = 17;    ///< significant digits of coordinates in text formats (17 round-trips a double)
};

/*!
 * \ingroup PkgReSyFunctions
 * writes `soup` to `path` as OFF, OBJ or PLY (chosen by the extension), keeping every triangle's
 * vertex order and every vertex index.
 * \returns `Error_code::OK`, `ERROR_UNKNOWN_FORMAT` or `ERROR_CANNOT_WRITE_FILE`
 */
Error_code write_triangle_soup(const std::string& path,
                               const Triangle_soup& soup,
                               const Write_options& options = Write_options());

} // namespace ReSy

#endif // RESY_IO_WRITE_TRIANGLE_SOUP_H
