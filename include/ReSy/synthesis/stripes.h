// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SYNTHESIS_STRIPES_H
#define RESY_SYNTHESIS_STRIPES_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/field/Reflection_field.h>
#include <ReSy/render/Image.h>
#include <ReSy/render/render_surface.h>
#include <ReSy/surface/Surface.h>

#include <array>
#include <complex>
#include <cstdint>
#include <string>
#include <vector>

namespace ReSy {

/// Knobs of `compute_stripe_pattern()`.
struct Stripe_options
{
  /// stripes per unit length (of the stored points) along the field; 0: one stripe per 8 mean edge
  /// lengths, or fewer so that the longest edge spans at most a quarter period
  double frequency = 0.;
  double tolerance = 1e-6;  ///< relative residual of the eigenvector
  int max_iterations = 300; ///< block inverse iterations per component
  std::uint32_t seed = 1;   ///< seed of the start vectors
};

/// What kind of triangle the stripes cross.
enum class Stripe_face_kind : std::uint8_t
{
  REGULAR = 0, ///< the phases are one linear function (up to sign and 2π) on the triangle
  BRANCH = 1,  ///< the line field is regular but the phase winds by 2π·winding around the triangle (a zero of ψ)
  FIELD_SINGULAR = 2 ///< the line field's directions do not close up around the triangle (odd index numerator)
};

/*!
 * \ingroup PkgReSyClasses
 * A stripe pattern along a line field (Knöppel, Crane, Pinkall, Schröder 2015, "Stripe patterns
 * on surfaces"): per vertex a complex value ψ_v whose argument is the phase of the stripes measured
 * along the direction X_v (one of the field's two directions, as a 3D vector), and per corner a
 * phase α such that the stripes are `cos α`. Nothing needs an orientation: flipping X_v conjugates ψ_v,
 * and the stripe value cos α is the same for both signs.
 *
 * **Corner phases.** In triangle f every corner phase is measured along the direction of corner 0
 * (`corner_sign[c]` = ±1 says whether that is +X_v or −X_v at corner c): α_0 = arg ψ_0 and α_k =
 * α_0 + ω_0k + wrap(arg ψ̃_k − α_0 − ω_0k), ω the edge phase change of the energy below. On a
 * REGULAR face the three corners agree on every edge with the neighbour up to sign and 2π, so cos α
 * is continuous; BRANCH and FIELD_SINGULAR faces are drawn by extending the stripe values of their
 * edges radially from the centroid (`value()`), which is continuous except at the centroid itself.
 */
struct Stripe_pattern
{
  double frequency = 0.;                          ///< stripes per unit length (ν / 2π)
  std::vector<std::complex<double>> vertex_value; ///< ψ_v (unused vertices: 0)
  std::vector<Vector_3d> vertex_direction;        ///< X_v, a unit tangent vector (unused vertices: 0)
  std::vector<double> corner_phase;               ///< α per corner 3f+k
  std::vector<std::int8_t> corner_sign;           ///< per corner: the phase is measured along corner_sign · X_v
  std::vector<Stripe_face_kind> face_kind;
  std::vector<int> face_winding; ///< per face: the winding of the phase (stored order), 0 for FIELD_SINGULAR
  /// per edge: the phases at its two ends (smaller vertex first) along the direction of the smaller
  /// vertex, ω included: the one function both triangles show along the edge
  std::vector<std::array<double, 2>> edge_phase;

