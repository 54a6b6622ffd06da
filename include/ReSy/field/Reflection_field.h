// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_REFLECTION_FIELD_H
#define RESY_FIELD_REFLECTION_FIELD_H

#include <ReSy/field/Field_surface.h>

#include <array>
#include <complex>
#include <cstdint>
#include <memory>
#include <vector>

namespace ReSy {

/*!
 * \ingroup PkgReSyClasses
 * An N-ReSy field stored as one value per base vertex: the complex power representative
 * `u_v = z^N` of its N directions in the flattened frame of the vertex (`Field_surface`), so
 * singularities lie inside triangles. The N directions at `v` are `z·ω^j` with
 * `z = exp(i·arg(u_v)/N)` and `ω = exp(2πi/N)`; the modulus of `u_v` carries no direction (it is
 * what the linear solves produce and vanishes at singularities).
 *
 * Reversing the stored vertex order of triangles changes the frames (and hence the stored
 * numbers) but not the field: its directions in 3D, its singularities and its indices stay the
 * same. On an orientable mesh stored consistently every vertex frame has the same handedness
 * and the field is an ordinary N-RoSy field.
 */
class Reflection_field
{
public:
  /// identifies the frame convention in files (see doc/field_file_format.md)
  static constexpr const char* frame_convention = "resy-flattened-lift-1";

  Reflection_field() = default;
  /// a field of symmetry `n` with all representatives zero
  Reflection_field(std::shared_ptr<const Field_surface> surface, int n)
    : m_surface(std::move(surface))
    , m_n(n)
    , m_values(m_surface ? m_surface->number_of_vertices() : 0)
  {}
  Reflection_field(std::shared_ptr<const Field_surface> surface, int n, std::vector<std::complex<double>> values)
    : m_surface(std::move(surface))
    , m_n(n)
    , m_values(std::move(values))
  {}

  bool is_empty() const { return !m_surface; }
  /// the symmetry order N
  int symmetry() const { return m_n; }
  const Field_surface& surface() const { return *m_surface; }
  const std::shared_ptr<const Field_surface>& surface_pointer() const { return m_surface; }
  std::size_t number_of_vertices() const { return m_values.size(); }

  /// the power representative at `v` in the frame of `v`
  std::complex<double> representative(std::uint32_t v) const { return m_values[v]; }
  void set_representative(std::uint32_t v, std::complex<double> u) { m_values[v] = u; }
  const std::vector<std::complex<double>>& representatives() const { return m_values; }
  std::vector<std::complex<double>>& representatives() { return m_values; }

  /// the angle (in the frame of `v`) of the first of the N directions, `arg(u_v)/N`
  double first_direction_angle(std::uint32_t v) const;
  /// the N directions at `v` as 3D unit vectors (`Field_surface::vertex_direction()`); empty for an unused vertex
  std::vector<Vector_3d> member_directions(std::uint32_t v) const;

  /// the representative of vertex `k` of face `f` brought into the frame of `f`
  std::complex<double> vertex_value_in_face(std::uint32_t f, int k) const;
  /// the representative at barycentric coordinates `b` of face `f`, in the frame of `f`: the
  /// linear interpolation of the three vertex values after bringing them into the face frame
  std::complex<double> face_representative(std::uint32_t f, const std::array<double, 3>& b) const;
  /// the N directions at barycentric coordinates `b` of face `f` as 3D unit vectors in the face plane
  std::vector<Vector_3d> member_directions_in_face(std::uint32_t f, const std::array<double, 3>& b) const;

private:
  std::shared_ptr<const Field_surface> m_surface;
  int m_n = 0;
  std::vector<std::complex<double>> m_values;
};

/// `exp(i·n·angle)`, the power of a unit direction
inline std::complex<double> power_of_angle(double angle, int n) { return std::polar(1., n * angle); }

} // namespace ReSy

#endif // RESY_FIELD_REFLECTION_FIELD_H
