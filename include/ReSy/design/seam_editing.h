// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_DESIGN_SEAM_EDITING_H
#define RESY_DESIGN_SEAM_EDITING_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/design/Edge_loop.h>

#include <cstdint>
#include <vector>

namespace ReSy {

class Surface;
class Section;

/// What `flip_region()` changed.
struct Seam_edit_report
{
  std::size_t flipped_faces = 0;
  std::size_t seam_edges_before = 0, seam_edges_after = 0; ///< seam edges as stored
  double seam_length_before = 0., seam_length_after = 0.;
  std::size_t region_boundary_edges = 0; ///< interior edges with one triangle in the region: where the seam changes
};

/*!
 * \ingroup PkgReSyFunctions
 * seam editing (the paper's Fig. 5): reverses the stored vertex order of every triangle in `faces`. The
 * seam as stored changes exactly on the region's boundary (an edge there becomes a seam edge or stops
 * being one); the double cover, hence every topological quantity, does not change.
 * \returns `OK`, or `ERROR_INVALID_ARGUMENT` for a face id out of range or given twice
 */
Error_code flip_region(const Surface& surface, const std::vector<std::uint32_t>& faces, Triangle_soup& result,
                       Seam_edit_report& report, Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * the triangles on side a (or b) of a separating loop (sides as in `Loop_report`)
 * \returns `OK`, or `ERROR_INVALID_ARGUMENT` when the loop is refused by `check_loop()` or does not separate
 */
Error_code faces_on_side(const Surface& surface, const Edge_loop& loop, bool side_b, std::vector<std::uint32_t>& faces,
                         Error_detail* detail = nullptr);

/// the triangles whose centroid lies within `radius` of `center` (a ball region)
std::vector<std::uint32_t> faces_within(const Surface& surface, const Point_3d& center, double radius);

/*!
 * \ingroup PkgReSyFunctions
 * seam editing by region: a section whose seam avoids the interior of `region` (one flag per triangle).
 * The dual graph is walked breadth first inside each connected piece of the region before anything
 * else, so every edge inside an orientable piece joins adjacent copies; the seam falls outside, where
 * the walk's fronts meet, and is then shortened by flipping single triangles outside the region while
 * that removes seam edges. Writes the section into `section` and returns the number of seam edges
 * left inside the region (0 when every piece is orientable, such as a disk or an annulus).
 */
std::size_t section_avoiding(const Surface& surface, const std::vector<std::uint8_t>& region, Section& section);

} // namespace ReSy

#endif // RESY_DESIGN_SEAM_EDITING_H
