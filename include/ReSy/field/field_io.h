// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_FIELD_IO_H
#define RESY_FIELD_FIELD_IO_H

#include <ReSy/Error_code.h>
#include <ReSy/field/Design_element.h>
#include <ReSy/field/Reflection_field.h>
#include <ReSy/field/singularities.h>

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace ReSy {

/*!
 * \ingroup PkgReSyFunctions
 * writes `field` in the ReSy field text format (doc/field_file_format.md, version 2): the
 * symmetry, the frame convention, the mesh sizes and the fingerprint of its stored triangles, one
 * line `re im dx dy dz` per vertex (the representative and the first direction in 3D), and
 * optionally the singular triangles. The path variant writes through `ReSy::Atomic_file`.
 * \returns `OK` or `ERROR_CANNOT_WRITE_FILE`
 */
Error_code write_reflection_field(std::ostream& out, const Reflection_field& field,
                                  const Singularity_report* singularities = nullptr);
Error_code write_reflection_field(const std::string& path, const Reflection_field& field,
                                  const Singularity_report* singularities = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * the fingerprint of the stored triangles that a field file records (doc/field_file_format.md):
 * the 64-bit FNV-1a hash of the vertex count and the face count (8 bytes each, little-endian)
 * followed by the three vertex indices of every triangle in file order (4 bytes each,
 * little-endian). A field's values are stored in frames that depend on the triangles and their
 * vertex orders, so the same points stored with other triangle orders have another fingerprint.
 * Coordinates do not enter: a field stays readable on a moved or rescaled copy of the mesh.
 */
std::uint64_t triangle_soup_fingerprint(const Triangle_soup& soup);

/// What `read_reflection_field()` found in a file besides the values.
struct Field_file_info
{
  int version = 0;               ///< the format version of the file (1 or 2)
  bool has_fingerprint = false;  ///< false for version-1 files: only the vertex and face counts could be checked
  std::uint64_t fingerprint = 0; ///< the fingerprint stored in the file (checked against the surface)
};

/*!
 * \ingroup PkgReSyFunctions
 * reads a field written by `write_reflection_field()` for the mesh of `surface`: the vertex and
 * face counts, the frame convention and, in files of format version 2, the fingerprint of the
 * stored triangles (`triangle_soup_fingerprint()`) must match. Files of version 1 have no
 * fingerprint and are accepted on counts alone; `info->has_fingerprint` tells the caller, who
 * should warn.
 * \returns `OK`, `ERROR_CANNOT_OPEN_FILE`, `ERROR_MALFORMED_FILE`, `ERROR_TRUNCATED_FILE`,
 * `ERROR_NON_FINITE_COORDINATE`, or `ERROR_INVALID_ARGUMENT` (the file belongs to another mesh, or
 * to the same points stored with other triangles or vertex orders)
 */
Error_code read_reflection_field(std::istream& in, const std::shared_ptr<const Field_surface>& surface,
                                 Reflection_field& field, Error_detail& report, Field_file_info* info = nullptr);
Error_code read_reflection_field(const std::string& path, const std::shared_ptr<const Field_surface>& surface,
                                 Reflection_field& field, Error_detail& report, Field_file_info* info = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * reads design elements in the constraint text format (doc/field_file_format.md). Locations are
 * checked against `surface`; `point x y z` locations become the nearest vertex. `symmetry` receives
 * the value of an optional `symmetry N` line (0 when absent).
 * \returns `OK`, `ERROR_CANNOT_OPEN_FILE`, `ERROR_MALFORMED_FILE` (unknown keyword, missing or
 * malformed number), `ERROR_INDEX_OUT_OF_RANGE`, `ERROR_NON_FINITE_COORDINATE`, `ERROR_INVALID_ARGUMENT`
 * (k = 0, zero direction, negative weight)
 */
Error_code read_design_elements(std::istream& in, const Field_surface& surface, std::vector<Design_element>& elements,
                                int& symmetry, Error_detail& report);
Error_code read_design_elements(const std::string& path, const Field_surface& surface,
                                std::vector<Design_element>& elements, int& symmetry, Error_detail& report);

/// writes `elements` in the constraint text format (for round trips and examples)
Error_code write_design_elements(std::ostream& out, const std::vector<Design_element>& elements, int symmetry);

/*!
 * \ingroup PkgReSyFunctions
 * writes N short line segments per vertex (the field's directions, `length_fraction` times the
 * mean edge length long) as an OBJ (`v` and `l` records) or an ASCII PLY (vertices and edges),
 * chosen by the extension of `path` (`.obj` or `.ply`).
 * \returns `OK`, `ERROR_UNKNOWN_FORMAT` or `ERROR_CANNOT_WRITE_FILE`
 */
Error_code write_field_glyphs(const std::string& path, const Reflection_field& field, double length_fraction = 0.4);

} // namespace ReSy

#endif // RESY_FIELD_FIELD_IO_H
