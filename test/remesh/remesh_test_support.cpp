// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "remesh_test_support.h"

#include <ReSy/field/solve_reflection_field.h>

#include "test_data.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>
#include <set>
#include <tuple>

namespace remesh_test {

namespace {

__extension__ typedef __int128 Int128;
using Point = std::array<std::int64_t, 2>;
constexpr std::int64_t unit = std::int64_t(1) << ReSy::Seamless_map::quantization_bits;

Int128 orient(const Point& p, const Point& q, const Point& r)
{
  return Int128(q[0] - p[0]) * Int128(r[1] - p[1]) - Int128(q[1] - p[1]) * Int128(r[0] - p[0]);
}

Int128 gcd(Int128 a, Int128 b)
{
  a = a < 0 ? -a : a;
  b = b < 0 ? -b : b;
  while(b != 0) {
    const Int128 t = a % b;
    a = b;
    b = t;
  }
  return a;
}

std::int64_t floor_div(std::int64_t p, std::int64_t q) { return p >= 0 ? p / q : -((-p + q - 1) / q); }
int mod(std::int64_t p, int q) { return static_cast<int>(p - q * floor_div(p, q)); }

// 0: vertex, 1: edge midpoint, 2: cell centre, -1: none (residues of a point of the refined lattice)
int point_type(int n, int r0, int r1)
{
  if(n == 4)
    return r0 + r1;
  if(r0 == 0 && r1 == 0)
    return 0;
  if((r0 == 3 || r0 == 0) && (r1 == 3 || r1 == 0))
    return 1;
  if((r0 == 2 && r1 == 2) || (r0 == 4 && r1 == 4))
    return 2;
  return -1;
}

} // namespace

Mapped map_quotient(const param_test::Quotient_surface& q, double scale, int n, const ReSy::Point_3d* direction)
{
  Mapped m;
  m.surface = param_test::surface_of(q);
  m.geometry = q.geometry;
  ReSy::Error_detail detail;
  std::vector<std::complex<double>> values = q.face_values;
  if(direction)
    for(std::uint32_t f = 0; f < values.size(); ++f) {
      const ReSy::Point_3d e1 = ReSy::face_frame_direction(q.geometry, f, 0.);
      const ReSy::Point_3d e2 = ReSy::face_frame_direction(q.geometry, f, param_test::pi / 2);
      const ReSy::Point_3d& d = *direction;
      const double angle =
          std::atan2(d[0] * e2[0] + d[1] * e2[1] + d[2] * e2[2], d[0] * e1[0] + d[1] * e1[1] + d[2] * e1[2]);
      values[f] = std::polar(1., n * angle);
    }
  REQUIRE(ReSy::compute_face_matchings(*m.surface, q.geometry, n, values, m.matchings, &detail) ==
          ReSy::Error_code::OK);
  ReSy::Param_options options;
  options.scale = scale;
  const ReSy::Error_code code =
      ReSy::compute_seamless_map(*m.surface, q.geometry, m.matchings, options, m.map, &detail);
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  REQUIRE(m.map.is_seamless());
  return m;
}

Mapped map_field(const std::shared_ptr<const ReSy::Field_surface>& surface, const ReSy::Reflection_field& field,
                 const ReSy::Param_options& options)
{
  Mapped m;
  m.field_surface = surface;
  m.field = field;
  m.surface = surface->surface_pointer();
  m.geometry = ReSy::corner_geometry(*m.surface);
  ReSy::Error_detail detail;
  REQUIRE(ReSy::compute_face_matchings(*surface, field, m.matchings, &detail) == ReSy::Error_code::OK);
  const ReSy::Error_code code =
      ReSy::compute_seamless_map(*m.surface, m.geometry, m.matchings, options, m.map, &detail);
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  REQUIRE(m.map.is_seamless());
  return m;
}

Mapped map_shape(const ReSy::Triangle_soup& soup, int n, const ReSy::Param_options& options)
{
  std::shared_ptr<const ReSy::Field_surface> surface;
  REQUIRE(ReSy::make_field_surface(soup, surface) == ReSy::Error_code::OK);
  ReSy::Field_options field_options;
  field_options.n = n;
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  REQUIRE(ReSy::compute_smoothest_field(surface, field_options, field, report) == ReSy::Error_code::OK);
  return map_field(surface, field, options);
}

Mapped flip_free_map_of_shape(const std::string& name, int n, std::uint32_t seed, const std::vector<int>& resolutions)
{
  for(int resolution : resolutions) {
    Mapped m = map_shape(ReSy_test::randomly_reversed(param_test::shape(name, resolution), 0.45, seed), n);
    if(m.map.report.flipped_triangles == 0 && m.map.report.degenerate_triangles == 0)
      return m;
    WARN(name << " N=" << n << " at resolution " << resolution << ": " << m.map.report.flipped_triangles
              << " flipped triangles, trying the next resolution");
  }
  FAIL("no flip-free " << n << "-map of " << name << " at any of the resolutions tried");
  return Mapped();
}

ReSy::Polygon_soup extract(const Mapped& m, ReSy::Grid_mesh_report& report)
{
  ReSy::Polygon_soup out;
  ReSy::Error_detail detail;
  const ReSy::Error_code code =
      ReSy::extract_grid_mesh(*m.surface, m.geometry, m.map, ReSy::Grid_mesh_options(), out, report, &detail);
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  return out;
}

Counts counts_of(const ReSy::Grid_mesh_report& report)
{
  Counts c;
  c.vertices = static_cast<long>(report.vertices);
  c.edges = static_cast<long>(report.edges);
  c.faces = static_cast<long>(report.faces);
  for(std::size_t k = 0; k < report.output.interior_valence.size(); ++k)
    if(report.output.interior_valence[k] > 0)
      c.valence[static_cast<long>(k)] = static_cast<long>(report.output.interior_valence[k]);
  return c;
}

Counts twice(const Counts& c)
{
  Counts d = c;
  d.vertices *= 2;
  d.edges *= 2;
  d.faces *= 2;
  for(auto& [k, count] : d.valence)
    count *= 2;
  return d;
}

Counts lattice_sample_counts(const ReSy::Surface& surface, const ReSy::Seamless_map& map)
{
  const int n = map.n, d = n == 4 ? 2 : 6; // the refined lattice (1/d) Z^2
  std::set<std::uint32_t> at_vertex[3];
  std::set<std::tuple<std::uint32_t, Int128, Int128>> on_edge[3];
  std::set<std::tuple<std::uint32_t, std::int64_t, std::int64_t>> in_face[3];
  const auto& connectivity = surface.connectivity();
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f) {
    const bool reversed = map.cut.section.is_reversed(f);
    const std::uint32_t c[3] = {3 * f, 3 * f + (reversed ? 2u : 1u), 3 * f + (reversed ? 1u : 2u)};
    Point u[3];
    for(int m = 0; m < 3; ++m)
      u[m] = {d * map.corner_numerator[c[m]][0], d * map.corner_numerator[c[m]][1]};
    std::int64_t lo[2], hi[2];
    for(int k = 0; k < 2; ++k) {
      lo[k] = floor_div(std::min({u[0][k], u[1][k], u[2][k]}), unit);
      hi[k] = floor_div(std::max({u[0][k], u[1][k], u[2][k]}), unit);
    }
    for(std::int64_t y0 = lo[0]; y0 <= hi[0]; ++y0)
      for(std::int64_t y1 = lo[1]; y1 <= hi[1]; ++y1) {
        const int type = point_type(n, mod(y0, d), mod(y1, d));
        if(type < 0)
          continue;
        const Point X{y0 * unit, y1 * unit};
        const Int128 o[3] = {orient(u[1], u[2], X), orient(u[2], u[0], X), orient(u[0], u[1], X)};
        if(o[0] < 0 || o[1] < 0 || o[2] < 0)
          continue;
        const int zeros = (o[0] == 0) + (o[1] == 0) + (o[2] == 0);
        if(zeros == 2) {
          const int m = o[0] != 0 ? 0 : (o[1] != 0 ? 1 : 2);
          at_vertex[type].insert(surface.corner_vertex(c[m]));
        } else if(zeros == 1) {
          const int m = o[0] == 0 ? 0 : (o[1] == 0 ? 1 : 2);
          const std::uint32_t va = surface.corner_vertex(c[(m + 1) % 3]), vb = surface.corner_vertex(c[(m + 2) % 3]);
          // the edge by its two vertices (manifold: one edge per vertex pair around a face)
          std::uint32_t edge = 0;
          for(std::uint32_t k = 0; k < 3; ++k) {
            const std::uint32_t s = 3 * f + k;
            const auto ends = connectivity.edge_vertices(connectivity.edge_of_side(s));
            if((ends.first == va && ends.second == vb) || (ends.first == vb && ends.second == va))
              edge = connectivity.edge_of_side(s);
          }
          Int128 p = va > vb ? o[(m + 1) % 3] : o[(m + 2) % 3], q = o[(m + 1) % 3] + o[(m + 2) % 3];
          const Int128 g = gcd(p, q);
          on_edge[type].insert({edge, p / g, q / g});
        } else {
          in_face[type].insert({f, y0, y1});
        }
      }
  }
  Counts counts;
  long totals[3];
  for(int t = 0; t < 3; ++t)
    totals[t] = static_cast<long>(at_vertex[t].size() + on_edge[t].size() + in_face[t].size());
  counts.vertices = totals[0];
  counts.edges = totals[1];
  counts.faces = totals[2];
  // valences: N at every grid point off the mesh vertices; at a mesh vertex its uv angle sum / (2π/N)
  std::vector<double> angle(surface.number_of_vertices(), 0.);
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f)
    for(std::uint32_t k = 0; k < 3; ++k) {
      const auto& p = map.corner_uv[3 * f + k];
      const auto& q = map.corner_uv[3 * f + (k + 1) % 3];
      const auto& r = map.corner_uv[3 * f + (k + 2) % 3];
      const double ax = q[0] - p[0], ay = q[1] - p[1], bx = r[0] - p[0], by = r[1] - p[1];
      angle[surface.corner_vertex(3 * f + k)] += std::abs(std::atan2(ax * by - ay * bx, ax * bx + ay * by));
    }
  const long regular = totals[0] - static_cast<long>(at_vertex[0].size());
  if(regular > 0)
    counts.valence[n] += regular;
  for(std::uint32_t v : at_vertex[0])
    ++counts.valence[std::lround(angle[v] / (2 * param_test::pi / n))];
  return counts;
}

