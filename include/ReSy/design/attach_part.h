// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_DESIGN_ATTACH_PART_H
#define RESY_DESIGN_ATTACH_PART_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/design/Edge_loop.h>
#include <ReSy/design/canonical_parts.h>
#include <ReSy/surface/Topology_report.h>

#include <cstdint>
#include <string>
#include <vector>

namespace ReSy {

class Surface;

/// How a part's boundary runs along the loop it is glued to.
enum class Gluing_direction
{
  BEST = 0, ///< the direction of the best similarity fit
  FORWARD,  ///< the part's boundary order runs along the loop's order
  BACKWARD  ///< against it
};

/// Knobs of `attach_part()`, `attach_tube()` and `cut_handle()`.
struct Design_options
{
  bool keep_side_a = false; ///< keep side a (the smaller) and replace side b; default: replace side a
  Gluing_direction direction = Gluing_direction::BEST; ///< one-loop parts only (the topology does not depend on it)
  bool twisted = false; ///< tubes: glue so that the tube reverses the orientation (a cross-handle instead of a handle)
  int collar_rings = 2; ///< rings of vertices on both sides of each glued loop that are relaxed
  int relaxation_iterations = 10; ///< uniform Laplacian steps on the collar
  double relaxation_step = 0.5;   ///< in (0, 1]
  int tube_rings = 0;             ///< rings of a tube; 0: from its length and the loops' edge lengths
  /// self-intersection control: placement and relaxation steps that would make an intersecting pair
  /// with a triangle outside the allowed set are shortened (halved) or rejected
  bool control = false;
  int max_halvings = 8;
  /// extra allowed triangles, in the input's numbering (the new part's triangles are always allowed,
  /// and so are the input's triangles that already intersect)
  std::vector<std::uint32_t> allowed_faces;
  bool count_self_intersections = true; ///< count intersecting pairs before and after (exact; costs a box pass)
  Part_options part;
};

/// What a design operation did, with the topology before and after.
struct Design_report
{
  std::string operation; ///< "attach", "attach-tube" or "cut-handle"
  std::string part;      ///< the part's name ("tube" or "twisted tube" for tubes, "2 caps" for cut-handle)
  Topology_report before, after;
  long expected_euler_characteristic = 0;
  Tristate expected_orientable = Tristate::UNKNOWN; ///< UNKNOWN where it is not predicted (cut-handle)
  long part_euler_characteristic = 0;
  std::size_t removed_faces = 0;         ///< triangles of the replaced side(s)
  long removed_euler_characteristic = 0; ///< V - E + F of the replaced side(s) with their loops
  std::size_t added_faces = 0;           ///< triangles of the part(s)
  std::size_t loop_vertices = 0;         ///< of the (first) loop
  std::size_t placement_shift = 0;       ///< loop vertex i took part boundary vertex (shift ± i)
  bool placement_reversed = false;       ///< the part's boundary runs against the loop
  bool placement_mirrored = false;       ///< the part was mirrored so that it lies on the removed side
  double placement_rms = 0.;             ///< distance of the fitted boundary to the loop, root mean square
  double placement_scale = 1.;
  int placement_halvings = 0; ///< control: times the part was flattened by half
  std::size_t collar_vertices = 0;
  int relaxation_iterations = 0, relaxation_halvings = 0, relaxation_rejected = 0;
  long self_intersecting_pairs_before = -1, self_intersecting_pairs_after = -1; ///< -1: not counted
  long pairs_outside_allowed = -1; ///< intersecting pairs with a triangle outside the allowed set (-1: not counted)
  double seconds = 0.;
};

/*!
 * \ingroup PkgReSyFunctions
 * replaces one side of the separating loop `loop` by the canonical part `kind`: removes side a (or b
 * with `keep_side_a`), builds the part with a boundary of as many vertices as the loop, places it by
 * the similarity that best maps its boundary onto the loop (every cyclic shift, both directions; the
 * part is mirrored if it would lie on the kept side), glues it by index (boundary vertex ↦ loop
 * vertex), and relaxes a collar. The result is checked against the bookkeeping
 * χ' = χ − χ(removed side) + χ(part) and orientability (kept side and part orientable) with the
 * topology report; a mismatch is an error, never a silently changed topology.
 * \returns `OK`; `ERROR_INVALID_ARGUMENT` for a loop that is not separating or does not pass
 * `check_loop()`, or a part that cannot have the loop's vertex count; `ERROR_NOT_CONVERGED` when
 * control cannot place the part without a pair outside the allowed set
 */
Error_code attach_part(const Surface& surface, const Edge_loop& loop, Part_kind kind, const Design_options& options,
                       Triangle_soup& result, Design_report& report, Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * removes side a (or b) of two disjoint separating loops and joins the two holes by a tube. The
 * gluing direction at the second hole is chosen on the double cover: the kept surface's boundary
 * orientations at the two loops, read in one sheet of the cover, are matched so that the tube keeps
 * the orientation (a handle), or, with `twisted`, reverses it (a cross-handle). On a non-orientable
 * surface the two are homeomorphic. Geometry: the tube follows a cubic curve from hole to hole and
 * enters the second hole from the other side of the surface when the gluing demands it.
 * \returns as `attach_part()`; also `ERROR_INVALID_ARGUMENT` when the removed sides overlap or
 * contain the other loop
 */
Error_code attach_tube(const Surface& surface, const Edge_loop& first, const Edge_loop& second,
                       const Design_options& options, Triangle_soup& result, Design_report& report,
                       Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * handle removal: cuts along the two-sided non-separating loop `loop` (χ unchanged, two more
 * boundary loops), pulls the two copies of the loop apart by half a ring, and caps each with a flat
 * disk glued by index, so χ grows by 2. A cross-handle's removal may leave an orientable surface
 * (a Klein bottle along a two-sided loop gives a sphere).
 * \returns `OK`; `ERROR_INVALID_ARGUMENT` for a one-sided or separating loop, or one `check_loop()`
 * refuses
 */
Error_code cut_handle(const Surface& surface, const Edge_loop& loop, const Design_options& options,
                      Triangle_soup& result, Design_report& report, Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_DESIGN_ATTACH_PART_H
