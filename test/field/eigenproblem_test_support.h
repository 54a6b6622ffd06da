// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// The connection Laplacian of a whole surface as the eigensolver's problem (white-box tests of
// src/field/eigensolver.h and multilevel_start.h).
#ifndef RESY_TEST_FIELD_EIGENPROBLEM_TEST_SUPPORT_H
#define RESY_TEST_FIELD_EIGENPROBLEM_TEST_SUPPORT_H

#include "field/connection_system.h"

#include <ReSy/field/Field_surface.h>

#include <Eigen/Core>

namespace field_test {

/// `lower` = the lower triangle of A = L + εM (the cotan connection Laplacian of N-fields on every
/// vertex, ε = `shift`) and `mass` = diag M, two unknowns per vertex
inline void connection_eigenproblem(const ReSy::Field_surface& surface, int n, double shift,
                                    ReSy::internal::Sparse_matrix& lower, Eigen::VectorXd& mass)
{
  std::vector<std::uint8_t> all(surface.number_of_vertices(), 1);
  const auto free = ReSy::internal::number_free_vertices(all);
  std::vector<double> diagonal(surface.number_of_vertices());
  mass.resize(2 * surface.number_of_vertices());
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v) {
    diagonal[v] = shift * surface.vertex_mass(v);
    mass[2 * v] = mass[2 * v + 1] = surface.vertex_mass(v);
  }
  ReSy::internal::Split_system system;
  ReSy::internal::assemble_connection_system(surface, n, ReSy::Laplacian_weights::COTAN, free, {}, diagonal, system);
  lower = system.lower;
}

} // namespace field_test

#endif // RESY_TEST_FIELD_EIGENPROBLEM_TEST_SUPPORT_H
