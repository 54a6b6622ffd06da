// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_ERROR_CODE_H
#define RESY_ERROR_CODE_H

#include <cstddef>
#include <string>
#include <utility>

namespace ReSy {

/*!
 * \ingroup PkgReSyRef
 * Input-dependent failures. Every ReSy function that can fail on user data returns one of these;
 * contract violations are `CGAL_precondition`s instead. The command-line tool maps each value to
 * its own exit code (`exit_code()`). The type is `[[nodiscard]]`: a call whose code is ignored is
 * a compiler warning (an error in the CI's strict build).
 */
// (clang-format 14 reads the attribute as the start of an initializer list)
// clang-format off
enum class [[nodiscard]] Error_code
{
  OK = 0,
  ERROR_CANNOT_OPEN_FILE,           ///< missing or unreadable file
  ERROR_UNKNOWN_FORMAT,             ///< the file extension names no supported format
  ERROR_MALFORMED_FILE,             ///< a token or header that does not parse
  ERROR_TRUNCATED_FILE,             ///< the file ends before the data its header announces
  ERROR_NON_FINITE_COORDINATE,      ///< NaN or infinite vertex coordinate
  ERROR_INDEX_OUT_OF_RANGE,         ///< a polygon refers to a vertex that does not exist
  ERROR_DEGENERATE_POLYGON,         ///< a polygon with a repeated vertex or fewer than 3 vertices
  ERROR_EMPTY_MESH,                 ///< no polygon at all
  ERROR_SIZE_LIMIT,                 ///< a count beyond the reader's memory bound
  ERROR_NON_MANIFOLD_EDGE,          ///< an edge with three or more faces: no double cover exists
  ERROR_NON_MANIFOLD_VERTEX,        ///< a vertex whose faces form several fans (where one tangent plane is needed)
  ERROR_CANNOT_WRITE_FILE,          ///< the output file could not be written
  ERROR_INVALID_ARGUMENT,           ///< an argument outside its documented range
  ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, ///< a factorization or solve failed
  ERROR_NOT_CONVERGED               ///< an iterative method did not reach its tolerance
};
// clang-format on

/*!
 * \ingroup PkgReSyRef
 * What went wrong, beyond the `Error_code`: the one channel every ReSy function uses for details
 * (readers, surface validation, solvers, editing refusals). Functions take an optional
 * `Error_detail*`; on failure they fill it, on success they leave it unchanged.
 */
struct Error_detail
{
  /// one line naming the problem and the element (for example "vertex 12 has 2 separate fans of
  /// triangles"); without the file name, which the caller knows
  std::string message;
  /// 1-based line of a text file where the problem is, 0 when it has no line
  std::size_t line = 0;
};

namespace internal {
/// stores `message` (and `line`) in `detail` when it is given, and returns `code`
inline Error_code fail(Error_code code, Error_detail* detail, std::string message, std::size_t line = 0)
{
  if(detail) {
    detail->message = std::move(message);
    detail->line = line;
  }
  return code;
}
} // namespace internal

/// returns a one-line English description of `code`
const char* get_error_message(Error_code code);

/// returns the short stable name of `code` (for example `"ERROR_EMPTY_MESH"`), used in JSON output
const char* get_error_name(Error_code code);

/// returns the process exit code the `resy` tool uses for `code` (0 for `OK`, distinct values otherwise)
int exit_code(Error_code code);

} // namespace ReSy

#endif // RESY_ERROR_CODE_H
