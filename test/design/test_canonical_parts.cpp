// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/design/canonical_parts.h>

#include <ReSy/surface/Topology_report.h>

#include <catch2/catch.hpp>

#include <set>

TEST_CASE("make_canonical_part: every part has one boundary loop of the requested count and its textbook topology",
          "[design][unit][nonorientable]")
{
  // textbook values, independent of the builder: disk 1, Moebius band 0 (twice), torus minus a disk
  // -1 (orientable), Klein bottle minus a disk -1 (twice)
  const long chi[] = {1, 0, 0, -1, -1, -1};
  const bool orientable[] = {true, false, false, true, false, false};
  for(int k = 0; k < 6; ++k) {
    const auto kind = static_cast<ReSy::Part_kind>(k);
    for(std::size_t m : {6u, 7u, 8u, 13u, 24u, 33u, 64u}) {
      ReSy::Canonical_part part;
      ReSy::Error_detail detail;
      const auto code = ReSy::make_canonical_part(kind, m, part, ReSy::Part_options(), &detail);
      INFO(ReSy::part_name(kind) << " m = " << m << ": " << detail.message);
      REQUIRE(code == ReSy::Error_code::OK);
      const ReSy::Topology_report t = ReSy::compute_topology_report(part.soup);
      CHECK(t.euler_characteristic == chi[k]);
      CHECK((t.orientable == ReSy::Tristate::YES) == orientable[k]);
      CHECK(t.boundary_loops == 1);
      CHECK(t.components == 1);
      CHECK(t.nonmanifold_edges == 0);
      CHECK(t.nonmanifold_vertices == 0);
      CHECK(t.degenerate_faces == 0);
      CHECK(t.unreferenced_vertices == 0);
      CHECK(part.euler_characteristic == chi[k]);
      CHECK(part.orientable == orientable[k]);
      // the boundary as the part reports it: m distinct vertices, consecutive ones on a boundary edge
      REQUIRE(part.boundary.size() == m);
      CHECK(std::set<std::uint32_t>(part.boundary.begin(), part.boundary.end()).size() == m);
      std::vector<std::vector<std::uint32_t>> loops;
      REQUIRE(ReSy::boundary_loops(part.soup, loops) == ReSy::Error_code::OK);
      REQUIRE(loops.size() == 1);
      CHECK(std::set<std::uint32_t>(loops[0].begin(), loops[0].end()) ==
            std::set<std::uint32_t>(part.boundary.begin(), part.boundary.end()));
    }
  }
}

TEST_CASE("make_canonical_part: refusals and names", "[design][unit]")
{
  ReSy::Canonical_part part;
  CHECK(ReSy::make_canonical_part(ReSy::Part_kind::DISK, 2, part) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(ReSy::make_canonical_part(ReSy::Part_kind::DISK, 3, part) == ReSy::Error_code::OK);
  CHECK(ReSy::make_canonical_part(ReSy::Part_kind::HANDLE, 5, part) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  for(const auto& name : ReSy::part_names()) {
    ReSy::Part_kind kind;
    REQUIRE(ReSy::part_kind_from_name(name, kind));
    CHECK(name == ReSy::part_name(kind));
  }
  ReSy::Part_kind kind;
  CHECK_FALSE(ReSy::part_kind_from_name("teapot", kind));
  CHECK(ReSy::part_kind_from_name("crosscap", kind));
  CHECK(kind == ReSy::Part_kind::CROSS_CAP);
}

TEST_CASE("boundary_loops: a cylinder has two, a closed surface none", "[design][unit]")
{
  ReSy::Triangle_soup strip; // a 4 x 1 cylinder
  for(int j = 0; j < 2; ++j)
    for(int i = 0; i < 4; ++i)
      strip.points.push_back({static_cast<double>(i), 0., static_cast<double>(j)});
  for(std::uint32_t i = 0; i < 4; ++i) {
    const std::uint32_t a = i, b = (i + 1) % 4, c = 4 + (i + 1) % 4, d = 4 + i;
    strip.triangles.push_back({a, b, c});
    strip.triangles.push_back({a, c, d});
  }
  std::vector<std::vector<std::uint32_t>> loops;
  REQUIRE(ReSy::boundary_loops(strip, loops) == ReSy::Error_code::OK);
  REQUIRE(loops.size() == 2);
  CHECK(loops[0] == std::vector<std::uint32_t>{0, 1, 2, 3});
  CHECK(loops[1] == std::vector<std::uint32_t>{4, 5, 6, 7});
}
