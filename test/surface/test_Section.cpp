// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/surface/Section.h>

#include <ReSy/surface/Topology_report.h>

#include "hand_made.h"
#include "test_data.h"

#include <catch2/catch.hpp>

namespace {

// The seam is a Z2 cocycle: around every interior vertex the number of seam edges is even.
void check_even_seam_count_at_interior_vertices(const ReSy::Soup_connectivity& c, const ReSy::Section& section)
{
  std::vector<int> seams(c.soup().points.size(), 0), boundary(c.soup().points.size(), 0);
  for(std::uint32_t e = 0; e < c.number_of_edges(); ++e) {
    const auto [a, b] = c.edge_vertices(e);
    if(section.is_seam_edge(c, e)) {
      ++seams[a];
      ++seams[b];
    }
    if(c.is_boundary_edge(e)) {
      ++boundary[a];
      ++boundary[b];
    }
  }
  for(std::size_t v = 0; v < seams.size(); ++v)
    if(boundary[v] == 0)
      CHECK(seams[v] % 2 == 0);
}

} // namespace

TEST_CASE("Section: every interior vertex has an even number of seam edges", "[unit][nonorientable]")
{
  for(const char* kind : {"klein", "mobius", "torus"})
    for(std::uint32_t seed = 1; seed <= 3; ++seed) {
      INFO(kind << " seed " << seed);
      const auto soup = ReSy_test::randomly_reversed(ReSy_test::grid_surface(kind, 10, 6), 0.45, seed);
      const ReSy::Soup_connectivity c(soup);
      check_even_seam_count_at_interior_vertices(c, ReSy::Section(soup.triangles.size()));
      ReSy::Section oriented;
      ReSy::orient_with_few_seams(c, oriented);
      check_even_seam_count_at_interior_vertices(c, oriented);
    }
}

TEST_CASE("orient_with_few_seams: an orientable mesh with random flips gets no seam", "[unit]")
{
  for(const char* kind : {"torus", "cylinder", "disk"})
    for(std::uint32_t seed = 1; seed <= 4; ++seed) {
      INFO(kind << " seed " << seed);
      const auto soup = ReSy_test::randomly_reversed(ReSy_test::grid_surface(kind, 14, 9), 0.4, seed);
      const ReSy::Soup_connectivity c(soup);
      ReSy::Section section;
      const auto report = ReSy::orient_with_few_seams(c, section);
      CHECK(report.seam_edges_before > 0);
      CHECK(report.seam_edges_after == 0);
      // Writing the chosen copies gives a consistently stored mesh.
      CHECK(ReSy::compute_topology_report(section.applied_to(soup)).seam_edges == 0);
    }
  auto sphere = ReSy_test::randomly_reversed(ReSy_test::octahedron(), 0.5, 11);
  ReSy::Section section;
  CHECK(ReSy::orient_with_few_seams(ReSy::Soup_connectivity(sphere), section).seam_edges_after == 0);
}

TEST_CASE("orient_with_few_seams: a Klein bottle keeps a short seam that cannot vanish", "[unit][nonorientable]")
{
  // The grid's u-direction loops reverse orientation; a seam must cut each of them, and the
  // identification column (nv edges) is one valid seam. The result must be nonzero and short.
  const int nu = 24, nv = 12;
  const auto soup = ReSy_test::randomly_reversed(ReSy_test::grid_surface("klein", nu, nv), 0.5, 5);
  const ReSy::Soup_connectivity c(soup);
  ReSy::Section section;
  const auto report = ReSy::orient_with_few_seams(c, section);
  CHECK(report.seam_edges_after > 0);
  CHECK(report.seam_edges_after <= static_cast<std::size_t>(2 * nv));
  CHECK(report.seam_edges_after < report.seam_edges_before);
  CHECK(report.seam_edges_after == section.number_of_seam_edges(c));
  // The oriented soup is the same surface (no vertex duplicated, topology unchanged).
  const auto before = ReSy::compute_topology_report(soup);
  const auto after = ReSy::compute_topology_report(section.applied_to(soup));
  CHECK(after.vertices == before.vertices);
  CHECK(after.classification == "Klein bottle");
  CHECK(after.seam_edges == report.seam_edges_after);
}

TEST_CASE("Section: flipping a region moves the seam by the region's boundary", "[unit][nonorientable]")
{
  const auto soup = ReSy_test::grid_surface("torus", 8, 8);
  const ReSy::Soup_connectivity c(soup);
  ReSy::Section section(soup.triangles.size());
  REQUIRE(section.number_of_seam_edges(c) == 0);
  // Two triangles of one grid quad form a disk whose boundary has 4 edges.
  section.flip(std::vector<std::uint32_t>{0, 1});
  CHECK(section.number_of_seam_edges(c) == 4);
  section.flip(std::vector<std::uint32_t>{0, 1});
  CHECK(section.number_of_seam_edges(c) == 0);
}
