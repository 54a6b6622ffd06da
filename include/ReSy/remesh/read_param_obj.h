// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_REMESH_READ_PARAM_OBJ_H
#define RESY_REMESH_READ_PARAM_OBJ_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/surface/Section.h>

#include <array>
#include <string>
#include <vector>

namespace ReSy {

/// The content of an OBJ written by `write_param_obj()` (`resy param -o`).
struct Param_obj
{
  Triangle_soup soup;                           ///< the points and triangles, as stored
  int n = 0;                                    ///< N from the header comment
  double scale = 0.;                            ///< the scale from the header comment
  Section section;                              ///< the section bits from the comments
  std::vector<std::array<double, 2>> corner_uv; ///< per corner 3f+k, the `vt` the face refers to
};

/*!
 * \ingroup PkgReSyFunctions
 * reads an OBJ written by `write_param_obj()`: the header comment `# resy param: … N = n, scale h`,
 * the `# section` bit lines, `v`, `vt` and triangles `f a/ta b/tb c/tc` (every corner with its `vt`).
 * The values are read as written (17 significant digits round-trip a double); make the exact map with
 * `seamless_map_from_corners()`.
 * \returns `OK`; `ERROR_CANNOT_OPEN_FILE`; `ERROR_MALFORMED_FILE` (with the line) for a line that does not
 * parse, a face that is not a triangle with texture indices, a missing header or section bits that do
 * not match the faces; `ERROR_INDEX_OUT_OF_RANGE` for an index beyond the `v` or `vt` lines;
 * `ERROR_NON_FINITE_COORDINATE`
 */
Error_code read_param_obj(const std::string& path, Param_obj& obj, Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_REMESH_READ_PARAM_OBJ_H
