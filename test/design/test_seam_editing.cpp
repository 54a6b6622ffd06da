// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/design/seam_editing.h>

#include <ReSy/design/self_intersection_control.h>
#include <ReSy/surface/Section.h>
#include <ReSy/surface/Surface.h>
#include <ReSy/surface/Topology_report.h>

#include "design_test_support.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <random>

TEST_CASE("flip_region: the seam as stored changes exactly on the region's boundary, the topology not at all",
          "[design][unit][nonorientable]")
{
  const ReSy::Triangle_soup soup = ReSy_test::randomly_reversed(design_test::shape_soup("klein-figure8", 10), 0.3, 5);
  const auto surface = ReSy_test::surface_of(soup);
  const ReSy::Soup_connectivity& c = surface->connectivity();
  std::mt19937 random(3);
  std::vector<std::uint32_t> region;
  std::vector<std::uint8_t> in(surface->number_of_faces(), 0);
  for(std::uint32_t f = 0; f < surface->number_of_faces(); ++f)
    if(random() % 3 == 0) {
      region.push_back(f);
      in[f] = 1;
    }
  ReSy::Triangle_soup edited;
  ReSy::Seam_edit_report report;
  REQUIRE(ReSy::flip_region(*surface, region, edited, report) == ReSy::Error_code::OK);
  const auto after = ReSy_test::surface_of(edited);
  std::size_t changed = 0, boundary = 0;
  for(std::uint32_t e = 0; e < c.number_of_edges(); ++e) {
    if(c.edge_degree(e) != 2)
      continue;
    const bool on_boundary = in[c.sides_begin(e)[0] / 3] != in[c.sides_begin(e)[1] / 3];
    // the same edge numbering: the edge table depends on the vertex pairs only
    const bool flipped = c.is_seam_as_stored(e) != after->connectivity().is_seam_as_stored(e);
    CHECK(flipped == on_boundary);
    changed += flipped;
    boundary += on_boundary;
  }
  CHECK(changed == boundary);
  CHECK(report.region_boundary_edges == boundary);
  const auto t0 = ReSy::compute_topology_report(*surface), t1 = ReSy::compute_topology_report(*after);
  CHECK(t0.euler_characteristic == t1.euler_characteristic);
  CHECK(t0.orientable == t1.orientable);
  CHECK(t0.classification == t1.classification);
  CHECK(report.seam_edges_after == t1.seam_edges);
  CHECK(ReSy::flip_region(*surface, {0, 0}, edited, report) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(ReSy::flip_region(*surface, {static_cast<std::uint32_t>(surface->number_of_faces())}, edited, report) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
}

TEST_CASE("faces_on_side: the sides of a separating loop", "[design][unit]")
{
  const int n = 8;
  const auto sphere = ReSy_test::surface_of(design_test::shape_soup("sphere", n));
  const auto loop = design_test::sphere_latitude(*sphere, n, 2);
  std::vector<std::uint32_t> a, b;
  REQUIRE(ReSy::faces_on_side(*sphere, loop, false, a) == ReSy::Error_code::OK);
  REQUIRE(ReSy::faces_on_side(*sphere, loop, true, b) == ReSy::Error_code::OK);
  CHECK(a.size() + b.size() == sphere->number_of_faces());
  CHECK(a.size() == 2u * (2 * n) * 2 - 2 * n); // two rows of the 2n-column grid around the pole, the first row of fans
  // flipping side a makes the loop the seam as stored
  ReSy::Triangle_soup edited;
  ReSy::Seam_edit_report report;
  REQUIRE(ReSy::flip_region(*sphere, a, edited, report) == ReSy::Error_code::OK);
  CHECK(report.seam_edges_after == loop.vertices.size());
}

TEST_CASE("section_avoiding: no seam inside orientable regions; a one-sided neighbourhood keeps one",
          "[design][unit][nonorientable]")
{
  const auto klein =
      ReSy_test::surface_of(ReSy_test::randomly_reversed(design_test::shape_soup("klein-figure8", 12), 0.5, 9));
  // a disk: the triangles around one vertex and two more rings
  std::vector<std::uint8_t> disk(klein->number_of_faces(), 0);
  for(std::uint32_t f = 0; f < klein->number_of_faces(); ++f)
    for(auto v : klein->triangles()[f])
      if(v == 40)
        disk[f] = 1;
  ReSy::Section section;
  CHECK(ReSy::section_avoiding(*klein, disk, section) == 0);
  const auto& c = klein->connectivity();
  for(std::uint32_t e = 0; e < c.number_of_edges(); ++e)
    if(c.edge_degree(e) == 2 && disk[c.sides_begin(e)[0] / 3] && disk[c.sides_begin(e)[1] / 3])
      CHECK_FALSE(section.is_seam_edge(c, e));
  CHECK(section.number_of_seam_edges(c) > 0); // a Klein bottle keeps a seam somewhere
  // the whole torus is orientable: no seam at all
  const auto torus = ReSy_test::surface_of(ReSy_test::randomly_reversed(design_test::shape_soup("torus", 8), 0.5, 2));
  CHECK(ReSy::section_avoiding(*torus, std::vector<std::uint8_t>(torus->number_of_faces(), 1), section) == 0);
  CHECK(section.number_of_seam_edges(torus->connectivity()) == 0);
  // the whole Klein bottle cannot be avoided
  CHECK(ReSy::section_avoiding(*klein, std::vector<std::uint8_t>(klein->number_of_faces(), 1), section) > 0);
}
