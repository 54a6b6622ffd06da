// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_REFLECTION_FIELD_SOLVER_H
#define RESY_FIELD_REFLECTION_FIELD_SOLVER_H

#include <ReSy/Error_code.h>
#include <ReSy/field/Design_element.h>
#include <ReSy/field/Field_surface.h>
#include <ReSy/field/Reflection_field.h>
#include <ReSy/field/solve_reflection_field.h>

#include <cstddef>
#include <memory>
#include <vector>

namespace ReSy {

/*!
 * \ingroup PkgReSyClasses
 * A field solver that keeps its work between solves: bind a surface and options, add, change or
 * clear design elements, and solve as often as needed. What depends only on the matrix (the
 * numbering of the free vertices, the assembled connection Laplacian, its sparse factorization
 * and the smoothest field of the components without constraints) is reused as long as the options
 * and the set of constrained vertices (and soft weights) stay the same: changing the direction of
 * a regular element, or the index of a singular element with the same rings, costs one right-hand
 * side and one solve. Adding or removing an element that constrains other vertices changes the
 * matrix, which is then assembled and factorized again (`number_of_factorizations()` counts).
 * With `Linear_solver_kind::AUTOMATIC`, a matrix solved by conjugate gradients the first time is
 * factorized when a second right-hand side comes (with CHOLMOD), since the factor then pays off.
 *
 * `compute_smoothest_field()` and `compute_designed_field()` are one-shot uses of this class.
 */
class Reflection_field_solver
{
public:
  Reflection_field_solver();
  ~Reflection_field_solver();
  Reflection_field_solver(Reflection_field_solver&&) noexcept;
  Reflection_field_solver& operator=(Reflection_field_solver&&) noexcept;
  Reflection_field_solver(const Reflection_field_solver&) = delete;
  Reflection_field_solver& operator=(const Reflection_field_solver&) = delete;

  /// binds `surface` with `options` (checked); forgets the design elements and everything kept.
  /// \returns `OK` or `ERROR_INVALID_ARGUMENT` (no surface, bad options)
  Error_code set_surface(const std::shared_ptr<const Field_surface>& surface, const Field_options& options,
                         Error_detail* detail = nullptr);
  /// changes the options (checked); what was kept stays valid unless N, the weights or the solver kind change
  Error_code set_options(const Field_options& options, Error_detail* detail = nullptr);
  const Field_options& options() const;

  /// appends a design element (checked against the surface when solving)
  void add_design_element(const Design_element& element);
  /// replaces element `index`; \returns `ERROR_INVALID_ARGUMENT` if there is no such element
  Error_code set_design_element(std::size_t index, const Design_element& element);
  /// removes element `index`; \returns `ERROR_INVALID_ARGUMENT` if there is no such element
  Error_code remove_design_element(std::size_t index);
  /// removes every design element (the next solve gives the smoothest field)
  void clear_design_elements();
  const std::vector<Design_element>& design_elements() const;

  /*!
   * solves: the designed field of the current elements (`compute_designed_field()`), or the
   * smoothest field when there are none (`compute_smoothest_field()`); the same results as those
   * functions. On a solve that reused the factorization `report.seconds_factorization` is 0, and
   * on one that reused the eigen-solved components `report.iterations` is 0.
   * \returns the errors of those functions; `ERROR_INVALID_ARGUMENT` before `set_surface()`
   */
  Error_code solve(Reflection_field& field, Field_report& report, Error_detail* detail = nullptr);

  /// sparse factorizations done so far (a measure of what was reused)
  std::size_t number_of_factorizations() const;

private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

} // namespace ReSy

#endif // RESY_FIELD_REFLECTION_FIELD_SOLVER_H
