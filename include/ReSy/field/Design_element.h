// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_DESIGN_ELEMENT_H
#define RESY_FIELD_DESIGN_ELEMENT_H

#include <ReSy/field/Field_surface.h>

#include <array>
#include <cstdint>

namespace ReSy {

/// A point on the surface: inside a face (barycentric coordinates) or at a vertex.
struct Surface_location
{
  enum class Kind
  {
    FACE = 0,
    VERTEX = 1
  };
  Kind kind = Kind::VERTEX;
  std::uint32_t index = 0;                         ///< the face or the vertex
  std::array<double, 3> barycentric{{1., 0., 0.}}; ///< FACE only: weights of the face's stored vertices

  static Surface_location in_face(std::uint32_t f, const std::array<double, 3>& b) { return {Kind::FACE, f, b}; }
  static Surface_location at_vertex(std::uint32_t v) { return {Kind::VERTEX, v, {{1., 0., 0.}}}; }
};

/// the 3D point of a location (no range checks)
Point_3d location_point(const Field_surface& surface, const Surface_location& location);
/// the used vertex nearest to `p` (linear search), or `Field_surface::invalid` for an empty surface
std::uint32_t nearest_vertex(const Field_surface& surface, const Point_3d& p);

/// What a design element prescribes.
enum class Design_element_kind
{
  REGULAR = 0, ///< a direction at a point
  SINGULAR = 1 ///< a singularity of index k/N at a point
};

/*!
 * \ingroup PkgReSyClasses
 * A Palacios–Zhang design element (math.md §3.1), turned into constraints on the vertices of a
 * small neighbourhood:
 * - REGULAR in a face: the three vertices of the face get the direction, brought into their
 *   frames through the face frame (so interpolation in that face reproduces it exactly); at a
 *   vertex: that vertex. `rings > 0` adds the vertices up to that many edges further away.
 * - SINGULAR of index k/N: in a chart of the element's face centred at the point, the first
 *   direction at chart angle `a` is `k·a/N` (measured from `direction`, or from the direction to
 *   the face's lowest-numbered vertex when `direction` is zero); every vertex within `rings`
 *   edges of the face (or vertex) gets that value, except a vertex at the centre. With
 *   `rings = -1` the rings grow (up to 4) until the outermost ring resolves the winding.
 *   A vertex-based field carries at most ±1 in a single flat-ish triangle, so an element with
 *   |k| ≥ 2 shows as several adjacent singular triangles whose numerators sum to k.
 * `weight == 0` makes the constraints hard (Dirichlet); `weight > 0` makes them soft, the term
 * `weight · Σ m_v |u_v − target_v|²` being added to the energy.
 */
struct Design_element
{
  Design_element_kind kind = Design_element_kind::REGULAR;
  Surface_location location;
  Vector_3d direction{{0., 0., 0.}}; ///< REGULAR: the direction; SINGULAR: optional reference direction
  int index_numerator = 0;           ///< SINGULAR: k (the index is k/N), nonzero
  double weight = 0.;                ///< 0: hard constraint; > 0: soft weight
  int rings = -1;                    ///< neighbourhood size; -1: 0 for REGULAR, automatic for SINGULAR

  static Design_element regular(const Surface_location& location, const Vector_3d& direction, double weight = 0.)
  {
    Design_element e;
    e.kind = Design_element_kind::REGULAR;
    e.location = location;
    e.direction = direction;
    e.weight = weight;
    return e;
  }
  static Design_element singular(const Surface_location& location, int index_numerator, double weight = 0.)
  {
    Design_element e;
    e.kind = Design_element_kind::SINGULAR;
    e.location = location;
    e.index_numerator = index_numerator;
    e.weight = weight;
    return e;
  }
};

} // namespace ReSy

#endif // RESY_FIELD_DESIGN_ELEMENT_H
