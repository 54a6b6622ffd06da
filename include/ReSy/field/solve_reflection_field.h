// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_SOLVE_REFLECTION_FIELD_H
#define RESY_FIELD_SOLVE_REFLECTION_FIELD_H

#include <ReSy/Error_code.h>
#include <ReSy/field/Design_element.h>
#include <ReSy/field/Field_surface.h>
#include <ReSy/field/Reflection_field.h>
#include <ReSy/field/connection_laplacian.h>

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace ReSy {

/// What happens at boundary vertices.
enum class Boundary_condition
{
  FREE = 0,   ///< natural boundary: nothing is added
  ALIGNED = 1 ///< hard constraint: one direction along the boundary (the loop's travel direction)
};

/// How the sparse systems are solved.
enum class Linear_solver_kind
{
  AUTOMATIC =
      0, ///< DIRECT for eigenproblems (with CHOLMOD at every size, else up to `direct_solver_limit` unknowns) and, with
         ///< CHOLMOD, for constrained systems from `direct_constrained_limit` unknowns; ITERATIVE otherwise
  DIRECT = 1, ///< one sparse factorization: CHOLMOD supernodal Cholesky (METIS on the vertex graph) when the library
              ///< was built with CHOLMOD, else Eigen SimplicialLDLT (AMD on the vertex graph)
  ITERATIVE =
      2 ///< Jacobi-preconditioned conjugate gradients (linear memory; the eigensolver uses it as preconditioner)
};

/// number of real unknowns (2 per free vertex) up to which AUTOMATIC factorizes eigenproblems in a build without
/// CHOLMOD
constexpr std::size_t direct_solver_limit = 20000;
/// number of real unknowns from which AUTOMATIC also factorizes constrained (designed) systems with CHOLMOD
constexpr std::size_t direct_constrained_limit = 100000;

/// The shift of the factorized matrix on components solved as eigenproblems, relative to the
/// spectral scale `tr L / tr M`: `A = L + ε M` with `ε = field_shift_relative · tr L / tr M`. It only makes
/// `A` definite when `L` is singular (a parallel field exists) and does not change the eigenvectors.
constexpr double field_shift_relative = 1e-8;

/// the relative modulus below which `Field_report::near_zero_fraction` counts a vertex
constexpr double near_zero_threshold = 1e-3;

/// the `Field_report::near_zero_fraction` of the smoothest field above which it counts as localized:
/// `resy demo` then uses the normalized field (`Field_options::normalization_iterations`)
constexpr double localized_field_threshold = 0.05;

/// the normalization steps of `resy field --method normalized` (and of `resy demo` on a localized field)
constexpr int default_normalization_iterations = 3;

/// the largest `Field_options::normalization_iterations`
constexpr int max_normalization_iterations = 1000;

/// Where a field solve is (for `Field_options::progress`).
struct Field_progress
{
  const char* stage; ///< "assembly", "factorization", "solve" (constrained components) or "iterations" (eigensolver)
  int iteration;     ///< "iterations": the eigensolver iteration (0 first)
  double residual;   ///< "iterations": the largest relative residual of the eigen-solved components
  double seconds;    ///< seconds since the stage began
};

/// Knobs of the field solvers.
struct Field_options
{
  int n = 4; ///< symmetry order N ≥ 1 (at most `max_symmetry`)
  Laplacian_weights weights = Laplacian_weights::COTAN;
  Boundary_condition boundary = Boundary_condition::FREE;
  double tolerance = 1e-8;  ///< relative residual `‖Lx − λMx‖_{M⁻¹} / (λ + ε)` of the eigenvector
  int max_iterations = 500; ///< cap of the eigensolver iterations
  int block_size = 1;       ///< vectors iterated together (LOBPCG); larger blocks can speed up some clustered spectra
  std::uint32_t seed = 1;   ///< seed of the start vectors
  Linear_solver_kind solver = Linear_solver_kind::AUTOMATIC;
  double linear_tolerance = 1e-8;     ///< ITERATIVE: relative residual of the constrained (Dirichlet) solve
  int preconditioner_iterations = 20; ///< ITERATIVE: conjugate-gradient steps per eigensolver preconditioning
  /// the normalized field (Knöppel et al. 2013, "globally optimal direction fields"): after the
  /// eigenvector u is found, k steps of `u_v ← u_v / |u_v|` at every vertex, then `A x = M u` with the
  /// factorization the eigensolver used (`A = L + εM`), `u ← x`; at the end `u_v ← u_v / |u_v|` again.
  /// The result has |u_v| = 1 at every vertex of the eigen-solved components, so it has directions
  /// everywhere even where the eigenvector is localized (nearly zero on large regions). A vertex where
  /// u is exactly 0 stays 0 in a normalization (the next solve fills it in from its neighbours).
  /// 0 (the default): the eigenvector itself. Components with constraints are left alone.
  int normalization_iterations = 0;
  /// when the eigen-solved components have at least this many free vertices, the eigensolver starts
  /// from a hierarchy of aggregated coarser levels (the coarsest level's four smallest eigenvectors,
  /// prolonged and smoothed level by level; the first Rayleigh–Ritz step over all four puts close
  /// eigenvalues back in order) instead of random vectors. 0: never. It saves iterations on every
  /// test shape but the round sphere, whose λ₁ belongs to a cluster (1M-face torus 29 → 18,
  /// figure-8 Klein bottle 58 → 22; 200k-face Boy's surface 76 → 33; doc/performance.md)
  std::size_t multilevel_vertices = 20000;
  /// called at the end of each stage and after every eigensolver iteration (empty: not called);
  /// the CLI prints it on stderr for solves over ~2 s
  std::function<void(const Field_progress&)> progress;

  static constexpr int max_symmetry = 360;
};

/// What a solve did.
struct Field_report
{
  double energy = 0.; ///< Rayleigh quotient `xᵀLx / xᵀMx` of the result
  double eigenvalue =
      std::numeric_limits<double>::quiet_NaN(); ///< λ₁ (largest over eigen-solved components); NaN if none
  std::vector<double> component_eigenvalues;    ///< per component; NaN for a component solved with constraints
  int iterations = 0;                           ///< block inverse iterations
  int coarse_levels = 0;                        ///< levels of the multilevel start (0: random start)
  double seconds_coarse_start = 0.;             ///< the part of `seconds_solve` spent on the multilevel start
  double residual = 0.;                         ///< largest relative residual of an eigen-solved component
  bool converged = true;                        ///< false if the iteration cap was reached first
  double shift = 0.;                            ///< ε
  bool direct_solver = true;                    ///< whether the systems were factorized (else conjugate gradients)
  std::string factorization;  ///< the direct solver: "CHOLMOD", "CHOLMOD complex Hermitian" (components without
                              ///< handedness flips), "CHOLMOD complex Hermitian + seam Schur complement (m
                              ///< vertices)" (flips on a seam of m vertices) or "Eigen SimplicialLDLT"; empty when
                              ///< iterative
  long linear_iterations = 0; ///< conjugate-gradient iterations in total (ITERATIVE)
  /// the fraction of used vertices where |u| < `near_zero_threshold` × the largest |u| of their
  /// component: near 0 for a field that lives everywhere; a large value means a localized
  /// eigenvector (directions are then unreliable where |u| is tiny)
  double near_zero_fraction = 0.;
  int normalization_iterations =
      0; ///< normalization steps done (`Field_options::normalization_iterations`, 0 if no component is eigen-solved)
  /// with normalization: `energy` and `near_zero_fraction` of the eigenvector before it (NaN without normalization)
  double eigenvector_energy = std::numeric_limits<double>::quiet_NaN();
  double eigenvector_near_zero_fraction = std::numeric_limits<double>::quiet_NaN();
  std::size_t free_vertices = 0;
  std::size_t constrained_vertices = 0; ///< hard constraints (design elements and aligned boundary)
  std::size_t soft_vertices = 0;
  std::vector<std::vector<std::uint32_t>> element_vertices; ///< per design element: the vertices it constrains
  double seconds_assembly = 0.;
  double seconds_factorization = 0.; ///< ordering and numeric factorization (or the Jacobi set-up)
  double seconds_ordering =
      0.; ///< the part of `seconds_factorization` spent on the fill-reducing ordering and symbolic analysis
  double seconds_solve = 0.;         ///< constrained solve and eigensolver iterations (and the normalization)
  double seconds_normalization = 0.; ///< the part of `seconds_solve` spent on the normalization steps
};

/// the BLAS that the sparse factorizations run on, as loaded in this process (for example
/// "OpenBLAS (/usr/lib/x86_64-linux-gnu/openblas-pthread/libblas.so.3)" or "reference BLAS (...)");
/// "none" when the library was built without CHOLMOD (Eigen's own kernels)
std::string field_blas_library();

/*!
 * \ingroup PkgReSyFunctions
 * computes the smoothest N-ReSy field: on every component without constraints the eigenvector
 * of the smallest eigenvalue of `L x = λ M x` (real O(2) connection Laplacian, mass matrix),
 * by block inverse iteration with Rayleigh–Ritz on one factorization of `L + εM`; it stops when
 * the relative residual is below `options.tolerance` or after `options.max_iterations`. A nearly
 * degenerate λ₁ is fine: any vector of the eigenspace is returned. With `ALIGNED` boundaries a
 * component with boundary is instead the Dirichlet (harmonic) extension of the boundary values.
 * The result is scaled so that `Σ m_v |u_v|² = Σ m_v` per component, and its global factor (a sign,
 * or e^{iθ} on an orientable component) is fixed from the geometry: the one that best aligns the
 * field with a principal axis of the component (then the other axes when that alignment vanishes
 * by symmetry), so that the same surface gives the same directions however its vertices and
 * triangles are numbered or oriented; not fixed when λ₁ is degenerate beyond that factor, or when
 * the alignment with every axis vanishes (then `report.near_zero_fraction` and the eigenvalues tell).
 * An eigenvector can be localized (|u| < 1e-3 of its largest value on a third of the vertices of
 * CGAL's elephant, as reported in issue 20), so that streamlines and singularities there depend on rounding and on the
 * tolerance. With `options.normalization_iterations` = k > 0 the result is instead the normalized field (see there):
 * unit modulus at every vertex, `report.near_zero_fraction` 0, `report.energy` ≥ λ₁, and `report.eigenvector_energy`
 * and `report.eigenvector_near_zero_fraction` tell the eigenvector's. \returns `OK` (also when not converged: see
 * `report.converged`), `ERROR_INVALID_ARGUMENT` for bad options, `ERROR_CANNOT_SOLVE_LINEAR_SYSTEM` if the
 * factorization fails.
 */
Error_code compute_smoothest_field(const std::shared_ptr<const Field_surface>& surface, const Field_options& options,
                                   Reflection_field& field, Field_report& report, Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * computes a designed N-ReSy field (Palacios–Zhang, math.md §3.1): the elements become hard
 * (Dirichlet) or soft constraints, and the free values minimize the same connection energy:
 * `L_FF x_F = −L_FC x_C`, or `(L + μM) x = μ M x*` for soft elements. With `ALIGNED` boundaries the
 * boundary constraints replace element constraints at boundary vertices. A component without any
 * constraint gets the smoothest field.
 * \returns `OK`, `ERROR_INVALID_ARGUMENT` (bad options, an element with an out-of-range location,
 * a non-finite or zero direction, k = 0, a negative weight), `ERROR_CANNOT_SOLVE_LINEAR_SYSTEM`.
 */
Error_code compute_designed_field(const std::shared_ptr<const Field_surface>& surface,
                                  const std::vector<Design_element>& elements, const Field_options& options,
                                  Reflection_field& field, Field_report& report, Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_FIELD_SOLVE_REFLECTION_FIELD_H
