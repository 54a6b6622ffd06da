// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_RENDER_REFLECTION_FIELD_DIRECTIONS_H
#define RESY_RENDER_REFLECTION_FIELD_DIRECTIONS_H

// Header-only bridge from the field layer to the render layer: the render library links the
// field library (its surface tracer walks on the field layer's face charts), and pictures of a
// `Reflection_field` read it through `Tangent_directions`.
#include <ReSy/field/Reflection_field.h>
#include <ReSy/field/singularities.h>
#include <ReSy/render/field_drawing.h>

#include <cmath>
#include <complex>

namespace ReSy {

/*!
 * \ingroup PkgReSyClasses
 * `Tangent_directions` of a `Reflection_field`: the N directions of the interpolated face
 * representative. Where its modulus is below `min_modulus` times the root-mean-square modulus
 * of the vertex values, the field counts as having no direction (streamlines stop before they
 * reach a singularity).
 */
class Reflection_field_directions : public Tangent_directions
{
public:
  /// `field` must outlive this object
  explicit Reflection_field_directions(const Reflection_field& field, double min_modulus = 1e-4)
    : m_field(&field)
  {
    double sum = 0.;
    std::size_t count = 0;
    for(const auto& u : field.representatives()) {
      sum += std::norm(u);
      ++count;
    }
    m_threshold = min_modulus * (count > 0 ? std::sqrt(sum / count) : 0.);
  }

  int symmetry() const override { return m_field->symmetry(); }

  bool directions(std::uint32_t face, const std::array<double, 3>& b, std::vector<Point_3d>& out) const override
  {
    if(m_field->is_empty() || face >= m_field->surface().number_of_faces())
      return false;
    if(!(std::abs(m_field->face_representative(face, b)) > m_threshold))
      return false;
    const auto d = m_field->member_directions_in_face(face, b);
    out.assign(d.begin(), d.end());
    return !out.empty();
  }

private:
  const Reflection_field* m_field;
  double m_threshold = 0.;
};

/// the singular triangles of `report` as markers (position of the zero, index numerator)
inline std::vector<Marked_singularity> marked_singularities(const Singularity_report& report)
{
  std::vector<Marked_singularity> out;
  for(const auto& s : report.singularities)
    out.push_back({s.position, s.index_numerator});
  return out;
}

} // namespace ReSy

#endif // RESY_RENDER_REFLECTION_FIELD_DIRECTIONS_H
