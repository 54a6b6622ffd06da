// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/Error_code.h>

namespace ReSy {

const char* get_error_message(Error_code code)
{
  switch(code) {
  case Error_code::OK: return "success";
  case Error_code::ERROR_CANNOT_OPEN_FILE: return "cannot open the file";
  case Error_code::ERROR_UNKNOWN_FORMAT: return "unknown file format (use .off, .obj, .ply or .stl)";
  case Error_code::ERROR_MALFORMED_FILE: return "malformed file";
  case Error_code::ERROR_TRUNCATED_FILE: return "the file ends before the data its header announces";
  case Error_code::ERROR_NON_FINITE_COORDINATE: return "a vertex coordinate is NaN or infinite";
  case Error_code::ERROR_INDEX_OUT_OF_RANGE: return "a polygon refers to a vertex that does not exist";
  case Error_code::ERROR_DEGENERATE_POLYGON: return "a polygon has a repeated vertex or fewer than 3 vertices";
  case Error_code::ERROR_EMPTY_MESH: return "the mesh has no faces";
  case Error_code::ERROR_SIZE_LIMIT: return "a count exceeds the reader's memory bound";
  case Error_code::ERROR_NON_MANIFOLD_EDGE: return "an edge has three or more faces (run 'resy repair' to split it)";
  case Error_code::ERROR_NON_MANIFOLD_VERTEX:
    return "a vertex has several fans of faces (run 'resy repair' to split it)";
  case Error_code::ERROR_CANNOT_WRITE_FILE: return "cannot write the output file";
  case Error_code::ERROR_INVALID_ARGUMENT: return "invalid argument";
  case Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM: return "the linear system could not be solved";
  case Error_code::ERROR_NOT_CONVERGED: return "the iterative method did not converge";
  }
  return "unknown error";
}

const char* get_error_name(Error_code code)
{
  switch(code) {
  case Error_code::OK: return "OK";
  case Error_code::ERROR_CANNOT_OPEN_FILE: return "ERROR_CANNOT_OPEN_FILE";
  case Error_code::ERROR_UNKNOWN_FORMAT: return "ERROR_UNKNOWN_FORMAT";
  case Error_code::ERROR_MALFORMED_FILE: return "ERROR_MALFORMED_FILE";
  case Error_code::ERROR_TRUNCATED_FILE: return "ERROR_TRUNCATED_FILE";
  case Error_code::ERROR_NON_FINITE_COORDINATE: return "ERROR_NON_FINITE_COORDINATE";
  case Error_code::ERROR_INDEX_OUT_OF_RANGE: return "ERROR_INDEX_OUT_OF_RANGE";
  case Error_code::ERROR_DEGENERATE_POLYGON: return "ERROR_DEGENERATE_POLYGON";
  case Error_code::ERROR_EMPTY_MESH: return "ERROR_EMPTY_MESH";
  case Error_code::ERROR_SIZE_LIMIT: return "ERROR_SIZE_LIMIT";
  case Error_code::ERROR_NON_MANIFOLD_EDGE: return "ERROR_NON_MANIFOLD_EDGE";
  case Error_code::ERROR_NON_MANIFOLD_VERTEX: return "ERROR_NON_MANIFOLD_VERTEX";
  case Error_code::ERROR_CANNOT_WRITE_FILE: return "ERROR_CANNOT_WRITE_FILE";
  case Error_code::ERROR_INVALID_ARGUMENT: return "ERROR_INVALID_ARGUMENT";
  case Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM: return "ERROR_CANNOT_SOLVE_LINEAR_SYSTEM";
  case Error_code::ERROR_NOT_CONVERGED: return "ERROR_NOT_CONVERGED";
  }
  return "ERROR_UNKNOWN";
}

int exit_code(Error_code code)
{
  // 1 is left for unexpected internal failures and 2 for command-line usage errors.
  return code == Error_code::OK ? 0 : 10 + static_cast<int>(code);
}

} // namespace ReSy
