// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_COVER_COVER_CUT_GRAPH_H
#define RESY_COVER_COVER_CUT_GRAPH_H

#include <ReSy/Error_code.h>
#include <ReSy/cover/Branched_cover.h>
#include <ReSy/param/face_matchings.h>
#include <ReSy/surface/Section.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace ReSy {

/// How the cones of a group were put together.
enum class Cover_group_kind
{
  PAIR = 0,  ///< two cones of opposite residues `k ≡ −k' (mod N)`
  CHAIN = 1, ///< `N / gcd(k, N)` cones of one residue `k`, joined in a linear graph
  MIXED = 2  ///< what could be neither paired nor chained, joined in one linear graph
};

/// What a cut path is made of.
enum class Cover_path_kind
{
  GROUP = 0,    ///< part of the linear graph joining the cones of a group
  CLOSING = 1,  ///< the closing path of a group's polygon (polygonal cut graph)
  LOOP = 2,     ///< part of a generator loop (tree–cotree)
  PARALLEL = 3, ///< the parallel copy of a loop made by the annulus trick
  BOUNDARY = 4  ///< joins a group whose residues do not sum to 0 to the boundary
};

/// A group of branch points whose monodromies compose to the identity (residues summing to 0 mod N).
struct Cover_group
{
  Cover_group_kind kind = Cover_group_kind::PAIR;
  std::vector<std::uint32_t> cones; ///< base vertices, in the order of the linear graph
  std::vector<int> numerators;      ///< their index numerators `k`
  std::vector<std::uint32_t> paths; ///< the cut paths whose edges were routed for this group
  bool polygon = false;             ///< closed into a polygon and flipped inside (polygonal cut graph)
  std::size_t inside_faces = 0;     ///< faces inside the polygon
};

/*!
 * \ingroup PkgReSyClasses
 * A maximal path of cut edges between nodes (branch points, boundary vertices, vertices where
 * the cut does not have two edges), or a closed loop without node.
 *
 * **Sides.** `side_a[i]` is the face of edge `edges[i]` on side A. Side A of the first edge is its
 * smaller face; it is carried along the path through the fans of the path's inner vertices (no
 * orientation is used), so a closed loop that comes back with the sides exchanged is one-sided.
 * **Jump.** Crossing the path from side A to side B, layer `i` continues as layer `jump[i]`
 * (the same for every edge of the path).
 */
struct Cover_cut_path
{
  Cover_path_kind kind = Cover_path_kind::GROUP;
  std::vector<std::uint32_t> vertices; ///< base vertices; a closed path repeats its first at the end
  std::vector<std::uint32_t> edges;    ///< `edges[i]` joins `vertices[i]` and `vertices[i+1]`
  std::vector<std::uint32_t> side_a;   ///< per edge: its face on side A
  std::vector<int> jump;               ///< permutation of the layers, from side A to side B
  bool closed = false;
  bool one_sided = false;         ///< a closed path whose side A comes back as side B
  int group = -1;                 ///< the group it was routed for, −1 for loops
  std::size_t transpositions = 0; ///< 2-cycles of `jump`: tubes in the pairwise layout
  std::size_t fixed_sheets = 0;   ///< fixed points of `jump`: layers sealed along the path
  std::size_t longest_cycle = 0;

  bool is_involution() const { return longest_cycle <= 2; }
};

/// Knobs of `compute_cover_cut_graph()`.
struct Cover_cut_options
{
  /// close every group into a polygon and flip the section inside it, and flip an annulus beside
  /// every loop whose jump has order > 2 (the paper's §6.2, cookbook §5.4–5.5): every jump becomes
  /// an involution, so that layers connect pairwise by tubes
  bool polygonal = false;
};

