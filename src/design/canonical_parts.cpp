// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/design/canonical_parts.h>

#include <ReSy/shapes/Parametric_grid_builder.h>
#include <ReSy/shapes/parametric_surfaces.h>
#include <ReSy/surface/Soup_connectivity.h>

#include "internal/geometry.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace ReSy {

namespace {

using Builder = Parametric_grid_builder;
using internal::pi;
constexpr std::uint32_t none = Soup_connectivity::invalid;

// (nu, j) ~ (0, j)
void wrap_u(Builder& b, std::size_t p)
{
  for(int j = 0; j <= b.cells_v(p); ++j)
    b.identify(b.node(p, b.cells_u(p), j), b.node(p, 0, j));
}

// (i, nv) ~ (i, 0)
void wrap_v(Builder& b, std::size_t p)
{
  for(int i = 0; i <= b.cells_u(p); ++i)
    b.identify(b.node(p, i, b.cells_v(p)), b.node(p, i, 0));
}

// (nu, j) ~ (0, (shift - j) mod nv when periodic)
void wrap_u_reflected(Builder& b, std::size_t p, int shift, bool periodic)
{
  const int nu = b.cells_u(p), nv = b.cells_v(p);
  for(int j = 0; j <= nv; ++j) {
    int k = shift - j;
    if(periodic)
      k = ((k % nv) + nv) % nv;
    b.identify(b.node(p, nu, j), b.node(p, 0, k));
  }
}

// A boundary count of `m` from a construction with an even one: m' = m or m + 1.
int even_up(std::size_t m) { return static_cast<int>(m % 2 == 0 ? m : m + 1); }

void make_disk(std::size_t m, const Part_options& options, Builder& b)
{
  const int nu = static_cast<int>(m);
  const int nv = std::max(options.min_rings, static_cast<int>(std::lround(nu / (2. * pi))));
  const double h = options.cap_height;
  const auto p = b.add_patch(nu, nv, [&](int i, int j) {
    const double r = static_cast<double>(nv - j) / nv; // row 0 is the boundary
    Point_3d q = disk_point(r, 2. * pi * i / nu);
    q[2] = h * (1. - r * r);
    return q;
  });
  wrap_u(b, p);
  b.collapse_row(p, nv);
}

// The Sudanese Möbius band in S³, (e^{iφ} sin η, e^{iφ/2} cos η), projected stereographically from
// the point of S³ farthest from it, (z1, z2) = (−1/√2, 1/√2): embedded, its boundary (η = 0, π) a
// round circle.
Point_3d sudanese_point(double phi, double eta)
{
  const double a = std::sqrt(0.5);
  const double x[4] = {std::cos(phi) * std::sin(eta), std::sin(phi) * std::sin(eta),
                       std::cos(0.5 * phi) * std::cos(eta), std::sin(0.5 * phi) * std::cos(eta)};
  const double d = 1. - (-a * x[0] + a * x[2]); // >= 1 - 1/√2
  return {x[1] / d, (a * x[0] + a * x[2]) / d, x[3] / d};
}

// The boundary circle of the Sudanese band is (0, 0, cos ψ, sin ψ) in S³; its image is a circle, but
// the projection spaces it unevenly. `boundary_parameters()` returns ψ at n + 1 points evenly spaced
// by arc length along the image from ψ = `from` to ψ = `from` + π (each half of the circle is half
// of the image, by the symmetry ψ ↦ 2π − ψ of the projection).
std::vector<double> boundary_parameters(double from, int n)
{
  const int samples = 4096;
  std::vector<double> psi(samples + 1), arc(samples + 1, 0.);
  for(int k = 0; k <= samples; ++k)
    psi[k] = from + pi * k / samples;
  const double a = std::sqrt(0.5);
  auto image = [&](double t) {
    return Point_3d{0., a * std::cos(t) / (1. - a * std::cos(t)), std::sin(t) / (1. - a * std::cos(t))};
  };
  for(int k = 1; k <= samples; ++k)
    arc[k] = arc[k - 1] + internal::distance(image(psi[k - 1]), image(psi[k]));
  std::vector<double> out(n + 1);
  for(int i = 0, k = 0; i <= n; ++i) {
    const double target = arc[samples] * i / n;
    while(k < samples - 1 && arc[k + 1] < target)
      ++k;
    const double f = arc[k + 1] > arc[k] ? std::clamp((target - arc[k]) / (arc[k + 1] - arc[k]), 0., 1.) : 0.;
    out[i] = psi[k] + f * (psi[k + 1] - psi[k]);
  }
  out.front() = from;
  out.back() = from + pi;
  return out;
}

void make_mobius(std::size_t m, const Part_options& options, Builder& b)
{
  const int nu = even_up(m) / 2;
  const int nv = std::max(options.min_rings, nu / 2);
  // Row 0 (η = 0) has ψ = φ/2, row nv (η = π) has ψ = φ/2 + π: each row gets its own φ spacing so that
  // the whole boundary is evenly spaced, blended across the band; φ = 0 and 2π stay fixed, so the
  // identification (2π, η) ~ (0, π − η) holds exactly.
  const std::vector<double> first = boundary_parameters(0., nu), second = boundary_parameters(pi, nu);
  const auto p = b.add_patch(nu, nv, [&](int i, int j) {
    const double w = static_cast<double>(j) / nv;
    const double phi = (1. - w) * 2. * first[i] + w * 2. * (second[i] - pi);
    return sudanese_point(phi, pi * j / nv);
  });
  wrap_u_reflected(b, p, nv, false);
  if(m % 2 == 1)
    b.identify(b.node(p, nu / 2, 0), b.node(p, nu / 2 + 1, 0));
}

// RP² minus a disk: the points of S² at angle t in [t0(u), π/2] from c = (0, 1, 0) in the direction
// cos u e1 + sin u e2 (e1 = (1, 0, 0), e2 = (0, 0, 1)), the great circle t = π/2 glued antipodally,
// mapped by the cross-cap F(p) = (yz, 2xy, x² − y²). Near c the map is regular (F(c) = (0, 0, −1), the
// bottom of the bag) and stretches e1 twice as much as e2, so the hole is an ellipse t0(u) ∝
// 1/|(2 cos u, sin u)| whose image is round, and u is spaced so that the image angle is even.
void make_cross_cap(std::size_t m, const Part_options& options, Builder& b)
{
  const int nu = std::max(6, even_up(m));
  const int nv = std::max(options.min_rings, nu / 4);
  const double rho = 0.5;
  const auto p = b.add_patch(nu, nv, [&](int i, int j) {
    const double theta = 2. * pi * i / nu;
    const double u = std::atan2(2. * std::sin(theta), std::cos(theta)); // tan u = 2 tan θ: u(θ + π) = u(θ) + π
    const double t0 = rho / std::hypot(2. * std::cos(u), std::sin(u)) * 2.;
    const double t = t0 + (0.5 * pi - t0) * j / nv;
    const Point_3d s = {std::sin(t) * std::cos(u), std::cos(t), std::sin(t) * std::sin(u)};
    return cross_cap_point(s);
  });
  wrap_u(b, p);
  for(int i = 0; i < nu / 2; ++i)
    b.identify(b.node(p, i, nv), b.node(p, i + nu / 2, nv));
  if(m % 2 == 1)
    b.identify(b.node(p, nu / 2, 0), b.node(p, nu / 2 + 1, 0));
}

// A closed grid surface minus a block of cells around a chosen node.
struct Block_surface
{
  std::function<Point_3d(double, double)> point; // of (s, t) in [0,1]²
  double ratio;                                  // nu / nv
  double center_s, center_t;                     // the hole's centre in (s, t)
  double fraction_t;                             // the hole's share of the t range
  int even_nv;                                   // 1: nv must be even
  std::function<void(Builder&, std::size_t)> close;
};

Block_surface block_surface(Part_kind kind)
{
  Block_surface s;
  if(kind == Part_kind::HANDLE) {
    s.point = [](double u, double v) { return torus_point(2. * pi * u, 2. * pi * v - pi, 1., 0.4); };
    s.ratio = 2.;
    s.center_s = 0.5;
    s.center_t = 0.5; // the outer equator
    s.fraction_t = 1. / 3.;
    s.even_nv = 0;
    s.close = [](Builder& b, std::size_t p) {
      wrap_u(b, p);
      wrap_v(b, p);
    };
  } else if(kind == Part_kind::CROSS_HANDLE) {
    s.point = [](double u, double v) { return klein_figure8_point(2. * pi * u, 2. * pi * v, 3.); };
    s.ratio = 2.;
    s.center_s = 0.5;
    s.center_t = 0.25; // between the two sheets of the double circle, as phase 1's cross-handle
    s.fraction_t = 1. / 6.;
    s.even_nv = 0;
    s.close = [](Builder& b, std::size_t p) {
      wrap_v(b, p);
      wrap_u_reflected(b, p, b.cells_v(p), true);
    };
  } else {
    s.point = [](double u, double v) { return klein_bottle_point(pi * u, 2. * pi * v); };
    s.ratio = 0.5;
    s.center_s = 0.23; // on the bulb, away from the neck
    s.center_t = 0.5;
    s.fraction_t = 0.12;
    s.even_nv = 1;
    s.close = [](Builder& b, std::size_t p) {
      wrap_v(b, p);
      wrap_u_reflected(b, p, b.cells_v(p) / 2, true);
    };
  }
  return s;
}

void make_block_part(Part_kind kind, std::size_t m, Builder& b)
{
  const Block_surface s = block_surface(kind);
  const int half = even_up(m) / 2;
  // Cell sizes at the centre for nu = ratio nv: split the hole's a + b = half so that it is square.
  const double d = 1e-5;
  const Point_3d c = s.point(s.center_s, s.center_t);
  const double length_s = internal::distance(s.point(s.center_s + d, s.center_t), c) / d / s.ratio;
  const double length_t = internal::distance(s.point(s.center_s, s.center_t + d), c) / d;
  int a = static_cast<int>(std::lround(half * length_t / (length_s + length_t)));
  a = std::clamp(a, m % 2 == 1 ? 2 : 1, half - 1);
  const int bt = half - a;
  int nv = std::max(4, static_cast<int>(std::ceil(bt / s.fraction_t)));
  if(s.even_nv && nv % 2 == 1)
    ++nv;
  const int nu = std::max(a + 4, static_cast<int>(std::lround(s.ratio * nv)));
  const auto p = b.add_patch(
      nu, nv, [&](int i, int j) { return s.point(static_cast<double>(i) / nu, static_cast<double>(j) / nv); });
  s.close(b, p);
  const int i0 = static_cast<int>(std::lround(s.center_s * nu)) - a / 2;
  const int j0 = static_cast<int>(std::lround(s.center_t * nv)) - bt / 2;
  for(int i = i0; i < i0 + a; ++i)
    for(int j = j0; j < j0 + bt; ++j)
      b.remove_cell(p, i, j);
  if(m % 2 == 1)
    b.identify(b.node(p, i0 + a / 2, j0), b.node(p, i0 + a / 2 + 1, j0));
}

} // namespace

