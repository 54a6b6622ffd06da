// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_DESIGN_SMOOTHING_H
#define RESY_DESIGN_SMOOTHING_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/design/self_intersection_control.h>

#include <cstdint>
#include <vector>

namespace ReSy {

class Surface;
class Section;

/// The Laplacian of the smoothing step; both are orientation-free (unsigned areas and angles).
enum class Smoothing_weights
{
  UNIFORM = 0, ///< L_ij = 1 per edge, mass 1: τ is dimensionless (about 0.1 to 1)
  COTANGENT    ///< cotangent weights, lumped area mass: τ is an area of the normalized frame (about 1e-3)
};

/// The experimental section-dependent term (math-phase2.md §4.3: smoothing alone cannot see the seam).
enum class Seam_term
{
  NONE = 0, ///< orientation-free smoothing only
  /// at a vertex of a seam edge, the pull of the neighbour across the seam is reflected in the vertex's
  /// tangent plane (as transport across a seam reflects): the normal part of its Laplacian term changes
  /// sign, so the two sheets meeting at the seam are pushed apart along the normal (a fold forms there)
  REFLECT,
  /// a pressure along the section's vertex normals (area vectors summed with the shown vertex orders),
  /// which cancel at seam vertices: the two sides of the seam move in opposite directions
  PRESSURE
};

/// Knobs of `smooth_surface()`.
struct Smoothing_options
{
  int frames = 10; ///< frames after the first (frame 0 is the input)
  int steps_per_frame = 1;
  double tau = 1e-3; ///< time step of (M − τL) p' = M p (+ τ seam term), see `Smoothing_weights`
  Smoothing_weights weights = Smoothing_weights::COTANGENT;
  Seam_term seam_term = Seam_term::NONE;
  double seam_weight = 1.;   ///< the seam term's factor
  bool preserve_area = true; ///< after each step, scale about the centroid back to the initial area
  /// self-intersection control: a step that creates an intersecting pair with a triangle outside
  /// `allowed` is halved up to `max_halvings` times, then rejected (the surface stops there)
  bool control = false;
  std::vector<std::uint8_t> allowed; ///< one flag per triangle (required with control)
  int max_halvings = 6;
  bool count_self_intersections = true; ///< intersecting pairs of every frame (exact)
  bool measure_seam_distance = false;   ///< distance of the double curve to the seam in every frame
};

/// One frame of a smoothing sequence.
struct Smoothing_frame
{
  long self_intersecting_pairs = -1; ///< -1: not counted
  long pairs_outside_allowed = -1;   ///< with `allowed` given
  int halvings = 0;                  ///< control: steps of this frame that were shortened
  bool rejected = false;             ///< control stopped the surface before this frame
  double area = 0.;
  Curve_seam_distance seam_distance; ///< with `measure_seam_distance`
};

/// What `smooth_surface()` did.
struct Smoothing_report
{
  std::vector<Smoothing_frame> frames; ///< frame 0 is the input
  double seconds = 0.;
};

/*!
 * \ingroup PkgReSyFunctions
 * implicit Laplacian smoothing of `surface` in frames: `frames[k]` are the positions after k ·
 * `steps_per_frame` steps of (M − τL) p' = M p + τ G (Eigen's `SimplicialLDLT` on the normalized
 * points), with G the seam term of `section` (zero with `Seam_term::NONE`). The connectivity never
 * changes, so every frame has the input's triangles, χ and orientability bit for bit. Without a seam
 * term the result does not depend on the stored vertex orders.
 * \returns `OK`; `ERROR_INVALID_ARGUMENT` for options out of range (frames in [0, 10000], steps in
 * [1, 1000], τ > 0 and finite, an `allowed` of the wrong size with control) or a section of the wrong
 * size; `ERROR_EMPTY_MESH`; `ERROR_CANNOT_SOLVE_LINEAR_SYSTEM` when a factorization fails
 */
Error_code smooth_surface(const Surface& surface, const Section& section, const Smoothing_options& options,
                          std::vector<std::vector<Point_3d>>& frames, Smoothing_report& report,
                          Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_DESIGN_SMOOTHING_H
