// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/surface/Topology_report.h>

#include "hand_made.h"
#include "test_data.h"

#include <catch2/catch.hpp>

using ReSy::Tristate;

namespace {

struct Expected
{
  const char* name;
  ReSy::Triangle_soup soup;
  long chi;
  Tristate orientable;
  std::size_t boundary_loops;
  const char* classification;
};

std::vector<Expected> known_surfaces()
{
  using namespace ReSy_test;
  return {
      {"octahedron", octahedron(), 2, Tristate::YES, 0, "sphere"},
      {"torus grid", grid_surface("torus", 12, 7), 0, Tristate::YES, 0, "torus"},
      {"disk grid", grid_surface("disk", 5, 4), 1, Tristate::YES, 1, "disk"},
      {"cylinder grid", grid_surface("cylinder", 9, 3), 0, Tristate::YES, 2, "annulus"},
      {"moebius strip", moebius_strip(11), 0, Tristate::NO, 1, "Moebius band"},
      {"moebius grid", grid_surface("mobius", 10, 3), 0, Tristate::NO, 1, "Moebius band"},
      {"klein grid", grid_surface("klein", 12, 8), 0, Tristate::NO, 0, "Klein bottle"},
      {"6-vertex RP2", projective_plane_6(), 1, Tristate::NO, 0, "projective plane"},
  };
}

} // namespace

TEST_CASE("compute_topology_report: Euler characteristic, orientability and classification of known surfaces",
          "[unit][nonorientable]")
{
  for(const auto& s : known_surfaces()) {
    INFO(s.name);
    const auto r = ReSy::compute_topology_report(s.soup);
    // chi = V - E + F computed independently of the report's own counts where we can.
    CHECK(r.faces == s.soup.triangles.size());
    CHECK(r.euler_characteristic == s.chi);
    CHECK(r.orientable == s.orientable);
    CHECK(r.boundary_loops == s.boundary_loops);
    CHECK(r.components == 1);
    CHECK(r.classification == s.classification);
    CHECK(r.nonmanifold_edges == 0);
    CHECK(r.nonmanifold_vertices == 0);
    CHECK(r.degenerate_faces == 0);
    REQUIRE(r.component_reports.size() == 1);
    CHECK(r.component_reports[0].euler_characteristic == s.chi);
  }
}

TEST_CASE("compute_topology_report: unchanged when a random 30-50% of faces are stored reversed",
          "[unit][nonorientable]")
{
  for(const auto& s : known_surfaces()) {
    const auto reference = ReSy::compute_topology_report(s.soup);
    for(std::uint32_t seed = 1; seed <= 5; ++seed) {
      INFO(s.name << " seed " << seed);
      const double fraction = 0.3 + 0.05 * (seed - 1);
      const auto flipped = ReSy_test::randomly_reversed(s.soup, fraction, seed);
      const auto r = ReSy::compute_topology_report(flipped);
      CHECK(r.vertices == reference.vertices);
      CHECK(r.edges == reference.edges);
      CHECK(r.faces == reference.faces);
      CHECK(r.euler_characteristic == reference.euler_characteristic);
      CHECK(r.orientable == reference.orientable);
      CHECK(r.boundary_loops == reference.boundary_loops);
      CHECK(r.classification == reference.classification);
    }
  }
}

TEST_CASE("compute_topology_report: seam edges as stored are counted", "[unit]")
{
  // A consistently stored orientable surface has no seam; reversing one interior triangle of a
  // torus makes exactly its three edges seams.
  auto torus = ReSy_test::grid_surface("torus", 8, 6);
  CHECK(ReSy::compute_topology_report(torus).seam_edges == 0);
  std::swap(torus.triangles[5][1], torus.triangles[5][2]);
  const auto r = ReSy::compute_topology_report(torus);
  CHECK(r.seam_edges == 3);
  CHECK(r.seam_length > 0.);
  CHECK(r.orientable == Tristate::YES);
}

