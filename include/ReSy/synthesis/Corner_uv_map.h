// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SYNTHESIS_CORNER_UV_MAP_H
#define RESY_SYNTHESIS_CORNER_UV_MAP_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/param/seamless_map.h>
#include <ReSy/surface/Section.h>
#include <ReSy/surface/Surface.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ReSy {

/*!
 * \ingroup PkgReSyClasses
 * What texture and geometry synthesis read from a seamless integer-grid map: the symmetry order,
 * the section the map is positive in (its seam is where the transitions reflect), and per corner
 * `3f+k` the exact lattice coordinates as integers times `2^-quantization_bits` (the coordinates of
 * `Seamless_map::corner_numerator`: N = 4 the plane itself, N = 6 `(a, b) ↦ a + bω`).
 *
 * It is built from a `Seamless_map` (`corner_uv_map()`), read back from the OBJ file
 * `write_param_obj()` writes (`read_param_obj()`), or refined (`refine_with_map()`, where every
 * 1-to-4 split adds one bit). Nothing in it is rounded: the values are those the map has.
 */
struct Corner_uv_map
{
  int n = 0; ///< 4 (lattice Z²) or 6 (lattice Z[ω])
  int quantization_bits = Seamless_map::quantization_bits;
  Section section; ///< the map is positive in this orientation; its seam carries the reflections
  std::vector<std::array<std::int64_t, 2>> corner_numerator; ///< per corner: lattice coordinates × 2^quantization_bits

  std::size_t number_of_faces() const { return corner_numerator.size() / 3; }
  /// the exact lattice coordinates of corner `c` (exact as doubles while they have at most 53 bits)
  std::array<double, 2> corner_lattice(std::uint32_t c) const;
  /*!
   * the lattice coordinates of the three corners of face `f` after subtracting the same lattice
   * vector from all three (the integer part of corner 0, exactly): a pattern periodic under the
   * lattice gives the same values, and interpolating small numbers keeps rounding small
   */
  std::array<std::array<double, 2>, 3> reduced_face_lattice(std::uint32_t f) const;
};

/// the point of the plane of lattice coordinates `x`: N = 4 `x` itself, N = 6 `(a + b/2, b√3/2)`
std::array<double, 2> lattice_to_plane(const std::array<double, 2>& x, int n);

/// the corner map of a seamless map (its section is `map.cut.section`)
Corner_uv_map corner_uv_map(const Seamless_map& map);

/// What `check_corner_uv_map()` found.
struct Uv_map_check
{
  std::size_t interior_edges = 0;
  std::size_t cut_edges = 0; ///< interior edges whose two sides differ by a transition other than the identity
  std::size_t reflection_transitions = 0; ///< edges whose transition reflects (det = −1)
  std::size_t seam_edges = 0;             ///< seam edges of the map's section
  std::size_t degenerate_edges = 0;       ///< edges of zero uv length on one side (the transition is not unique there)
  std::size_t flipped_triangles = 0;      ///< uv triangles of negative orientation in the section order (exact)
  bool seamless = false; ///< every edge has a transition in D_N ⋉ lattice, reflecting exactly on the seam
  std::uint32_t first_bad_edge = Surface::invalid; ///< the first edge that breaks it, or `invalid`
};

/*!
 * \ingroup PkgReSyFunctions
 * finds, for every interior edge of `surface`, the transition `x ↦ L x + t` (`L` in D_N as
 * `transition_matrix()` gives it, `t` in the lattice) that carries the corner values of one triangle
 * at the edge's two ends to those of the other, in exact integer arithmetic, and checks that it
 * reflects (det L = −1) exactly on the seam edges of `map.section`. This is the condition under which
 * a pattern invariant under the group is continuous across every edge.
 * \returns `OK` (see `check.seamless`); `ERROR_INVALID_ARGUMENT` for a map that does not fit the surface
 * (sizes, N other than 4 or 6) or a non-manifold surface
 */
Error_code check_corner_uv_map(const Surface& surface, const Corner_uv_map& map, Uv_map_check& check,
                               Error_detail* detail = nullptr);

/// What `read_param_obj()` read.
struct Param_obj_info
{
  int n = 0;
  double scale = 0.; ///< grid lines per unit length, from the header comment
  std::size_t vertices = 0;
  std::size_t faces = 0;
};

/*!
 * \ingroup PkgReSyFunctions
 * reads an OBJ file written by `write_param_obj()` back exactly: the points and triangles as stored,
 * N, the scale, the section bits, and per corner the exact lattice coordinates (N = 4: the `vt`
 * values are dyadic with 17 significant digits, so they read back bit for bit; N = 6: the lattice
 * coordinates are recovered from `(a + b/2, b√3/2)` by rounding to `2^-20` and the point is checked
 * against the file to 1e-9 of its size). The file is untrusted: any other content is refused.
 * \returns `OK`; `ERROR_CANNOT_OPEN_FILE`; `ERROR_MALFORMED_FILE` (with the line) for anything
 * `write_param_obj()` does not write, a missing header or section, or a `vt` that is not a lattice
 * value; `ERROR_INDEX_OUT_OF_RANGE`; `ERROR_SIZE_LIMIT`
 */
Error_code read_param_obj(const std::string& path, Triangle_soup& soup, Corner_uv_map& map, Param_obj_info& info,
                          Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_SYNTHESIS_CORNER_UV_MAP_H
