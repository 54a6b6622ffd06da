// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_COVER_COVER_LAYOUT_H
#define RESY_COVER_COVER_LAYOUT_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/cover/Branched_cover.h>
#include <ReSy/cover/cover_cut_graph.h>
#include <ReSy/surface/Topology_report.h>

#include <cstdint>
#include <limits>
#include <vector>

namespace ReSy {

/// How the layers of a cover are placed (phase2.md §5.2).
enum class Cover_layout_kind
{
  COINCIDENT = 0, ///< every layer at the base positions (optionally offset along the section normal)
  DOCKING = 1,    ///< layers moved apart, joined near the cut by tubes and docking stations
  PAIRWISE = 2    ///< layers moved apart, slit along the polygonal cut graph, joined by tubes only
};

/// What a face of a layout belongs to.
enum class Cover_piece_kind
{
  LAYER = 0,   ///< a face of a layer (a cover face at its layer's place)
  TUBE = 1,    ///< a tube between two layers
  STATION = 2, ///< a docking station (several layers meet)
  COLLAR = 3   ///< DOCKING: the swept cylinder between a layer's opening and its tube or station
};

/// Knobs of `compute_cover_layout()`.
struct Cover_layout_options
{
  Cover_layout_kind kind = Cover_layout_kind::COINCIDENT;
  /// COINCIDENT: layer `i` moved by `i · offset` along the normal of the cut graph's section (which
  /// flips side across the seam: a visual aid only); 0 keeps every layer at the base positions
  double offset = 0.;
  /// DOCKING, PAIRWISE: the distance between consecutive layers along the axis of least extent of
  /// the base's bounding box; 0: that extent plus half the largest extent
  double spacing = 0.;
  int tube_segments = 8;    ///< rings from one end of a tube (or collar) to the other, at least 1
  double slit_width = 0.25; ///< PAIRWISE: half-width of an opened slit, relative to the shorter path edge at the vertex
  bool count_self_intersections = true; ///< count the intersecting triangle pairs of the result (exact, can be slow)
};

/// A tube: a cylinder that joins an opening of layer `layer_a` to one of layer `layer_b`.
struct Cover_tube
{
  static constexpr std::uint32_t invalid = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t path = invalid; ///< PAIRWISE: the cut path it follows; DOCKING: invalid
  int layer_a = 0, layer_b = 0;
  std::size_t faces = 0;
};

/// A docking station: the part of the cover around a component of the cut where three or more
/// layers meet (or two layers in a piece that is no annulus).
struct Cover_station
{
  std::vector<int> layers; ///< the layers it joins
  std::size_t holes = 0;   ///< its boundary loops, one per opening of a layer
  long euler_characteristic = 0;
  bool orientable = true;
  int genus = 0; ///< orientable genus, or number of cross-caps
  std::size_t faces = 0;
};

/*!
 * \ingroup PkgReSyClasses
 * A placed cover: a triangle soup glued by index (shared vertex numbers) whose topology must be the
 * cover's.
 *
 * - COINCIDENT: the cover soup itself, each face on its layer (`Cover_cut_graph::layer_of`).
 * - DOCKING: layer `i` is moved by `i · spacing`. The region `R` = the faces touching the cut (widened
 *   until every vertex on its border sees one run of `R` faces) is cut out of every layer; the cover
 *   faces over `R` fall into connected pieces; a piece on one layer stays there (a sealed sheet), a
 *   piece joining two layers that is an annulus is a *tube*, any other piece a *station* (its holes
 *   and genus are those of the cover there, e.g. a sphere with m holes for an m-cycle on one path, a
 *   torus with 3 holes for a chain of 3 cones of index 1/3). Tubes and stations are placed beside the
 *   stack of layers and joined to the layers' openings by *collars*, cylinders swept between the two
 *   copies of each opening's boundary.
 * - PAIRWISE (needs a cut graph whose jumps are all involutions, `Cover_cut_options::polygonal`):
 *   layer `i` is moved by `i · spacing` and slit along every path whose jump moves it (the vertices
 *   inside the path are doubled and pulled apart; nodes stay single: the slits of a layer meet there);
 *   every transposition `(i j)` of a path's jump is one tube swept from the slit of layer `i` to the
 *   slit of layer `j`, joining side A of `i` to side B of `j` and side B of `i` to side A of `j` (a
 *   closed two-sided loop gives two tubes, A_i–B_j and A_j–B_i); fixed sheets stay sealed.
 *
 * `matches_cover` is true when `topology` has the cover's Euler characteristic, components and
 * orientability and no non-manifold edge or vertex.
 */
struct Cover_layout
{
  static constexpr std::uint32_t invalid = std::numeric_limits<std::uint32_t>::max();

  Cover_layout_kind kind = Cover_layout_kind::COINCIDENT;
  int n = 0;
  Triangle_soup soup;
  std::vector<int> face_layer;          ///< per face: its layer (LAYER faces), else −1
  std::vector<std::uint8_t> face_piece; ///< per face: a `Cover_piece_kind`
  std::vector<std::uint32_t>
      face_part; ///< per face: its tube or station index (LAYER: the layer; COLLAR: the piece it joins)
  std::vector<std::uint32_t> cover_face; ///< per face: the cover face it places, or invalid (swept faces)
  std::vector<Cover_tube> tubes;
  std::vector<Cover_station> stations;
  std::size_t openings = 0;        ///< holes opened in layers
  std::size_t sealed_openings = 0; ///< per cut path, the layers its jump fixes (not opened there)
  Topology_report topology;        ///< of `soup`
  bool matches_cover = false;
  bool self_intersections_counted = false;
  std::size_t self_intersecting_pairs = 0;
};

/*!
 * \ingroup PkgReSyFunctions
 * places `cover` by the layers of `cut` (see `Cover_layout`).
 * \returns `OK`; `ERROR_INVALID_ARGUMENT` for bad options, a cut graph of another base, PAIRWISE with a
 * jump that is no involution (`detail` names the path and the notes of the cut graph say why), or a
 * layout whose topology differs from the cover's (`matches_cover` false; `layout` is filled so that
 * it can be inspected, `detail` says what differs)
 */
Error_code compute_cover_layout(const Branched_cover& cover, const Cover_cut_graph& cut,
                                const Cover_layout_options& options, Cover_layout& layout,
                                Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_COVER_COVER_LAYOUT_H
