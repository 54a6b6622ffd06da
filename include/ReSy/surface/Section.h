// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SURFACE_SECTION_H
#define RESY_SURFACE_SECTION_H

#include <ReSy/surface/Soup_connectivity.h>
#include <ReSy/Triangle_soup.h>

#include <cstdint>
#include <vector>

namespace ReSy {

/*!
 * \ingroup PkgReSyClasses
 * A section of the orientation double cover: one bit per base triangle choosing which copy is
 * shown (0 = the stored vertex order, 1 = reversed). The seam is the set of manifold interior
 * edges whose two chosen copies are not adjacent in the cover. Editing a section (flipping bits)
 * moves the seam; the cover, and every quantity computed on it, does not change.
 */
class Section
{
public:
  Section() = default;
  /// the section that shows every triangle as stored
  explicit Section(std::size_t number_of_faces)
    : m_reversed(number_of_faces, 0)
  {}

  std::size_t size() const { return m_reversed.size(); }
  bool is_reversed(std::uint32_t f) const { return m_reversed[f] != 0; }
  void set_reversed(std::uint32_t f, bool reversed) { m_reversed[f] = reversed ? 1 : 0; }
  void flip(std::uint32_t f) { m_reversed[f] ^= 1; }
  /// flips every face of the range (seam editing: the seam changes by the boundary of the region)
  template <typename FaceRange>
  void flip(const FaceRange& faces)
  {
    for(auto f : faces)
      flip(static_cast<std::uint32_t>(f));
  }

  /// true if `e` is a manifold interior edge whose chosen copies are not adjacent in the cover
  bool is_seam_edge(const Soup_connectivity& connectivity, std::uint32_t e) const;
  std::size_t number_of_seam_edges(const Soup_connectivity& connectivity) const;
  /// the total Euclidean length of the seam edges
  double seam_length(const Soup_connectivity& connectivity) const;
  /// the triangles with the vertex orders of the chosen copies (no vertex is duplicated)
  Triangle_soup applied_to(const Triangle_soup& soup) const;

private:
  std::vector<std::uint8_t> m_reversed;
};

/// Knobs of `orient_with_few_seams()`.
struct Orientation_options
{
  int max_improvement_passes = 50; ///< passes of local face flips after the spanning-tree orientation
};

/// What `orient_with_few_seams()` did.
struct Orientation_report
{
  std::size_t seam_edges_before = 0; ///< seam edges as stored
  std::size_t seam_edges_after = 0;
  double seam_length_before = 0.;
  double seam_length_after = 0.;
  std::size_t reversed_faces = 0; ///< faces whose chosen copy is the reversed one
  int improvement_passes = 0;
};

/*!
 * \ingroup PkgReSyFunctions
 * chooses a section with a short seam: a breadth-first spanning tree of the dual graph (through
 * manifold edges) makes every tree edge consistent, then faces are flipped while a flip shortens
 * the seam. An orientable component gets no seam at all; a non-orientable one keeps a seam that
 * no section can remove. Nothing is cut, welded or duplicated.
 */
Orientation_report orient_with_few_seams(const Soup_connectivity& connectivity, Section& section,
                                         const Orientation_options& options = Orientation_options());

} // namespace ReSy

#endif // RESY_SURFACE_SECTION_H
