// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SRC_DESIGN_ASSEMBLY_H
#define RESY_SRC_DESIGN_ASSEMBLY_H

// Private to the design layer: a soup being assembled from kept triangles and placed parts, glued by
// index, then relaxed, compacted and checked.

#include <ReSy/design/attach_part.h>
#include <ReSy/design/canonical_parts.h>
#include <ReSy/design/self_intersection_control.h>
#include <ReSy/surface/Surface.h>

#include <cstdint>
#include <functional>
#include <vector>

namespace ReSy {
namespace design_internal {

struct Assembly
{
  Triangle_soup soup;                      ///< points: the input's (or the cut's) first, then new ones
  std::vector<std::uint8_t> allowed;       ///< per triangle: allowed to intersect (control)
  std::vector<std::uint32_t> collar_seeds; ///< glued loop vertices: the collar grows from them
  std::vector<Face_pair> input_pairs;      ///< the input's intersecting pairs (when counted)
};

/// starts an assembly with the triangles of `surface` (or of `cut`, when given) whose `keep` flag is
/// set; allowed: the input's intersecting triangles and `options.allowed_faces`
void start_assembly(const Surface& surface, const Triangle_soup* cut, const std::vector<std::uint8_t>& keep,
                    const Design_options& options, Assembly& assembly, Design_report& report);

/// appends triangles made of existing vertices (a tube, an adapter) as allowed new triangles
void append_new_triangles(Assembly& assembly, const std::vector<Triangle_indices>& triangles);

/// triangles joining ring `a` to ring `b` (both closed, in the same direction, starting together):
/// |a| + |b| triangles, each ring edge in one of them
void zip_rings(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b,
               std::vector<Triangle_indices>& out);

/*!
 * places `part` at the loop `loop` (vertex ids of the assembly, in order): its boundary is fitted onto
 * the loop (or, when the part's boundary is coarser, onto the loop resampled, and joined to the loop by
 * a ring of triangles), on the side of `away` (a point of the removed side; the part is mirrored if it
 * would lie on the other side), glued by index, and its distances to the loop's plane scaled by
 * `flatten` (1: as placed).
 */
void place_part(const Canonical_part& part, const std::vector<std::uint32_t>& loop, const Point_3d& away,
                Gluing_direction direction, double flatten, Assembly& assembly, Design_report& report);

/// builds an assembly with its parts flattened by the given factor (see `place_part()`)
using Assembly_builder = std::function<Error_code(double flatten, Assembly& assembly, Design_report& report)>;

/*!
 * builds and finishes an assembly (`finish_assembly()`). With control, a result with an intersecting
 * pair outside the allowed set is built again with its parts flattened by half, up to
 * `options.max_halvings` times, then refused (`ERROR_NOT_CONVERGED`).
 */
Error_code build_with_control(const Assembly_builder& build, const Design_options& options, Design_report& report,
                              Triangle_soup& result, Error_detail* detail);

/// the loop-vertex count a part is built with for a loop of `m` vertices (coarser parts get a ring
/// of triangles to the loop)
std::size_t part_boundary_size(Part_kind kind, std::size_t m);

/// relaxes the collar, counts intersecting pairs, drops unused points and checks the topology
/// against `report.expected_*` (an error when they differ); writes `result`
Error_code finish_assembly(Assembly& assembly, const Design_options& options, Design_report& report,
                           Triangle_soup& result, Error_detail* detail);

/// the mean of the points of the triangles marked in `faces`
Point_3d centroid_of_faces(const Surface& surface, const std::vector<std::uint8_t>& faces);

/// the topology of the triangles of `surface` marked in `faces` (as their own soup)
Topology_report topology_of_faces(const Surface& surface, const std::vector<std::uint8_t>& faces);

} // namespace design_internal
} // namespace ReSy

#endif // RESY_SRC_DESIGN_ASSEMBLY_H
