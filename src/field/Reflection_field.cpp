// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/Reflection_field.h>

#include <cmath>

namespace ReSy {

namespace {
constexpr double pi = 3.14159265358979323846;
}

double Reflection_field::first_direction_angle(std::uint32_t v) const { return std::arg(m_values[v]) / m_n; }

std::vector<Vector_3d> Reflection_field::member_directions(std::uint32_t v) const
{
  std::vector<Vector_3d> out;
  if(!m_surface->is_used_vertex(v))
    return out;
  const double psi = first_direction_angle(v);
  out.reserve(m_n);
  for(int j = 0; j < m_n; ++j)
    out.push_back(m_surface->vertex_direction(v, psi + 2 * pi * j / m_n));
  return out;
}

std::complex<double> Reflection_field::vertex_value_in_face(std::uint32_t f, int k) const
{
  const std::uint32_t c = 3 * f + static_cast<std::uint32_t>(k);
  const std::complex<double> u = m_values[m_surface->soup().triangles[f][k]];
  const std::complex<double> rotation = power_of_angle(m_surface->vertex_to_face_angle(c), m_n);
  return rotation * (m_surface->corner_orientation(c) > 0 ? u : std::conj(u));
}

std::complex<double> Reflection_field::face_representative(std::uint32_t f, const std::array<double, 3>& b) const
{
  return b[0] * vertex_value_in_face(f, 0) + b[1] * vertex_value_in_face(f, 1) + b[2] * vertex_value_in_face(f, 2);
}

std::vector<Vector_3d> Reflection_field::member_directions_in_face(std::uint32_t f,
                                                                   const std::array<double, 3>& b) const
{
  const double theta = std::arg(face_representative(f, b)) / m_n;
  std::vector<Vector_3d> out;
  out.reserve(m_n);
  for(int j = 0; j < m_n; ++j)
    out.push_back(m_surface->face_direction(f, theta + 2 * pi * j / m_n));
  return out;
}

} // namespace ReSy
