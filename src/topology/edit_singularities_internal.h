// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TOPOLOGY_EDIT_SINGULARITIES_INTERNAL_H
#define RESY_TOPOLOGY_EDIT_SINGULARITIES_INTERNAL_H

// The machinery shared by the singularity edits (edit_singularities_*.cpp): dual paths, regions,
// the re-solve of a region and the edit context. Private to src/topology.

#include <ReSy/topology/edit_singularities.h>

#include "field/face_charts.h"

#include <array>
#include <chrono>
#include <complex>
#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

namespace ReSy {
namespace internal {
namespace edit {

using Clock = std::chrono::steady_clock;
constexpr std::uint32_t invalid = Field_surface::invalid;

// ---- regions and paths (edit_singularities_region.cpp) ----------------------------------------

Point_3d centroid(const Field_surface& surface, std::uint32_t f);

/// Dijkstra on the dual graph (faces joined through interior edges, centroid distances) from
/// `source`; faces with `blocked[f]` are never entered. Stops at `target` (or at `limit`).
/// Returns the distances of settled faces and their predecessors.
void dual_distances(const Face_charts& charts, const std::vector<Point_3d>& centroids, std::uint32_t source,
                    std::uint32_t target, const std::vector<std::uint8_t>& blocked, double limit,
                    std::unordered_map<std::uint32_t, double>& distance,
                    std::unordered_map<std::uint32_t, std::uint32_t>& previous);

/// the faces of the dual path from `source` to `target`, or empty if there is none
std::vector<std::uint32_t> dual_path(const Face_charts& charts, const std::vector<Point_3d>& centroids,
                                     std::uint32_t source, std::uint32_t target,
                                     const std::vector<std::uint8_t>& blocked);

/// `faces` dilated by `rings` vertex rings (every face sharing a vertex with the set is added)
std::vector<std::uint8_t> dilate(const Field_surface& surface, const std::vector<std::uint32_t>& faces, int rings);

/// the indices where `in` is set
std::vector<std::uint32_t> members(const std::vector<std::uint8_t>& in);

/// vertices whose whole star lies in the region and that are not on the surface boundary
std::vector<std::uint8_t> interior_vertices(const Field_surface& surface, const std::vector<std::uint8_t>& in);

// ---- the re-solve of a region (edit_singularities_resolve.cpp) --------------------------------

/// The Dirichlet problem of the connection Laplacian on the free vertices, the others fixed.
Error_code solve_dirichlet(const Field_surface& surface, int n, Laplacian_weights weights,
                           const std::vector<std::uint8_t>& is_free, std::vector<std::complex<double>>& values);

/// What a region re-solve is asked to do.
struct Region_request
{
  const std::vector<std::uint8_t>& in;                  ///< the region R as a face mask
  const std::vector<std::uint32_t>& region_faces;       ///< R as a list
  const std::unordered_map<std::uint32_t, int>& wanted; ///< wanted numerators (0 elsewhere in R)
  std::uint32_t exact_face = invalid;                   ///< the triangle whose interpolant must vanish at `exact_b`
  std::array<double, 3> exact_b{};
  Laplacian_weights weights = Laplacian_weights::COTAN;
};

/// Re-solves the field on the interior of the disk region so that its triangles get the wanted
/// numerators (see the .cpp); `free` receives the re-solved vertices; `out` stays empty and `why`
/// says why when it cannot.
Error_code resolve_region(const Reflection_field& field, const Singularity_report& singularities,
                          const Region_request& request, std::vector<std::uint8_t>& free, Reflection_field& out,
                          std::string& why);

// ---- the edits (edit_singularities_cancel.cpp) ------------------------------------------------

std::string fraction(long k, int n);

/// The shared machinery of the edits: singular faces, charts, centroids.
struct Edit_context
{
  const Reflection_field* field;
  const Field_surface& surface;
  Face_charts charts;
  Singularity_report singularities;
  std::vector<Point_3d> centroids;

  explicit Edit_context(const Reflection_field& f);
  /// switches to another field on the same surface
  void rebind(const Reflection_field& f);
};

/// Grows the region around `path` ring by ring and calls `attempt` on each region that is a disk
/// without foreign singularities (with `clusters`: foreign singularities are allowed when the
/// numerators in the region sum to zero); `attempt` sets `done` when the edit succeeded.
Error_code grow_and_try(const Edit_context& context, const std::vector<std::uint32_t>& path,
                        const std::vector<std::uint32_t>& own_faces, const Edit_options& options, bool clusters,
                        Edit_report& report,
                        const std::function<Error_code(const std::vector<std::uint8_t>&, bool&)>& attempt);

/// The cancellation of the singularities in faces `a` and `b` (opposite numerators) on the field
/// of `context`; `result` receives the new field on success.
Error_code cancel_in_context(const Edit_context& context, std::uint32_t a, std::uint32_t b, const Edit_options& options,
                             bool clusters, Reflection_field& result, Edit_report& report);

/// the counts after the edit and the time since `start`
void finish(const Reflection_field& result, Edit_report& report, Clock::time_point start);

} // namespace edit
} // namespace internal
} // namespace ReSy

#endif // RESY_TOPOLOGY_EDIT_SINGULARITIES_INTERNAL_H
