// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SYNTHESIS_DISPLACEMENT_H
#define RESY_SYNTHESIS_DISPLACEMENT_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/surface/Section.h>
#include <ReSy/surface/Surface.h>
#include <ReSy/surface/Topology_report.h>
#include <ReSy/synthesis/Corner_uv_map.h>
#include <ReSy/synthesis/Lattice_pattern.h>

#include <array>
#include <cstdint>
#include <vector>

namespace ReSy {

/*!
 * \ingroup PkgReSyClasses
 * A surface refined by 1-to-4 splits on the soup, by index: per level every edge gets one new
 * vertex at its midpoint (numbered after the old vertices, by edge), and triangle `(a, b, c)` becomes
 * `(a, m_ab, m_ca)`, `(m_ab, b, m_bc)`, `(m_ca, m_bc, c)`, `(m_ab, m_bc, m_ca)`, each with the stored
 * orientation of its parent. Topology and seams as stored are kept; a section carries over face
 * by face. The map is interpolated per corner exactly (one more bit per level).
 */
struct Refined_surface
{
  Triangle_soup soup;
  Corner_uv_map map;                      ///< the section is the coarse map's, face by face
  std::vector<std::uint32_t> coarse_face; ///< per refined face: the input face it lies in
  /// per refined corner: its barycentric coordinates in the input face, times 2^levels (exact)
  std::vector<std::array<std::uint32_t, 3>> coarse_barycentric;
  int levels = 0;
};

/*!
 * \ingroup PkgReSyFunctions
 * refines `surface` and `map` `levels` times (see `Refined_surface`).
 * \returns `OK`; `ERROR_INVALID_ARGUMENT` for `levels` outside [0, 6], a map that does not fit, a
 * non-manifold surface, or corner values that would overflow; `ERROR_SIZE_LIMIT` beyond 2^28 triangles
 */
Error_code refine_with_map(const Surface& surface, const Corner_uv_map& map, int levels, Refined_surface& refined,
                           Error_detail* detail = nullptr);

/// Knobs of `displace_surface()`.
struct Displacement_options
{
  double amplitude = 0.05; ///< the largest displacement, in the units of the points (the height is in [−1, 1])
  int levels = 2;          ///< 1-to-4 splits before displacing, in [0, 6]
  /// rings of input edges around the seam over which the height fades to 0 (smoothstep of the edge
  /// distance / R); 0 for none. An ordinary (invariant) height needs R ≥ 1 when the section has a seam
  int seam_band = 0;
  /// the section whose oriented normals an ordinary height moves along (nullptr: the map's); editing
  /// it moves the seam and with it the band. A pseudo-scalar height always uses the map's section,
  /// where the normal flips exactly where the transitions reflect
  const Section* section = nullptr;
  /// the corners of a vertex must agree to this times max(1, bounding radius) before the mesh is built
  double tear_tolerance = 1e-12;
};

/// What `displace_surface()` did.
struct Displacement_report
{
  int levels = 0;
  int seam_band = 0;
  bool pseudo_scalar = false;
  bool map_section = true; ///< the normals are those of the map's section
  double amplitude = 0.;
  std::size_t input_vertices = 0, input_faces = 0;
  std::size_t output_vertices = 0, output_faces = 0;
  std::size_t seam_edges = 0;     ///< seam edges (input) of the section whose normals are used
  std::size_t faded_vertices = 0; ///< output vertices with a fade weight below 1
  double max_corner_gap = 0.;     ///< max over vertices of the distance between displaced corner positions
  std::uint32_t worst_vertex = Surface::invalid;
  double max_displacement = 0.; ///< largest |displacement| applied
  Topology_report input_topology, output_topology;
  bool same_topology = false; ///< χ, orientability, components and boundary loops agree
  double seconds_refine = 0., seconds_displace = 0., seconds_topology = 0.;
};

/*!
 * \ingroup PkgReSyFunctions
 * geometry synthesis by displacement (math-phase2.md §3.2): refines `surface` (`refine_with_map()`),
 * evaluates the height `h` of `pattern` at every refined corner through its exact lattice
 * coordinates, and moves each corner along its oriented normal: the normal of the cover vertex its
 * shown copy (the section) contains, interpolated from the input corners, so nothing is averaged
 * across the seam. `p + amplitude · w · h · n`, `w` the seam-band fade. All corners of a vertex must
 * land on the same point (to `tear_tolerance`) before the output soup, with the refined soup's
 * indices, is built; its topology is then checked against the input's. `displaced_map`, when given,
 * receives the refined map (the output's corners, the input section face by face).
 *
 * On a seam the normal flips, so an invariant height would tear there: a pseudo-scalar pattern
 * (`h(Lx + t) = det(L) h(x)`) flips with it; an ordinary one needs the fade.
 * \returns `OK`; `ERROR_INVALID_ARGUMENT` for an ordinary pattern with `seam_band` 0 on a section
 * with seam edges (always the case on a non-orientable surface; the message says why), bad options,
 * a pattern for another N, or a map that is not seamless (`check_corner_uv_map()`);
 * `ERROR_NOT_CONVERGED` if corners of a vertex disagree (the map or pattern is not what it claims)
 * or the topology changed; the errors of `refine_with_map()`
 */
Error_code displace_surface(const Surface& surface, const Corner_uv_map& map, const Lattice_pattern& pattern,
                            const Displacement_options& options, Triangle_soup& displaced, Displacement_report& report,
                            Error_detail* detail = nullptr, Corner_uv_map* displaced_map = nullptr);

} // namespace ReSy

#endif // RESY_SYNTHESIS_DISPLACEMENT_H
