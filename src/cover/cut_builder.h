// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SRC_COVER_CUT_BUILDER_H
#define RESY_SRC_COVER_CUT_BUILDER_H

// Private to the cover layer: the state of `compute_cover_cut_graph()` shared by its steps
// (grouping and routing in cover_cut_graph.cpp; loops, gauge and paths in cover_gauge.cpp).

#include <ReSy/cover/cover_cut_graph.h>

#include "cover/cover_graph.h"

#include <cstdint>
#include <vector>

namespace ReSy {
namespace internal {

/// where a cut edge came from (`Cover_path_kind`, or NONE)
constexpr int edge_source_none = -1;

struct Cut_builder
{
  Cut_builder(const Cover_base& base, Cover_cut_graph& cut);

  const Cover_base& base;
  const Surface& surface;
  const Face_matchings& matchings;
  const int n;
  Base_graph graph;
  Cover_cut_graph& cut;

  std::vector<std::uint8_t> branch; ///< per vertex: k ≢ 0 (mod N)
  std::vector<int> residue;         ///< per vertex: k mod N in [0, N)
  std::vector<int> edge_kind;       ///< per edge: `Cover_path_kind` of the routed edge, or edge_source_none
  std::vector<int> edge_group;      ///< per edge: its group, or −1
  std::vector<int> chain_group; ///< per edge: the group whose linear graph (or path to the boundary) uses it, or −1
  std::vector<std::uint8_t> cut_vertex;                   ///< per vertex: on a routed group path (or a polygon)
  std::vector<std::vector<std::uint32_t>> group_vertices; ///< per group: its routed vertices (and its polygon's inside)
  std::vector<std::vector<std::uint32_t>> group_inside;   ///< per group: the faces inside its polygon
  std::vector<std::vector<std::uint32_t>> chain_vertices; ///< per group: the vertices of its linear graph
  std::vector<Vertex_path> chain;         ///< per group: its linear graph as one vertex path (empty if not routed)
  std::vector<std::uint8_t> to_boundary;  ///< per group: its residues do not sum to 0, it is routed to the boundary
  std::vector<std::uint8_t> in_gauge_cut; ///< per edge: the gauge may not cross it (group paths and loops)

  // grouping and routing (cover_cut_graph.cpp)
  void group_cones();
  /// routes every group's linear graph; with `polygonal`, closes each into a polygon right after it
  void route_groups(bool polygonal);
  void close_polygon(std::size_t g);
  /// undoes the polygons that a loop touches off their linear graph; true if any was undone
  bool drop_touched_polygons();
  // loops, gauge, paths (cover_gauge.cpp)
  void build_loops();
  Error_code compute_gauge(Error_detail* detail);
  void update_jumps();
  Error_code split_paths(Error_detail* detail);
  void annulus_trick();
  /// flips the annulus beside closed loop `loop` on side A (or B); keeps it if it helps
  bool flip_strip(const Cover_cut_path& loop, bool side_b);
};

} // namespace internal
} // namespace ReSy

#endif // RESY_SRC_COVER_CUT_BUILDER_H
