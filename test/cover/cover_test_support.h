// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TEST_COVER_COVER_TEST_SUPPORT_H
#define RESY_TEST_COVER_COVER_TEST_SUPPORT_H

#include <ReSy/cover/Branched_cover.h>
#include <ReSy/cover/cover_cut_graph.h>
#include <ReSy/param/Corner_geometry.h>
#include <ReSy/param/face_matchings.h>
#include <ReSy/surface/Surface.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace cover_test {

/// A face field on a surface, ready for `compute_branched_cover()`.
struct Field_case
{
  std::string name;
  std::shared_ptr<const ReSy::Surface> surface;
  ReSy::Corner_geometry geometry;
  ReSy::Face_matchings matchings;
};

/// the matchings of the face field whose direction 0 in face `f` is the 3D vector `direction(f)`
/// (the test fails if they cannot be computed)
Field_case field_case(const std::string& name, const std::shared_ptr<const ReSy::Surface>& surface,
                      const ReSy::Corner_geometry& geometry, int n,
                      const std::function<ReSy::Vector_3d(std::uint32_t)>& direction);

/*!
 * the unit sphere (`generate_shape("sphere", resolution)`, a fraction `reversed` of its triangles
 * reversed) with an N-direction field that has exactly 2N cones of index 1/N, at the mesh vertices
 * nearest to N points at latitude −35° and N points at latitude +35°: the stereographic image of the
 * plane field whose N-th power is `Π (w − p_i)` (index 1/N at every `p_i`, 0 at infinity). The
 * cones must be two groups of N cones of index 1/N (checked).
 */
Field_case sphere_with_two_groups(int n, int resolution, double reversed, std::uint32_t seed);

/// the same with the second cone of the first group moved onto a neighbour of the first cone
Field_case sphere_with_adjacent_cones(int n, int resolution);

/// the jittered hemicube RP² (param_test::hemicube_rp2) with its cube-axis cross field (N = 4)
Field_case hemicube_cross_field(int k, double jitter, double reversed, std::uint32_t seed);

/// the flat Klein bottle 5.3 x 3.7 (param_test::flat_klein, 8 x 6 cells) with the constant
/// direction `direction` (in the plane of the unfolded rectangle) as an N-direction field
Field_case flat_klein_field(int n, const ReSy::Vector_3d& direction, double reversed, std::uint32_t seed);

/// a flat torus [0,6]x[0,4] (6 x 4 cells, unfolded corners, a fraction `reversed` of the triangles
/// reversed) with the N-direction field at angle `turns · (2π/N) · x / 6`: no cone, and the loops
/// along x have the monodromy ρ^turns (cookbook §5.5)
Field_case flat_torus_turning_field(int n, int turns, double reversed, std::uint32_t seed);

/// a phase-1 shape with its smoothest N-ReSy field, a fraction `reversed` of its triangles reversed
Field_case smoothest_on_shape(const std::string& name, int resolution, int n, double reversed, std::uint32_t seed);

/// the cover of a case (the test fails if it cannot be built)
ReSy::Branched_cover cover_of(const Field_case& c, const ReSy::Cover_options& options = ReSy::Cover_options());

/// the essential cut graph of a cover, linear or polygonal (the test fails if it cannot be built)
ReSy::Cover_cut_graph cut_of(const ReSy::Branched_cover& cover, bool polygonal);

/// Connectivity counts of a soup read with the phase-1 topology report.
struct Counts
{
  std::size_t vertices = 0, edges = 0, faces = 0, components = 0;
  long euler_characteristic = 0;
  bool orientable = false;
  std::size_t nonmanifold_edges = 0, nonmanifold_vertices = 0, boundary_loops = 0;
};
Counts counts_of(const ReSy::Triangle_soup& soup);

} // namespace cover_test

#endif // RESY_TEST_COVER_COVER_TEST_SUPPORT_H
