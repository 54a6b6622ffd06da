// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/Reflection_field_solver.h>

#include "field/field_constraints.h"
#include "field/field_solve_cache.h"

#include <chrono>

namespace ReSy {

struct Reflection_field_solver::Impl
{
  std::shared_ptr<const Field_surface> surface;
  Field_options options;
  std::vector<Design_element> elements;
  internal::Field_solve_cache cache;
};

Reflection_field_solver::Reflection_field_solver()
  : m_impl(new Impl)
{}
Reflection_field_solver::~Reflection_field_solver() = default;
Reflection_field_solver::Reflection_field_solver(Reflection_field_solver&&) noexcept = default;
Reflection_field_solver& Reflection_field_solver::operator=(Reflection_field_solver&&) noexcept = default;

Error_code Reflection_field_solver::set_surface(const std::shared_ptr<const Field_surface>& surface,
                                                const Field_options& options, Error_detail* detail)
{
  if(!m_impl)
    m_impl.reset(new Impl);
  if(!surface)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "no surface");
  if(const Error_code code = internal::check_field_options(options, detail); code != Error_code::OK)
    return code;
  const std::size_t factorizations = m_impl->cache.factorizations;
  m_impl.reset(new Impl);
  m_impl->surface = surface;
  m_impl->options = options;
  m_impl->cache.factorizations = factorizations;
  return Error_code::OK;
}

Error_code Reflection_field_solver::set_options(const Field_options& options, Error_detail* detail)
{
  if(const Error_code code = internal::check_field_options(options, detail); code != Error_code::OK)
    return code;
  const Field_options& old = m_impl->options;
  // The eigen-solved components depend on the eigensolver's knobs too.
  if(old.tolerance != options.tolerance || old.max_iterations != options.max_iterations ||
     old.block_size != options.block_size || old.seed != options.seed ||
     old.preconditioner_iterations != options.preconditioner_iterations)
    m_impl->cache.eigen_done = false;
  m_impl->options = options;
  return Error_code::OK;
}

const Field_options& Reflection_field_solver::options() const { return m_impl->options; }

void Reflection_field_solver::add_design_element(const Design_element& element) { m_impl->elements.push_back(element); }

Error_code Reflection_field_solver::set_design_element(std::size_t index, const Design_element& element)
{
  if(index >= m_impl->elements.size())
    return Error_code::ERROR_INVALID_ARGUMENT;
  m_impl->elements[index] = element;
  return Error_code::OK;
}

Error_code Reflection_field_solver::remove_design_element(std::size_t index)
{
  if(index >= m_impl->elements.size())
    return Error_code::ERROR_INVALID_ARGUMENT;
  m_impl->elements.erase(m_impl->elements.begin() + static_cast<std::ptrdiff_t>(index));
  return Error_code::OK;
}

void Reflection_field_solver::clear_design_elements() { m_impl->elements.clear(); }

const std::vector<Design_element>& Reflection_field_solver::design_elements() const { return m_impl->elements; }

std::size_t Reflection_field_solver::number_of_factorizations() const { return m_impl->cache.factorizations; }

Error_code Reflection_field_solver::solve(Reflection_field& field, Field_report& report, Error_detail* detail)
{
  report = Field_report();
  const Impl& d = *m_impl;
  if(!d.surface)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "no surface");
  const auto start = std::chrono::steady_clock::now();
  internal::Field_constraints constraints(d.surface->number_of_vertices());
  std::vector<std::vector<std::uint32_t>> element_vertices;
  if(!d.elements.empty())
    if(const Error_code code =
           internal::add_design_elements(*d.surface, d.options.n, d.elements, constraints, element_vertices, detail);
       code != Error_code::OK)
      return code;
  if(d.options.boundary == Boundary_condition::ALIGNED)
    internal::add_aligned_boundary(*d.surface, d.options.n, constraints);
  const double seconds_constraints =
      d.elements.empty() ? 0. : std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const Error_code code =
      internal::solve_field(d.surface, d.options, constraints, field, report, detail, &m_impl->cache);
  report.element_vertices = std::move(element_vertices);
  report.seconds_assembly += seconds_constraints;
  return code;
}

} // namespace ReSy