/*!
 * \ingroup PkgReSyClasses
 * The essential cut graph of a branched cover (phase2.md §5.2) with the gauge that makes the cover
 * N layers off the cut.
 *
 * **Construction.** Branch points (`k ≢ 0 mod N`) are grouped: opposite residues paired nearest
 * first, then equal residues `k` chained nearest first into groups of `N / gcd(k, N)`, the rest in one
 * mixed linear graph per component (`ungrouped`; a mixed group whose residues do not sum to 0, which
 * only a surface with boundary allows, is joined to the boundary). Each group is joined by shortest
 * paths (edge lengths of the corner geometry) that avoid other cones, the boundary and earlier paths.
 * Generator loops come from a tree–cotree decomposition of the surface in which each group (with its
 * polygon) and each boundary loop is contracted to a point: a primal BFS tree that passes through a
 * group only when nothing else is left, a dual spanning tree that takes the edges at the groups
 * first (so no loop ends at a group), and one loop per leftover edge with the tree paths of its ends
 * to the root. The gauge `g_f` relabels the directions of face `f` (label `j` is layer `g_f(j)`) with
 * the identity on the first face of each region between the groups' paths and the loops, so that every
 * jump `τ_e = g_to ∘ σ_e ∘ g_from⁻¹` is the identity off the cut (checked). Cut edges whose jump acts
 * on the labels as the identity are dropped (this makes the graph *essential*: loops with a trivial
 * monodromy disappear); the rest is split into `paths`.
 * With `polygonal`, each group is also closed into a polygon, by a path along the ring of vertices
 * beside its linear graph (either side) or else by the shortest path avoiding every cut vertex, if one
 * side of the polygon is a disk without other cones or paths; the gauge inside is composed with the
 * reflection `s: j ↦ −j` (a seam edit: the cover does not change, the polygon's jumps become `s·τ` and
 * `s`). A group whose polygon fails, or that a loop meets, stays linear and is named in `notes`.
 *
 * **Layers.** Cover face `N·f + j` lies on layer `g_f(j)`. `section` reverses exactly the faces whose
 * gauge is a reflection, so each layer is consistently oriented off the cut.
 */
struct Cover_cut_graph
{
  static constexpr std::uint32_t invalid = std::numeric_limits<std::uint32_t>::max();

  int n = 0;
  std::vector<Dihedral_element> gauge; ///< per face of the cover base: `g_f`
  std::vector<Dihedral_element> jump;  ///< per edge: `τ_e` from `edge_from` to `edge_to` (identity on boundary edges)
  std::vector<std::uint32_t> path_of_edge; ///< per edge: its cut path, or invalid
  std::vector<Cover_cut_path> paths;
  std::vector<Cover_group> groups;
  std::vector<std::uint32_t> ungrouped; ///< branch points in the mixed group (neither paired nor chained)
  std::size_t generator_loops = 0;      ///< loops of the tree–cotree decomposition
  std::size_t essential_loops = 0;      ///< paths of kind LOOP (loops with a jump other than the identity)
  Section section;                      ///< reversed where the gauge is a reflection
  bool polygonal = false;
  std::vector<std::string> notes; ///< what could not be done (a group left linear, a loop left of order > 2)

  /// the layer of cover face `c` of a cover with this base
  int layer_of(std::uint32_t c) const { return apply(gauge[c / n], static_cast<int>(c % n), n); }
  /// true when every path's jump is an involution
  bool all_involutions() const;
};

/*!
 * \ingroup PkgReSyFunctions
 * the essential cut graph of the cover built on `base` (see `Cover_cut_graph`).
 * \returns `OK`; `ERROR_INVALID_ARGUMENT` when the matchings do not fit the base, or when the
 * gauge is not the identity off the cut (which the construction rules out; `detail` names the edge)
 */
Error_code compute_cover_cut_graph(const Cover_base& base, Cover_cut_graph& cut,
                                   const Cover_cut_options& options = Cover_cut_options(),
                                   Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * the face matchings of `base` relabelled by the gauge of `cut`: `σ'_e = g_to ∘ σ_e ∘ g_from⁻¹`, i.e. the
 * jumps; a cover built from them is the same surface with its sheets renamed (cookbook §5.4), with
 * the N faces over `f` in layer order. Everything but `matching` is copied from `base.matchings`.
 */
Face_matchings relabelled_matchings(const Cover_base& base, const Cover_cut_graph& cut);

} // namespace ReSy

#endif // RESY_COVER_COVER_CUT_GRAPH_H
