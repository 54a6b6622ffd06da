// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TEST_REMESH_REMESH_TEST_SUPPORT_H
#define RESY_TEST_REMESH_REMESH_TEST_SUPPORT_H

#include <ReSy/field/Field_surface.h>
#include <ReSy/field/Reflection_field.h>
#include <ReSy/param/Corner_geometry.h>
#include <ReSy/param/face_matchings.h>
#include <ReSy/param/seamless_map.h>
#include <ReSy/remesh/extract_grid_mesh.h>
#include <ReSy/surface/Surface.h>

#include "param_test_support.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace remesh_test {

/// a surface with its corner geometry and a seamless map on it
struct Mapped
{
  std::shared_ptr<const ReSy::Surface> surface;
  ReSy::Corner_geometry geometry;
  ReSy::Face_matchings matchings;
  ReSy::Seamless_map map;
  std::shared_ptr<const ReSy::Field_surface> field_surface; ///< only for phase-1 shapes
  ReSy::Reflection_field field;                             ///< only for phase-1 shapes
};

/// the seamless N-map of a quotient model at `scale` (the test fails if it cannot be made): with the
/// model's 4-field, or (`direction` given) with the N-field of that constant 3D direction
Mapped map_quotient(const param_test::Quotient_surface& q, double scale, int n = 4,
                    const ReSy::Point_3d* direction = nullptr);

/// the smoothest N-field of `soup` and its seamless map (default options: one cell per 8 triangles)
Mapped map_shape(const ReSy::Triangle_soup& soup, int n, const ReSy::Param_options& options = ReSy::Param_options());
/// the map of the first resolution of `resolutions` at which the phase-1 shape `name` (stored with 45%
/// of its triangles reversed, seed `seed`) has a flip-free N-map. Extraction needs one, and whether a
/// given resolution gives one depends on the field's details (rounding, gauge); the test fails if none does.
Mapped flip_free_map_of_shape(const std::string& name, int n, std::uint32_t seed, const std::vector<int>& resolutions);

/// the same with a given field on a given surface
Mapped map_field(const std::shared_ptr<const ReSy::Field_surface>& surface, const ReSy::Reflection_field& field,
                 const ReSy::Param_options& options = ReSy::Param_options());

/// extraction that must succeed (the test fails with the message otherwise)
ReSy::Polygon_soup extract(const Mapped& m, ReSy::Grid_mesh_report& report);

/// Counts that must agree between a mesh and another extraction of the same grid.
struct Counts
{
  long vertices = 0, edges = 0, faces = 0;
  std::map<long, long> valence; ///< interior valence histogram
  friend bool operator==(const Counts& a, const Counts& b)
  {
    return a.vertices == b.vertices && a.edges == b.edges && a.faces == b.faces && a.valence == b.valence;
  }
};
Counts counts_of(const ReSy::Grid_mesh_report& report);
Counts twice(const Counts& c);

/*!
 * An independent count of the grid mesh a valid map defines, without extracting it: the points of a
 * refined lattice on the surface, deduplicated by an orientation-free key (vertex; edge and exact λ of
 * the larger vertex; face and point): N = 4: lattice points (vertices), half-integer points with one
 * odd coordinate (edge midpoints) and with two (quad centres); N = 6: lattice points, the half-lattice
 * points other than the lattice (edge midpoints) and the centroids of the triangles (thirds). Valences
 * from the uv angle sums at the grid points that are mesh vertices (N elsewhere).
 */
Counts lattice_sample_counts(const ReSy::Surface& surface, const ReSy::Seamless_map& map);

/// the orientation double cover of `base` as a consistently ordered soup (face 2f+s is copy s of f),
/// with its corner geometry and the map lifted to it (section copy as is, the other reflected by D),
/// rebuilt with `seamless_map_from_corners()`
Mapped lift_to_cover(const Mapped& base);

/// checks the identities of a closed pure grid mesh (quads: V − F = χ, Σ(4 − val) = 4χ; triangles:
/// 2V − F = 2χ, Σ(6 − val) = 6χ), faces = uv area, the cones' valences N − k, topology preserved
void check_closed_identities(const ReSy::Grid_mesh_report& report, long chi);

} // namespace remesh_test

#endif // RESY_TEST_REMESH_REMESH_TEST_SUPPORT_H
