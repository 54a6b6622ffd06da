// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/topology/separatrices.h>

#include "topology/face_charts.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <iomanip>

namespace ReSy {

namespace {
constexpr double pi = 3.14159265358979323846;
}

std::vector<Radial_direction> radial_directions(const Reflection_field& field, std::uint32_t face,
                                                const std::array<double, 3>& barycentric, int samples)
{
  std::vector<Radial_direction> out;
  if(field.is_empty() || face >= field.surface().number_of_faces() || samples < 8)
    return out;
  const int n = field.symmetry();
  const Field_surface& surface = field.surface();
  // The chart of this one triangle (as internal::Face_charts builds it): its frame, origin at v0.
  std::array<std::array<double, 2>, 3> corner{};
  {
    const auto& t = surface.soup().triangles[face];
    const Point_3d& p0 = surface.soup().points[t[0]];
    for(int k = 1; k < 3; ++k) {
      const Point_3d& p = surface.soup().points[t[k]];
      const Vector_3d d{p[0] - p0[0], p[1] - p0[1], p[2] - p0[2]};
      const Vector_3d& e1 = surface.face_e1(face);
      const Vector_3d& e2 = surface.face_e2(face);
      corner[k] = {d[0] * e1[0] + d[1] * e1[1] + d[2] * e1[2], d[0] * e2[0] + d[1] * e2[1] + d[2] * e2[2]};
    }
  }
  const double area2 = (corner[1][0] - corner[0][0]) * (corner[2][1] - corner[0][1]) -
                       (corner[1][1] - corner[0][1]) * (corner[2][0] - corner[0][0]);
  if(!(std::abs(area2) > 0.))
    return out;
  std::array<std::array<double, 2>, 3> gradient{};
  for(int k = 0; k < 3; ++k) {
    const auto& a = corner[(k + 1) % 3];
    const auto& c = corner[(k + 2) % 3];
    gradient[k] = {(a[1] - c[1]) / area2, (c[0] - a[0]) / area2};
  }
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
      x.line.points.push_back(tracer.charts().point(s.face, s.barycentric));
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

Error_code write_separatrices_obj(const std::string& path, const std::vector<Separatrix>& separatrices, int n)
{
  std::ofstream out(path);
  if(!out)
    return Error_code::ERROR_CANNOT_WRITE_FILE;
  out << "# ReSy separatrices: " << separatrices.size() << " polylines, grouped by singularity\n" << std::setprecision(10);
  for(const Separatrix& x : separatrices)
    for(const Point_3d& p : x.line.points)
      out << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  std::size_t base = 1;
  std::size_t group = static_cast<std::size_t>(-1);
  for(const Separatrix& x : separatrices) {
    if(x.singularity != group) {
      group = x.singularity;
      out << "g singularity_" << group << '\n';
    }
    out << "# singularity " << x.singularity << " face " << x.face << " index " << x.index_numerator << '/' << n
        << (x.radial.outgoing ? " outgoing" : " incoming") << " length " << x.line.length << " stop "
        << streamline_stop_name(x.line.stop_forward) << '\n';
    if(x.line.points.size() >= 2) {
      out << 'l';
      for(std::size_t k = 0; k < x.line.points.size(); ++k)
        out << ' ' << base + k;
      out << '\n';
    }
    base += x.line.points.size();
  }
  out.close();
  return out ? Error_code::OK : Error_code::ERROR_CANNOT_WRITE_FILE;
}

} // namespace ReSy
