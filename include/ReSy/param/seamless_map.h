// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_PARAM_SEAMLESS_MAP_H
#define RESY_PARAM_SEAMLESS_MAP_H

#include <ReSy/Error_code.h>
#include <ReSy/field/Field_surface.h>
#include <ReSy/field/Reflection_field.h>
#include <ReSy/param/Corner_geometry.h>
#include <ReSy/param/cut_graph.h>
#include <ReSy/param/face_matchings.h>
#include <ReSy/surface/Surface.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ReSy {

/// How the integer variables are rounded (math-phase2.md §1.5).
enum class Param_rounding
{
  GREEDY = 0,      ///< one variable per step: the free one closest to an integer (cones first)
  GREEDY_BATCH = 1 ///< every free variable within `batch_threshold` of an integer at once, else as GREEDY
};

/// Knobs of `compute_seamless_map()`.
struct Param_options
{
  /// h: grid lines per unit length (the target gradient length); 0: chosen from `target_faces`
  double scale = 0.;
  /// wanted number of grid cells (quads for N = 4, triangles for N = 6) when `scale` is 0; 0: one
  /// cell per 8 input triangles
  std::size_t target_faces = 0;
  Param_rounding rounding = Param_rounding::GREEDY;
  double batch_threshold = 0.1; ///< GREEDY_BATCH: fix at once every variable this close to an integer
  bool cones_first = true; ///< round the cone coordinates before the translations (false reproduces the failing order)
  bool retry = true;       ///< when a fix makes the constraints infeasible, try the other neighbouring integer
  /// when the greedy rounding ends infeasible, round again in an integer basis of the lattice of
  /// solutions of the closure rows (always feasible)
  bool lattice_fallback = true;
  int stiffening_iterations = 5; ///< at most this many re-solves with the integers kept while triangles are flipped
                                 ///< (their weight + 5 each time, MIQ's d = 5)
};

/// What `compute_seamless_map()` did and what the map is like (the JSON keys of `resy param`).
struct Param_report
{
  int n = 0;
  double scale = 0.; ///< h used
  std::size_t faces = 0;
  std::size_t cones = 0;
  std::size_t cut_edges = 0;
  std::size_t seam_edges = 0;             ///< seam edges of the cut graph's section
  std::size_t reflection_transitions = 0; ///< cut edges with det M = −1 (equal to `seam_edges`)
  std::size_t branches = 0;               ///< cut paths with one translation each
  std::size_t integer_variables = 0;      ///< translation components and cone coordinates (the anchor cone excluded)
  std::size_t constraint_rows = 0;        ///< closure rows at cones and cut-graph nodes
  std::size_t rounding_steps = 0;         ///< variables fixed by the rounding (the others were implied)
  std::size_t rounding_retries = 0;       ///< fixes undone because they made the constraints infeasible
  std::size_t rounding_failures = 0;      ///< fixes for which neither neighbouring integer was feasible
  bool lattice_rounding = false;          ///< the greedy rounding ended infeasible; the lattice-basis rounding was used
  long constraint_residual = 0;           ///< max |closure row| after rounding, exact (integers): 0 on success
  double seamless_error = 0.; ///< max |uv_to − (M uv_from + t)| over cut-edge endpoints, exact: 0 on success
  double max_translation_fraction =
      0.;                            ///< largest distance to an integer of an integer variable in the relaxed solution
  std::size_t flipped_triangles = 0; ///< uv triangles of negative orientation in the section order (exact)
  std::size_t degenerate_triangles = 0; ///< uv triangles of zero area (exact)
  /// vertices whose uv corner angles (signed, section orientation) do not sum to 2π(1 − k/N): the map
  /// folds or winds there although no triangle need be flipped; 0 for a valid integer-grid map
  std::size_t winding_vertices = 0;
  double uv_area = 0.;         ///< Σ signed uv area in lattice units (quads for N = 4, half the triangles for N = 6)
  std::string uv_area_exact;   ///< the same as an exact rational "p/q" (or "p")
  long grid_cells = 0;         ///< quads (N = 4) or triangles (N = 6) if the area is an integer, else −1
  std::size_t grid_points = 0; ///< lattice points on the surface (deduplicated by vertex, edge and face)
  double max_conformal_distortion = 0.; ///< max σ₁/σ₂ of the chart → plane Jacobians
  double min_area_ratio = 0.;           ///< min σ₁σ₂ / mean(σ₁σ₂)
  double max_area_ratio = 0.;
  double energy = 0.;                ///< the MIQ energy of the final map
  double relaxed_energy = 0.;        ///< the energy before rounding
  int stiffening_iterations = 0;     ///< re-solves done
  double seconds_setup = 0.;         ///< matchings excluded: cut graph, reduction, assembly
  double seconds_solve = 0.;         ///< factorization, Schur complement, final solves (and stiffening)
  double seconds_factorization = 0.; ///< the sparse factorization (part of `seconds_solve`)
  double seconds_rounding = 0.;
  double seconds_validity = 0.; ///< exact corner values, seamless check, flips, grid points, distortion
  double seconds = 0.;          ///< everything in `compute_seamless_map()`
};

/// An affine transition of the parameter plane in lattice coordinates: `x ↦ L x + translation`,
/// `L = transition_matrix(linear, n)`.
struct Grid_transition
{
  Dihedral_element linear;
  std::array<long, 2> translation{{0, 0}};
};

