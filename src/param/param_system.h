// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SRC_PARAM_PARAM_SYSTEM_H
#define RESY_SRC_PARAM_PARAM_SYSTEM_H

#include <ReSy/Error_code.h>
#include <ReSy/param/cut_graph.h>
#include <ReSy/param/face_matchings.h>
#include <ReSy/surface/Surface.h>

#include <array>
#include <cstdint>
#include <vector>

namespace ReSy {
namespace internal {

/// a 2x2 integer matrix, row-major
using Mat2i = std::array<int, 4>;

inline Mat2i mat_identity() { return {1, 0, 0, 1}; }
inline Mat2i mat_mul(const Mat2i& a, const Mat2i& b)
{
  return {a[0] * b[0] + a[1] * b[2], a[0] * b[1] + a[1] * b[3], a[2] * b[0] + a[3] * b[2], a[2] * b[1] + a[3] * b[3]};
}
inline Mat2i mat_add(const Mat2i& a, const Mat2i& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]}; }
inline Mat2i mat_neg(const Mat2i& a) { return {-a[0], -a[1], -a[2], -a[3]}; }
inline bool mat_is_zero(const Mat2i& a) { return a[0] == 0 && a[1] == 0 && a[2] == 0 && a[3] == 0; }

/// `R^m D^l` in the lattice coordinates of N = 4 (Z², R = +90°) or N = 6 (a + bω, R = ω, D = conj)
Mat2i lattice_matrix(const Dihedral_element& g, int n);

/// One term of a corner expression: `matrix · z[block]` (2 unknowns per block).
struct Expression_term
{
  std::uint32_t block;
  Mat2i matrix;
};

/*!
 * The variable reduction of math-phase2.md §1.4 on the cut graph: one block (u, v) per vertex (its
 * *master*, the value of the root wedge of its fan) and one block (t_u, t_v) per *branch* (maximal cut
 * path through regular vertices, where all edges share one transition). Every corner value is an
 * integer combination of blocks; closure rows at cut-graph nodes (cones, cut valence >= 3) are the
 * integer relations the blocks must satisfy. All values are in lattice coordinates.
 */
struct Param_system
{
  int n = 0;
  std::uint32_t vertex_blocks = 0;        ///< blocks 0 .. V-1 are vertex masters
  std::uint32_t branch_blocks = 0;        ///< blocks V .. V+B-1 are branch translations
  std::vector<std::uint32_t> edge_branch; ///< per edge: its branch, or invalid off the cut
  std::vector<std::uint8_t>
      edge_parity; ///< per cut edge: 1 if `edge_from -> edge_to` is the inverse of the branch transition
  std::vector<Dihedral_element> branch_transition; ///< per branch: the linear part (of its root edge, from -> to)
  std::vector<std::uint32_t> corner_offset;        ///< CSR over corners 3f+k into `terms`
  std::vector<Expression_term> terms;
  /// closure rows: each pair of rows (u, v) is a list of terms that must sum to zero
  std::vector<std::vector<Expression_term>> closures;
  std::vector<std::uint32_t> closure_vertex;

  std::size_t number_of_blocks() const { return vertex_blocks + branch_blocks; }
};

/// builds the reduction; fails (with a message) only on internal inconsistencies
Error_code build_param_system(const Surface& surface, const Face_matchings& matchings, const Cut_graph& cut,
                              Param_system& system, Error_detail* detail);

/// the transition of cut edge `e` from face `a` (one of its two faces) to the other, applied to a term list
void apply_transition(const Param_system& system, const Face_matchings& matchings, std::uint32_t e, std::uint32_t a,
                      std::vector<Expression_term>& expression);

} // namespace internal
} // namespace ReSy

#endif // RESY_SRC_PARAM_PARAM_SYSTEM_H
