// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_IO_READ_TRIANGLE_SOUP_H
#define RESY_IO_READ_TRIANGLE_SOUP_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>

#include <cstddef>
#include <string>

namespace ReSy {

/// the file formats ReSy reads and writes
enum class Mesh_format
{
  UNKNOWN,
  OFF,
  OBJ,
  PLY_ASCII,
  PLY_BINARY_LITTLE_ENDIAN,
  PLY_BINARY_BIG_ENDIAN,
  STL_ASCII,
  STL_BINARY
};

/// returns `OFF`, `OBJ`, `PLY_ASCII` (for any `.ply`), `STL_ASCII` (for any `.stl`) or `UNKNOWN`
/// from the extension of `path` (case-insensitive); the PLY/STL flavour is decided from the content
Mesh_format format_from_extension(const std::string& path);

/// returns a short lower-case name of `format` such as `"ply-binary-le"`
const char* format_name(Mesh_format format);

/// Knobs of `read_triangle_soup()`. The bounds make a hostile header an error, not an allocation.
struct Read_options
{
  std::size_t max_vertices = std::size_t(1) << 28; ///< larger claimed or actual counts give `ERROR_SIZE_LIMIT`
  std::size_t max_faces = std::size_t(1) << 28;    ///< likewise for polygons (before triangulation)
  /// when true, polygons with a repeated vertex or fewer than 3 vertices are dropped and counted in
  /// `Read_report::dropped_degenerate_polygons` instead of giving `ERROR_DEGENERATE_POLYGON`
  bool drop_degenerate_polygons = false;
  /// when true, a triangle (3 vertices) with a repeated vertex is kept as stored and counted in
  /// `Read_report::repeated_vertex_triangles` (`ReSy::Surface` accepts it and the topology report
  /// counts it as degenerate); other degenerate polygons follow `drop_degenerate_polygons`
  bool keep_repeated_vertex_triangles = false;
};

/// What a reader saw, and on failure where and why.
struct Read_report
{
  Mesh_format format = Mesh_format::UNKNOWN;
  std::size_t polygons = 0;                    ///< polygons in the file (accepted ones)
  std::size_t triangulated_polygons = 0;       ///< polygons with more than 3 vertices that were split
  std::size_t dropped_degenerate_polygons = 0; ///< only with `Read_options::drop_degenerate_polygons`
  std::size_t stl_merged_points = 0;           ///< STL stores no indices: corners with equal coordinates are one vertex
  std::size_t repeated_vertex_triangles = 0;   ///< only with `Read_options::keep_repeated_vertex_triangles`
  bool byte_order_mark = false;                ///< the text began with a UTF-8 byte-order mark (skipped)
  /// records after the ones the file declares, ignored: non-blank, non-comment lines after the last
  /// OFF face or ASCII PLY element, whole 50-byte triangles after the count of a binary STL
  std::size_t ignored_trailing_records = 0;
  std::size_t ignored_trailing_bytes = 0; ///< binary STL and PLY: bytes after the declared data, ignored
  Error_detail error; ///< on failure: one line naming the problem (without the path) and, for text formats, its line
};

/*!
 * \ingroup PkgReSyFunctions
 * reads the OFF, OBJ, PLY (ASCII and binary) or STL (ASCII and binary) file `path` into `soup`
 * exactly as stored: the vertex order of every polygon is kept, no vertex is welded or duplicated.
 * Polygons with more than 3 vertices are triangulated without changing their orientation (quads by
 * the shorter diagonal, larger polygons by a fan). STL, which has no vertex indices, identifies
 * corners whose coordinates are equal as numbers (so 0.0 and -0.0 are the same; the first
 * appearance is stored).
 *
 * Format details: text may begin with a UTF-8 byte-order mark (skipped and reported; UTF-16 text is
 * refused with `ERROR_MALFORMED_FILE`). OFF vertex and face records are one per line (extra columns
 * such as colours are ignored); OBJ faces may refer to vertices defined later; PLY elements other
 * than `vertex` and `face` are skipped, and binary input is checked against the sizes its header
 * implies before anything is allocated; STL is binary when its size is 84 + 50 n bytes for the count
 * n it stores (or when it does not start with `solid`). Data after what the header declares (OFF
 * faces, PLY elements, binary STL triangles) is ignored and counted in `report`.
 *
 * \returns `Error_code::OK`, or the reason the file was rejected (details in `report.error`).
 * On failure `soup` is left empty and the counts of `report`
 * are zero.
 */
Error_code read_triangle_soup(const std::string& path, Triangle_soup& soup, Read_report& report,
                              const Read_options& options = Read_options());

/// the same from a memory buffer with a known format (`PLY_ASCII` and `STL_ASCII` also detect
/// binary content); used by the fuzzing targets and tests
Error_code read_triangle_soup_from_buffer(const char* data, std::size_t size, Mesh_format format, Triangle_soup& soup,
                                          Read_report& report, const Read_options& options = Read_options());

} // namespace ReSy

#endif // RESY_IO_READ_TRIANGLE_SOUP_H
