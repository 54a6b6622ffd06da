// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/param/cut_graph.h>

#include "internal/geometry.h"

#include <array>
#include <deque>
#include <string>

namespace ReSy {

namespace {

// Dual breadth-first forest and the relabellings that comb it (g_child = g_parent ∘ σ⁻¹).
void grow_tree(const Surface& surface, const Face_matchings& m, Cut_graph& cut)
{
  const std::uint32_t F = static_cast<std::uint32_t>(surface.number_of_faces());
  const Soup_connectivity& connectivity = surface.connectivity();
  cut.tree_parent.assign(F, Cut_graph::invalid);
  cut.tree_edge.assign(F, Cut_graph::invalid);
  cut.face_relabelling.assign(F, Dihedral_element());
  cut.face_order.clear();
  std::vector<std::uint8_t> seen(F, 0);
  std::deque<std::uint32_t> queue;
  for(std::uint32_t root = 0; root < F; ++root) {
    if(seen[root])
      continue;
    ++cut.components;
    seen[root] = 1;
    queue.push_back(root);
    while(!queue.empty()) {
      const std::uint32_t f = queue.front();
      queue.pop_front();
      cut.face_order.push_back(f);
      // neighbours by increasing face index, so that the tree does not depend on the stored orders
      std::array<std::uint32_t, 3> sides{3 * f, 3 * f + 1, 3 * f + 2};
      std::array<std::uint32_t, 3> neighbour{};
      for(int k = 0; k < 3; ++k) {
        const std::uint32_t other = connectivity.opposite_side(sides[k]);
        neighbour[k] = other == Soup_connectivity::invalid ? Cut_graph::invalid : other / 3;
      }
      for(int a = 0; a < 3; ++a)
        for(int b = a + 1; b < 3; ++b)
          if(neighbour[b] < neighbour[a]) {
            std::swap(neighbour[a], neighbour[b]);
            std::swap(sides[a], sides[b]);
          }
      for(int k = 0; k < 3; ++k) {
        const std::uint32_t side = sides[k];
        const std::uint32_t e = connectivity.edge_of_side(side);
        if(neighbour[k] == Cut_graph::invalid)
          continue;
        const std::uint32_t g = neighbour[k];
        if(seen[g])
          continue;
        seen[g] = 1;
        cut.tree_parent[g] = f;
        cut.tree_edge[g] = e;
        cut.face_relabelling[g] = compose(cut.face_relabelling[f], inverse(m.matching_from(e, f), m.n), m.n);
        queue.push_back(g);
      }
    }
  }
}

// Removes cut edges that end at a non-cone vertex with one cut edge, repeatedly.
void prune(const Surface& surface, const Face_matchings& m, Cut_graph& cut)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  const std::size_t V = surface.number_of_vertices();
  std::vector<std::vector<std::uint32_t>> incident(V);
  cut.cut_valence.assign(V, 0);
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e)
    if(cut.is_cut[e]) {
      const auto [a, b] = connectivity.edge_vertices(e);
      incident[a].push_back(e);
      incident[b].push_back(e);
      ++cut.cut_valence[a];
      ++cut.cut_valence[b];
    }
  std::vector<std::uint32_t> stack;
  for(std::uint32_t v = 0; v < V; ++v)
    if(cut.cut_valence[v] == 1 && m.vertex_numerator[v] == 0)
      stack.push_back(v);
  while(!stack.empty()) {
    const std::uint32_t v = stack.back();
    stack.pop_back();
    if(cut.cut_valence[v] != 1)
      continue;
    for(std::uint32_t e : incident[v]) {
      if(!cut.is_cut[e])
        continue;
      cut.is_cut[e] = 0;
      const auto [a, b] = connectivity.edge_vertices(e);
      const std::uint32_t w = a == v ? b : a;
      --cut.cut_valence[v];
      --cut.cut_valence[w];
      if(cut.cut_valence[w] == 1 && m.vertex_numerator[w] == 0)
        stack.push_back(w);
      break;
    }
  }
}

