// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// The essential edges (jump other than the identity) split into paths between nodes, and the
// annulus trick for loops whose jump has order > 2 (cookbook §5.5).
#include "cover/cut_builder.h"

#include <CGAL/assertions.h>

#include <algorithm>
#include <set>
#include <string>

namespace ReSy {
namespace internal {

namespace {

constexpr Dihedral_element identity{0, 0};
constexpr Dihedral_element reflection{0, 1};

// true when g acts on the N labels as the identity (for N = 2 the reflection s_0 does)
bool acts_trivially(const Dihedral_element& g, int n)
{
  for(int j = 0; j < n; ++j)
    if(apply(g, j, n) != j)
      return false;
  return true;
}

bool same_action(const Dihedral_element& a, const Dihedral_element& b, int n)
{
  for(int j = 0; j < n; ++j)
    if(apply(a, j, n) != apply(b, j, n))
      return false;
  return true;
}

void cycle_statistics(Cover_cut_path& p)
{
  const std::size_t n = p.jump.size();
  std::vector<std::uint8_t> seen(n, 0);
  for(std::size_t i = 0; i < n; ++i) {
    if(seen[i])
      continue;
    std::size_t length = 0;
    for(std::size_t j = i; !seen[j]; j = static_cast<std::size_t>(p.jump[j])) {
      seen[j] = 1;
      ++length;
    }
    p.fixed_sheets += length == 1 ? 1 : 0;
    p.transpositions += length == 2 ? 1 : 0;
    p.longest_cycle = std::max(p.longest_cycle, length);
  }
}

} // namespace

Error_code Cut_builder::split_paths(Error_detail* detail)
{
  const std::size_t V = surface.number_of_vertices(), E = surface.number_of_edges();
  const Soup_connectivity& c = surface.connectivity();
  cut.paths.clear();
  cut.path_of_edge.assign(E, Cover_cut_graph::invalid);
  cut.essential_loops = 0;
  for(Cover_group& g : cut.groups)
    g.paths.clear();
  std::vector<std::uint8_t> essential(E, 0), node(V, 0);
  std::vector<std::uint32_t> valence(V, 0);
  for(std::uint32_t e = 0; e < E; ++e)
    if(c.edge_degree(e) == 2 && !acts_trivially(cut.jump[e], n)) {
      essential[e] = 1;
      ++valence[c.edge_vertices(e).first];
      ++valence[c.edge_vertices(e).second];
    }
  for(std::uint32_t v = 0; v < V; ++v)
    node[v] = branch[v] || valence[v] != 2 || graph.is_boundary_vertex(v) ? 1 : 0;
  auto next_edge = [&](std::uint32_t v, std::uint32_t e) {
    for(const std::uint32_t* it = graph.edges_begin(v); it != graph.edges_end(v); ++it)
      if(*it != e && essential[*it] && cut.path_of_edge[*it] == Cover_cut_graph::invalid)
        return *it;
    return cover_invalid;
  };
  auto walk = [&](std::uint32_t start, std::uint32_t e, bool closed) -> Error_code {
    Cover_cut_path p;
    p.closed = closed;
    p.vertices.push_back(start);
    const std::uint32_t index = static_cast<std::uint32_t>(cut.paths.size());
    std::uint32_t a = std::min(edge_faces(surface, e).first, edge_faces(surface, e).second), v = start;
    for(;;) {
      cut.path_of_edge[e] = index;
      p.edges.push_back(e);
      p.side_a.push_back(a);
      v = graph.other_end(e, v);
      p.vertices.push_back(v);
      if(closed ? v == start : node[v] != 0)
        break;
      const std::uint32_t out = next_edge(v, e);
      a = out == cover_invalid ? cover_invalid : carry_side(graph, v, e, a, out);
      if(a == cover_invalid)
        return fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                    "the cut path through vertex " + std::to_string(v) + " cannot be followed");
      e = out;
    }
    if(closed)
      p.one_sided = carry_side(graph, start, p.edges.back(), p.side_a.back(), p.edges.front()) != p.side_a.front();
    Dihedral_element jump = identity;
    for(std::size_t i = 0; i < p.edges.size(); ++i) {
      const std::uint32_t f = p.edges[i];
      const Dihedral_element el = p.side_a[i] == matchings.edge_from[f] ? cut.jump[f] : inverse(cut.jump[f], n);
      if(i == 0)
        jump = el;
      else if(!same_action(el, jump, n))
        return fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                    "the jump changes along the cut path at edge " + std::to_string(f));
    }
    for(int j = 0; j < n; ++j)
      p.jump.push_back(apply(jump, j, n));
    cycle_statistics(p);
    // the group it was routed for, if any of its edges was
    p.kind = edge_kind[p.edges.front()] == edge_source_none ? Cover_path_kind::LOOP
                                                            : Cover_path_kind(edge_kind[p.edges.front()]);
    for(std::uint32_t f : p.edges)
      if(edge_group[f] >= 0) {
        p.group = edge_group[f];
        p.kind = Cover_path_kind(edge_kind[f]);
        break;
      }
    if(p.group >= 0)
      cut.groups[p.group].paths.push_back(index);
    cut.essential_loops += p.kind == Cover_path_kind::LOOP ? 1 : 0;
    cut.paths.push_back(std::move(p));
    return Error_code::OK;
  };
  for(std::uint32_t v = 0; v < V; ++v)
    if(node[v] && valence[v] > 0)
      for(std::uint32_t e = next_edge(v, cover_invalid); e != cover_invalid; e = next_edge(v, cover_invalid))
        if(const Error_code code = walk(v, e, false); code != Error_code::OK)
          return code;
  for(std::uint32_t e = 0; e < E; ++e)
    if(essential[e] && cut.path_of_edge[e] == Cover_cut_graph::invalid)
      if(const Error_code code = walk(c.edge_vertices(e).first, e, true); code != Error_code::OK)
        return code;
  return Error_code::OK;
}

