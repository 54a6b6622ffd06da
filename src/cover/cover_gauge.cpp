// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// The generator loops (tree–cotree with groups, polygons and boundary loops contracted), the gauge
// that makes every jump the identity off the cut, and the split of the essential edges into paths.
#include "cover/cut_builder.h"

#include "internal/Union_find.h"

#include <algorithm>
#include <deque>
#include <string>

namespace ReSy {
namespace internal {

namespace {

constexpr Dihedral_element identity{0, 0};
constexpr Dihedral_element reflection{0, 1}; // s: j -> -j

// The primal spanning tree on the contracted graph: every group (with its polygon) and every boundary
// loop is one node; group nodes are entered but not passed through unless nothing else is left.
struct Contracted_tree
{
  std::vector<std::uint32_t> node_of; // per vertex
  std::vector<std::uint8_t> leaf, boundary;
  std::vector<std::uint32_t> parent_edge, parent_node;
  std::vector<std::uint8_t> visited;
  std::vector<std::uint32_t> member_offsets, members;
  std::vector<std::uint32_t> root_of;
};

// one tree per connected component: group nodes are entered but passed through only when the
// ordinary nodes reachable so far are exhausted
void grow(const Base_graph& graph, Contracted_tree& t, std::uint32_t start, std::vector<std::uint8_t>& in_tree)
{
  std::deque<std::uint32_t> queue{start}, deferred;
  while(!queue.empty() || !deferred.empty()) {
    if(queue.empty()) {
      queue.push_back(deferred.front());
      deferred.pop_front();
    }
    const std::uint32_t x = queue.front();
    queue.pop_front();
    for(std::uint32_t i = t.member_offsets[x]; i < t.member_offsets[x + 1]; ++i) {
      const std::uint32_t v = t.members[i];
      for(const std::uint32_t* it = graph.edges_begin(v); it != graph.edges_end(v); ++it) {
        const std::uint32_t y = t.node_of[graph.other_end(*it, v)];
        if(y == x || t.visited[y])
          continue;
        t.visited[y] = 1;
        t.parent_edge[y] = *it;
        t.parent_node[y] = x;
        t.root_of[y] = t.root_of[x];
        in_tree[*it] = 1;
        (t.leaf[y] ? deferred : queue).push_back(y);
      }
    }
  }
}

// the nodes of the surface with each set of vertices joined by contracted edges made one node
// (a group node if it holds a group's vertex); members listed per node
Contracted_tree contracted_nodes(const Base_graph& graph, const std::vector<std::vector<std::uint32_t>>& group_vertices,
                                 const std::vector<std::uint8_t>& edge_in_a)
{
  const Surface& surface = graph.surface();
  const Soup_connectivity& c = surface.connectivity();
  const std::size_t V = surface.number_of_vertices(), E = surface.number_of_edges();
  Union_find uf(V);
  for(std::uint32_t e = 0; e < E; ++e)
    if(edge_in_a[e])
      uf.unite(c.edge_vertices(e).first, c.edge_vertices(e).second);
  Contracted_tree t;
  const std::size_t K = uf.compact(t.node_of);
  t.leaf.assign(K, 0);
  t.boundary.assign(K, 0);
  for(const auto& vertices : group_vertices)
    for(std::uint32_t v : vertices)
      t.leaf[t.node_of[v]] = 1;
  for(std::uint32_t v = 0; v < V; ++v)
    if(graph.is_boundary_vertex(v))
      t.boundary[t.node_of[v]] = 1;
  for(std::size_t x = 0; x < K; ++x)
    t.leaf[x] = t.leaf[x] && !t.boundary[x];
  t.member_offsets.assign(K + 1, 0);
  for(std::uint32_t v = 0; v < V; ++v)
    ++t.member_offsets[t.node_of[v] + 1];
  for(std::size_t x = 0; x < K; ++x)
    t.member_offsets[x + 1] += t.member_offsets[x];
  t.members.resize(V);
  std::vector<std::uint32_t> fill(t.member_offsets.begin(), t.member_offsets.end() - 1);
  for(std::uint32_t v = 0; v < V; ++v)
    t.members[fill[t.node_of[v]]++] = v;
  t.parent_edge.assign(K, cover_invalid);
  t.parent_node.assign(K, cover_invalid);
  t.root_of.assign(K, cover_invalid);
  t.visited.assign(K, 0);
  return t;
}

} // namespace

void Cut_builder::build_loops()
{
  const std::size_t E = surface.number_of_edges(), F = surface.number_of_faces();
  const Soup_connectivity& c = surface.connectivity();
  // start again from the routed groups (loops may be rebuilt after a polygon is dropped)
  cut.generator_loops = 0;
  for(std::uint32_t e = 0; e < E; ++e) {
    if(edge_group[e] < 0)
      edge_kind[e] = edge_source_none;
    in_gauge_cut[e] = chain_group[e] >= 0 ? 1 : 0;
  }
  // what is contracted to a point: each group's paths with its polygon (a closed disk), and each
  // boundary loop (capped by a disk, so that the loops include arcs between boundaries); a group
  // edge that would close a cycle (paths of two groups crossing twice, a path leaving and
  // re-entering a polygon) stays an ordinary edge, so that what is contracted is contractible
  std::vector<std::uint8_t> edge_in_a(E, 0), face_in_a(F, 0);
  Union_find joined(surface.number_of_vertices());
  auto take = [&](std::uint32_t e) {
    edge_in_a[e] = 1;
    joined.unite(c.edge_vertices(e).first, c.edge_vertices(e).second);
  };
  for(const auto& inside : group_inside)
    for(std::uint32_t f : inside) {
      face_in_a[f] = 1;
      for(int k = 0; k < 3; ++k)
        take(c.edge_of_side(3 * f + k));
    }
  for(std::uint32_t e = 0; e < E; ++e)
    if(c.is_boundary_edge(e))
      take(e);
  for(std::uint32_t e = 0; e < E; ++e)
    if((edge_group[e] >= 0 || chain_group[e] >= 0) && !edge_in_a[e] &&
       joined.find(c.edge_vertices(e).first) != joined.find(c.edge_vertices(e).second))
      take(e);
  Contracted_tree t = contracted_nodes(graph, group_vertices, edge_in_a);
  const std::size_t K = t.leaf.size();

  std::vector<std::uint8_t> in_tree(E, 0);
  // one root per component: a boundary node if there is one, else an ordinary node, else a group node
  for(int pass = 0; pass < 3; ++pass)
    for(std::uint32_t x = 0; x < K; ++x)
      if(!t.visited[x] && t.member_offsets[x + 1] > t.member_offsets[x] &&
         (pass == 0   ? t.boundary[x] != 0
          : pass == 1 ? !t.leaf[x]
                      : true))
      {
        t.visited[x] = 1;
        t.root_of[x] = x;
        grow(graph, t, x, in_tree);
      }

  // the dual spanning tree of the contracted surface (faces and edges outside what is contracted),
  // Kruskal in two classes: first the edges at group nodes, so that no leftover edge, hence no loop,
  // ends at a group or polygon (all its spokes but the tree edge are dual tree edges)
  std::vector<std::uint8_t> in_cotree(E, 0);
  Union_find faces(F);
  for(int pass = 0; pass < 2; ++pass)
    for(std::uint32_t e = 0; e < E; ++e) {
      if(c.edge_degree(e) != 2 || in_tree[e] || edge_in_a[e])
        continue;
      const auto ends = c.edge_vertices(e);
      const bool at_group = t.leaf[t.node_of[ends.first]] || t.leaf[t.node_of[ends.second]];
      if(at_group != (pass == 0))
        continue;
      const auto fs = edge_faces(surface, e);
      if(faces.find(fs.first) != faces.find(fs.second)) {
        faces.unite(fs.first, fs.second);
        in_cotree[e] = 1;
      }
    }
  // loops: every leftover edge with the tree paths of its two nodes to the root (untrimmed, so that
  // all loops of a component meet at its root), and the tree paths of the boundary nodes
  std::vector<std::uint8_t> climbed(K, 0);
  auto climb = [&](std::uint32_t x) {
    while(x != t.root_of[x] && !climbed[x]) {
      climbed[x] = 1;
      const std::uint32_t e = t.parent_edge[x];
      if(edge_kind[e] == edge_source_none)
        edge_kind[e] = int(Cover_path_kind::LOOP);
      in_gauge_cut[e] = 1;
      x = t.parent_node[x];
    }
  };
  for(std::uint32_t e = 0; e < E; ++e) {
    if(c.edge_degree(e) != 2 || in_tree[e] || in_cotree[e] || edge_in_a[e])
      continue;
    const auto ends = c.edge_vertices(e);
    ++cut.generator_loops;
    if(edge_kind[e] == edge_source_none)
      edge_kind[e] = int(Cover_path_kind::LOOP);
    in_gauge_cut[e] = 1;
    climb(t.node_of[ends.first]);
    climb(t.node_of[ends.second]);
  }
  for(std::uint32_t x = 0; x < K; ++x)
    if(t.boundary[x])
      climb(x);
}

void Cut_builder::update_jumps()
{
  const std::size_t F = surface.number_of_faces(), E = surface.number_of_edges();
  cut.jump.assign(E, identity);
  for(std::uint32_t e = 0; e < E; ++e)
    if(matchings.edge_from[e] != Face_matchings::invalid)
      cut.jump[e] = compose(cut.gauge[matchings.edge_to[e]],
                            compose(matchings.matching[e], inverse(cut.gauge[matchings.edge_from[e]], n), n), n);
  cut.section = Section(F);
  for(std::uint32_t f = 0; f < F; ++f)
    cut.section.set_reversed(f, cut.gauge[f].l != 0);
}

Error_code Cut_builder::compute_gauge(Error_detail* detail)
{
  const std::size_t F = surface.number_of_faces(), E = surface.number_of_edges();
  const Soup_connectivity& c = surface.connectivity();
  cut.gauge.assign(F, identity);
  std::vector<std::uint8_t> reached(F, 0);
  std::vector<std::uint32_t> stack;
  for(std::uint32_t root = 0; root < F; ++root) {
    if(reached[root])
      continue;
    reached[root] = 1;
    stack.push_back(root);
    while(!stack.empty()) {
      const std::uint32_t f = stack.back();
      stack.pop_back();
      for(int k = 0; k < 3; ++k) {
        const std::uint32_t e = c.edge_of_side(3 * f + k);
        if(c.edge_degree(e) != 2 || in_gauge_cut[e])
          continue;
        const std::uint32_t g = face_across(surface, e, f);
        if(reached[g])
          continue;
        reached[g] = 1;
        // label j of f continues as label σ(j) of g: both on layer g_f(j)
        cut.gauge[g] = compose(cut.gauge[f], inverse(matchings.matching_from(e, f), n), n);
        stack.push_back(g);
      }
    }
  }
  for(std::size_t g = 0; g < cut.groups.size(); ++g)
    for(std::uint32_t f : group_inside[g])
      cut.gauge[f] = compose(reflection, cut.gauge[f], n);
  update_jumps();
  for(std::uint32_t e = 0; e < E; ++e)
    if(c.edge_degree(e) == 2 && !in_gauge_cut[e] && edge_kind[e] != int(Cover_path_kind::CLOSING) &&
       cut.jump[e] != identity)
      return fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                  "the cut leaves a region with a non-trivial monodromy: the jump across edge " + std::to_string(e) +
                      " is not the identity");
  return Error_code::OK;
}

} // namespace internal
} // namespace ReSy
