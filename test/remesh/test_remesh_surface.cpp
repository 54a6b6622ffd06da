// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/remesh/remesh_surface.h>

#include <ReSy/field/solve_reflection_field.h>

#include "param_test_support.h"
#include "remesh_test_support.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <iostream>

TEST_CASE("remesh_surface: flip-free phase-1 shapes end to end - topology kept, Hausdorff below half the edge length",
          "[unit][remesh][nonorientable]")
{
  for(const char* name : {"klein-figure8", "torus", "genus"}) {
    INFO(name);
    std::shared_ptr<const ReSy::Field_surface> surface;
    REQUIRE(ReSy::make_field_surface(ReSy_test::randomly_reversed(param_test::shape(name, 20), 0.45, 9), surface) ==
            ReSy::Error_code::OK);
    ReSy::Field_options field_options;
    ReSy::Reflection_field field;
    ReSy::Field_report field_report;
    REQUIRE(ReSy::compute_smoothest_field(surface, field_options, field, field_report) == ReSy::Error_code::OK);
    ReSy::Polygon_soup out;
    ReSy::Seamless_map map;
    ReSy::Remesh_report r;
    ReSy::Error_detail detail;
    const ReSy::Error_code code = ReSy::remesh_surface(*surface, field, ReSy::Remesh_options(), out, map, r, &detail);
    INFO(detail.message);
    REQUIRE(code == ReSy::Error_code::OK);
    std::cerr << name << ": " << r.mesh.faces << " quads, edge " << r.target_edge_length << ", Hausdorff "
              << r.distance.max_distance << " (mean " << r.distance.mean_distance << ", " << r.distance.samples
              << " samples), s " << r.seconds << "\n";
    remesh_test::check_closed_identities(r.mesh, surface->euler_characteristic());
    CHECK(r.target_edge_length == Approx(1. / map.scale));
    CHECK(r.distance.samples > 0);
    CHECK(r.distance.max_distance < 0.5 * r.target_edge_length);
    CHECK(out.polygons.size() == r.mesh.faces);
    CHECK(r.mesh.inverted_faces == 0);
  }
}

TEST_CASE("remesh_surface: surfaces with boundary are refused by the parameterization, with a message",
          "[unit][remesh][nonorientable]")
{
  std::shared_ptr<const ReSy::Field_surface> surface;
  REQUIRE(ReSy::make_field_surface(param_test::shape("mobius", 10), surface) == ReSy::Error_code::OK);
  ReSy::Field_options field_options;
  ReSy::Reflection_field field;
  ReSy::Field_report field_report;
  REQUIRE(ReSy::compute_smoothest_field(surface, field_options, field, field_report) == ReSy::Error_code::OK);
  ReSy::Polygon_soup out;
  ReSy::Seamless_map map;
  ReSy::Remesh_report r;
  ReSy::Error_detail detail;
  CHECK(ReSy::remesh_surface(*surface, field, ReSy::Remesh_options(), out, map, r, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("boundary") != std::string::npos);
  CHECK(out.polygons.empty());
}
