// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SRC_COVER_COVER_BASE_H
#define RESY_SRC_COVER_COVER_BASE_H

// Private to the cover layer: the base a cover is built on (the input, or its refinement where two
// branch points share an edge), and small D_N helpers on permutations of sheet labels.

#include <ReSy/cover/Branched_cover.h>

#include <cstdint>
#include <vector>

namespace ReSy {
namespace internal {

/// the edges of `surface` whose two ends are branch points of `matchings`, increasing
std::vector<std::uint32_t> edges_between_branch_points(const Surface& surface, const Face_matchings& matchings);

/*!
 * the base of a cover: a copy of the input when `split` is empty, else the input with the edges
 * `split` cut at their midpoints (red-green: a face with one, two or three marked sides becomes
 * two, three or four children with the parent's orientation and directions) and its matchings
 * recomputed; checks that every input vertex keeps its index numerator.
 */
Error_code make_cover_base(const std::shared_ptr<const Surface>& surface, const Corner_geometry& geometry,
                           const Face_matchings& matchings, const std::vector<std::uint32_t>& split, Cover_base& base,
                           Error_detail* detail);

/// true when `v` lies on a boundary edge of `surface`
std::vector<std::uint8_t> boundary_vertices(const Surface& surface);

} // namespace internal
} // namespace ReSy

#endif // RESY_SRC_COVER_COVER_BASE_H
