// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_REMESH_SURFACE_DISTANCE_H
#define RESY_REMESH_SURFACE_DISTANCE_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>

#include <cstddef>

namespace ReSy {

/// Knobs of `one_sided_hausdorff_distance()`.
struct Surface_distance_options
{
  /// the largest distance between neighbouring samples on a triangle of `from`; 0: a tenth of the
  /// mean edge length of `from`
  double spacing = 0.;
  /// at most this many samples per triangle (a bound for very long triangles)
  std::size_t max_samples_per_triangle = 4096;
};

/// What `one_sided_hausdorff_distance()` measured.
struct Surface_distance_report
{
  double max_distance =
      0.; ///< the largest sampled distance (a lower bound of the Hausdorff distance, within `spacing`)
  double mean_distance = 0.;
  std::size_t samples = 0;
  double spacing = 0.; ///< the spacing used
  double seconds = 0.;
};

/*!
 * \ingroup PkgReSyFunctions
 * the one-sided Hausdorff distance from `from` to `to`, `max_{p ∈ from} min_{q ∈ to} |p − q|`, estimated on
 * samples: every triangle of `from` (with three distinct vertices) is sampled on a barycentric grid
 * whose neighbouring points are at most `spacing` apart (its vertices included), and each sample's
 * distance to the closest point of `to` is exact up to rounding (CGAL AABB tree of `to`'s triangles,
 * filtered `Epick` construction). The true value lies in `[max_distance, max_distance + spacing]`
 * (every point of a sampled triangle is within `spacing` of a sample, and distance is 1-Lipschitz).
 * \returns `OK`; `ERROR_EMPTY_MESH` if either soup has no triangle with three distinct vertices;
 * `ERROR_INVALID_ARGUMENT` for a negative or non-finite spacing;
 * \pre every index is in range and every used coordinate is finite
 */
Error_code one_sided_hausdorff_distance(const Triangle_soup& from, const Triangle_soup& to,
                                        const Surface_distance_options& options, Surface_distance_report& report,
                                        Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_REMESH_SURFACE_DISTANCE_H
