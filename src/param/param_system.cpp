// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "param/param_system.h"

#include <string>

namespace ReSy {
namespace internal {

namespace {

Mat2i rotation_generator(int n) { return n == 6 ? Mat2i{0, -1, 1, 1} : Mat2i{0, -1, 1, 0}; }
Mat2i reflection_generator(int n) { return n == 6 ? Mat2i{1, 1, 0, -1} : Mat2i{1, 0, 0, -1}; }

// Union-find over cut edges with a parity bit: parity(e) tells whether e's transition (from -> to) is
// the inverse of its root's.
struct Parity_union_find
{
  std::vector<std::uint32_t> parent;
  std::vector<std::uint8_t> parity;
  explicit Parity_union_find(std::size_t n)
    : parent(n)
    , parity(n, 0)
  {
    for(std::size_t i = 0; i < n; ++i)
      parent[i] = static_cast<std::uint32_t>(i);
  }
  std::uint32_t find(std::uint32_t a, std::uint8_t& p)
  {
    p = 0;
    std::uint32_t r = a;
    while(parent[r] != r) {
      p ^= parity[r];
      r = parent[r];
    }
    // path compression with parities
    std::uint8_t q = p;
    while(parent[a] != r) {
      const std::uint32_t next = parent[a];
      const std::uint8_t pa = parity[a];
      parent[a] = r;
      parity[a] = q;
      q ^= pa;
      a = next;
    }
    return r;
  }
  void unite(std::uint32_t a, std::uint32_t b, std::uint8_t relation)
  {
    std::uint8_t pa = 0, pb = 0;
    const std::uint32_t ra = find(a, pa), rb = find(b, pb);
    if(ra == rb)
      return;
    parent[rb] = ra;
    parity[rb] = pa ^ pb ^ relation;
  }
};

// The fan of v as steps: corner i of the oriented fan and the edge from its face to the next one.
struct Fan_step
{
  std::uint32_t corner;
  std::uint32_t edge;
};

void fan_steps(const Surface& surface, std::uint32_t v, std::vector<Surface::Oriented_corner>& fan,
               std::vector<Fan_step>& steps)
{
  bool closed = false;
  surface.oriented_fan(*surface.lifts_begin(v), fan, closed);
  steps.clear();
  const Soup_connectivity& connectivity = surface.connectivity();
  std::uint32_t previous = Soup_connectivity::invalid;
  for(std::size_t i = 0; i < fan.size(); ++i) {
    const std::uint32_t f = fan[i].corner / 3, k = fan[i].corner % 3;
    const std::uint32_t next_face = fan[(i + 1) % fan.size()].corner / 3;
    // the two sides of f at v: k (v -> v_{k+1}) and k+2 (v_{k+2} -> v)
    const std::uint32_t sides[2] = {3 * f + (fan[i].reversed ? k : (k + 2) % 3),
                                    3 * f + (fan[i].reversed ? (k + 2) % 3 : k)};
    std::uint32_t edge = Soup_connectivity::invalid;
    for(std::uint32_t side : sides) {
      const std::uint32_t e = connectivity.edge_of_side(side);
      if(e == previous)
        continue;
      if(connectivity.opposite_side(side) != Soup_connectivity::invalid &&
         connectivity.opposite_side(side) / 3 == next_face) {
        edge = e;
        break;
      }
    }
    steps.push_back({fan[i].corner, edge});
    previous = edge;
  }
}

void add_term(std::vector<Expression_term>& expression, std::uint32_t block, const Mat2i& matrix)
{
  for(auto it = expression.begin(); it != expression.end(); ++it)
    if(it->block == block) {
      it->matrix = mat_add(it->matrix, matrix);
      if(mat_is_zero(it->matrix))
        expression.erase(it);
      return;
    }
  if(!mat_is_zero(matrix))
    expression.push_back({block, matrix});
}

// branches: cut edges joined through the regular cut vertices (two cut edges, index 0)
Error_code build_branches(const Surface& surface, const Face_matchings& m, const Cut_graph& cut, Param_system& system,
                          Error_detail* detail)
{
  const std::size_t E = surface.number_of_edges();
  Parity_union_find uf(E);
  std::vector<Surface::Oriented_corner> fan;
  std::vector<Fan_step> steps;
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v) {
    if(cut.cut_valence[v] != 2 || m.vertex_numerator[v] != 0)
      continue;
    fan_steps(surface, v, fan, steps);
    std::size_t at[2] = {0, 0}, found = 0;
    for(std::size_t i = 0; i < steps.size() && found < 2; ++i)
      if(steps[i].edge != Soup_connectivity::invalid && cut.is_cut[steps[i].edge])
        at[found++] = i;
    if(found != 2)
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "internal inconsistency: the fan of vertex " + std::to_string(v) +
                                " does not cross its two cut edges");
    const std::uint32_t e1 = steps[at[0]].edge, e2 = steps[at[1]].edge;
    // W1 holds the face before e1 and the face after e2
    const std::uint8_t q1 = m.edge_from[e1] != steps[at[0]].corner / 3 ? 1 : 0;
    const std::uint8_t q2 = m.edge_from[e2] != steps[(at[1] + 1) % steps.size()].corner / 3 ? 1 : 0;
    uf.unite(e1, e2, q1 ^ q2);
  }
  const std::uint32_t V = static_cast<std::uint32_t>(surface.number_of_vertices());
  system.vertex_blocks = V;
  system.edge_branch.assign(E, Cut_graph::invalid);
  system.edge_parity.assign(E, 0);
  std::vector<std::uint32_t> branch_of_root(E, Cut_graph::invalid);
  for(std::uint32_t e : cut.cut_edges) {
    std::uint8_t p = 0;
    const std::uint32_t r = uf.find(e, p);
    if(branch_of_root[r] == Cut_graph::invalid) {
      branch_of_root[r] = static_cast<std::uint32_t>(system.branch_transition.size());
      system.branch_transition.push_back(cut.transition[r]);
    }
    system.edge_branch[e] = branch_of_root[r];
    system.edge_parity[e] = p;
  }
  system.branch_blocks = static_cast<std::uint32_t>(system.branch_transition.size());
  for(std::uint32_t e : cut.cut_edges) {
    const Dihedral_element& b = system.branch_transition[system.edge_branch[e]];
    if(cut.transition[e] != (system.edge_parity[e] ? inverse(b, m.n) : b))
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "internal inconsistency: cut edge " + std::to_string(e) + " disagrees with its branch");
  }
  return Error_code::OK;
}

} // namespace

