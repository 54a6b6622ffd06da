// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TEST_PARAM_PARAM_TEST_SUPPORT_H
#define RESY_TEST_PARAM_PARAM_TEST_SUPPORT_H

#include <ReSy/Triangle_soup.h>
#include <ReSy/field/Field_surface.h>
#include <ReSy/field/Reflection_field.h>
#include <ReSy/param/Corner_geometry.h>
#include <ReSy/param/face_matchings.h>
#include <ReSy/surface/Surface.h>

#include <complex>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace param_test {

constexpr double pi = 3.14159265358979323846;

/// A surface given by its corners (a quotient of a flat or polyhedral model), with a face field.
struct Quotient_surface
{
  ReSy::Triangle_soup soup;                      ///< one point per vertex (the first corner seen; only for display)
  ReSy::Corner_geometry geometry;                ///< the true per-corner positions
  std::vector<std::complex<double>> face_values; ///< unit power representatives (N = 4) in the face frames
  std::vector<std::uint32_t> cones;              ///< vertices that must be cones
};

/// RP² as the boundary of the cube [0,k]³ modulo the antipodal map (one triangle of each pair
/// kept; vertices are antipodal classes), interior nodes of the cube faces moved in their plane by
/// up to `jitter`/2 (antipodal nodes by the opposite offset), a fraction `reversed` of the stored
/// triangles reversed; the field is the cube-axis cross field; the 4 corner classes are the cones
/// (the builder of phase2-scripts/common.py `hemicube_rp2`, with C++ random numbers).
Quotient_surface hemicube_rp2(int k, double jitter, double reversed, std::uint32_t seed);

/// the flat Klein bottle [0,A]x[0,B] with (x, B) ~ (x, 0) and (A, y) ~ (0, B − y), an nx x ny grid
/// of squares split into triangles, interior nodes jittered by up to `jitter`/2 cell, a fraction
/// `reversed` of the triangles reversed; the field is the constant x direction (common.py `flat_klein`)
Quotient_surface flat_klein(int nx, int ny, double a, double b, double jitter, double reversed, std::uint32_t seed);

/// a phase-1 shape (`generate_shape`) at `resolution` (the test fails if it cannot be made)
ReSy::Triangle_soup shape(const std::string& name, int resolution);

/// the surface of a quotient model (the test fails if it cannot be built)
std::shared_ptr<const ReSy::Surface> surface_of(const Quotient_surface& q);

/// the soup with a random fraction of its triangles reversed and its vertices and faces renumbered
/// at random; `vertex_map[v]` and `face_map[f]` give the new numbers, `reversed[f]` tells whether
/// (old) face f was reversed (its corners 1 and 2 swapped)
struct Scrambled
{
  ReSy::Triangle_soup soup;
  std::vector<std::uint32_t> vertex_map, face_map;
  std::vector<std::uint8_t> reversed;
};
Scrambled scrambled(const ReSy::Triangle_soup& soup, double reversed_fraction, std::uint32_t seed);
/// the soup with a fraction of its triangles reversed (`ReSy_test::randomly_reversed`), numbering kept
Scrambled reversed_only(const ReSy::Triangle_soup& soup, double reversed_fraction, std::uint32_t seed);

/// the field `field` carried to `surface` (the scrambled soup of `s`) with the same 3D directions
ReSy::Reflection_field transferred(const ReSy::Reflection_field& field,
                                   const std::shared_ptr<const ReSy::Field_surface>& surface, const Scrambled& s);

/// the relabelling of face f between two copies of the same face field: label j of the first copy
/// is label g(j) of the second (found from the 3D directions)
ReSy::Dihedral_element relabelling(const ReSy::Corner_geometry& a, const ReSy::Face_matchings& ma, std::uint32_t f,
                                   const ReSy::Corner_geometry& b, const ReSy::Face_matchings& mb, std::uint32_t g);

} // namespace param_test

#endif // RESY_TEST_PARAM_PARAM_TEST_SUPPORT_H
