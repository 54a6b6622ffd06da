// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "param_test_support.h"

#include <ReSy/shapes/generate_shape.h>

#include "test_data.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <random>

namespace param_test {

namespace {

using Key = std::array<int, 3>;

struct Union_find
{
  std::vector<int> p;
  explicit Union_find(int n)
    : p(n)
  {
    std::iota(p.begin(), p.end(), 0);
  }
  int find(int a)
  {
    while(p[a] != a)
      a = p[a] = p[p[a]];
    return a;
  }
  void unite(int a, int b)
  {
    a = find(a);
    b = find(b);
    if(a != b)
      p[std::max(a, b)] = std::min(a, b);
  }
};

// the angle of the 3D direction `d` in the face frame of triangle `f` of `geometry`
double frame_angle(const ReSy::Corner_geometry& geometry, std::uint32_t f, const ReSy::Point_3d& d)
{
  const ReSy::Point_3d e1 = ReSy::face_frame_direction(geometry, f, 0.),
                       e2 = ReSy::face_frame_direction(geometry, f, pi / 2);
  return std::atan2(d[0] * e2[0] + d[1] * e2[1] + d[2] * e2[2], d[0] * e1[0] + d[1] * e1[1] + d[2] * e1[2]);
}

// reverses a fraction of the triangles (corners 1 and 2 swapped) and fills the soup's points
void finish(Quotient_surface& q, double reversed, std::mt19937& rng, std::size_t vertices)
{
  std::uniform_real_distribution<double> coin(0., 1.);
  q.soup.points.assign(vertices, {0., 0., 0.});
  std::vector<bool> seen(vertices, false);
  for(std::size_t f = 0; f < q.soup.triangles.size(); ++f) {
    if(coin(rng) < reversed) {
      std::swap(q.soup.triangles[f][1], q.soup.triangles[f][2]);
      std::swap(q.geometry.corners[f][1], q.geometry.corners[f][2]);
    }
    for(int k = 0; k < 3; ++k)
      if(!seen[q.soup.triangles[f][k]]) {
        seen[q.soup.triangles[f][k]] = true;
        q.soup.points[q.soup.triangles[f][k]] = q.geometry.corners[f][k];
      }
  }
}

} // namespace

Quotient_surface hemicube_rp2(int k, double jitter, double reversed, std::uint32_t seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0., 1.);
  auto anti = [k](const Key& p) { return Key{k - p[0], k - p[1], k - p[2]}; };
  auto canon = [&](const Key& p) { return std::min(p, anti(p)); };
  std::map<Key, std::array<double, 3>> offsets;
  auto offset = [&](const Key& p) {
    const Key c = canon(p);
    int on_face = 0, axis = -1;
    for(int d = 0; d < 3; ++d)
      if(c[d] == 0 || c[d] == k) {
        ++on_face;
        axis = d;
      }
    std::array<double, 3> o{0., 0., 0.};
    if(on_face != 1 || jitter == 0.)
      return o;
    auto it = offsets.find(c);
    if(it == offsets.end()) {
      for(int d = 0; d < 3; ++d)
        if(d != axis)
          o[d] = jitter * (uniform(rng) - 0.5);
      it = offsets.emplace(c, o).first;
    }
    o = it->second;
    if(!(c == p))
      for(double& x : o)
        x = -x;
    return o;
  };
  Quotient_surface q;
  std::map<Key, std::uint32_t> ids;
  std::vector<int> axis_of_face;
  for(int axis = 0; axis < 3; ++axis)
    for(int side : {0, k}) {
      int a1 = -1, a2 = -1;
      for(int d = 0; d < 3; ++d)
        if(d != axis)
          (a1 < 0 ? a1 : a2) = d;
      for(int i = 0; i < k; ++i)
        for(int j = 0; j < k; ++j) {
          auto P = [&](int ii, int jj) {
            Key p{0, 0, 0};
            p[axis] = side;
            p[a1] = ii;
            p[a2] = jj;
            return p;
          };
          const Key quad[4] = {P(i, j), P(i + 1, j), P(i + 1, j + 1), P(i, j + 1)};
          for(const auto& t :
              {std::array<Key, 3>{quad[0], quad[1], quad[2]}, std::array<Key, 3>{quad[0], quad[2], quad[3]}}) {
            Key centre{0, 0, 0}, anti_centre{0, 0, 0};
            for(int d = 0; d < 3; ++d) {
              centre[d] = t[0][d] + t[1][d] + t[2][d];
              anti_centre[d] = 3 * k - centre[d];
            }
            if(!(centre < anti_centre))
              continue;
            ReSy::Triangle_indices tri{};
            std::array<ReSy::Point_3d, 3> corners{};
            for(int c = 0; c < 3; ++c) {
              const Key key = canon(t[c]);
              const auto found = ids.emplace(key, static_cast<std::uint32_t>(ids.size())).first;
              tri[c] = found->second;
              const auto o = offset(t[c]);
              for(int d = 0; d < 3; ++d)
                corners[c][d] = t[c][d] + o[d];
            }
            q.soup.triangles.push_back(tri);
            q.geometry.corners.push_back(corners);
            axis_of_face.push_back(a1);
          }
        }
    }
  REQUIRE(q.soup.triangles.size() == static_cast<std::size_t>(6 * k * k));
  for(int x : {0, k})
    for(int y : {0, k})
      for(int z : {0, k}) {
        const auto it = ids.find(canon(Key{x, y, z}));
        if(it != ids.end())
          q.cones.push_back(it->second);
      }
  std::sort(q.cones.begin(), q.cones.end());
  q.cones.erase(std::unique(q.cones.begin(), q.cones.end()), q.cones.end());
  finish(q, reversed, rng, ids.size());
  for(std::uint32_t f = 0; f < q.soup.triangles.size(); ++f) {
    ReSy::Point_3d axis{0., 0., 0.};
    axis[axis_of_face[f]] = 1.;
    q.face_values.push_back(std::polar(1., 4 * frame_angle(q.geometry, f, axis)));
  }
  return q;
}

