// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TEST_FIELD_CGAL_TEST_SUPPORT_H
#define RESY_TEST_FIELD_CGAL_TEST_SUPPORT_H

// The user's side of the CGAL facades' tests: CGAL meshes and soups built from ReSy's test soups,
// renumbered and re-oriented at random, and the comparisons of directions.
#include <ReSy/Triangle_soup.h>
#include <ReSy/field/Reflection_field.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <unordered_map>
#include <vector>

namespace cgal_test {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

/// a kernel and a mesh type, for TEMPLATE_TEST_CASE
template <typename K, typename M>
struct Combo
{
  using Kernel = K;
  using Mesh = M;
};
using Sm_epick = Combo<Epick, CGAL::Surface_mesh<Epick::Point_3>>;
using Sm_epeck = Combo<Epeck, CGAL::Surface_mesh<Epeck::Point_3>>;
using Polyhedron_epick = Combo<Epick, CGAL::Polyhedron_3<Epick>>;
using Polyhedron_epeck = Combo<Epeck, CGAL::Polyhedron_3<Epeck>>;

/// a soup renumbered at random (points and triangles shuffled), with the way back
struct Renumbered
{
  ReSy::Triangle_soup soup;
  std::vector<std::uint32_t> old_vertex; ///< new point -> original point
  std::vector<std::uint32_t> old_face;   ///< new triangle -> original triangle
};

inline Renumbered renumbered(const ReSy::Triangle_soup& soup, std::uint32_t seed)
{
  std::mt19937 rng(seed);
  Renumbered r;
  r.old_vertex.resize(soup.points.size());
  std::iota(r.old_vertex.begin(), r.old_vertex.end(), 0u);
  std::shuffle(r.old_vertex.begin(), r.old_vertex.end(), rng);
  r.old_face.resize(soup.triangles.size());
  std::iota(r.old_face.begin(), r.old_face.end(), 0u);
  std::shuffle(r.old_face.begin(), r.old_face.end(), rng);
  std::vector<std::uint32_t> new_vertex(soup.points.size());
  for(std::uint32_t i = 0; i < r.old_vertex.size(); ++i)
    new_vertex[r.old_vertex[i]] = i;
  for(std::uint32_t i = 0; i < r.old_vertex.size(); ++i)
    r.soup.points.push_back(soup.points[r.old_vertex[i]]);
  for(std::uint32_t t : r.old_face) {
    const auto& x = soup.triangles[t];
    r.soup.triangles.push_back({new_vertex[x[0]], new_vertex[x[1]], new_vertex[x[2]]});
  }
  return r;
}

/// every triangle's stored order reversed (a consistently ordered soup stays consistent)
inline ReSy::Triangle_soup all_reversed(ReSy::Triangle_soup soup)
{
  for(auto& t : soup.triangles)
    std::swap(t[1], t[2]);
  return soup;
}

template <typename Point>
std::vector<Point> points_of(const ReSy::Triangle_soup& soup)
{
  std::vector<Point> points;
  for(const auto& p : soup.points)
    points.emplace_back(p[0], p[1], p[2]);
  return points;
}

inline std::vector<std::vector<std::size_t>> polygons_of(const ReSy::Triangle_soup& soup)
{
  std::vector<std::vector<std::size_t>> polygons;
  for(const auto& t : soup.triangles)
    polygons.push_back({t[0], t[1], t[2]});
  return polygons;
}

/// a CGAL mesh of a consistently ordered soup: vertex i (in `vertices(mesh)` order) is point i,
/// face t (in `faces(mesh)` order) is triangle t
template <typename Mesh>
void mesh_of(const ReSy::Triangle_soup& soup, Mesh& mesh)
{
  using Point =
      typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type;
  auto points = points_of<Point>(soup);
  auto polygons = polygons_of(soup);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  REQUIRE(num_faces(mesh) == soup.triangles.size());
  REQUIRE(num_vertices(mesh) == soup.points.size());
}

template <typename Descriptor, typename Range>
std::unordered_map<Descriptor, std::size_t> ordinals(const Range& range)
{
  std::unordered_map<Descriptor, std::size_t> index;
  for(const auto x : range)
    index.emplace(x, index.size());
  return index;
}

template <typename Vector>
ReSy::Vector_3d doubles(const Vector& v)
{
  return {CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z())};
}

inline double dot(const ReSy::Vector_3d& a, const ReSy::Vector_3d& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// `m` projected onto the plane orthogonal to the unit `n`, normalized
inline ReSy::Vector_3d projected(const ReSy::Vector_3d& m, const ReSy::Vector_3d& n)
{
  const double s = dot(m, n);
  ReSy::Vector_3d t{m[0] - s * n[0], m[1] - s * n[1], m[2] - s * n[2]};
  const double l = std::sqrt(dot(t, t));
  return {t[0] / l, t[1] / l, t[2] / l};
}

/// the largest cosine between `d` and one of `members` projected onto the plane orthogonal to `n`:
/// 1 when `d` is one of the N directions (the same direction up to the N-fold symmetry)
inline double best_match(const ReSy::Vector_3d& d, const std::vector<ReSy::Vector_3d>& members,
                         const ReSy::Vector_3d& n)
{
  double best = -2.;
  for(const auto& m : members)
    best = std::max(best, dot(d, projected(m, n)));
  return best;
}

/// `d` rotated by `angle` about the unit `n`
inline ReSy::Vector_3d rotated(const ReSy::Vector_3d& d, const ReSy::Vector_3d& n, double angle)
{
  const ReSy::Vector_3d c{n[1] * d[2] - n[2] * d[1], n[2] * d[0] - n[0] * d[2], n[0] * d[1] - n[1] * d[0]};
  const double k = dot(n, d) * (1 - std::cos(angle));
  return {d[0] * std::cos(angle) + c[0] * std::sin(angle) + n[0] * k,
          d[1] * std::cos(angle) + c[1] * std::sin(angle) + n[1] * k,
          d[2] * std::cos(angle) + c[2] * std::sin(angle) + n[2] * k};
}

} // namespace cgal_test

#endif // RESY_TEST_FIELD_CGAL_TEST_SUPPORT_H
