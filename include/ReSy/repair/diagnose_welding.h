// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_REPAIR_DIAGNOSE_WELDING_H
#define RESY_REPAIR_DIAGNOSE_WELDING_H

#include <ReSy/surface/Surface.h>

#include <cstddef>
#include <string>

namespace ReSy {

/// Signs that a soup was saved without shared vertices (every triangle, or every patch of a
/// parameterization, with its own copies of the points), found by `diagnose_welding()`.
struct Weld_diagnosis
{
  std::size_t used_vertices = 0;
  std::size_t boundary_vertices = 0; ///< used vertices on an edge with one triangle
  /// boundary vertices at exactly the position of another boundary vertex (they merge with
  /// `resy repair`, whose default weld is exact)
  std::size_t coincident_boundary_points = 0;
  /// boundary vertices that merge with another one within `tolerance` times the bounding-box diagonal
  /// (coincident ones included)
  std::size_t close_boundary_points = 0;
  double tolerance = 0.; ///< the relative tolerance used for `close_boundary_points`
  /// true when at least a tenth of the boundary vertices (and at least two) coincide or nearly
  /// coincide with others: the boundary is most likely a seam that was never welded
  bool looks_unwelded = false;
  /// what to run, for example "resy repair --weld-tolerance 1e-06" (empty unless `looks_unwelded`)
  std::string suggestion;
};

/*!
 * \ingroup PkgReSyFunctions
 * looks for boundary vertices of `surface` that lie on top of each other (exactly, or within
 * `relative_tolerance` times the diagonal of the bounding box): an unwelded soup shows many, an
 * honest surface with boundary almost never does. Only boundary vertices are compared, in
 * O(B log B) for B boundary vertices; nothing is changed.
 */
Weld_diagnosis diagnose_welding(const Surface& surface, double relative_tolerance = 1e-6);

} // namespace ReSy

#endif // RESY_REPAIR_DIAGNOSE_WELDING_H