Mapped lift_to_cover(const Mapped& base)
{
  const ReSy::Surface& s = *base.surface;
  const auto& cover = s.cover_connectivity();
  ReSy::Triangle_soup soup;
  soup.points.resize(cover.number_of_vertices());
  for(std::uint32_t v = 0; v < cover.number_of_vertices(); ++v)
    soup.points[v] = s.points()[cover.base_vertex(v)];
  Mapped m;
  const int order[2][3] = {{0, 1, 2}, {0, 2, 1}};
  const auto D = ReSy::transition_matrix({0, 1}, base.map.n);
  std::vector<std::array<double, 2>> uv;
  for(std::uint32_t f = 0; f < s.number_of_faces(); ++f)
    for(int copy = 0; copy < 2; ++copy) {
      ReSy::Triangle_indices t{};
      std::array<ReSy::Point_3d, 3> corners{};
      for(int k = 0; k < 3; ++k) {
        const std::uint32_t c = 3 * f + static_cast<std::uint32_t>(order[copy][k]);
        t[k] = s.corner_lift(c, copy == 1);
        corners[k] = base.geometry.corners[f][order[copy][k]];
        std::array<std::int64_t, 2> x = base.map.corner_numerator[c];
        if((copy == 1) != base.map.cut.section.is_reversed(f))
          x = {D[0] * x[0] + D[1] * x[1], D[2] * x[0] + D[3] * x[1]};
        const double a = static_cast<double>(x[0]) / unit, b = static_cast<double>(x[1]) / unit;
        uv.push_back(base.map.n == 4 ? std::array<double, 2>{a, b}
                                     : std::array<double, 2>{a + b / 2., b * std::sqrt(3.) / 2.});
      }
      soup.triangles.push_back(t);
      m.geometry.corners.push_back(corners);
    }
  REQUIRE(ReSy::make_surface(soup, m.surface, ReSy::Surface_requirements::manifold()) == ReSy::Error_code::OK);
  ReSy::Error_detail detail;
  const ReSy::Error_code code = ReSy::seamless_map_from_corners(
      *m.surface, base.map.n, base.map.scale, ReSy::Section(m.surface->number_of_faces()), uv, m.map, &detail);
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  return m;
}

