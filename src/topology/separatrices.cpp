// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/topology/separatrices.h>

#include "field/face_charts.h"
#include "internal/geometry.h"
#include "topology/polyline_obj.h"

#include <algorithm>
#include <cmath>
#include <complex>

namespace ReSy {

using internal::pi;

std::vector<Radial_direction> radial_directions(const Reflection_field& field, std::uint32_t face,
                                                const std::array<double, 3>& barycentric, int samples)
{
  std::vector<Radial_direction> out;
  if(field.is_empty() || face >= field.surface().number_of_faces() || samples < 8)
    return out;
  const int n = field.symmetry();
  const Field_surface& surface = field.surface();
  // The chart of this one triangle, as the tracer's charts have it: its frame, origin at v0.
  const auto& t = surface.soup().triangles[face];
  const auto& points = surface.soup().points;
  const std::array<internal::Point_2d, 3> corner =
      internal::chart_corners(points[t[0]], points[t[1]], points[t[2]], surface.face_e1(face), surface.face_e2(face));
  if(!(std::abs(internal::twice_signed_area(corner)) > 0.))
    return out;
  const std::array<internal::Point_2d, 3> gradient = internal::barycentric_gradients(corner);
  std::complex<double> g_x = 0., g_y = 0.;
  for(int k = 0; k < 3; ++k) {
    const std::complex<double> r = field.vertex_value_in_face(face, k);
    g_x += gradient[k][0] * r;
    g_y += gradient[k][1] * r;
  }
  const std::complex<double> centre = field.face_representative(face, barycentric);
  // Radius: a fraction of the triangle's inradius (only matters when the zero was clamped).
  double perimeter = 0.;
  for(int k = 0; k < 3; ++k)
    perimeter += std::hypot(corner[(k + 1) % 3][0] - corner[k][0], corner[(k + 1) % 3][1] - corner[k][1]);
  const double epsilon = perimeter > 0. ? 0.3 * 2. * surface.face_area(face) / perimeter : 1.;
  auto u_at = [&](double phi) { return centre + epsilon * (std::cos(phi) * g_x + std::sin(phi) * g_y); };
  auto rotated = [&](double phi) { return std::polar(1., -n * phi) * u_at(phi); };
  const double step = 2 * pi / samples;
  double previous = rotated(0.).imag();
  for(int s = 1; s <= samples; ++s) {
    const double phi = s * step;
    const double current = rotated(phi).imag();
    if(previous == 0. || (previous < 0.) != (current < 0.)) {
      double lo = phi - step, hi = phi;
      double f_lo = previous;
      if(previous != 0.)
        for(int it = 0; it < 60; ++it) {
          const double mid = 0.5 * (lo + hi);
          const double f_mid = rotated(mid).imag();
          if((f_mid < 0.) == (f_lo < 0.)) {
            lo = mid;
            f_lo = f_mid;
          } else
            hi = mid;
        }
      const double root = previous == 0. ? phi - step : 0.5 * (lo + hi);
      const double c = rotated(root).real();
      if(c > 0. || (c < 0. && n % 2 == 1)) {
        Radial_direction r;
        r.angle = std::remainder(root, 2 * pi);
        r.direction = surface.face_direction(face, r.angle);
        r.outgoing = c > 0.;
        out.push_back(r);
      }
    }
    previous = current;
  }
  return out;
}

Error_code trace_separatrices(const Reflection_field& field, const Singularity_report& singularities,
                              const Streamline_options& options, std::vector<Separatrix>& separatrices)
{
  separatrices.clear();
  if(field.is_empty() || singularities.face_numerators.size() != field.surface().number_of_faces())
    return Error_code::ERROR_INVALID_ARGUMENT;
  const Streamline_tracer tracer(field, options);
  for(std::size_t i = 0; i < singularities.singularities.size(); ++i) {
    const Singularity& s = singularities.singularities[i];
    for(const Radial_direction& r : radial_directions(field, s.face, s.barycentric)) {
      Separatrix x;
      x.singularity = i;
      x.face = s.face;
      x.index_numerator = s.index_numerator;
      x.radial = r;
      x.line.seed_face = s.face;
      x.line.points.push_back(tracer.point(s.face, s.barycentric));
      const std::array<double, 2> out_direction{std::cos(r.angle), std::sin(r.angle)};
      // An incoming separatrix follows the member −e^{iφ} backwards, away from the zero.
      const std::array<double, 2> member =
          r.outgoing ? out_direction : std::array<double, 2>{-out_direction[0], -out_direction[1]};
      x.line.stop_forward = tracer.trace_from(s.face, s.barycentric, member, r.outgoing ? +1 : -1, true, x.line);
      x.line.stop_backward = Streamline_stop::SINGULAR_FACE;
      separatrices.push_back(std::move(x));
    }
  }
  return Error_code::OK;
}

Error_code write_separatrices_obj(const std::string& path, const std::vector<Separatrix>& separatrices, int n,
                                  bool segments)
{
  std::size_t group = static_cast<std::size_t>(-1);
  return internal::write_polylines_obj(
      path, "ReSy separatrices: " + std::to_string(separatrices.size()) + " polylines, grouped by singularity",
      separatrices.size(), [&](std::size_t i) -> const std::vector<Point_3d>& { return separatrices[i].line.points; },
      [&](std::size_t i, std::ostream& out) {
        const Separatrix& x = separatrices[i];
        if(x.singularity != group) {
          group = x.singularity;
          out << "g singularity_" << group << '\n';
        }
        out << "# singularity " << x.singularity << " face " << x.face << " index " << x.index_numerator << '/' << n
            << (x.radial.outgoing ? " outgoing" : " incoming") << " length " << x.line.length << " stop "
            << streamline_stop_name(x.line.stop_forward) << '\n';
      },
      segments);
}

} // namespace ReSy
