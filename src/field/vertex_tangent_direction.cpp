// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/vertex_tangent_direction.h>

#include <ReSy/field/curvature_directions.h>

#include "internal/geometry.h"

#include <cmath>

namespace ReSy {

bool vertex_tangent_direction(const Reflection_field& field, std::uint32_t v, Vector_3d& normal, Vector_3d& direction)
{
  const Field_surface& surface = field.surface();
  if(!surface.is_used_vertex(v))
    return false;
  const Vector_3d first = surface.vertex_direction(v, field.first_direction_angle(v));
  Vector_3d n = vertex_lift_normal(surface, v);
  Vector_3d t = internal::sub(first, internal::scale(n, internal::dot(first, n)));
  if(internal::norm(t) < min_tangent_projection) {
    // The fan triangle whose plane holds the first direction best, with the fan's orientation.
    double best = 2.;
    for(auto it = surface.fan_begin(v); it != surface.fan_end(v); ++it) {
      const Vector_3d& m = surface.face_normal(Field_surface::corner_face(*it));
      const double off = std::abs(internal::dot(first, m));
      if(off < best) {
        best = off;
        n = internal::scale(m, surface.corner_orientation(*it));
      }
    }
    t = internal::sub(first, internal::scale(n, internal::dot(first, n)));
  }
  if(!internal::normalize(t))
    t = first;
  normal = n;
  direction = t;
  return true;
}

} // namespace ReSy