void check_closed_identities(const ReSy::Grid_mesh_report& report, long chi)
{
  const ReSy::Polygon_soup_report& r = report.output;
  const long N = report.n, degree = N == 4 ? 4 : 3, full = N == 4 ? 4 : 6;
  CHECK(r.faces_by_degree.size() == static_cast<std::size_t>(degree + 1));
  CHECK(r.faces_by_degree.back() == r.faces); // pure quads (triangles)
  CHECK(r.nonmanifold_edges == 0);
  CHECK(r.topology.nonmanifold_vertices == 0);
  CHECK(r.boundary_edges == 0);
  CHECK(r.repeated_vertex_polygons == 0);
  CHECK(static_cast<long>(report.faces) == report.expected_faces);
  CHECK(static_cast<long>(r.edges) * 2 == degree * static_cast<long>(r.faces));
  if(N == 4)
    CHECK(static_cast<long>(r.vertices) - static_cast<long>(r.faces) == chi);
  else
    CHECK(2 * static_cast<long>(r.vertices) - static_cast<long>(r.faces) == 2 * chi);
  long defect = 0;
  for(std::size_t k = 0; k < r.interior_valence.size(); ++k)
    defect += (full - static_cast<long>(k)) * static_cast<long>(r.interior_valence[k]);
  CHECK(defect == full * chi);
  CHECK(r.topology.euler_characteristic == chi);
  CHECK(report.topology_preserved);
  for(const auto& cone : report.cones) {
    INFO("cone at vertex " << cone.vertex << " index " << cone.index_numerator << "/" << N);
    CHECK(cone.output_vertex != ReSy::Surface::invalid);
    CHECK(static_cast<long>(cone.valence) == full - cone.index_numerator);
  }
}

} // namespace remesh_test