  /// the stripe value cos α at barycentric coordinates `b` (weights of the stored vertices) of face `f`
  double value(const Surface& surface, std::uint32_t f, const std::array<double, 3>& b) const;
};

/// What `compute_stripe_pattern()` did.
struct Stripe_report
{
  double frequency = 0.;
  std::size_t vertices = 0, faces = 0, components = 0;
  double eigenvalue = 0.; ///< the largest over components of the smallest eigenvalue of L x = λ M x
  int iterations = 0;     ///< the most any component needed
  double residual = 0.;   ///< the largest final relative residual
  bool converged = true;
  std::size_t regular_faces = 0, branch_faces = 0, field_singular_faces = 0;
  long absolute_winding_sum = 0; ///< Σ |winding| over the BRANCH faces
  /// edges where the two vertices' directions X point opposite ways (depends on which of its two
  /// directions the field's representative picks at each vertex; the pattern does not)
  std::size_t sign_flip_edges = 0;
  double max_edge_phase = 0.;              ///< max |ω| over the edges (π would be one stripe per two edges)
  double max_corner_phase_difference = 0.; ///< max over REGULAR faces of the spread of the corner phases
  double seconds_assembly = 0., seconds_solve = 0., seconds_phases = 0.;
  double seconds_factorization = 0.; ///< the sparse factorizations (part of `seconds_solve`)
};

/*!
 * \ingroup PkgReSyFunctions
 * computes the stripe pattern of the line field `field` (N = 2): with X_v the field's direction at
 * v and s_ij = ±1 the sign that makes X_j agree with X_i after transport along edge ij, the edge phase
 * ω_ij = (ν/2)⟨X_i + s_ij X_j, p_j − p_i⟩ (ν = 2π · frequency); ψ minimizes Σ w_ij |ψ_j − ρ_ij(ψ_i)|²
 * with ρ(ψ) = e^{iω}ψ (s = 1) or conj(e^{iω}ψ) (s = −1), w the cotangent weights, against the lumped
 * mass: the smallest eigenvector of a real 2V×2V matrix with the sparsity of the graph Laplacian,
 * per component, by block inverse iteration on one sparse Cholesky factorization. Then the corner
 * phases and face kinds (see `Stripe_pattern`).
 * \returns `OK` (also when not converged: see `report.converged`); `ERROR_INVALID_ARGUMENT` for a field
 * that is not a line field (N ≠ 2) or is empty, bad options, or a frequency so high that the stripes
 * would alias: some |ω_e| ≥ π (half a period along one edge) or the phases of a REGULAR triangle
 * spread over more than 2π (lower the frequency or refine the mesh; the message says how far);
 * `ERROR_CANNOT_SOLVE_LINEAR_SYSTEM`
 */
Error_code compute_stripe_pattern(const Reflection_field& field, const Stripe_options& options, Stripe_pattern& pattern,
                                  Stripe_report& report, Error_detail* detail = nullptr);

/// One stripe curve (the level set α ∈ 2πZ).
struct Stripe_polyline
{
  std::vector<Point_3d> points;
  bool closed = false;
};

/*!
 * \ingroup PkgReSyFunctions
 * extracts the stripe curves: the level sets α ∈ 2πZ (where cos α = 1), as segments across the
 * REGULAR faces (linear), and as segments from the crossings on the edges to the centroid in the
 * BRANCH and FIELD_SINGULAR faces, chained into polylines at shared crossings. Crossings on an edge
 * are computed once from `edge_phase`, so the curves of two neighbours meet exactly.
 */
void compute_stripe_lines(const Surface& surface, const Stripe_pattern& pattern, std::vector<Stripe_polyline>& lines);

/// writes the stripe curves as an OBJ of polylines (`l` records); temporary file and rename
Error_code write_stripe_lines_obj(const std::string& path, const std::vector<Stripe_polyline>& lines,
                                  Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * writes the surface with the stripe phases as texture coordinates, one `vt (α/2π, 0.5)` per corner,
 * and beside it `STEM.mtl` and `STEM_texture.png` (a horizontal stripe tile (1 + cos 2πu)/2), so that
 * viewers show the stripes; comment lines name the BRANCH and FIELD_SINGULAR faces, where linear
 * texture interpolation is not the pattern.
 * \returns `OK`, `ERROR_INVALID_ARGUMENT` (a path without `.obj`), `ERROR_CANNOT_WRITE_FILE`
 */
Error_code write_stripe_phases_obj(const std::string& path, const Surface& surface, const Stripe_pattern& pattern,
                                   Error_detail* detail = nullptr);

/// Knobs of `render_stripes()`.
struct Stripe_render_options
{
  Render_options render;
  Color_rgba8 dark{40, 40, 60, 255};
  Color_rgba8 light{240, 236, 225, 255};
  /// dots at the centroids of the FIELD_SINGULAR (red) and BRANCH (blue) faces
  bool mark_special_faces = true;
};

/*!
 * \ingroup PkgReSyFunctions
 * renders the stripes on the surface (with `section`): each sample's colour mixes `dark` and
 * `light` by (1 + value)/2 (`Stripe_pattern::value()`), lit like the side colours.
 * \returns as `Surface_renderer::rasterize()`; `ERROR_INVALID_ARGUMENT` if the pattern does not fit
 */
Error_code render_stripes(const Surface& surface, const Section& section, const Stripe_pattern& pattern,
                          const Stripe_render_options& options, Image& image, Render_report* report = nullptr);

} // namespace ReSy

#endif // RESY_SYNTHESIS_STRIPES_H