/*!
 * \ingroup PkgReSyFunctions
 * the 2×2 integer matrix (row-major) of `g` in lattice coordinates: N = 4, coordinates (u, v) of Z²,
 * `R = [[0,−1],[1,0]]`, `D = diag(1,−1)`; N = 6, coordinates (a, b) of `a + bω` in `Z[ω]`, `ω = e^{iπ/3}`,
 * `R = [[0,−1],[1,1]]` (multiplication by ω), `D = [[1,1],[0,−1]]` (conjugation). Returns `R^m D^l`.
 */
std::array<int, 4> transition_matrix(const Dihedral_element& g, int n);

/*!
 * \ingroup PkgReSyClasses
 * A seamless integer-grid map with reflection transitions (math-phase2.md §1): per corner `3f+k`
 * an exact point of the parameter plane, such that across every cut edge `e` (from the face
 * `matchings.edge_from[e]` to `edge_to[e]`) the values at both endpoints satisfy
 * `x_to = L_e x_from + t_e` exactly, `t_e` integer, `L_e = R^m D^l` with `l = 1` exactly on the seam
 * edges of `cut.section`, and uncut edges have equal values on both sides.
 *
 * **Coordinates.** Lattice coordinates (`transition_matrix()`): N = 4, the plane itself (grid lines
 * `u, v ∈ Z`, cells are quads); N = 6, `(a, b) ↦ a + bω` (grid lines `a, b, a + b ∈ Z`... the three
 * families of the triangle grid, cells are triangles of side 1). `corner_numerator[c]` is the exact
 * value times `2^quantization_bits` (a dyadic rational); `corner_uv[c]` is the point of the plane
 * (equal to the exact value for N = 4, `(a + b/2, b√3/2)` for N = 6).
 *
 * **Orientation.** The map is meant positive in the section orientation: corners 0, 1, 2 as stored
 * for an unreversed face, 0, 2, 1 for a reversed one (`cut.section`); `report.flipped_triangles` counts
 * the faces where it is not (exactly). The map does not depend on which section is used except
 * through which edges carry the reflections.
 */
struct Seamless_map
{
  static constexpr int quantization_bits = 20;

  int n = 0;
  double scale = 0.;
  Cut_graph cut;
  std::vector<Grid_transition> transition;                   ///< per edge (identity off the cut)
  std::vector<std::array<std::int64_t, 2>> corner_numerator; ///< per corner 3f+k: lattice coordinates × 2^20
  std::vector<std::array<double, 2>> corner_uv;              ///< per corner 3f+k: the point of the plane
  Param_report report;

  /// true when the transitions hold exactly and the closure rows are satisfied
  bool is_seamless() const
  {
    return report.constraint_residual == 0 && report.seamless_error == 0. && !corner_uv.empty();
  }
  /// the exact lattice coordinates of corner `c` as doubles (exact: they are dyadic with at most 53 bits)
  std::array<double, 2> corner_lattice(std::uint32_t c) const
  {
    const double d = static_cast<double>(std::int64_t(1) << quantization_bits);
    return {static_cast<double>(corner_numerator[c][0]) / d, static_cast<double>(corner_numerator[c][1]) / d};
  }
};

/*!
 * \ingroup PkgReSyFunctions
 * computes a seamless integer-grid map of a closed surface from its face matchings: cut graph
 * (`compute_cut_graph()`), variable reduction (one master per vertex, one translation per cut path),
 * the MIQ energy `Σ_f A_f |∇x − h F_f|²` with `F_f` the combed frame, greedy mixed-integer rounding
 * (cones first, then translations; retry with the other integer when a fix is infeasible) on the
 * Schur complement of the integer variables, then exact quantization and the validity report.
 * Only N = 4 and N = 6 are supported.
 * \returns `OK` (also when the map is not seamless or has flips: see `report`, `is_seamless()`);
 * `ERROR_INVALID_ARGUMENT` for N other than 4 or 6, bad options, a surface with boundary, a cut that
 * is no disk, or a map too large to quantize; `ERROR_CANNOT_SOLVE_LINEAR_SYSTEM`; the errors of
 * `check_corner_geometry()`
 */
Error_code compute_seamless_map(const Surface& surface, const Corner_geometry& geometry,
                                const Face_matchings& matchings, const Param_options& options, Seamless_map& map,
                                Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * the same from a vertex field: `compute_face_matchings()` then the function above with the
 * surface's own corner geometry.
 */
Error_code compute_seamless_map(const Field_surface& surface, const Reflection_field& field,
                                const Param_options& options, Seamless_map& map, Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * writes `surface` with the map as an OBJ file: the points as `v`, one `vt` per corner (`corner_uv`,
 * 17 significant digits, exact for N = 4), faces `f a/ta b/tb c/tc` in the stored vertex order
 * (orientation: see `Seamless_map`), and comment lines with N, the scale and the section bits. The
 * file is written to a temporary file in the same folder and renamed.
 * \returns `OK` or `ERROR_CANNOT_WRITE_FILE`; `ERROR_INVALID_ARGUMENT` if the map does not fit
 */
Error_code write_param_obj(const std::string& path, const Surface& surface, const Seamless_map& map,
                           Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_PARAM_SEAMLESS_MAP_H
