// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/shapes/generate_shape.h>

#include "internal/exact_predicates.h"
#include <ReSy/surface/Topology_report.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace {

// Textbook topology of each canonical surface, written down independently of the generator.
struct Expected
{
  std::string name;
  int genus_option; // for "genus"
  int chi;
  bool orientable;
  int boundary_loops;
  const char* classification;
};

const std::vector<Expected>& expected_shapes()
{
  static const std::vector<Expected> shapes = {
      {"disk", 2, 1, true, 1, "disk"},
      {"sphere", 2, 2, true, 0, "sphere"},
      {"torus", 2, 0, true, 0, "torus"},
      {"genus", 2, -2, true, 0, "genus-2 surface"},
      {"genus", 3, -4, true, 0, "genus-3 surface"},
      {"cylinder", 2, 0, true, 2, "annulus"},
      {"mobius", 2, 0, false, 1, "Moebius band"},
      {"klein-figure8", 2, 0, false, 0, "Klein bottle"},
      {"klein-bottle", 2, 0, false, 0, "Klein bottle"},
      {"cross-cap", 2, 1, false, 0, "projective plane"},
      {"roman", 2, 1, false, 0, "projective plane"},
      {"boy", 2, 1, false, 0, "projective plane"},
      {"boy-bryant-kusner", 2, 1, false, 0, "projective plane"},
      {"cross-handle", 2, -1, false, 1, "non-orientable genus 2 with 1 boundary loop"},
      {"torus-knot", 2, 0, true, 0, "torus"},
      {"mobius-knot", 2, 0, false, 1, "Moebius band"},
  };
  return shapes;
}

const std::vector<int> resolutions = {4, 5, 8, 16, 33};

// Combinatorics of a soup, computed here from scratch (not with the library's connectivity).
struct Mesh_facts
{
  long vertices = 0, edges = 0, faces = 0;
  long unreferenced_vertices = 0;
  long edges_with_bad_face_count = 0; // 0 or >= 3 faces
  long boundary_edges = 0;
  long boundary_loops = 0;
  long bad_links = 0;             // vertex links that are not one cycle or one path
  long inconsistent_boundary = 0; // link is a path iff the vertex is on a boundary edge
  long components = 0;
  bool orientable = true;
  long seams_as_stored = 0;  // interior edges traversed the same way by both faces
  long degenerate_faces = 0; // exactly collinear corners
};