const char* part_name(Part_kind kind)
{
  switch(kind) {
  case Part_kind::DISK: return "disk";
  case Part_kind::MOBIUS: return "mobius";
  case Part_kind::CROSS_CAP: return "cross-cap";
  case Part_kind::HANDLE: return "handle";
  case Part_kind::CROSS_HANDLE: return "cross-handle";
  case Part_kind::KLEIN_BOTTLE: return "klein-bottle";
  }
  return "unknown";
}

std::vector<std::string> part_names()
{
  return {"disk", "mobius", "cross-cap", "handle", "cross-handle", "klein-bottle"};
}

bool part_kind_from_name(const std::string& name, Part_kind& kind)
{
  const std::vector<std::string> names = part_names();
  for(std::size_t k = 0; k < names.size(); ++k)
    if(name == names[k]) {
      kind = static_cast<Part_kind>(k);
      return true;
    }
  if(name == "crosscap" || name == "crosshandle" || name == "klein") {
    kind = name == "crosscap"      ? Part_kind::CROSS_CAP
           : name == "crosshandle" ? Part_kind::CROSS_HANDLE
                                   : Part_kind::KLEIN_BOTTLE;
    return true;
  }
  return false;
}

Error_code boundary_loops(const Triangle_soup& soup, std::vector<std::vector<std::uint32_t>>& loops,
                          Error_detail* detail)
{
  const Soup_connectivity connectivity(soup);
  std::vector<std::array<std::uint32_t, 2>> next(soup.points.size(), {none, none});
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e) {
    if(!connectivity.is_boundary_edge(e))
      continue;
    const auto ab = connectivity.edge_vertices(e);
    for(auto [x, y] : {std::pair{ab.first, ab.second}, std::pair{ab.second, ab.first}}) {
      auto& slot = next[x];
      if(slot[0] == none)
        slot[0] = y;
      else if(slot[1] == none)
        slot[1] = y;
      else
        return internal::fail(Error_code::ERROR_NON_MANIFOLD_VERTEX, detail,
                              "vertex " + std::to_string(x) + " has more than two boundary edges");
    }
  }
  std::vector<std::vector<std::uint32_t>> result;
  std::vector<std::uint8_t> done(soup.points.size(), 0);
  for(std::uint32_t v = 0; v < next.size(); ++v) {
    if(done[v] || next[v][0] == none)
      continue;
    if(next[v][1] == none)
      return internal::fail(Error_code::ERROR_NON_MANIFOLD_VERTEX, detail,
                            "vertex " + std::to_string(v) + " has one boundary edge");
    std::vector<std::uint32_t> loop{v};
    done[v] = 1;
    std::uint32_t previous = v, current = std::min(next[v][0], next[v][1]);
    while(current != v) {
      if(done[current] || next[current][1] == none)
        return internal::fail(Error_code::ERROR_NON_MANIFOLD_VERTEX, detail,
                              "the boundary at vertex " + std::to_string(current) + " is not a loop");
      loop.push_back(current);
      done[current] = 1;
      const std::uint32_t following = next[current][0] == previous ? next[current][1] : next[current][0];
      previous = current;
      current = following;
    }
    result.push_back(std::move(loop));
  }
  loops = std::move(result);
  return Error_code::OK;
}

