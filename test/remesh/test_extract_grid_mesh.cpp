// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/remesh/extract_grid_mesh.h>

#include <ReSy/surface/Topology_report.h>

#include "param_test_support.h"
#include "remesh_test_support.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <iostream>

namespace {

void print(const std::string& name, const ReSy::Grid_mesh_report& r)
{
  std::cerr << name << ": pieces " << r.pieces << " glued " << r.glued_sides << " V " << r.vertices << " E " << r.edges << " F "
            << r.faces << " expected " << r.expected_faces_exact << " seams " << r.seam_edges << " chi "
            << r.output.topology.euler_characteristic << " " << r.output.topology.classification << " valences";
  for(std::size_t k = 0; k < r.output.interior_valence.size(); ++k)
    if(r.output.interior_valence[k] > 0)
      std::cerr << " " << k << ":" << r.output.interior_valence[k];
  std::cerr << " cones " << r.cones.size() << " s " << r.seconds << "\n";
}

bool is_box(long quads)
{
  for(long a = 1; a < 8; ++a)
    for(long b = a; b < 8; ++b)
      for(long c = b; c < 8; ++c)
        if(a * b + b * c + c * a == quads)
          return true;
  return false;
}

} // namespace

TEST_CASE("extract_grid_mesh: flat Klein bottle 5.3 x 3.7 at h = 1 gives 20 quads on 20 vertices, none irregular", "[unit][remesh][nonorientable]")
{
  for(std::uint32_t seed : {10u, 11u, 12u}) {
    INFO("seed " << seed);
    remesh_test::Counts first;
    for(double reversed : {0., 0.45}) {
      const remesh_test::Mapped m = remesh_test::map_quotient(param_test::flat_klein(8, 6, 5.3, 3.7, 0.5, reversed, seed), 1.);
      ReSy::Grid_mesh_report r;
      const ReSy::Polygon_soup out = remesh_test::extract(m, r);
      print("klein seed " + std::to_string(seed), r);
      remesh_test::check_closed_identities(r, 0);
      CHECK(r.faces == 20);
      CHECK(r.vertices == 20);
      CHECK(r.output.interior_valence.size() == 5);
      CHECK(r.output.interior_valence[4] == 20);
      CHECK(r.cones.empty());
      CHECK(r.output.topology.orientable == ReSy::Tristate::NO);
      CHECK(r.output.topology.classification == "Klein bottle");
      // a quad mesh of a Klein bottle cannot be consistently ordered: the soup has a seam as stored
      CHECK(r.seam_edges > 0);
      CHECK(out.polygon_origin.size() == out.polygons.size());
      // the stored orders of the input change no count
      if(reversed == 0.)
        first = remesh_test::counts_of(r);
      CHECK(remesh_test::counts_of(r) == first);
    }
  }
}

TEST_CASE("extract_grid_mesh: hemicube RP2 gives a box ab + bc + ca with one more vertex and 4 valence-3 cones", "[unit][remesh][nonorientable]")
{
  for(double per_side : {2.6, 3.4})
    for(std::uint32_t seed : {0u, 1u, 2u}) {
      remesh_test::Counts first;
      for(double reversed : {0., 0.45}) {
        INFO("target " << per_side << " per side, seed " << seed << ", reversed " << reversed);
        const remesh_test::Mapped m = remesh_test::map_quotient(param_test::hemicube_rp2(4, 0.35, reversed, seed), per_side / 4);
        ReSy::Grid_mesh_report r;
        remesh_test::extract(m, r);
        print("hemicube " + std::to_string(per_side), r);
        remesh_test::check_closed_identities(r, 1);
        CHECK(is_box(static_cast<long>(r.faces)));
        CHECK(r.vertices == r.faces + 1);
        CHECK(r.faces == static_cast<std::size_t>(m.map.report.grid_cells));
        CHECK(r.vertices == m.map.report.grid_points);
        REQUIRE(r.cones.size() == 4);
        for(const auto& cone : r.cones) {
          CHECK(cone.index_numerator == 1);
          CHECK(cone.valence == 3);
        }
        CHECK(r.output.interior_valence[3] == 4);
        CHECK(r.output.topology.classification == "projective plane");
        CHECK(r.seam_edges > 0);
        if(reversed == 0.)
          first = remesh_test::counts_of(r);
        CHECK(remesh_test::counts_of(r) == first);
      }
    }
}

TEST_CASE("extract_grid_mesh: flip-free phase-1 maps give closed pure quad meshes with the Euler identities", "[unit][remesh][nonorientable]")
{
  for(const char* name : {"klein-figure8", "torus", "genus"}) {
    INFO(name);
    const remesh_test::Mapped m = remesh_test::map_shape(ReSy_test::randomly_reversed(param_test::shape(name, 20), 0.45, 5), 4);
    REQUIRE(m.map.report.flipped_triangles == 0);
    ReSy::Grid_mesh_report r;
    remesh_test::extract(m, r);
    print(name, r);
    const long chi = m.field_surface->euler_characteristic();
    remesh_test::check_closed_identities(r, chi);
    CHECK(r.vertices == m.map.report.grid_points);
    CHECK(r.cones.size() == m.matchings.cones.size());
    const ReSy::Topology_report input = ReSy::compute_topology_report(*m.surface);
    CHECK(r.output.topology.orientable == input.orientable);
    CHECK(r.output.topology.classification == input.classification);
  }
}
