// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_DESIGN_DESIGN_IO_H
#define RESY_DESIGN_DESIGN_IO_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>

#include <string>
#include <vector>

namespace ReSy {

/// true when `a` and `b` name the same file (the same file on disk, or the same normalized path
/// when one of them does not exist yet)
bool is_same_file(const std::string& a, const std::string& b);

/*!
 * \ingroup PkgReSyFunctions
 * refuses an output path that names one of `inputs` (`ERROR_INVALID_ARGUMENT`, "the output would
 * overwrite an input"); empty input names (built-in surfaces) are skipped
 */
Error_code check_output_path(const std::string& output, const std::vector<std::string>& inputs,
                             Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * writes `soup` with `write_triangle_soup()` to a temporary file in the folder of `path` (same
 * extension) and renames it over `path`, so that a reader never sees a half-written file
 * \returns as `write_triangle_soup()`
 */
Error_code write_soup_atomically(const std::string& path, const Triangle_soup& soup, Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * writes `text` to a temporary file in the folder of `path` and renames it over `path`
 * \returns `OK` or `ERROR_CANNOT_WRITE_FILE`
 */
Error_code write_text_atomically(const std::string& path, const std::string& text, Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_DESIGN_DESIGN_IO_H
