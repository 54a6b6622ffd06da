// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SURFACE_TOPOLOGY_REPORT_H
#define RESY_SURFACE_TOPOLOGY_REPORT_H

#include <ReSy/Triangle_soup.h>

#include <cstdint>
#include <string>
#include <vector>

namespace ReSy {

class Surface;

/// Three-valued answer: a component with a non-manifold edge has no double cover, so its
/// orientability is not defined until `resy repair` splits the edge.
enum class Tristate
{
  NO = 0,
  YES = 1,
  UNKNOWN = 2
};

/// Counts of one connected component (faces joined through shared edges, manifold or not).
struct Component_report
{
  std::size_t vertices = 0; ///< distinct vertices used by the component's faces
  std::size_t edges = 0;
  std::size_t faces = 0;
  std::size_t boundary_loops = 0; ///< closed chains of boundary edges (counted on the double cover)
  long euler_characteristic = 0;  ///< V - E + F as stored
  Tristate orientable = Tristate::UNKNOWN;
  std::size_t seam_edges = 0; ///< edges whose two faces traverse them in the same direction, as stored
  double seam_length = 0.;
  std::size_t nonmanifold_edges = 0;    ///< edges with three or more faces
  std::size_t nonmanifold_vertices = 0; ///< vertices whose faces form more than one fan
  std::size_t degenerate_faces = 0;     ///< zero area (exact collinearity test) or a repeated vertex
  int genus = -1;             ///< orientable genus, or number of cross-caps when non-orientable; -1 if unknown
  std::string classification; ///< "sphere", "torus", "Klein bottle", "Moebius band", ...
};

/// The topology of a whole triangle soup, plus one `Component_report` per connected component.
struct Topology_report
{
  std::size_t vertices = 0; ///< vertices used by some face
  std::size_t unreferenced_vertices = 0;
  std::size_t edges = 0;
  std::size_t faces = 0;
  std::size_t components = 0;
  std::size_t boundary_loops = 0;
  long euler_characteristic = 0;
  Tristate orientable = Tristate::UNKNOWN;
  std::size_t seam_edges = 0;
  double seam_length = 0.;
  std::size_t nonmanifold_edges = 0;
  std::size_t nonmanifold_vertices = 0;
  std::size_t degenerate_faces = 0;
  std::string classification; ///< the component's name, or a summary for several components
  std::vector<Component_report> component_reports;
};

/*!
 * \ingroup PkgReSyFunctions
 * computes the topology of `surface` as stored. Orientability comes from the orientation double
 * cover (a component is orientable iff it lifts to two components), so it does not depend on the
 * stored vertex orders; seam counts do.
 */
Topology_report compute_topology_report(const Surface& surface);

/// the same for a soup (`make_surface()` with the default requirements, then the above)
/// \pre every index is in range and every used coordinate is finite
Topology_report compute_topology_report(const Triangle_soup& soup);

/// the textbook name of a connected compact surface, e.g. "Klein bottle" or "non-orientable
/// genus 3 with 2 boundary loops"; "invalid" when the numbers describe no surface
std::string classify_surface(long euler_characteristic, bool orientable, std::size_t boundary_loops);

} // namespace ReSy

#endif // RESY_SURFACE_TOPOLOGY_REPORT_H
