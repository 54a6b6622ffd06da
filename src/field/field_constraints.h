// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_INTERNAL_FIELD_CONSTRAINTS_H
#define RESY_FIELD_INTERNAL_FIELD_CONSTRAINTS_H

#include <ReSy/Error_code.h>
#include <ReSy/field/Design_element.h>
#include <ReSy/field/Field_surface.h>
#include <ReSy/field/solve_reflection_field.h>

#include <complex>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace ReSy {
namespace internal {

/// Per-vertex constraints of one solve (power representatives in the vertex frames).
struct Field_constraints
{
  std::vector<std::complex<double>> hard_value;
  std::vector<std::uint8_t> is_hard;
  std::vector<double> soft_weight;               ///< μ_v
  std::vector<std::complex<double>> soft_target; ///< Σ μ x* accumulated (divide by μ_v for the target)

  explicit Field_constraints(std::size_t vertices = 0)
    : hard_value(vertices)
    , is_hard(vertices, 0)
    , soft_weight(vertices, 0.)
    , soft_target(vertices)
  {}
};

Error_code add_design_elements(const Field_surface& surface, int n, const std::vector<Design_element>& elements,
                               Field_constraints& constraints,
                               std::vector<std::vector<std::uint32_t>>& element_vertices, Error_detail* detail);

/// fixes every boundary vertex to its boundary tangent (replacing other hard or soft constraints there)
void add_aligned_boundary(const Field_surface& surface, int n, Field_constraints& constraints);

struct Field_solve_cache;

/// the shared solver behind `compute_smoothest_field()`, `compute_designed_field()` and
/// `Reflection_field_solver`; with a `cache`, what depends only on the matrix (its numbering,
/// assembly, factorization and the eigen-solved components) is kept and reused while the options
/// and the constrained vertices and soft weights stay the same
Error_code solve_field(const std::shared_ptr<const Field_surface>& surface, const Field_options& options,
                       const Field_constraints& constraints, Reflection_field& field, Field_report& report,
                       Error_detail* detail, Field_solve_cache* cache = nullptr);

Error_code check_field_options(const Field_options& options, Error_detail* detail);

} // namespace internal
} // namespace ReSy

#endif // RESY_FIELD_INTERNAL_FIELD_CONSTRAINTS_H