// χ of every component cut open: Σ_v max(1, cut valence) − (E + |cut|) + F, which must be 1.
Error_code check_disks(const Surface& surface, const Cut_graph& cut, Error_detail* detail)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  std::vector<long> chi(connectivity.number_of_components(), 0);
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f)
    chi[connectivity.face_component(f)] += 1;
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e)
    chi[connectivity.face_component(connectivity.sides_begin(e)[0] / 3)] -= cut.is_cut[e] ? 2 : 1;
  std::vector<std::uint32_t> vertex_face(surface.number_of_vertices(), Cut_graph::invalid);
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f)
    for(std::uint32_t v : surface.triangles()[f])
      vertex_face[v] = f;
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v)
    if(vertex_face[v] != Cut_graph::invalid)
      chi[connectivity.face_component(vertex_face[v])] += cut.cut_valence[v] > 1 ? cut.cut_valence[v] : 1;
  for(std::size_t c = 0; c < chi.size(); ++c)
    if(chi[c] != 1)
      return internal::fail(
          Error_code::ERROR_INVALID_ARGUMENT, detail,
          "component " + std::to_string(c) + " cut open has Euler characteristic " + std::to_string(chi[c]) +
              ", not 1 (a disk): a sphere with fewer than two cones cannot be cut to a disk through its cones");
  for(std::uint32_t v : cut.cones)
    if(cut.cut_valence[v] == 0)
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "cone " + std::to_string(v) + " is not on the cut");
  return Error_code::OK;
}

} // namespace

Error_code compute_cut_graph(const Surface& surface, const Face_matchings& m, Cut_graph& cut, Error_detail* detail)
{
  cut = Cut_graph();
  if(const Error_code code = surface.check(Surface_requirements::manifold(), detail); code != Error_code::OK)
    return code;
  const Soup_connectivity& connectivity = surface.connectivity();
  const std::uint32_t F = static_cast<std::uint32_t>(surface.number_of_faces());
  const std::uint32_t E = static_cast<std::uint32_t>(connectivity.number_of_edges());
  if(m.number_of_faces() != F || m.number_of_edges() != E || m.number_of_vertices() != surface.number_of_vertices() ||
     m.n < 1)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the face matchings belong to another surface");
  for(std::uint32_t e = 0; e < E; ++e)
    if(connectivity.is_boundary_edge(e))
      return internal::fail(
          Error_code::ERROR_INVALID_ARGUMENT, detail,
          "the surface has a boundary (edge " + std::to_string(e) +
              "); parameterizations of surfaces with boundary (Moebius bands, cylinders) are not supported yet");
  const int n = m.n;
  cut.n = n;
  grow_tree(surface, m, cut);
  cut.section = Section(F);
  cut.combed_angle.resize(F);
  for(std::uint32_t f = 0; f < F; ++f) {
    const Dihedral_element& g = cut.face_relabelling[f];
    cut.section.set_reversed(f, g.l != 0);
    const int j0 = apply(inverse(g, n), 0, n);
    const double alpha = m.face_angle[f] + internal::two_pi * j0 / n;
    cut.combed_angle[f] = g.l ? -alpha : alpha;
  }
  cut.is_cut.assign(E, 0);
  for(std::uint32_t e = 0; e < E; ++e)
    cut.is_cut[e] = 1;
  for(std::uint32_t f = 0; f < F; ++f)
    if(cut.tree_edge[f] != Cut_graph::invalid)
      cut.is_cut[cut.tree_edge[f]] = 0;
  cut.cones = m.cones;
  for(std::uint32_t v : cut.cones)
    cut.cone_numerator.push_back(m.vertex_numerator[v]);
  prune(surface, m, cut);
  cut.transition.assign(E, Dihedral_element());
  for(std::uint32_t e = 0; e < E; ++e) {
    const bool seam = cut.section.is_seam_edge(connectivity, e);
    cut.seam_edges += seam ? 1 : 0;
    const std::uint32_t from = m.edge_from[e], to = m.edge_to[e];
    const Dihedral_element tau =
        compose(cut.face_relabelling[to], compose(m.matching[e], inverse(cut.face_relabelling[from], n), n), n);
    if(tau.l != (seam ? 1 : 0))
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "internal inconsistency: the transition of edge " + std::to_string(e) +
                                " disagrees with the seam");
    if(!cut.is_cut[e]) {
      if(tau != Dihedral_element())
        return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                              "internal inconsistency: uncut edge " + std::to_string(e) +
                                  " has a nontrivial transition");
      continue;
    }
    cut.transition[e] = tau;
    cut.cut_edges.push_back(e);
    cut.reflection_transitions += tau.l;
  }
  return check_disks(surface, cut, detail);
}

} // namespace ReSy
