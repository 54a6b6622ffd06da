// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/remesh/surface_distance.h>

#include <catch2/catch.hpp>

#include <cmath>

namespace {

ReSy::Triangle_soup square(double size, double z)
{
  ReSy::Triangle_soup s;
  s.points = {{0., 0., z}, {size, 0., z}, {size, size, z}, {0., size, z}};
  s.triangles = {{0, 1, 2}, {0, 2, 3}};
  return s;
}

} // namespace

TEST_CASE("one_sided_hausdorff_distance: exact values on planar cases", "[unit][remesh]")
{
  ReSy::Surface_distance_report r;
  ReSy::Surface_distance_options options;
  options.spacing = 0.05;
  // parallel squares 0.3 apart: every sample is 0.3 from the other square
  REQUIRE(ReSy::one_sided_hausdorff_distance(square(1., 0.), square(1., 0.3), options, r) == ReSy::Error_code::OK);
  CHECK(r.max_distance == Approx(0.3).epsilon(1e-12));
  CHECK(r.mean_distance == Approx(0.3).epsilon(1e-12));
  CHECK(r.samples >= 2 * 21 * 22 / 2);
  // the unit square lies inside [0,2]^2: distance 0 one way, the far corner sqrt(2) the other way
  REQUIRE(ReSy::one_sided_hausdorff_distance(square(1., 0.), square(2., 0.), options, r) == ReSy::Error_code::OK);
  CHECK(r.max_distance == Approx(0.).margin(1e-12));
  REQUIRE(ReSy::one_sided_hausdorff_distance(square(2., 0.), square(1., 0.), options, r) == ReSy::Error_code::OK);
  CHECK(r.max_distance == Approx(std::sqrt(2.)).epsilon(1e-12));
  // default spacing: a tenth of the mean edge length
  REQUIRE(ReSy::one_sided_hausdorff_distance(square(1., 0.), square(1., 0.3), ReSy::Surface_distance_options(), r) ==
          ReSy::Error_code::OK);
  CHECK(r.spacing > 0.);
  CHECK(r.spacing < 0.2);
}

TEST_CASE("one_sided_hausdorff_distance: refusals", "[unit][remesh]")
{
  ReSy::Surface_distance_report r;
  ReSy::Triangle_soup empty;
  CHECK(ReSy::one_sided_hausdorff_distance(empty, square(1., 0.), ReSy::Surface_distance_options(), r) ==
        ReSy::Error_code::ERROR_EMPTY_MESH);
  CHECK(ReSy::one_sided_hausdorff_distance(square(1., 0.), empty, ReSy::Surface_distance_options(), r) ==
        ReSy::Error_code::ERROR_EMPTY_MESH);
  ReSy::Surface_distance_options options;
  options.spacing = -1.;
  CHECK(ReSy::one_sided_hausdorff_distance(square(1., 0.), square(1., 0.), options, r) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
}
