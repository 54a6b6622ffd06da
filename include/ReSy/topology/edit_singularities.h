// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TOPOLOGY_EDIT_SINGULARITIES_H
#define RESY_TOPOLOGY_EDIT_SINGULARITIES_H

#include <ReSy/Error_code.h>
#include <ReSy/field/Reflection_field.h>
#include <ReSy/field/connection_laplacian.h>
#include <ReSy/field/singularities.h>

#include <cstdint>
#include <string>
#include <vector>

namespace ReSy {

/// The topology of a set of triangles (`region_topology()`).
struct Region_topology
{
  std::size_t vertices = 0;
  std::size_t edges = 0;
  std::size_t faces = 0;
  long euler_characteristic = 0;  ///< V − E + F of the set
  std::size_t boundary_loops = 0; ///< cycles of edges with one side in the set (surface boundary included)
  std::size_t components = 0;     ///< connected through edges
  bool manifold_boundary = true;  ///< every boundary vertex has exactly two boundary edges
  /// a topological disk: connected, χ = 1, one boundary loop that does not touch itself
  bool is_disk() const
  {
    return components == 1 && euler_characteristic == 1 && boundary_loops == 1 && manifold_boundary;
  }
};

/// the topology of the triangles `faces` of `surface` (duplicates are ignored)
Region_topology region_topology(const Field_surface& surface, const std::vector<std::uint32_t>& faces);

/// Knobs of the topological edits.
struct Edit_options
{
  int initial_rings = 1; ///< the region is the dual path dilated by this many vertex rings …
  int max_rings = 6;     ///< … grown one ring at a time up to this many while the edit fails
  Laplacian_weights weights = Laplacian_weights::COTAN;
};

/// What an edit did (or why it refused).
struct Edit_report
{
  bool success = false;
  std::string reason;                      ///< one sentence on success or refusal
  int rings = 0;                           ///< the dilation of the region that was used (or tried last)
  std::vector<std::uint32_t> region_faces; ///< the region R (sorted)
  std::size_t free_vertices = 0;           ///< vertices re-solved: those of R's interior
  std::size_t singularities_before = 0;
  std::size_t singularities_after = 0;
  long numerator_sum_before = 0; ///< Σ N·I(f) before (N·χ plus boundary turning)
  long numerator_sum_after = 0;
  std::uint32_t target_face = Field_surface::invalid; ///< `move_singularity()`: the triangle of the new zero
  double seconds = 0.;
};

/*!
 * \ingroup PkgReSyFunctions
 * cancels the singularities `first` and `second` (indices into the singularities of `field`, as
 * `compute_singularities()` lists them), whose numerators must be opposite (math.md §3.2): the
 * region R is the shortest dual path between their triangles (avoiding other singular
 * triangles), dilated by `initial_rings` vertex rings; R must be a topological disk (χ = 1, one
 * boundary loop) containing no other singularity. The vertices inside R (not on its boundary, not
 * on the surface boundary) are re-solved, everything else is kept bit for bit (Dirichlet on the
 * complement), so the index sum of R — and of the surface — cannot change.
 *
 * The re-solve is not the linear harmonic extension of the representatives: that keeps the zeros
 * of a field that is already nearly harmonic (a smoothest field). Instead the directions are
 * lifted to real angles on the disk (frames made consistent by signs, integer period jumps moved
 * along a dual spanning tree so that every triangle gets index 0) and the angles are solved as a
 * harmonic function with the kept values as boundary data; the moduli are interpolated
 * harmonically. If a triangle of R still has an index (the angles turn by more than π/N across
 * an edge), R grows by one ring, up to `max_rings`.
 * \returns `OK` (then `report.success` says whether the pair is gone, and `report.reason` why
 * not: not a disk, another singularity in the way, still singular after `max_rings`), or
 * `ERROR_INVALID_ARGUMENT` (empty field, index out of range, the same singularity twice,
 * numerators that do not cancel, bad rings), or `ERROR_CANNOT_SOLVE_LINEAR_SYSTEM`. On refusal
 * `result` is a copy of `field`.
 */
Error_code cancel_singularity_pair(const Reflection_field& field, std::size_t first, std::size_t second,
                                   const Edit_options& options, Reflection_field& result, Edit_report& report);

/*!
 * \ingroup PkgReSyFunctions
 * moves singularity `index` (numerator ±1) to the surface point nearest to `target` (math.md
 * §3.3): the region R is the dual path from its triangle to the target triangle, dilated as for a
 * cancellation (a disk without other singularities, whose interior holds the target triangle's
 * corners). Inside R the field is re-solved as for a cancellation, except that the period jumps
 * carry the index to the target triangle (the branch cut of a singular element there), and the
 * moduli at its corners are set so that its linear interpolant vanishes exactly at the target.
 * Values outside R's interior are kept bit for bit, so the index sum cannot change.
 * \returns as `cancel_singularity_pair()`; `ERROR_INVALID_ARGUMENT` also for a numerator other
 * than ±1 or a non-finite target
 */
Error_code move_singularity(const Reflection_field& field, std::size_t index, const Point_3d& target,
                            const Edit_options& options, Reflection_field& result, Edit_report& report);

/// Knobs of `reduce_singularities()`.
struct Reduction_options
{
  /// pairs of opposite singularities whose triangles are closer than this along the dual graph
  /// (centroid to centroid) count as noise; 0: 4 × the mean edge length. Singularities that the
  /// topology or the geometry needs are, on a mesh that resolves the geometry, many edges apart
  /// or unpaired; noise makes pairs within one or two triangles.
  double max_distance = 0.;
  Edit_options edit;
  std::size_t max_cancellations = 100000;
};

/// What `reduce_singularities()` did.
struct Reduction_report
{
  std::size_t singularities_before = 0;
  std::size_t singularities_after = 0;
  std::size_t cancellations = 0; ///< regions re-solved; each removed a pair or a zero-sum cluster
  std::size_t refused_pairs = 0; ///< close pairs whose cancellation was refused
  long numerator_sum_before = 0;
  long numerator_sum_after = 0;
  double max_distance = 0.; ///< the threshold used
  double seconds = 0.;
};

/*!
 * \ingroup PkgReSyFunctions
 * removes singularities that are noise: takes the pairs of opposite singularities within
 * `max_distance` (dual-graph distance), closest first, and cancels each as
 * `cancel_singularity_pair()` does, except that the region may also hold other singularities
 * when all numerators in it sum to zero (noise comes in clusters; the region grows until its sum
 * is zero, up to `edit.max_rings`); repeats until a pass cancels nothing (a refused pair is not
 * tried again). The index sum is unchanged, and so is everything outside the re-solved regions.
 * \returns `OK`, `ERROR_INVALID_ARGUMENT` (empty field, negative distance, bad rings) or
 * `ERROR_CANNOT_SOLVE_LINEAR_SYSTEM`
 */
Error_code reduce_singularities(const Reflection_field& field, const Reduction_options& options,
                                Reflection_field& result, Reduction_report& report);

} // namespace ReSy

#endif // RESY_TOPOLOGY_EDIT_SINGULARITIES_H
