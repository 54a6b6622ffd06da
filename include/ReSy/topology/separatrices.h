// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TOPOLOGY_SEPARATRICES_H
#define RESY_TOPOLOGY_SEPARATRICES_H

#include <ReSy/Error_code.h>
#include <ReSy/field/Reflection_field.h>
#include <ReSy/field/singularities.h>
#include <ReSy/topology/streamlines.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ReSy {

/// A direction at a zero of the field along which one of the N directions is radial.
struct Radial_direction
{
  double angle = 0.; ///< in the frame of the zero's triangle (`Field_surface::face_direction()`)
  Vector_3d direction{{0., 0., 0.}};
  bool outgoing = true; ///< the member points away from the zero; for even N always (±d are both members)
};

/*!
 * \ingroup PkgReSyFunctions
 * the directions `e^{iφ}` at the point `b` of `face` along which the field is radial: with `U` the
 * face's linear interpolant (in the face frame) on a small circle `p + ε e^{iφ}`, the roots of
 * `Im(e^{−iNφ} U)`, outgoing where `Re(e^{−iNφ} U) > 0`, and for odd N incoming where it is
 * negative (then `−e^{iφ}` is the member). At a simple zero `U ≈ αw + βw̄` this gives N − 1
 * directions for index +1/N (|α| > |β|) and N + 1 for index −1/N, up to pairs that appear where
 * |α| ≈ |β|. `samples` points on the circle are bracketed and refined by bisection.
 */
std::vector<Radial_direction> radial_directions(const Reflection_field& field, std::uint32_t face,
                                                const std::array<double, 3>& barycentric, int samples = 1440);

/// One separatrix: the streamline leaving a singularity along a radial direction.
struct Separatrix
{
  std::size_t singularity = 0; ///< index into `Singularity_report::singularities`
  std::uint32_t face = 0;
  int index_numerator = 0;
  Radial_direction radial;
  Streamline line; ///< starts at the zero (`points.front()`); only `stop_forward` is meaningful
};

/*!
 * \ingroup PkgReSyFunctions
 * traces, from the zero of every singular triangle of `singularities` (which must be those of
 * `field`), the streamlines along its radial directions: straight for the first step, then by
 * the tracer, which stops when it enters a singular triangle (another singularity, or its own),
 * at the boundary, or by the limits of `options`.
 * \returns `OK` or `ERROR_INVALID_ARGUMENT` (empty field, report of another size)
 */
Error_code trace_separatrices(const Reflection_field& field, const Singularity_report& singularities,
                              const Streamline_options& options, std::vector<Separatrix>& separatrices);

/*!
 * \ingroup PkgReSyFunctions
 * writes separatrices as an OBJ file: one group `g singularity_<i>` per singularity, one `l`
 * record per separatrix (with `segments` one 2-point `l` per segment, which MeshLab and meshio
 * read), each preceded by a comment with its singularity, index and stop reason.
 * \returns `OK` or `ERROR_CANNOT_WRITE_FILE`
 */
Error_code write_separatrices_obj(const std::string& path, const std::vector<Separatrix>& separatrices, int n,
                                  bool segments = false);

} // namespace ReSy

#endif // RESY_TOPOLOGY_SEPARATRICES_H