namespace {

std::size_t non_involutions(const Cover_cut_graph& cut)
{
  return static_cast<std::size_t>(
      std::count_if(cut.paths.begin(), cut.paths.end(), [](const Cover_cut_path& p) { return !p.is_involution(); }));
}

} // namespace

bool Cut_builder::flip_strip(const Cover_cut_path& loop, bool side_b)
{
  const Soup_connectivity& c = surface.connectivity();
  std::vector<std::uint32_t> side = loop.side_a;
  if(side_b)
    for(std::size_t t = 0; t < side.size(); ++t)
      side[t] = face_across(surface, loop.edges[t], side[t]);
  const std::vector<std::uint32_t> strip = side_faces(graph, loop.vertices, loop.edges, side, true);
  std::vector<std::uint8_t> in_strip(surface.number_of_faces(), 0), on_loop(surface.number_of_edges(), 0),
      loop_vertex(surface.number_of_vertices(), 0);
  for(std::uint32_t f : strip)
    in_strip[f] = 1;
  for(std::uint32_t e : loop.edges)
    on_loop[e] = 1;
  for(std::uint32_t v : loop.vertices)
    loop_vertex[v] = 1;
  // an annulus beside the loop with no cone and no boundary off the loop
  if(strip.empty() || euler_characteristic_of_faces(surface, in_strip) != 0)
    return false;
  std::vector<std::uint32_t> outer;
  for(std::uint32_t f : strip)
    for(int k = 0; k < 3; ++k) {
      const std::uint32_t e = c.edge_of_side(3 * f + k), v = surface.triangles()[f][k];
      if(!loop_vertex[v] && (branch[v] || graph.is_boundary_vertex(v)))
        return false;
      if(!on_loop[e] && c.edge_degree(e) == 2 && !in_strip[face_across(surface, e, f)])
        outer.push_back(e);
    }
  // flip it; keep the flip only if the loop's jump became an involution and fewer jumps are not
  const std::size_t before = non_involutions(cut);
  const std::vector<Dihedral_element> gauge = cut.gauge;
  const std::vector<int> kinds = edge_kind;
  for(std::uint32_t e : outer)
    if(edge_kind[e] == edge_source_none)
      edge_kind[e] = int(Cover_path_kind::PARALLEL);
  for(std::uint32_t f : strip)
    cut.gauge[f] = compose(reflection, cut.gauge[f], n);
  update_jumps();
  bool improved = split_paths(nullptr) == Error_code::OK && non_involutions(cut) < before;
  for(std::uint32_t e : loop.edges)
    improved =
        improved && cut.path_of_edge[e] != Cover_cut_graph::invalid && cut.paths[cut.path_of_edge[e]].is_involution();
  if(!improved) {
    cut.gauge = gauge;
    edge_kind = kinds;
    update_jumps();
    // the paths of the restored gauge, which split_paths() followed before the trial flip
    [[maybe_unused]] const Error_code code = split_paths(nullptr);
    CGAL_assertion(code == Error_code::OK);
  }
  return improved;
}

void Cut_builder::annulus_trick()
{
  std::set<std::uint32_t> tried;
  for(;;) {
    std::size_t i = 0;
    while(i < cut.paths.size() && !(cut.paths[i].closed && !cut.paths[i].one_sided && !cut.paths[i].is_involution() &&
                                    !tried.count(cut.paths[i].edges.front())))
      ++i;
    if(i == cut.paths.size())
      return;
    const Cover_cut_path loop = cut.paths[i];
    tried.insert(loop.edges.front());
    if(!flip_strip(loop, false) && !flip_strip(loop, true))
      cut.notes.push_back("loop through vertex " + std::to_string(loop.vertices.front()) +
                          ": no annulus beside it could be flipped so that its jump (a cycle of length " +
                          std::to_string(loop.longest_cycle) + ") becomes an involution");
  }
}

} // namespace internal
} // namespace ReSy
