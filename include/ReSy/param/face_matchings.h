// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_PARAM_FACE_MATCHINGS_H
#define RESY_PARAM_FACE_MATCHINGS_H

#include <ReSy/Error_code.h>
#include <ReSy/field/Field_surface.h>
#include <ReSy/field/Reflection_field.h>
#include <ReSy/param/Corner_geometry.h>
#include <ReSy/surface/Surface.h>

#include <complex>
#include <cstdint>
#include <limits>
#include <vector>

namespace ReSy {

/*!
 * \ingroup PkgReSyClasses
 * An element of the dihedral group `D_N` acting on the labels `j ∈ Z_N` of the N directions of a
 * face: `j ↦ (−1)^l · j + m (mod N)`. `l = 0` is the rotation `ρ^m`, `l = 1` the reflection
 * `s_m: j ↦ m − j`. As a map of the parameter plane (N = 4: `R` = rotation by +90°, `D = diag(1, −1)`;
 * N = 6: `ω = e^{iπ/3}` and complex conjugation) the same pair is `R^m D^l` (resp. `z ↦ ω^m conj^l(z)`):
 * the direction label `j` stands for the unit vector `R^j (1,0)` (resp. `ω^j`), and
 * `R^m D^l R^j (1,0) = R^{(−1)^l j + m} (1,0)`. Composition follows `(R^a D^l)(R^b D^k) = R^{a + (−1)^l b} D^{l+k}`.
 */
struct Dihedral_element
{
  int m = 0; ///< rotation part, in [0, N)
  int l = 0; ///< 1 for a reflection (the frames on the two sides have opposite handedness)

  friend bool operator==(const Dihedral_element& a, const Dihedral_element& b) { return a.m == b.m && a.l == b.l; }
  friend bool operator!=(const Dihedral_element& a, const Dihedral_element& b) { return !(a == b); }
};

/// `g(j)` in `Z_N`
int apply(const Dihedral_element& g, int j, int n);
/// `a ∘ b` (first `b`, then `a`)
Dihedral_element compose(const Dihedral_element& a, const Dihedral_element& b, int n);
/// `g⁻¹` (a reflection is its own inverse)
Dihedral_element inverse(const Dihedral_element& g, int n);

/*!
 * \ingroup PkgReSyClasses
 * A face-based N-ReSy field with its principal matchings across the interior edges and the indices
 * of its vertices: what cut graphs, seamless maps and branched covers are built on.
 *
 * **Face field.** Face `f` carries the power representative `u_f` in its face frame (the frame of
 * `Corner_geometry`, equal to `Field_surface`'s: `e1` along corner 0 → 1, handedness from the stored
 * order). Its N directions are `d_j = exp(i(θ_f + 2πj/N))`, `θ_f = arg(u_f)/N` (`face_angle`);
 * direction `j` is "label j of f".
 *
 * **Edges.** On a manifold interior edge `e` the matching starts at `edge_from[e]`, the smaller face
 * index, and ends at `edge_to[e]`. Transport from `from` to `to` is the hinge map (unfold the two
 * triangles about the edge, which keeps the edge direction): `z ↦ r·z` when the two triangles
 * traverse the edge in opposite directions, `z ↦ ρ·conj(z)` when they traverse it in the same
 * direction (a *seam as stored*: the two face frames have opposite handedness), with `r = ε_to·conj(ε_from)`,
 * `ρ = ε_to·ε_from`, `ε` the unit direction of the edge from its smaller to its larger vertex index
 * in each face frame. The **principal matching** `matching[e] = σ` is the element of `D_N` with
 * `T(d_j of from) = (d_{σ(j)} of to) · exp(i·mismatch[e]/N)`, `mismatch[e] ∈ [−π, π]`: a rotation
 * (`l = 0`) on consistent edges and a reflection (`l = 1`) exactly on the seam edges as stored
 * (also for N = 1, 2, where a reflection may act on the labels like a rotation: `l` records the
 * handedness). Boundary edges have `edge_from = edge_to = invalid`, the identity and mismatch 0.
 *
 * **Vertices.** The index of interior vertex `v` is `vertex_numerator[v] / N` with
 * `N·I(v) = (N·K_v + Σ Δ)/2π` (math.md §2.1): `K_v = 2π − Σ` corner angles, and the mismatches of the
 * edges around `v` read in a consistently oriented walk around its fan. The matchings composed
 * around `v` (in that walk, starting anywhere) give the rotation `ρ^{vertex_numerator[v] mod N}`.
 * `cones` lists the interior vertices with a nonzero numerator. Boundary vertices get 0; instead each
 * base boundary loop `L` gets `boundary_turning[L]`, the same sum over the closed walk through the
 * fans of its vertices with `K` replaced by the boundary turning `π − Σ` corner angles: the number
 * of 2π/N turns of the field against the boundary tangent. Poincaré–Hopf holds exactly:
 * `numerator_sum + boundary_turning_sum = N·χ` (checked; the function fails otherwise).
 */
struct Face_matchings
{
  static constexpr std::uint32_t invalid = std::numeric_limits<std::uint32_t>::max();

