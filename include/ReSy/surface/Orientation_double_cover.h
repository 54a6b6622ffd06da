// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SURFACE_ORIENTATION_DOUBLE_COVER_H
#define RESY_SURFACE_ORIENTATION_DOUBLE_COVER_H

#include <ReSy/Error_code.h>
#include <ReSy/surface/Cover_connectivity.h>
#include <ReSy/surface/Section.h>
#include <ReSy/surface/Soup_connectivity.h>
#include <ReSy/Triangle_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace ReSy {

/*!
 * \ingroup PkgReSyClasses
 * A possibly non-orientable triangle surface, stored as its base triangle soup plus its
 * orientation double cover as an ordinary `CGAL::Surface_mesh` (always orientable and manifold),
 * and a `Section` that chooses which copy of every triangle is shown, hence where the seam runs.
 *
 * Cover face `2f` is base triangle `f` in its stored vertex order, `2f+1` the reversed copy. The
 * cover carries the property maps `f:resy_base_face`, `f:resy_reversed`, `v:resy_base_vertex` and
 * `h:resy_partner` (the halfedge of the other copy over the same base edge: the corner pair), so any
 * CGAL algorithm for oriented meshes runs on the cover and its results can be pushed down.
 *
 * Build with `create()`, which refuses non-manifold edges (`ERROR_NON_MANIFOLD_EDGE`): they have
 * no double cover. Non-manifold vertices are fine: each fan lifts to its own pair of cover vertices.
 */
class Orientation_double_cover
{
public:
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point_3 = Kernel::Point_3;
  using Mesh = CGAL::Surface_mesh<Point_3>;
  using vertex_descriptor = Mesh::Vertex_index;
  using halfedge_descriptor = Mesh::Halfedge_index;
  using face_descriptor = Mesh::Face_index;
  using Base_face_map = Mesh::Property_map<face_descriptor, std::uint32_t>;
  using Reversed_map = Mesh::Property_map<face_descriptor, bool>;
  using Base_vertex_map = Mesh::Property_map<vertex_descriptor, std::uint32_t>;
  using Partner_map = Mesh::Property_map<halfedge_descriptor, halfedge_descriptor>;

  /// one face of a consistently oriented one-ring: a base face and whether it is seen reversed
  struct Oriented_face
  {
    std::uint32_t face;
    bool reversed;
  };

  /// builds the surface of `soup` (copied) with the section that shows every triangle as stored
  static Error_code create(const Triangle_soup& soup, std::unique_ptr<Orientation_double_cover>& result);

  const Triangle_soup& base() const { return m_soup; }
  const Soup_connectivity& base_connectivity() const { return *m_connectivity; }
  const Cover_connectivity& cover_connectivity() const { return *m_cover_connectivity; }
  /// the double cover as a CGAL mesh (consistently oriented, twice as many faces as the base)
  const Mesh& cover() const { return m_mesh; }

  Base_face_map base_face_map() const { return m_base_face; }
  Reversed_map reversed_map() const { return m_reversed; }
  Base_vertex_map base_vertex_map() const { return m_base_vertex; }
  Partner_map partner_map() const { return m_partner; }

  /// the cover face over base face `f`: the stored order (`reversed == false`) or the reversed copy
  face_descriptor lift(std::uint32_t f, bool reversed) const { return face_descriptor(2 * f + (reversed ? 1 : 0)); }
  /// the copy of `f` that the section shows
  face_descriptor lift_in_section(std::uint32_t f) const { return lift(f, m_section.is_reversed(f)); }
  /// the cover vertex over base vertex `v` at its corner in copy `reversed` of base face `f`
  /// \pre `v` is a vertex of base face `f`
  vertex_descriptor lift(std::uint32_t v, std::uint32_t f, bool reversed) const;
  /// every cover vertex over base vertex `v` (two per fan)
  std::vector<vertex_descriptor> lifts(std::uint32_t v) const;

  /// the deck involution: the other copy of the same base face, vertex or (oriented) edge
  face_descriptor deck(face_descriptor f) const { return face_descriptor(static_cast<std::uint32_t>(f) ^ 1u); }
  vertex_descriptor deck(vertex_descriptor v) const;
  /// maps a cover halfedge a->b to the cover halfedge a->b over the same base edge in the other copy
  /// layer (the involution reverses orientation, so the image has the deck face on its right)
  halfedge_descriptor deck(halfedge_descriptor h) const;

  /// the faces around base vertex `v` in the fan of `lift`, in the counterclockwise order of the cover,
  /// each with the orientation in which the fan sees it: the consistently oriented one-ring
  std::vector<Oriented_face> oriented_one_ring(vertex_descriptor lift) const;
  /// the same for the first fan of base vertex `v`, seen from the lift at its corner in copy (f, +)
  std::vector<Oriented_face> oriented_one_ring(std::uint32_t v) const;

  /// the current section (which copy of each base face is shown)
  const Section& section() const { return m_section; }
  void set_section(const Section& section);
  /// seam editing: flip the shown copy of every face of `faces`. The seam changes by the boundary of
  /// the region; the cover does not change.
  void flip_section(const std::vector<std::uint32_t>& faces);
  /// true when base edge `e` (an index of `base_connectivity()`) is a seam of the current section
  bool is_seam_edge(std::uint32_t e) const { return m_section.is_seam_edge(*m_connectivity, e); }

private:
  Orientation_double_cover() = default;
  void build_mesh();

  Triangle_soup m_soup;
  std::unique_ptr<Soup_connectivity> m_connectivity;
  std::unique_ptr<Cover_connectivity> m_cover_connectivity;
  Section m_section;
  Mesh m_mesh;
  std::vector<std::uint32_t> m_cover_halfedge; // cover-connectivity halfedge -> mesh halfedge index
  Base_face_map m_base_face;
  Reversed_map m_reversed;
  Base_vertex_map m_base_vertex;
  Partner_map m_partner;
};

} // namespace ReSy

#endif // RESY_SURFACE_ORIENTATION_DOUBLE_COVER_H