TEST_CASE("compute_topology_report: non-manifold edges and vertices are reported, not fatal", "[unit]")
{
  SECTION("three triangles on one edge")
  {
    ReSy::Triangle_soup soup;
    soup.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
    soup.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
    const auto r = ReSy::compute_topology_report(soup);
    CHECK(r.nonmanifold_edges == 1);
    CHECK(r.orientable == Tristate::UNKNOWN);
    CHECK(r.components == 1);
    CHECK(r.euler_characteristic == 5 - 7 + 3);
    CHECK(r.classification.find("non-manifold") != std::string::npos);
  }
  SECTION("two fans of one component meet at a vertex")
  {
    // Identify two far-apart vertices of a disk grid: one component, one vertex with two fans.
    auto disk = ReSy_test::grid_surface("disk", 6, 6);
    const std::uint32_t keep = 1 * 7 + 3, merge = 5 * 7 + 3; // interior nodes (1,3) and (5,3)
    for(auto& t : disk.triangles)
      for(auto& v : t)
        if(v == merge)
          v = keep;
    const auto r = ReSy::compute_topology_report(disk);
    CHECK(r.nonmanifold_vertices == 1);
    CHECK(r.nonmanifold_edges == 0);
    CHECK(r.euler_characteristic == 0); // as stored: one vertex fewer than the disk
    CHECK(r.orientable == Tristate::YES);
    CHECK(r.classification.find("disk after splitting 1 non-manifold vertices") != std::string::npos);
  }
  SECTION("two triangles touching at a vertex are two components")
  {
    ReSy::Triangle_soup soup;
    soup.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
    soup.triangles = {{0, 1, 2}, {0, 3, 4}};
    const auto r = ReSy::compute_topology_report(soup);
    CHECK(r.components == 2);
    CHECK(r.nonmanifold_vertices == 1);
    CHECK(r.classification == "2 components: 2 x disk");
  }
}

TEST_CASE("compute_topology_report: degenerate faces are found by an exact collinearity test", "[unit]")
{
  ReSy::Triangle_soup soup;
  // 0.1 + 0.2 is not 0.3 in doubles; only exactly collinear points count.
  soup.points = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {0, 1, 0}, {0.1, 0.2, 0.3}};
  soup.triangles = {{0, 1, 2}, {0, 1, 3}, {0, 4, 1}};
  const auto r = ReSy::compute_topology_report(soup);
  CHECK(r.degenerate_faces == 1);
}

TEST_CASE("compute_topology_report: several components are reported one by one", "[unit][nonorientable]")
{
  auto a = ReSy_test::grid_surface("torus", 6, 5);
  const auto b = ReSy_test::grid_surface("klein", 8, 6);
  const auto offset = static_cast<std::uint32_t>(a.points.size());
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  for(auto t : b.triangles)
    a.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  a.points.push_back({9, 9, 9}); // unreferenced
  const auto r = ReSy::compute_topology_report(a);
  CHECK(r.components == 2);
  CHECK(r.orientable == Tristate::NO);
  CHECK(r.unreferenced_vertices == 1);
  CHECK(r.euler_characteristic == 0);
  CHECK(r.classification == "2 components: 1 x Klein bottle, 1 x torus");
}

TEST_CASE("classify_surface: textbook names and impossible numbers", "[unit]")
{
  CHECK(ReSy::classify_surface(2, true, 0) == "sphere");
  CHECK(ReSy::classify_surface(-2, true, 0) == "genus-2 surface");
  CHECK(ReSy::classify_surface(-1, false, 1) == "non-orientable genus 2 with 1 boundary loop");
  CHECK(ReSy::classify_surface(-1, false, 0) == "non-orientable genus 3");
  CHECK(ReSy::classify_surface(1, true, 0) == "invalid");
  CHECK(ReSy::classify_surface(2, false, 0) == "invalid");
}
