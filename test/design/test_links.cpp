// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/design/links.h>

#include <ReSy/shapes/generate_shape.h>

#include "design_test_support.h"

#include <catch2/catch.hpp>

#include <cmath>

namespace {

using design_test::pi;

std::vector<ReSy::Point_3d> circle(const ReSy::Point_3d& c, const ReSy::Point_3d& e1, const ReSy::Point_3d& e2,
                                   double r, int n)
{
  std::vector<ReSy::Point_3d> out;
  for(int k = 0; k < n; ++k) {
    const double t = 2. * pi * k / n;
    out.push_back({c[0] + r * (std::cos(t) * e1[0] + std::sin(t) * e2[0]),
                   c[1] + r * (std::cos(t) * e1[1] + std::sin(t) * e2[1]),
                   c[2] + r * (std::cos(t) * e1[2] + std::sin(t) * e2[2])});
  }
  return out;
}

ReSy::Link_component torus_component()
{
  ReSy::Link_component c;
  c.name = "torus";
  c.soup = design_test::shape_soup("torus", 16);
  REQUIRE(ReSy::shape_core_curve("torus", ReSy::Shape_options(), 128, c.core) == ReSy::Error_code::OK);
  return c;
}

} // namespace

TEST_CASE("gauss_linking_integral: Hopf link 1, separated circles 0, torus link T(2,4) 2", "[design][unit]")
{
  const ReSy::Point_3d o{0., 0., 0.}, x{1., 0., 0.}, y{0., 1., 0.}, z{0., 0., 1.};
  const auto a = circle(o, x, y, 1., 100);
  CHECK(std::abs(std::abs(ReSy::gauss_linking_integral(a, circle(x, x, z, 1., 90))) - 1.) < 1e-9);
  CHECK(std::abs(ReSy::gauss_linking_integral(a, circle({3., 0., 0.}, x, z, 1., 90))) < 1e-9);
  // reversing one curve reverses the sign
  auto b = circle(x, x, z, 1., 90);
  const double forward = ReSy::gauss_linking_integral(a, b);
  std::reverse(b.begin(), b.end());
  CHECK(std::abs(ReSy::gauss_linking_integral(a, b) + forward) < 1e-9);
  // two (1,2) curves on a torus
  auto torus_curve = [](double phase) {
    std::vector<ReSy::Point_3d> c;
    for(int k = 0; k < 200; ++k) {
      const double t = 2. * pi * k / 200;
      c.push_back({(2. + std::cos(2. * t + phase)) * std::cos(t), (2. + std::cos(2. * t + phase)) * std::sin(t),
                   std::sin(2. * t + phase)});
    }
    return c;
  };
  CHECK(std::abs(std::abs(ReSy::gauss_linking_integral(torus_curve(0.), torus_curve(pi))) - 2.) < 1e-9);
}

TEST_CASE("assemble_link: Hopf-linked tori have linking number 1, separated ones 0, and they do not meet",
          "[design][unit]")
{
  // The second torus turned into the xz plane and moved by R = 1: its core meets the first one's disk once.
  std::vector<ReSy::Link_component> hopf = {torus_component(), torus_component()};
  hopf[1].transform.rotation_degrees = {90., 0., 0.};
  hopf[1].transform.translation = {1., 0., 0.};
  ReSy::Triangle_soup scene;
  ReSy::Link_report report;
  REQUIRE(ReSy::assemble_link(hopf, scene, report) == ReSy::Error_code::OK);
  REQUIRE(report.linking_numbers.size() == 1);
  CHECK(std::abs(report.linking_numbers[0].linking_number) == 1);
  CHECK(report.linking_numbers[0].residual < 1e-6);
  CHECK(report.self_intersecting_pairs == 0);
  CHECK(report.topology.components == 2);
  CHECK(report.topology.euler_characteristic == 0);
  CHECK(scene.triangles.size() == 2 * hopf[0].soup.triangles.size());

  hopf[1].transform.translation = {4., 0., 0.};
  REQUIRE(ReSy::assemble_link(hopf, scene, report) == ReSy::Error_code::OK);
  CHECK(report.linking_numbers[0].linking_number == 0);
  CHECK(report.self_intersecting_pairs == 0);

  // overlapping tori meet: pairs between components
  hopf[1].transform.translation = {0.2, 0., 0.};
  hopf[1].transform.rotation_degrees = {0., 0., 0.};
  REQUIRE(ReSy::assemble_link(hopf, scene, report) == ReSy::Error_code::OK);
  CHECK(report.pairs_between_components > 0);
}

TEST_CASE("assemble_link: a knotted tube along the (2,3) torus knot links a circle through its hole twice",
          "[design][unit]")
{
  ReSy::Link_component knot;
  knot.name = "trefoil";
  ReSy::Shape_options options;
  options.resolution = 16;
  ReSy::Shape_info info;
  REQUIRE(ReSy::generate_shape("torus-knot", knot.soup, info, options) == ReSy::Error_code::OK);
  REQUIRE(ReSy::shape_core_curve("torus-knot", options, 512, knot.core) == ReSy::Error_code::OK);
  ReSy::Link_component ring = torus_component();
  // a ring in the xz plane through the knot's central hole (the knot winds p = 2 times around the z axis)
  ring.transform.rotation_degrees = {90., 0., 0.};
  ring.transform.scale = 4.;
  ring.transform.translation = {-4., 0., 0.};
  ReSy::Triangle_soup scene;
  ReSy::Link_report report;
  REQUIRE(ReSy::assemble_link({knot, ring}, scene, report) == ReSy::Error_code::OK);
  REQUIRE(report.linking_numbers.size() == 1);
  CHECK(std::abs(report.linking_numbers[0].linking_number) == 2);
  CHECK(report.linking_numbers[0].residual < 1e-6);
}

TEST_CASE("assemble_link and shape_core_curve: refusals", "[design][unit]")
{
  ReSy::Triangle_soup scene;
  ReSy::Link_report report;
  CHECK(ReSy::assemble_link({}, scene, report) == ReSy::Error_code::ERROR_EMPTY_MESH);
  std::vector<ReSy::Link_component> one = {torus_component()};
  one[0].transform.scale = 0.;
  CHECK(ReSy::assemble_link(one, scene, report) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  std::vector<ReSy::Point_3d> core;
  CHECK(ReSy::shape_core_curve("klein-bottle", ReSy::Shape_options(), 10, core) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(ReSy::shape_core_curve("torus", ReSy::Shape_options(), 2, core) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
}
