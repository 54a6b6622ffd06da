// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/shapes/generate_shape.h>

#include <ReSy/shapes/Parametric_grid_builder.h>
#include <ReSy/shapes/parametric_surfaces.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <numeric>

namespace ReSy {

namespace {

constexpr double pi = 3.14159265358979323846;

using Builder = Parametric_grid_builder;

// Textbook topology of a shape, set by construction.
void set_topology(Shape_info& info, int chi, bool orientable, int loops, bool immersion, int pinch = 0)
{
  info.euler_characteristic = chi;
  info.orientable = orientable;
  info.boundary_loops = loops;
  info.immersion = immersion;
  info.pinch_points = pinch;
}

// (nu, j) ~ (0, j): the u sides of a patch closed without a twist
void wrap_u(Builder& b, std::size_t patch)
{
  for(int j = 0; j <= b.cells_v(patch); ++j)
    b.identify(b.node(patch, b.cells_u(patch), j), b.node(patch, 0, j));
}

// (i, nv) ~ (i, 0)
void wrap_v(Builder& b, std::size_t patch)
{
  for(int i = 0; i <= b.cells_u(patch); ++i)
    b.identify(b.node(patch, i, b.cells_v(patch)), b.node(patch, i, 0));
}

// (nu, j) ~ (0, (shift - j) mod nv): the u sides closed with a reflection of v
void wrap_u_reflected(Builder& b, std::size_t patch, int shift, bool periodic_v)
{
  const int nu = b.cells_u(patch), nv = b.cells_v(patch);
  for(int j = 0; j <= nv; ++j) {
    int k = shift - j;
    if(periodic_v)
      k = ((k % nv) + nv) % nv;
    b.identify(b.node(patch, nu, j), b.node(patch, 0, k));
  }
}

// A disk whose boundary row j = nv is glued antipodally, (i, nv) ~ (i + nu/2, nv), and whose
// row j = 0 is one point: the projective plane. nu must be even and >= 6.
void close_as_projective_plane(Builder& b, std::size_t patch)
{
  const int nu = b.cells_u(patch), nv = b.cells_v(patch);
  wrap_u(b, patch);
  b.collapse_row(patch, 0);
  for(int i = 0; i < nu / 2; ++i)
    b.identify(b.node(patch, i, nv), b.node(patch, i + nu / 2, nv));
}

void make_disk(int n, Builder& b, Shape_info& info)
{
  const int nu = 2 * n, nv = std::max(2, n / 2);
  const auto p =
      b.add_patch(nu, nv, [&](int i, int j) { return disk_point(static_cast<double>(j) / nv, 2. * pi * i / nu); });
  wrap_u(b, p);
  b.collapse_row(p, 0);
  set_topology(info, 1, true, 1, false);
}

void make_sphere(int n, Builder& b, Shape_info& info)
{
  const int nu = 2 * n, nv = n;
  const auto p = b.add_patch(nu, nv, [&](int i, int j) { return sphere_point(2. * pi * i / nu, pi * j / nv); });
  wrap_u(b, p);
  b.collapse_row(p, 0);
  b.collapse_row(p, nv);
  set_topology(info, 2, true, 0, false);
}

constexpr double torus_major = 1., torus_minor = 0.4;

void make_torus(int n, Builder& b, Shape_info& info)
{
  const int nu = 2 * n, nv = n;
  const auto p = b.add_patch(
      nu, nv, [&](int i, int j) { return torus_point(2. * pi * i / nu, 2. * pi * j / nv, torus_major, torus_minor); });
  wrap_u(b, p);
  wrap_v(b, p);
  set_topology(info, 0, true, 0, false);
}

void make_cylinder(int n, Builder& b, Shape_info& info)
{
  const int nu = 2 * n, nv = std::max(2, n / 2);
  const auto p = b.add_patch(nu, nv, [&](int i, int j) { return cylinder_point(2. * pi * i / nu, -1. + 2. * j / nv); });
  wrap_u(b, p);
  set_topology(info, 0, true, 2, false);
}

void make_mobius(int n, Builder& b, Shape_info& info)
{
  const int nu = 2 * n, nv = std::max(2, n / 4);
  const auto p = b.add_patch(nu, nv, [&](int i, int j) { return mobius_point(2. * pi * i / nu, -1. + 2. * j / nv); });
  wrap_u_reflected(b, p, nv, false);
  set_topology(info, 0, false, 1, false);
}

// The figure-8 Klein bottle grid; the double circle is v = 0 ~ v = π.
std::size_t add_klein_figure8(int n, Builder& b)
{
  const int nu = 2 * n, nv = n;
  const auto p =
      b.add_patch(nu, nv, [&](int i, int j) { return klein_figure8_point(2. * pi * i / nu, 2. * pi * j / nv); });
  wrap_v(b, p);
  wrap_u_reflected(b, p, nv, true);
  return p;
}

void make_klein_figure8(int n, Builder& b, Shape_info& info)
{
  add_klein_figure8(n, b);
  set_topology(info, 0, false, 0, true);
}

void make_klein_bottle(int n, Builder& b, Shape_info& info)
{
  const int nu = n, nv = 2 * n; // the rule (π, v) ~ (0, π - v) needs an even nv
  const auto p = b.add_patch(nu, nv, [&](int i, int j) { return klein_bottle_point(pi * i / nu, 2. * pi * j / nv); });
  wrap_v(b, p);
  wrap_u_reflected(b, p, nv / 2, true);
  set_topology(info, 0, false, 0, true);
}

void make_cross_handle(int n, Builder& b, Shape_info& info)
{
  const auto p = add_klein_figure8(n, b);
  const int nu = b.cells_u(p), nv = b.cells_v(p);
  // A rectangular hole around (u, v) = (π, π/2), between the two sheets of the double circle.
  const int a = std::max(1, nu / 16), c = std::max(1, nv / 12);
  for(int i = nu / 2 - a; i < nu / 2 + a; ++i)
    for(int j = nv / 4 - c; j < nv / 4 + c; ++j)
      b.remove_cell(p, i, j);
  set_topology(info, -1, false, 1, true);
}

void make_boy_apery(int n, Builder& b, Shape_info& info)
{
  const int nu = 2 * n, nv = n; // u = π/2 must be a grid column
  const auto p = b.add_patch(nu, nv, [&](int i, int j) { return boy_apery_point(pi * i / nu, pi * j / nv); });
  wrap_u(b, p);
  for(int i = 0; i <= nu; ++i)
    b.identify(b.node(p, i, nv), b.node(p, nu - i, 0));
  b.collapse_column(p, nu / 2);
  set_topology(info, 1, false, 0, true);
}

void make_boy_bryant_kusner(int n, Builder& b, Shape_info& info)
{
  // The map stretches the disk strongly near the poles of its denominator: sample r finely.
  const int nu = 2 * n, nv = n;
  const auto p = b.add_patch(nu, nv, [&](int i, int j) {
    return boy_bryant_kusner_point(std::polar(static_cast<double>(j) / nv, 2. * pi * i / nu));
  });
  close_as_projective_plane(b, p);
  set_topology(info, 1, false, 0, true);
}

template <class Map>
void make_hemisphere_image(int n, Builder& b, const Map& map)
{
  const int nu = 2 * n, nv = std::max(2, n / 2);
  const auto p =
      b.add_patch(nu, nv, [&](int i, int j) { return map(sphere_point(2. * pi * i / nu, 0.5 * pi * j / nv)); });
  close_as_projective_plane(b, p);
}

void make_roman(int n, Builder& b, Shape_info& info)
{
  make_hemisphere_image(n, b, roman_point);
  set_topology(info, 1, false, 0, true, 6);
}

void make_cross_cap(int n, Builder& b, Shape_info& info)
{
  make_hemisphere_image(n, b, cross_cap_point);
  set_topology(info, 1, false, 0, true, 2);
}

// Genus g: g tori in a row along x, neighbours joined by tubes glued by index to rectangular
// holes on the facing sides (u = 0 and u = π, around the outer equator v = 0).
void make_genus(int n, int genus, Builder& b, Shape_info& info)
{
  const int m = (n + 1) / 2;
  const int nu = 4 * m, nv = 2 * m; // u = 0, π and v = 0 are grid lines
  const double spacing = 2. * (torus_major + torus_minor) + 0.4;
  const double du = 2. * pi / nu, dv = 2. * pi / nv;
  // Hole half-widths: about 0.3 rad around the axis and 1 rad around the tube, a roundish hole.
  const int hu = std::max(1, static_cast<int>(std::lround(0.3 / du)));
  const int hv = std::max(1, static_cast<int>(std::lround(1.0 / dv)));
  const int i_right = nu / 4, i_left = 3 * nu / 4, j_mid = nv / 2;

  std::vector<std::size_t> tori;
  for(int k = 0; k < genus; ++k) {
    const double x0 = k * spacing;
    tori.push_back(b.add_patch(nu, nv, [&](int i, int j) {
      Point_3d q = torus_point(-0.5 * pi + du * i, -pi + dv * j, torus_major, torus_minor);
      q[0] += x0;
      return q;
    }));
    wrap_u(b, tori.back());
    wrap_v(b, tori.back());
    for(int i = -hu; i < hu; ++i)
      for(int j = -hv; j < hv; ++j) {
        if(k + 1 < genus)
          b.remove_cell(tori.back(), i_right + i, j_mid + j);
        if(k > 0)
          b.remove_cell(tori.back(), i_left + i, j_mid + j);
      }
  }

  // The hole's boundary as cell-corner offsets, counter-clockwise in (u, v).
  std::vector<std::array<int, 2>> loop;
  for(int i = -hu; i < hu; ++i)
    loop.push_back({i, -hv});
  for(int j = -hv; j < hv; ++j)
    loop.push_back({hu, j});
  for(int i = hu; i > -hu; --i)
    loop.push_back({i, hv});
  for(int j = hv; j > -hv; --j)
    loop.push_back({-hu, j});
  const int columns = static_cast<int>(loop.size());
  const int rows = std::max(2, columns / 4);

  for(int k = 0; k + 1 < genus; ++k) {
    // Row 0 follows the right hole of torus k counter-clockwise, row `rows` the left hole of
    // torus k+1 clockwise (its mirror image): the gluing keeps the triangles coherently ordered.
    auto start = [&](int s) {
      const auto& o = loop[static_cast<std::size_t>(s % columns)];
      return b.node(tori[k], i_right + o[0], j_mid + o[1]);
    };
    auto end = [&](int s) {
      const auto& o = loop[static_cast<std::size_t>(s % columns)];
      return b.node(tori[k + 1], i_left - o[0], j_mid + o[1]);
    };
    // A cubic Hermite curve from hole to hole, leaving and entering along the row's axis x, so
    // the tube is a straight sleeve between the two holes.
    const auto tube = b.add_patch(columns, rows, [&](int s, int t) {
      const Point_3d a = b.position(start(s)), e = b.position(end(s));
      const double length = e[0] - a[0];
      const double h = static_cast<double>(t) / rows;
      const double h00 = (1. + 2. * h) * (1. - h) * (1. - h), h10 = h * (1. - h) * (1. - h);
      const double h01 = h * h * (3. - 2. * h), h11 = h * h * (h - 1.);
      Point_3d q;
      for(std::size_t d = 0; d < 3; ++d)
        q[d] = h00 * a[d] + h01 * e[d];
      q[0] += length * (h10 + h11);
      return q;
    });
    wrap_u(b, tube);
    for(int s = 0; s <= columns; ++s) {
      b.identify(b.node(tube, s, 0), start(s));
      b.identify(b.node(tube, s, rows), end(s));
    }
  }
  set_topology(info, 2 - 2 * genus, true, 0, false);
}

constexpr double knot_major = 2., knot_minor = 0.8;

// The tube radius (or band half-width) keeping the tube clear of the knot's other strands.
double knot_thickness(int p, int q)
{
  const double ap = std::abs(p), aq = std::abs(q);
  // Strands meet a meridian disk at |p| points of a circle of radius r; on the inner equator
  // the parallel strands are 2π(R-r)r / sqrt(p²(R-r)² + q²r²) apart.
  const double inner = knot_major - knot_minor;
  const double meridian = ap >= 2 ? 2. * knot_minor * std::sin(pi / ap) : 2. * knot_minor;
  const double parallel = 2. * pi * inner * knot_minor / std::hypot(ap * inner, aq * knot_minor);
  return std::min(0.25, 0.35 * std::min(meridian, parallel));
}

void make_torus_knot(int n, int p, int q, Builder& b, Shape_info& info)
{
  const int nt = n * (std::abs(p) + std::abs(q)), ns = std::max(4, n / 2);
  const double rho = knot_thickness(p, q);
  const auto patch = b.add_patch(nt, ns, [&](int i, int j) {
    const Knot_frame f = torus_knot_frame(p, q, knot_major, knot_minor, 2. * pi * i / nt);
    const double s = 2. * pi * j / ns, cs = std::cos(s), sn = std::sin(s);
    Point_3d x;
    for(std::size_t d = 0; d < 3; ++d)
      x[d] = f.point[d] + rho * (cs * f.normal[d] + sn * f.binormal[d]);
    return x;
  });
  wrap_u(b, patch);
  wrap_v(b, patch);
  set_topology(info, 0, true, 0, false);
}

void make_mobius_knot(int n, int p, int q, Builder& b, Shape_info& info)
{
  const int nt = n * (std::abs(p) + std::abs(q)), nv = std::max(2, n / 4);
  const double w = knot_thickness(p, q);
  const auto patch = b.add_patch(nt, nv, [&](int i, int j) {
    const double t = 2. * pi * i / nt, v = -1. + 2. * j / nv;
    const Knot_frame f = torus_knot_frame(p, q, knot_major, knot_minor, t);
    // Half a turn relative to the periodic frame: the band comes back reflected.
    const double ct = std::cos(0.5 * t), st = std::sin(0.5 * t);
    Point_3d x;
    for(std::size_t d = 0; d < 3; ++d)
      x[d] = f.point[d] + w * v * (ct * f.normal[d] + st * f.binormal[d]);
    return x;
  });
  wrap_u_reflected(b, patch, nv, false);
  set_topology(info, 0, false, 1, false);
}

} // namespace

std::vector<std::string> shape_names()
{
  return {"disk",          "sphere",       "torus",      "genus", "cylinder", "mobius",
          "klein-figure8", "klein-bottle", "cross-cap",  "roman", "boy",      "boy-bryant-kusner",
          "cross-handle",  "torus-knot",   "mobius-knot"};
}

Error_code generate_shape(const std::string& name, Triangle_soup& soup, Shape_info& info, const Shape_options& options)
{
  const int n = options.resolution;
  if(n < 4 || n > 4096)
    return Error_code::ERROR_INVALID_ARGUMENT;
  const bool knot = name == "torus-knot" || name == "mobius-knot";
  if(knot && (options.p == 0 || options.q == 0 || std::abs(options.p) > 64 || std::abs(options.q) > 64 ||
              std::gcd(std::abs(options.p), std::abs(options.q)) != 1))
    return Error_code::ERROR_INVALID_ARGUMENT;
  if(name == "genus" && (options.genus < 2 || options.genus > 32))
    return Error_code::ERROR_INVALID_ARGUMENT;

  Builder builder;
  Shape_info result;
  result.name = name;
  if(name == "disk")
    make_disk(n, builder, result);
  else if(name == "sphere")
    make_sphere(n, builder, result);
  else if(name == "torus")
    make_torus(n, builder, result);
  else if(name == "genus")
    make_genus(n, options.genus, builder, result);
  else if(name == "cylinder")
    make_cylinder(n, builder, result);
  else if(name == "mobius")
    make_mobius(n, builder, result);
  else if(name == "klein-figure8")
    make_klein_figure8(n, builder, result);
  else if(name == "klein-bottle")
    make_klein_bottle(n, builder, result);
  else if(name == "cross-cap")
    make_cross_cap(n, builder, result);
  else if(name == "roman")
    make_roman(n, builder, result);
  else if(name == "boy")
    make_boy_apery(n, builder, result);
  else if(name == "boy-bryant-kusner")
    make_boy_bryant_kusner(n, builder, result);
  else if(name == "cross-handle")
    make_cross_handle(n, builder, result);
  else if(name == "torus-knot")
    make_torus_knot(n, options.p, options.q, builder, result);
  else if(name == "mobius-knot")
    make_mobius_knot(n, options.p, options.q, builder, result);
  else
    return Error_code::ERROR_INVALID_ARGUMENT;

  const Error_code status = builder.build(soup, result.max_identification_error);
  if(status != Error_code::OK)
    return status;
  info = result;
  return Error_code::OK;
}

} // namespace ReSy