Quotient_surface flat_klein(int nx, int ny, double a, double b, double jitter, double reversed, std::uint32_t seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0., 1.);
  auto node = [ny](int i, int j) { return i * (ny + 1) + j; };
  Union_find uf((nx + 1) * (ny + 1));
  for(int i = 0; i <= nx; ++i)
    uf.unite(node(i, ny), node(i, 0));
  for(int j = 0; j <= ny; ++j)
    uf.unite(node(nx, j), node(0, (ny - j) % ny));
  std::map<int, std::uint32_t> label;
  std::vector<ReSy::Point_3d> position((nx + 1) * (ny + 1));
  for(int i = 0; i <= nx; ++i)
    for(int j = 0; j <= ny; ++j) {
      double x = a * i / nx, y = b * j / ny;
      if(jitter != 0. && 0 < i && i < nx && 0 < j && j < ny) {
        x += jitter * a / nx * (uniform(rng) - 0.5);
        y += jitter * b / ny * (uniform(rng) - 0.5);
      }
      position[node(i, j)] = {x, y, 0.};
    }
  Quotient_surface q;
  for(int i = 0; i < nx; ++i)
    for(int j = 0; j < ny; ++j) {
      const int quad[4] = {node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)};
      for(const auto& t :
          {std::array<int, 3>{quad[0], quad[1], quad[2]}, std::array<int, 3>{quad[0], quad[2], quad[3]}}) {
        ReSy::Triangle_indices tri{};
        std::array<ReSy::Point_3d, 3> corners{};
        for(int c = 0; c < 3; ++c) {
          const int root = uf.find(t[c]);
          tri[c] = label.emplace(root, static_cast<std::uint32_t>(label.size())).first->second;
          corners[c] = position[t[c]];
        }
        q.soup.triangles.push_back(tri);
        q.geometry.corners.push_back(corners);
      }
    }
  finish(q, reversed, rng, label.size());
  for(std::uint32_t f = 0; f < q.soup.triangles.size(); ++f)
    q.face_values.push_back(std::polar(1., 4 * frame_angle(q.geometry, f, {1., 0., 0.})));
  return q;
}

std::shared_ptr<const ReSy::Surface> surface_of(const Quotient_surface& q)
{
  std::shared_ptr<const ReSy::Surface> surface;
  ReSy::Error_detail detail;
  const ReSy::Error_code code = ReSy::make_surface(q.soup, surface, ReSy::Surface_requirements::manifold(), &detail);
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  return surface;
}