  int n = 0;                                    ///< symmetry order N
  std::vector<std::complex<double>> face_value; ///< per face: `u_f` in the face frame (not normalized)
  std::vector<double> face_angle;               ///< per face: `θ_f = arg(u_f)/N`, the angle of direction 0
  std::vector<std::uint32_t> edge_from;         ///< per edge: the smaller face index (invalid on a boundary edge)
  std::vector<std::uint32_t> edge_to;           ///< per edge: the larger face index (invalid on a boundary edge)
  std::vector<Dihedral_element> matching;       ///< per edge: `σ_e`, from `edge_from` to `edge_to`
  std::vector<double> mismatch;       ///< per edge: N times the angle from `d_{σ(j)}` of `to` to the transported `d_j`
  std::vector<int> vertex_numerator;  ///< per vertex: `k_v` (index `k_v/N`); 0 on boundary and unused vertices
  std::vector<std::uint32_t> cones;   ///< interior vertices with `k_v ≠ 0`, increasing
  std::vector<long> boundary_turning; ///< per base boundary loop (numbered by their smallest boundary edge)
  std::vector<std::uint32_t> boundary_loop_of_edge; ///< per edge: its boundary loop, or invalid for an interior edge
  long numerator_sum = 0;                           ///< Σ_v k_v
  long boundary_turning_sum = 0;                    ///< Σ_L boundary_turning[L]
  long euler_characteristic = 0;                    ///< V − E + F over the used vertices
  std::size_t reflection_edges = 0;                 ///< edges whose matching is a reflection (the seam edges as stored)
  double max_rounding_residual = 0.;                ///< largest |x − round(x)| of a vertex or loop sum x
  std::size_t inexact_vertices = 0; ///< vertices (and loops) whose residual exceeds `index_rounding_tolerance`
  std::size_t zero_faces = 0;       ///< faces with `u_f = 0` exactly (read as direction 0)

  std::size_t number_of_faces() const { return face_value.size(); }
  std::size_t number_of_edges() const { return matching.size(); }
  std::size_t number_of_vertices() const { return vertex_numerator.size(); }
  /// the matching read from face `f` across edge `e` (`σ_e` if `f` is `edge_from[e]`, else `σ_e⁻¹`)
  Dihedral_element matching_from(std::uint32_t e, std::uint32_t f) const
  {
    return f == edge_from[e] ? matching[e] : inverse(matching[e], n);
  }
};

/*!
 * \ingroup PkgReSyFunctions
 * the face-based field of a vertex field and its matchings and indices: `u_f` is the interpolated
 * representative at the barycentre of `f` in the face frame (`Reflection_field::face_representative`
 * at (1/3, 1/3, 1/3)); then as the overload below with the surface's own corner geometry.
 * \returns `OK`; `ERROR_INVALID_ARGUMENT` for an empty field, a field of another surface than
 * `surface`, or (with a message) when the vertex sums fail Poincaré–Hopf
 */
Error_code compute_face_matchings(const Field_surface& surface, const Reflection_field& field,
                                  Face_matchings& matchings, Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * the matchings and indices of a face field given directly: `face_values[f]` is the power
 * representative of the N-direction field of face `f` in the face frame of `geometry` (only its
 * argument matters; an exact zero reads as direction 0). `surface` must be a manifold
 * (`Surface_requirements::manifold()`); boundaries are allowed.
 * \returns `OK`; the error of `Surface::check()` for a non-manifold surface; `ERROR_INVALID_ARGUMENT`
 * for N < 1, sizes that do not match, or a Poincaré–Hopf failure (non-finite values); the errors of
 * `check_corner_geometry()` (with its default tolerance)
 */
Error_code compute_face_matchings(const Surface& surface, const Corner_geometry& geometry, int n,
                                  const std::vector<std::complex<double>>& face_values, Face_matchings& matchings,
                                  Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_PARAM_FACE_MATCHINGS_H
