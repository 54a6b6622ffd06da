// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_DESIGN_LINKS_H
#define RESY_DESIGN_LINKS_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/shapes/generate_shape.h>
#include <ReSy/surface/Topology_report.h>

#include <array>
#include <string>
#include <vector>

namespace ReSy {

/// x ↦ translation + scale · Rz Ry Rx x (rotations in degrees about the world axes, x first)
struct Placement_transform
{
  std::array<double, 3> rotation_degrees{{0., 0., 0.}};
  double scale = 1.;
  Point_3d translation{0., 0., 0.};
  Point_3d apply(const Point_3d& x) const;
};

/// One surface of a scene of several (a link of tori, a knotted tube beside a Klein bottle, ...).
struct Link_component
{
  std::string name;
  Triangle_soup soup;
  /// a closed polyline in the component's own coordinates that the linking numbers are computed
  /// for (the core curve of a tube or band); empty: the component has none
  std::vector<Point_3d> core;
  Placement_transform transform;
};

/// The linking number of the core curves of two components.
struct Linking_entry
{
  std::size_t first = 0, second = 0;
  double gauss_integral = 0.; ///< the discretized Gauss integral (exact solid angles of segment pairs)
  long linking_number = 0;    ///< rounded
  double residual = 0.;       ///< |integral − rounded|: far from 0 when the curves meet or are badly sampled
};

/// What `assemble_link()` built.
struct Link_report
{
  std::vector<std::size_t> vertex_offset, face_offset; ///< where each component starts in the scene
  std::vector<Linking_entry> linking_numbers;          ///< every pair of components that both have a core
  long self_intersecting_pairs = -1;                   ///< intersecting triangle pairs of the scene (-1: not counted)
  long pairs_between_components = -1;                  ///< of those, pairs of two different components
  Topology_report topology;                            ///< of the scene (one entry per component)
};

/*!
 * \ingroup PkgReSyFunctions
 * the discretized Gauss linking integral of two closed polylines: (1/4π) Σ Ω_ij over segment pairs,
 * Ω_ij the signed solid angle of the quadrilateral the two segments span (math-phase2.md §4.4). It is an
 * integer for disjoint closed curves up to rounding; a pair of segments that meet contributes 0.
 */
double gauss_linking_integral(const std::vector<Point_3d>& a, const std::vector<Point_3d>& b);

/*!
 * \ingroup PkgReSyFunctions
 * puts the components into one soup (each transformed, indices shifted; nothing is welded), counts its
 * intersecting pairs when `count_self_intersections`, reports its topology and the linking numbers of
 * the transformed core curves.
 * \returns `OK`, `ERROR_EMPTY_MESH` for no component, `ERROR_INVALID_ARGUMENT` for a non-finite
 * transform or a scale of 0, `ERROR_SIZE_LIMIT` beyond 32-bit indices
 */
Error_code assemble_link(const std::vector<Link_component>& components, Triangle_soup& scene, Link_report& report,
                         bool count_self_intersections = true, Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * the core curve of a shape of `generate_shape()` with `samples` points: the circle of radius 1 in
 * z = 0 for `torus` and `mobius`, the (p, q) torus knot (R = 2, r = 0.8) for `torus-knot` and
 * `mobius-knot`.
 * \returns `OK`, or `ERROR_INVALID_ARGUMENT` for a shape without a closed core curve or fewer than 3 samples
 */
Error_code shape_core_curve(const std::string& shape, const Shape_options& options, std::size_t samples,
                            std::vector<Point_3d>& core, Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_DESIGN_LINKS_H
