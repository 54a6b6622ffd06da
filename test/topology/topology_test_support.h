// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TEST_TOPOLOGY_TOPOLOGY_TEST_SUPPORT_H
#define RESY_TEST_TOPOLOGY_TOPOLOGY_TEST_SUPPORT_H

#include <ReSy/field/Field_surface.h>
#include <ReSy/field/Reflection_field.h>
#include <ReSy/field/singularities.h>
#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/shapes/generate_shape.h>

#include "../field/field_test_support.h"
#include "hand_made.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace topology_test {

// The field tests' helpers (pi, surface_of, shape) serve here too.
using field_test::pi;
using field_test::shape;
using field_test::surface_of;

/// the field whose first direction at every vertex is `direction(p)` (projected into the star by the field layer)
inline ReSy::Reflection_field field_from_directions(
    const std::shared_ptr<const ReSy::Field_surface>& surface, int n,
    const std::function<ReSy::Vector_3d(const ReSy::Point_3d&)>& direction)
{
  ReSy::Reflection_field field(surface, n);
  for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v)
    if(surface->is_used_vertex(v)) {
      const double psi = surface->vertex_angle_of_direction(v, direction(surface->soup().points[v]));
      field.set_representative(v, std::polar(1., n * psi));
    }
  return field;
}

/// the same field (same 3D directions, same moduli) on another storage of the same mesh
inline ReSy::Reflection_field transferred(const ReSy::Reflection_field& field,
                                          const std::shared_ptr<const ReSy::Field_surface>& target)
{
  const int n = field.symmetry();
  ReSy::Reflection_field out(target, n);
  for(std::uint32_t v = 0; v < target->number_of_vertices(); ++v)
    if(target->is_used_vertex(v)) {
      const ReSy::Vector_3d d = field.surface().vertex_direction(v, field.first_direction_angle(v));
      const double psi = target->vertex_angle_of_direction(v, d);
      out.set_representative(v, std::polar(std::abs(field.representative(v)), n * psi));
    }
  return out;
}

inline ReSy::Reflection_field smoothest(const std::shared_ptr<const ReSy::Field_surface>& surface, int n)
{
  ReSy::Field_options options;
  options.n = n;
  options.max_iterations = 2000;
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  REQUIRE(ReSy::compute_smoothest_field(surface, options, field, report) == ReSy::Error_code::OK);
  return field;
}

inline ReSy::Singularity_report singularities_of(const ReSy::Reflection_field& field)
{
  ReSy::Singularity_report report;
  REQUIRE(ReSy::compute_singularities(field, report) == ReSy::Error_code::OK);
  return report;
}

/// a sphere from an octahedron subdivided `levels` times and projected to the unit sphere
/// (well-shaped triangles, unlike the poles of the parametric sphere)
inline ReSy::Triangle_soup subdivided_sphere(int levels) { return field_test::octahedral_sphere(levels); }

inline double distance(const ReSy::Point_3d& a, const ReSy::Point_3d& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

} // namespace topology_test

#endif // RESY_TEST_TOPOLOGY_TOPOLOGY_TEST_SUPPORT_H
