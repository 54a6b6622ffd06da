// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_PARAM_CUT_GRAPH_H
#define RESY_PARAM_CUT_GRAPH_H

#include <ReSy/Error_code.h>
#include <ReSy/param/face_matchings.h>
#include <ReSy/surface/Section.h>
#include <ReSy/surface/Surface.h>

#include <cstdint>
#include <limits>
#include <vector>

namespace ReSy {

/*!
 * \ingroup PkgReSyClasses
 * A cut graph that opens a closed surface into one disk per component, with the section and the
 * combing that go with it (math-phase2.md §1.2).
 *
 * **Tree and section.** A breadth-first spanning tree of the dual graph grows from the smallest face
 * of every component (`tree_parent`, `tree_edge`, `face_order` lists parents first). Every face gets a
 * relabelling `face_relabelling[f] = g_f ∈ D_N` of its directions (stored label `j` becomes combed label
 * `g_f(j)`): `g_root = id` and `g_child = g_parent ∘ σ⁻¹` for the tree edge's matching `σ` read from the
 * parent, so every tree edge gets the identity. The section is `section.is_reversed(f) = (g_f is a
 * reflection)`: it makes every tree edge consistent, so every seam edge of the section lies on the cut.
 *
 * **Combed frame.** `combed_angle[f]` is the angle of the combed direction 0, `X_f`, in the chart of
 * `f` *in the section orientation*: the face frame of `Corner_geometry` for an unreversed face, its
 * mirror image `(x, y) ↦ (x, −y)` for a reversed one; the chart is counter-clockwise in the section's
 * vertex order (corners 0, 1, 2 as stored, or 0, 2, 1 when reversed).
 *
 * **Cut and transitions.** The cut is every interior edge off the tree, pruned repeatedly at vertices
 * that end one cut edge and are no cone (seam edges are never pruned). `transition[e] = τ_e =
 * g_to ∘ σ_e ∘ g_from⁻¹` (from `Face_matchings::edge_from` to `edge_to`), the identity on every uncut
 * edge. As a map of the parameter plane it is `uv_to = R^m D^l uv_from + t` (N = 4) with `l = 1`
 * exactly on the seam edges of `section`. Each component cut open is checked to be a disk
 * (`χ = 1`) that has every cone on its boundary (`cut_valence ≥ 1`).
 */
struct Cut_graph
{
  static constexpr std::uint32_t invalid = std::numeric_limits<std::uint32_t>::max();

  int n = 0;                                      ///< symmetry order N
  std::vector<std::uint32_t> tree_parent;         ///< per face: the parent face across a tree edge, invalid for a root
  std::vector<std::uint32_t> tree_edge;           ///< per face: the tree edge to the parent, invalid for a root
  std::vector<std::uint32_t> face_order;          ///< the faces in breadth-first order (parents first)
  std::vector<Dihedral_element> face_relabelling; ///< per face: `g_f`
  std::vector<double> combed_angle;               ///< per face: the angle of `X_f` in the section chart
  Section section;                                ///< `is_reversed(f)` iff `g_f` is a reflection
  std::vector<std::uint8_t> is_cut;               ///< per edge
  std::vector<std::uint32_t> cut_edges;           ///< the cut edges, increasing
  std::vector<Dihedral_element> transition;       ///< per edge: `τ_e` (identity off the cut)
  std::vector<std::uint32_t> cut_valence;         ///< per vertex: number of incident cut edges
  std::vector<std::uint32_t> cones;               ///< `Face_matchings::cones`
  std::vector<int> cone_numerator;                ///< per cone: its index numerator
  std::size_t seam_edges = 0;                     ///< seam edges of `section`
  std::size_t reflection_transitions = 0;         ///< cut edges with `l = 1`
  std::size_t components = 0;                     ///< connected components (one disk each)
};

/*!
 * \ingroup PkgReSyFunctions
 * the cut graph, section, combing and transitions of a face field (see `Cut_graph`) on a closed
 * manifold surface.
 * \returns `OK`; `ERROR_INVALID_ARGUMENT` when `matchings` does not belong to `surface` (sizes), when
 * the surface has a boundary (not supported yet: a Möbius band or a cylinder is refused with a
 * message, nothing is cut silently), or when a component cut open is no disk with its cones on the
 * boundary (a sphere with a single cone); the error of `Surface::check()` for a non-manifold surface
 */
Error_code compute_cut_graph(const Surface& surface, const Face_matchings& matchings, Cut_graph& cut,
                             Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_PARAM_CUT_GRAPH_H