ReSy::Triangle_soup shape(const std::string& name, int resolution)
{
  ReSy::Triangle_soup soup;
  ReSy::Shape_info info;
  ReSy::Shape_options options;
  options.resolution = resolution;
  REQUIRE(ReSy::generate_shape(name, soup, info, options) == ReSy::Error_code::OK);
  return soup;
}

Scrambled reversed_only(const ReSy::Triangle_soup& soup, double reversed_fraction, std::uint32_t seed)
{
  Scrambled s;
  s.soup = ReSy_test::randomly_reversed(soup, reversed_fraction, seed);
  s.vertex_map.resize(soup.points.size());
  std::iota(s.vertex_map.begin(), s.vertex_map.end(), 0u);
  s.face_map.resize(soup.triangles.size());
  std::iota(s.face_map.begin(), s.face_map.end(), 0u);
  for(std::size_t f = 0; f < soup.triangles.size(); ++f)
    s.reversed.push_back(s.soup.triangles[f] != soup.triangles[f] ? 1 : 0);
  return s;
}

Scrambled scrambled(const ReSy::Triangle_soup& soup, double reversed_fraction, std::uint32_t seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coin(0., 1.);
  Scrambled s;
  s.vertex_map.resize(soup.points.size());
  std::iota(s.vertex_map.begin(), s.vertex_map.end(), 0u);
  std::shuffle(s.vertex_map.begin(), s.vertex_map.end(), rng);
  s.face_map.resize(soup.triangles.size());
  std::iota(s.face_map.begin(), s.face_map.end(), 0u);
  std::shuffle(s.face_map.begin(), s.face_map.end(), rng);
  s.soup.points.resize(soup.points.size());
  for(std::size_t v = 0; v < soup.points.size(); ++v)
    s.soup.points[s.vertex_map[v]] = soup.points[v];
  s.soup.triangles.resize(soup.triangles.size());
  s.reversed.resize(soup.triangles.size());
  for(std::size_t f = 0; f < soup.triangles.size(); ++f) {
    ReSy::Triangle_indices t{};
    for(int k = 0; k < 3; ++k)
      t[k] = s.vertex_map[soup.triangles[f][k]];
    s.reversed[f] = coin(rng) < reversed_fraction ? 1 : 0;
    if(s.reversed[f])
      std::swap(t[1], t[2]);
    s.soup.triangles[s.face_map[f]] = t;
  }
  return s;
}

ReSy::Reflection_field transferred(const ReSy::Reflection_field& field,
                                   const std::shared_ptr<const ReSy::Field_surface>& surface, const Scrambled& s)
{
  const int n = field.symmetry();
  std::vector<std::complex<double>> values(surface->number_of_vertices());
  for(std::uint32_t v = 0; v < field.number_of_vertices(); ++v) {
    if(!field.surface().is_used_vertex(v))
      continue;
    const auto d = field.surface().vertex_direction(v, field.first_direction_angle(v));
    const std::uint32_t w = s.vertex_map[v];
    values[w] = std::abs(field.representative(v)) * ReSy::power_of_angle(surface->vertex_angle_of_direction(w, d), n);
  }
  return ReSy::Reflection_field(surface, n, std::move(values));
}

ReSy::Dihedral_element relabelling(const ReSy::Corner_geometry& a, const ReSy::Face_matchings& ma, std::uint32_t f,
                                   const ReSy::Corner_geometry& b, const ReSy::Face_matchings& mb, std::uint32_t g)
{
  const int n = ma.n;
  auto label = [&](int j) {
    const auto d = ReSy::face_frame_direction(a, f, ma.face_angle[f] + 2 * pi * j / n);
    int best = -1;
    double best_dot = -2.;
    for(int i = 0; i < n; ++i) {
      const auto e = ReSy::face_frame_direction(b, g, mb.face_angle[g] + 2 * pi * i / n);
      const double dot = d[0] * e[0] + d[1] * e[1] + d[2] * e[2];
      if(dot > best_dot) {
        best_dot = dot;
        best = i;
      }
    }
    CHECK(best_dot > std::cos(1e-6));
    return best;
  };
  const int g0 = label(0), g1 = label(1);
  const ReSy::Dihedral_element rotation{g0, 0}, reflection{g0, 1};
  if(ReSy::apply(rotation, 1, n) == g1)
    return rotation;
  CHECK(ReSy::apply(reflection, 1, n) == g1);
  return reflection;
}

} // namespace param_test