Error_code make_canonical_part(Part_kind kind, std::size_t m, Canonical_part& part, const Part_options& options,
                               Error_detail* detail)
{
  const std::size_t minimum = kind == Part_kind::DISK ? 3 : 6;
  if(m < minimum || m > (std::size_t(1) << 20))
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          std::string("a ") + part_name(kind) + " part needs a boundary of " + std::to_string(minimum) +
                              " to 2^20 vertices, not " + std::to_string(m));
  Builder builder;
  Canonical_part result;
  result.kind = kind;
  switch(kind) {
  case Part_kind::DISK: make_disk(m, options, builder); break;
  case Part_kind::MOBIUS:
    make_mobius(m, options, builder);
    result.euler_characteristic = 0;
    result.orientable = false;
    break;
  case Part_kind::CROSS_CAP:
    make_cross_cap(m, options, builder);
    result.euler_characteristic = 0;
    result.orientable = false;
    result.immersion = true;
    break;
  default:
    make_block_part(kind, m, builder);
    result.euler_characteristic = -1;
    result.orientable = kind == Part_kind::HANDLE;
    result.immersion = kind != Part_kind::HANDLE;
    break;
  }
  double identification_error = 0.;
  if(const Error_code status = builder.build(result.soup, identification_error); status != Error_code::OK)
    return internal::fail(status, detail, "the part does not fit in 32-bit indices");
  std::vector<std::vector<std::uint32_t>> loops;
  if(boundary_loops(result.soup, loops, detail) != Error_code::OK || loops.size() != 1 || loops[0].size() != m)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          std::string("internal error: the ") + part_name(kind) +
                              " part does not have one boundary loop of " + std::to_string(m) + " vertices");
  result.boundary = std::move(loops[0]);
  part = std::move(result);
  return Error_code::OK;
}

} // namespace ReSy