Mat2i lattice_matrix(const Dihedral_element& g, int n)
{
  Mat2i out = mat_identity();
  const Mat2i r = rotation_generator(n);
  for(int i = 0; i < g.m; ++i)
    out = mat_mul(r, out);
  if(g.l)
    out = mat_mul(out, reflection_generator(n));
  return out;
}

void apply_transition(const Param_system& system, const Face_matchings& m, std::uint32_t e, std::uint32_t a,
                      std::vector<Expression_term>& expression)
{
  const std::uint32_t branch = system.edge_branch[e];
  const Dihedral_element& g = system.branch_transition[branch];
  const bool forward = (a == m.edge_from[e]) != (system.edge_parity[e] != 0);
  // forward: x -> M x + t;  backward: x -> M^-1 x - M^-1 t
  const Mat2i M = lattice_matrix(forward ? g : inverse(g, m.n), m.n);
  for(auto& term : expression)
    term.matrix = mat_mul(M, term.matrix);
  add_term(expression, system.vertex_blocks + branch, forward ? mat_identity() : mat_neg(M));
}

Error_code build_param_system(const Surface& surface, const Face_matchings& m, const Cut_graph& cut,
                              Param_system& system, Error_detail* detail)
{
  system = Param_system();
  system.n = m.n;
  if(const Error_code code = build_branches(surface, m, cut, system, detail); code != Error_code::OK)
    return code;
  const std::size_t F = surface.number_of_faces();
  std::vector<std::vector<Expression_term>> corner(3 * F);
  std::vector<Surface::Oriented_corner> fan;
  std::vector<Fan_step> steps;
  std::vector<Expression_term> expression;
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v) {
    if(surface.number_of_fans(v) == 0)
      continue;
    fan_steps(surface, v, fan, steps);
    const std::size_t d = steps.size();
    std::size_t first_cut = d;
    for(std::size_t i = 0; i < d && first_cut == d; ++i) {
      if(steps[i].edge == Soup_connectivity::invalid)
        return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                              "internal inconsistency: the fan of vertex " + std::to_string(v) + " is not closed");
      if(cut.is_cut[steps[i].edge])
        first_cut = i;
    }
    expression.assign(1, {v, mat_identity()});
    if(first_cut == d) {
      for(const Fan_step& s : steps)
        corner[s.corner] = expression;
      continue;
    }
    // the root wedge starts after the first cut edge; walk once around
    for(std::size_t j = 0; j < d; ++j) {
      const Fan_step& s = steps[(first_cut + 1 + j) % d];
      corner[s.corner] = expression;
      if(cut.is_cut[s.edge])
        apply_transition(system, m, s.edge, s.corner / 3, expression);
    }
    // closure: the value carried around must be the master again
    add_term(expression, v, mat_neg(mat_identity()));
    if(!expression.empty()) {
      if(cut.cut_valence[v] == 2 && m.vertex_numerator[v] == 0)
        return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                              "internal inconsistency: the branch through vertex " + std::to_string(v) +
                                  " does not close");
      system.closures.push_back(expression);
      system.closure_vertex.push_back(v);
    }
  }
  system.corner_offset.assign(1, 0);
  for(const auto& c : corner) {
    system.terms.insert(system.terms.end(), c.begin(), c.end());
    system.corner_offset.push_back(static_cast<std::uint32_t>(system.terms.size()));
  }
  return Error_code::OK;
}

} // namespace internal
} // namespace ReSy