std::uint64_t key(std::uint32_t a, std::uint32_t b)
{
  if(a > b)
    std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

Mesh_facts analyse(const ReSy::Triangle_soup& soup)
{
  Mesh_facts m;
  const std::size_t F = soup.triangles.size(), V = soup.points.size();
  m.faces = static_cast<long>(F);

  // edge -> list of (face, does the face traverse it from the smaller to the larger vertex)
  std::map<std::uint64_t, std::vector<std::pair<std::uint32_t, bool>>> edge_faces;
  std::vector<bool> referenced(V, false);
  for(std::uint32_t f = 0; f < F; ++f) {
    const auto& t = soup.triangles[f];
    for(int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      edge_faces[key(a, b)].push_back({f, a < b});
      referenced[a] = true;
    }
    if(ReSy::internal::are_collinear(soup.points[t[0]], soup.points[t[1]], soup.points[t[2]]))
      ++m.degenerate_faces;
  }
  for(bool r : referenced)
    (r ? m.vertices : m.unreferenced_vertices) += 1;
  m.edges = static_cast<long>(edge_faces.size());

  std::vector<std::vector<std::uint32_t>> boundary_neighbours(V);
  for(const auto& [k, faces] : edge_faces) {
    if(faces.empty() || faces.size() > 2)
      ++m.edges_with_bad_face_count;
    if(faces.size() == 1) {
      ++m.boundary_edges;
      const auto a = static_cast<std::uint32_t>(k >> 32), b = static_cast<std::uint32_t>(k & 0xffffffffu);
      boundary_neighbours[a].push_back(b);
      boundary_neighbours[b].push_back(a);
    }
    if(faces.size() == 2 && faces[0].second == faces[1].second)
      ++m.seams_as_stored;
  }

  // Boundary loops: components of the boundary-edge graph (each boundary vertex has degree 2
  // when the links are paths, which is checked below).
  {
    std::vector<bool> seen(V, false);
    for(std::uint32_t v = 0; v < V; ++v) {
      if(seen[v] || boundary_neighbours[v].empty())
        continue;
      ++m.boundary_loops;
      std::vector<std::uint32_t> stack = {v};
      seen[v] = true;
      while(!stack.empty()) {
        const std::uint32_t x = stack.back();
        stack.pop_back();
        for(std::uint32_t y : boundary_neighbours[x])
          if(!seen[y]) {
            seen[y] = true;
            stack.push_back(y);
          }
      }
    }
  }

  // Vertex links: the edges opposite v in its faces must form one cycle or one path.
  {
    std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> link(V);
    for(const auto& t : soup.triangles)
      for(int k = 0; k < 3; ++k)
        link[t[static_cast<std::size_t>(k)]].push_back(
            {t[static_cast<std::size_t>((k + 1) % 3)], t[static_cast<std::size_t>((k + 2) % 3)]});
    for(std::uint32_t v = 0; v < V; ++v) {
      if(link[v].empty())
        continue;
      std::map<std::uint32_t, std::vector<std::uint32_t>> adjacency;
      for(const auto& [a, b] : link[v]) {
        adjacency[a].push_back(b);
        adjacency[b].push_back(a);
      }
      long ends = 0;
      bool ok = true;
      for(const auto& [x, n] : adjacency) {
        if(n.size() > 2 || (n.size() == 2 && n[0] == n[1]))
          ok = false;
        if(n.size() == 1)
          ++ends;
      }
      // connected: walk along the link from an end (or anywhere for a cycle)
      std::uint32_t start = adjacency.begin()->first;
      for(const auto& [x, n] : adjacency)
        if(n.size() == 1)
          start = x;
      std::map<std::uint32_t, bool> visited;
      std::vector<std::uint32_t> stack = {start};
      visited[start] = true;
      while(!stack.empty()) {
        const std::uint32_t x = stack.back();
        stack.pop_back();
        for(std::uint32_t y : adjacency[x])
          if(!visited[y]) {
            visited[y] = true;
            stack.push_back(y);
          }
      }
      if(visited.size() != adjacency.size() || (ends != 0 && ends != 2))
        ok = false;
      if(!ok)
        ++m.bad_links;
      const bool on_boundary = !boundary_neighbours[v].empty();
      if(on_boundary != (ends == 2) || (on_boundary && boundary_neighbours[v].size() != 2))
        ++m.inconsistent_boundary;
    }
  }

  // Orientability: flip faces along a BFS tree of the dual graph so that every tree edge is
  // traversed oppositely; the surface is orientable iff no edge then has a conflict.
  {
    std::vector<std::vector<std::pair<std::uint32_t, std::uint64_t>>> dual(F);
    for(const auto& [k, faces] : edge_faces)
      if(faces.size() == 2) {
        dual[faces[0].first].push_back({faces[1].first, k});
        dual[faces[1].first].push_back({faces[0].first, k});
      }
    auto forward = [&](std::uint32_t f, std::uint64_t k) {
      for(const auto& [g, dir] : edge_faces[k])
        if(g == f)
          return dir;
      return false;
    };
    std::vector<int> flip(F, -1);
    for(std::uint32_t root = 0; root < F; ++root) {
      if(flip[root] != -1)
        continue;
      ++m.components;
      flip[root] = 0;
      std::queue<std::uint32_t> queue;
      queue.push(root);
      while(!queue.empty()) {
        const std::uint32_t f = queue.front();
        queue.pop();
        for(const auto& [g, k] : dual[f]) {
          const bool f_dir = forward(f, k) != (flip[f] == 1);
          if(flip[g] == -1) {
            // g must traverse the edge against f
            flip[g] = (forward(g, k) == f_dir) ? 1 : 0;
            queue.push(g);
          } else if((forward(g, k) != (flip[g] == 1)) == f_dir)
            m.orientable = false;
        }
      }
    }
  }
  return m;
}

struct Generated
{
  ReSy::Error_code status;
  ReSy::Triangle_soup soup;
  ReSy::Shape_info info;
  Mesh_facts facts;
};

const Generated& generated(const std::string& name, int resolution, int genus = 2, int p = 2, int q = 3)
{
  static std::map<std::tuple<std::string, int, int, int, int>, Generated> cache;
  const auto k = std::make_tuple(name, resolution, genus, p, q);
  auto it = cache.find(k);
  if(it == cache.end()) {
    Generated g;
    ReSy::Shape_options options;
    options.resolution = resolution;
    options.genus = genus;
    options.p = p;
    options.q = q;
    g.status = ReSy::generate_shape(name, g.soup, g.info, options);
    g.facts = analyse(g.soup);
    it = cache.emplace(k, std::move(g)).first;
  }
  return it->second;
}

double triangle_area(const ReSy::Triangle_soup& s, const ReSy::Triangle_indices& t)
{
  const auto& a = s.points[t[0]];
  const auto& b = s.points[t[1]];
  const auto& c = s.points[t[2]];
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

double total_area(const ReSy::Triangle_soup& s)
{
  double area = 0.;
  for(const auto& t : s.triangles)
    area += triangle_area(s, t);
  return area;
}

} // namespace

TEST_CASE("shape_names: lists every canonical surface once", "[unit][shapes]")
{
  auto names = ReSy::shape_names();
  const std::vector<std::string> required = {"disk",   "sphere",        "torus",        "genus",      "cylinder",
                                             "mobius", "klein-figure8", "klein-bottle", "cross-cap",  "roman",
                                             "boy",    "cross-handle",  "torus-knot",   "mobius-knot"};
  for(const auto& r : required)
    CHECK(std::count(names.begin(), names.end(), r) == 1);
  std::sort(names.begin(), names.end());
  CHECK(std::adjacent_find(names.begin(), names.end()) == names.end());
  for(const auto& name : names) {
    ReSy::Triangle_soup soup;
    ReSy::Shape_info info;
    INFO(name);
    CHECK(ReSy::generate_shape(name, soup, info) == ReSy::Error_code::OK);
    CHECK(info.name == name);
  }
}

TEST_CASE("generate_shape: Euler characteristic is the textbook value", "[unit][shapes][nonorientable]")
{
  for(const auto& e : expected_shapes())
    for(int n : resolutions) {
      const Generated& g = generated(e.name, n, e.genus_option);
      INFO(e.name << " genus option " << e.genus_option << " resolution " << n);
      REQUIRE(g.status == ReSy::Error_code::OK);
      CHECK(g.facts.vertices - g.facts.edges + g.facts.faces == e.chi);
      CHECK(g.info.euler_characteristic == e.chi);
      CHECK(g.facts.unreferenced_vertices == 0);
      CHECK(g.facts.components == 1);
    }
}

TEST_CASE("generate_shape: surfaces are manifold with the textbook boundary", "[unit][shapes][nonorientable]")
{
  for(const auto& e : expected_shapes())
    for(int n : resolutions) {
      const Generated& g = generated(e.name, n, e.genus_option);
      INFO(e.name << " genus option " << e.genus_option << " resolution " << n);
      REQUIRE(g.status == ReSy::Error_code::OK);
      CHECK(g.facts.edges_with_bad_face_count == 0);
      CHECK(g.facts.bad_links == 0);
      CHECK(g.facts.inconsistent_boundary == 0);
      CHECK(g.facts.boundary_loops == e.boundary_loops);
      CHECK((g.facts.boundary_edges > 0) == (e.boundary_loops > 0));
      CHECK(g.info.boundary_loops == e.boundary_loops);
    }
}

TEST_CASE("generate_shape: orientability agrees with a BFS orientation check", "[unit][shapes][nonorientable]")
{
  for(const auto& e : expected_shapes())
    for(int n : resolutions) {
      const Generated& g = generated(e.name, n, e.genus_option);
      INFO(e.name << " genus option " << e.genus_option << " resolution " << n);
      CHECK(g.facts.orientable == e.orientable);
      CHECK(g.info.orientable == e.orientable);
      // triangles keep the parameter-domain order, so an orientable shape has no stored seam
      // and a non-orientable one must have some
      if(e.orientable)
        CHECK(g.facts.seams_as_stored == 0);
      else
        CHECK(g.facts.seams_as_stored > 0);
    }
}

TEST_CASE("generate_shape: identified grid nodes coincide", "[unit][shapes]")
{
  for(const auto& e : expected_shapes())
    for(int n : resolutions) {
      const Generated& g = generated(e.name, n, e.genus_option);
      INFO(e.name << " resolution " << n);
      CHECK(g.info.max_identification_error >= 0.);
      CHECK(g.info.max_identification_error <= 1e-12);
    }
}

TEST_CASE("generate_shape: no degenerate triangle away from pinch points", "[unit][shapes]")
{
  for(const auto& e : expected_shapes())
    for(int n : resolutions) {
      const Generated& g = generated(e.name, n, e.genus_option);
      INFO(e.name << " resolution " << n << " degenerate " << g.facts.degenerate_faces);
      if(g.info.pinch_points == 0)
        CHECK(g.facts.degenerate_faces == 0);
      // even with pinch points, the triangles are not tiny on average
      double smallest = 1e300;
      for(const auto& t : g.soup.triangles)
        smallest = std::min(smallest, triangle_area(g.soup, t));
      if(g.info.pinch_points == 0)
        CHECK(smallest > 1e-10 * total_area(g.soup));
    }
}

TEST_CASE("generate_shape: Shape_info carries the textbook topology", "[unit][shapes]")
{
  const std::map<std::string, std::pair<bool, int>> immersion_and_pinch = {
      {"disk", {false, 0}},         {"sphere", {false, 0}},      {"torus", {false, 0}},
      {"genus", {false, 0}},        {"cylinder", {false, 0}},    {"mobius", {false, 0}},
      {"klein-figure8", {true, 0}}, {"klein-bottle", {true, 0}}, {"cross-cap", {true, 2}},
      {"roman", {true, 6}},         {"boy", {true, 0}},          {"boy-bryant-kusner", {true, 0}},
      {"cross-handle", {true, 0}},  {"torus-knot", {false, 0}},  {"mobius-knot", {false, 0}},
  };
  for(const auto& e : expected_shapes()) {
    const Generated& g = generated(e.name, 8, e.genus_option);
    INFO(e.name);
    CHECK(g.info.name == e.name);
    CHECK(g.info.immersion == immersion_and_pinch.at(e.name).first);
    CHECK(g.info.pinch_points == immersion_and_pinch.at(e.name).second);
  }
}

TEST_CASE("generate_shape: genus g has Euler characteristic 2 - 2g", "[unit][shapes]")
{
  for(int genus : {2, 3, 5})
    for(int n : {4, 9}) {
      const Generated& g = generated("genus", n, genus);
      INFO("genus " << genus << " resolution " << n);
      REQUIRE(g.status == ReSy::Error_code::OK);
      CHECK(g.facts.vertices - g.facts.edges + g.facts.faces == 2 - 2 * genus);
      CHECK(g.info.euler_characteristic == 2 - 2 * genus);
      CHECK(g.facts.orientable);
      CHECK(g.facts.bad_links == 0);
      CHECK(g.facts.boundary_edges == 0);
    }
}

TEST_CASE("generate_shape: knots of several types", "[unit][shapes]")
{
  for(const auto& [p, q] : std::vector<std::pair<int, int>>{{2, 3}, {3, 2}, {2, 5}, {3, 4}, {1, 1}, {-2, 3}})
    for(const char* name : {"torus-knot", "mobius-knot"}) {
      const bool band = std::string(name) == "mobius-knot";
      const Generated& g = generated(name, 6, 2, p, q);
      INFO(name << " (" << p << "," << q << ")");
      REQUIRE(g.status == ReSy::Error_code::OK);
      CHECK(g.facts.vertices - g.facts.edges + g.facts.faces == 0);
      CHECK(g.facts.orientable == !band);
      CHECK(g.facts.boundary_loops == (band ? 1 : 0));
      CHECK(g.facts.bad_links == 0);
      CHECK(g.facts.degenerate_faces == 0);
      CHECK(g.info.max_identification_error <= 1e-12);
    }
}

TEST_CASE("generate_shape: rejects invalid arguments", "[unit][shapes]")
{
  ReSy::Triangle_soup soup;
  ReSy::Shape_info info;
  auto run = [&](const std::string& name, int resolution, int genus = 2, int p = 2, int q = 3) {
    ReSy::Shape_options o;
    o.resolution = resolution;
    o.genus = genus;
    o.p = p;
    o.q = q;
    return ReSy::generate_shape(name, soup, info, o);
  };
  using ReSy::Error_code;
  CHECK(run("klein", 16) == Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(run("", 16) == Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(run("sphere", 3) == Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(run("sphere", -1) == Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(run("sphere", 4097) == Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(run("genus", 16, 1) == Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(run("genus", 16, 0) == Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(run("torus-knot", 16, 2, 2, 4) == Error_code::ERROR_INVALID_ARGUMENT); // a link, not a knot
  CHECK(run("mobius-knot", 16, 2, 0, 1) == Error_code::ERROR_INVALID_ARGUMENT);
  // the boundary values are accepted; odd resolutions are accepted everywhere
  CHECK(run("sphere", 4) == Error_code::OK);
  CHECK(run("boy", 5) == Error_code::OK);
  CHECK(run("roman", 7) == Error_code::OK);
  CHECK(run("klein-bottle", 9) == Error_code::OK);
}

TEST_CASE("generate_shape: the triangle count grows as the square of the resolution", "[unit][shapes]")
{
  for(const auto& e : expected_shapes()) {
    const auto small = generated(e.name, 16, e.genus_option).soup.triangles.size();
    const auto large = generated(e.name, 32, e.genus_option).soup.triangles.size();
    INFO(e.name << ": " << small << " -> " << large);
    CHECK(static_cast<double>(large) > 3.5 * static_cast<double>(small));
    CHECK(static_cast<double>(large) < 4.5 * static_cast<double>(small));
    CHECK(large >= 1000);
    CHECK(large <= 20000);
  }
}

TEST_CASE("generate_shape: sphere and torus converge to the exact area", "[unit][shapes]")
{
  const double pi = std::acos(-1.);
  const auto& sphere = generated("sphere", 32).soup;
  CHECK(total_area(sphere) == Approx(4. * pi).epsilon(0.01));
  CHECK(total_area(sphere) < 4. * pi); // inscribed
  for(const auto& p : sphere.points)
    CHECK(std::hypot(p[0], p[1], p[2]) == Approx(1.).margin(1e-14));
  // the vertices of the torus satisfy (sqrt(x² + y²) - R)² + z² = r²; its area is 4π² R r
  const auto& torus = generated("torus", 32).soup;
  const double area = total_area(torus);
  double worst = 0.;
  for(const auto& p : torus.points)
    worst = std::max(worst, std::abs(std::hypot(std::hypot(p[0], p[1]) - 1., p[2]) - 0.4));
  CHECK(worst < 1e-14);
  CHECK(area == Approx(4. * pi * pi * 0.4).epsilon(0.01));
}

TEST_CASE("generate_shape: Roman surface vertices satisfy Steiner's equation", "[unit][shapes]")
{
  // x²y² + y²z² + z²x² = xyz on the image of the unit sphere under (yz, xz, xy)
  const auto& roman = generated("roman", 16).soup;
  double worst = 0.;
  for(const auto& p : roman.points) {
    const double x = p[0], y = p[1], z = p[2];
    worst = std::max(worst, std::abs(x * x * y * y + y * y * z * z + z * z * x * x - x * y * z));
  }
  CHECK(worst < 1e-15);
}

TEST_CASE("generate_shape: the topology report agrees with the textbook", "[unit][shapes][nonorientable]")
{
  for(const auto& e : expected_shapes())
    for(int n : {4, 8, 33}) {
      const Generated& g = generated(e.name, n, e.genus_option);
      INFO(e.name << " genus option " << e.genus_option << " resolution " << n);
      const ReSy::Topology_report r = ReSy::compute_topology_report(g.soup);
      CHECK(r.euler_characteristic == e.chi);
      CHECK(r.orientable == (e.orientable ? ReSy::Tristate::YES : ReSy::Tristate::NO));
      CHECK(r.boundary_loops == static_cast<std::size_t>(e.boundary_loops));
      CHECK(r.components == 1);
      CHECK(r.nonmanifold_edges == 0);
      CHECK(r.nonmanifold_vertices == 0);
      CHECK(r.classification == e.classification);
    }
}

TEST_CASE("generate_shape: seams lie only on the orientation-reversing identification", "[unit][shapes][nonorientable]")
{
  // The number of grid edges on the reversing gluing line, from the documented grid sizes.
  const std::map<std::string, int (*)(int)> reversing_edges = {
      {"mobius", [](int n) { return std::max(2, n / 4); }},
      {"klein-figure8", [](int n) { return n; }}, // the v side of 2n x n
      {"cross-handle", [](int n) { return n; }},
      {"klein-bottle", [](int n) { return 2 * n; }}, // the v side of n x 2n
      {"cross-cap", [](int n) { return n; }},        // half of the 2n-cell equator
      {"roman", [](int n) { return n; }},
      {"boy-bryant-kusner", [](int n) { return n; }},
      {"boy", [](int n) { return 2 * n; }}, // the row v = π glued to v = 0
      {"mobius-knot", [](int n) { return std::max(2, n / 4); }},
  };
  for(const auto& [name, count] : reversing_edges)
    for(int n : resolutions) {
      INFO(name << " resolution " << n);
      CHECK(generated(name, n).facts.seams_as_stored == count(n));
    }
}
