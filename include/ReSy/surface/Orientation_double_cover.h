// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SURFACE_ORIENTATION_DOUBLE_COVER_H
#define RESY_SURFACE_ORIENTATION_DOUBLE_COVER_H

#include <ReSy/surface/Section.h>
#include <ReSy/surface/Surface.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdint>
#include <vector>

namespace ReSy {

/*!
 * \ingroup PkgReSyClasses
 * The orientation double cover of a `Surface` as an ordinary `CGAL::Surface_mesh` (always
 * orientable and manifold), so that CGAL algorithms for oriented meshes run on a possibly
 * non-orientable surface. It is part of the surface value: get it with `Surface::double_cover()`.
 *
 * Cover face `2f+s` is copy `s` of base triangle `f` (0: stored vertex order, 1: reversed), cover
 * vertex `w` is vertex `w` of `Surface::cover_connectivity()`. Property maps: `f:resy_base_face`,
 * `f:resy_reversed`, `v:resy_base_vertex`, `h:resy_partner` (the halfedge of the other copy over
 * the same base side: the paper's corner pair), `h:resy_base_side` (the side `3f+k` under a
 * halfedge; border halfedges carry the side of their opposite) and `e:resy_seam_as_stored` (the
 * base edge's two triangles traverse it in the same direction). Triangles with a repeated vertex
 * have no copy: their two faces are removed elements of the mesh.
 *
 * Which copy is shown (the section, hence the seam) is not part of the cover: it is a `Section`
 * value beside it. Seam editing changes the section, never the cover.
 */
class Orientation_double_cover
{
public:
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point_3 = Kernel::Point_3;
  using Mesh = CGAL::Surface_mesh<Point_3>;
  using vertex_descriptor = Mesh::Vertex_index;
  using halfedge_descriptor = Mesh::Halfedge_index;
  using edge_descriptor = Mesh::Edge_index;
  using face_descriptor = Mesh::Face_index;
  using Base_face_map = Mesh::Property_map<face_descriptor, std::uint32_t>;
  using Reversed_map = Mesh::Property_map<face_descriptor, bool>;
  using Base_vertex_map = Mesh::Property_map<vertex_descriptor, std::uint32_t>;
  using Partner_map = Mesh::Property_map<halfedge_descriptor, halfedge_descriptor>;
  using Base_side_map = Mesh::Property_map<halfedge_descriptor, std::uint32_t>;
  using Seam_map = Mesh::Property_map<edge_descriptor, bool>;

  /// one face of a consistently oriented one-ring: a base face and whether it is seen reversed
  struct Oriented_face
  {
    std::uint32_t face;
    bool reversed;
  };

  Orientation_double_cover(const Orientation_double_cover&) = delete;
  Orientation_double_cover& operator=(const Orientation_double_cover&) = delete;

  const Surface& surface() const { return *m_surface; }
  /// the double cover as a CGAL mesh (consistently oriented, twice as many faces as the base)
  const Mesh& cover() const { return m_mesh; }

  Base_face_map base_face_map() const { return m_base_face; }
  Reversed_map reversed_map() const { return m_reversed; }
  Base_vertex_map base_vertex_map() const { return m_base_vertex; }
  Partner_map partner_map() const { return m_partner; }
  Base_side_map base_side_map() const { return m_base_side; }
  Seam_map seam_as_stored_map() const { return m_seam; }

  /// the cover face over base face `f`: the stored order (`reversed == false`) or the reversed copy
  face_descriptor lift(std::uint32_t f, bool reversed) const
  {
    return face_descriptor(Surface::cover_face(f, reversed));
  }
  /// the copy of `f` that `section` shows
  face_descriptor lift(std::uint32_t f, const Section& section) const { return lift(f, section.is_reversed(f)); }
  /// the cover vertex over base vertex `v` at its corner in copy `reversed` of base face `f`
  /// \pre `v` is a vertex of base face `f`
  vertex_descriptor lift(std::uint32_t v, std::uint32_t f, bool reversed) const;
  /// every cover vertex over base vertex `v` (two per fan)
  std::vector<vertex_descriptor> lifts(std::uint32_t v) const;
  /// the mesh halfedge over side `k` of copy `reversed` of base face `f` (`Surface::cover_halfedge()`)
  halfedge_descriptor halfedge(std::uint32_t f, bool reversed, std::uint32_t k) const
  {
    return halfedge_descriptor(m_cover_halfedge[Surface::cover_halfedge(f, reversed, k)]);
  }

  /// the deck involution: the other copy of the same base face, vertex or (oriented) edge
  face_descriptor deck(face_descriptor f) const
  {
    return face_descriptor(Surface::deck_face(static_cast<std::uint32_t>(f)));
  }
  vertex_descriptor deck(vertex_descriptor v) const;
  /// maps a cover halfedge a->b to the cover halfedge a->b over the same base edge in the other copy
  /// layer (the involution reverses orientation, so the image has the deck face on its right)
  halfedge_descriptor deck(halfedge_descriptor h) const;

  /// the faces around base vertex `v` in the fan of `lift`, in the counterclockwise order of the cover,
  /// each with the orientation in which the fan sees it: the consistently oriented one-ring
  std::vector<Oriented_face> oriented_one_ring(vertex_descriptor lift) const;
  /// the same for the first fan of base vertex `v`, seen from the lift at its corner in copy (f, +)
  std::vector<Oriented_face> oriented_one_ring(std::uint32_t v) const;

private:
  friend class Surface;
  explicit Orientation_double_cover(const Surface& surface);
  void build_connectivity();
  void build_property_maps();

  const Surface* m_surface;
  Mesh m_mesh;
  std::vector<std::uint32_t> m_cover_halfedge; // cover-connectivity halfedge -> mesh halfedge index
  Base_face_map m_base_face;
  Reversed_map m_reversed;
  Base_vertex_map m_base_vertex;
  Partner_map m_partner;
  Base_side_map m_base_side;
  Seam_map m_seam;
};

} // namespace ReSy

#endif // RESY_SURFACE_ORIENTATION_DOUBLE_COVER_H
