// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_DESIGN_CANONICAL_PARTS_H
#define RESY_DESIGN_CANONICAL_PARTS_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>

#include <cstdint>
#include <string>
#include <vector>

namespace ReSy {

/// The canonical parts of surface design (the paper's Fig. 10), each with one boundary loop.
enum class Part_kind
{
  DISK = 0, ///< a disk (χ 1): a spherical-looking cap
  MOBIUS,   ///< a Möbius band (χ 0), embedded: the Sudanese band projected from S³, whose boundary is a round circle
  CROSS_CAP,    ///< a Möbius band (χ 0) as the cross-cap immersion of the projective plane minus a disk
  HANDLE,       ///< a torus minus a disk (χ −1)
  CROSS_HANDLE, ///< a Klein bottle minus a disk (χ −1): the figure-8 immersion minus a block, as phase 1's
                ///< `cross-handle`
  KLEIN_BOTTLE  ///< a Klein bottle minus a disk (χ −1): the classic bottle immersion minus a block
};

/// the stable names: `disk, mobius, cross-cap, handle, cross-handle, klein-bottle`
const char* part_name(Part_kind kind);
/// every part name in the order of `Part_kind`
std::vector<std::string> part_names();
/// reads a name of `part_names()` (also `crosscap`, `crosshandle`, `klein`); false for an unknown one
bool part_kind_from_name(const std::string& name, Part_kind& kind);

/// A canonical part: a soup glued by index whose one boundary loop has the requested vertex count.
struct Canonical_part
{
  Part_kind kind = Part_kind::DISK;
  Triangle_soup soup;
  std::vector<std::uint32_t> boundary; ///< the boundary loop's vertices in order along it
  long euler_characteristic = 1;       ///< by construction (textbook): 1, 0, 0, −1, −1, −1
  bool orientable = true;              ///< by construction
  bool immersion = false;              ///< the part meets itself in space (cross-cap, cross-handle, Klein bottle)
};

/// Knobs of `make_canonical_part()`.
struct Part_options
{
  double cap_height = 0.35; ///< disk: height of the cap over its boundary circle, in boundary radii
  int min_rings = 2;        ///< rings of cells across the disk and the bands, at least
};

/*!
 * \ingroup PkgReSyFunctions
 * builds the canonical part `kind` whose boundary loop has exactly `boundary_vertices` vertices, with
 * `Parametric_grid_builder` and the phase-1 formulas (`disk_point`, `cross_cap_point`, `torus_point`,
 * `klein_figure8_point`, `klein_bottle_point`) and a Sudanese Möbius band. Bands and holes have an
 * even number of boundary edges by nature; an odd count is reached by collapsing one boundary edge
 * (one triangle less, the topology unchanged). The grid resolution follows the boundary count, so the
 * boundary's edges are about as long as the interior ones.
 * \returns `OK`, or `ERROR_INVALID_ARGUMENT` for fewer than 3 (disk) or 6 (other parts) boundary
 * vertices or more than 2^20
 */
Error_code make_canonical_part(Part_kind kind, std::size_t boundary_vertices, Canonical_part& part,
                               const Part_options& options = Part_options(), Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * the boundary loops of a soup, each as its vertices in order along it (boundary edges are edges
 * with one triangle), sorted by their smallest vertex id and starting there
 * \returns `OK`, or `ERROR_NON_MANIFOLD_VERTEX` when a vertex has other than two boundary edges
 */
Error_code boundary_loops(const Triangle_soup& soup, std::vector<std::vector<std::uint32_t>>& loops,
                          Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_DESIGN_CANONICAL_PARTS_H
