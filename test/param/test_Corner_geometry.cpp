// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/param/Corner_geometry.h>

#include "param_test_support.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <cmath>

TEST_CASE("Corner_geometry: the embedded geometry - isometric gluing checked - face frames as Field_surface's",
          "[unit][param]")
{
  const auto soup = ReSy_test::randomly_reversed(ReSy_test::grid_surface("klein", 6, 5), 0.5, 3);
  std::shared_ptr<const ReSy::Field_surface> field_surface;
  REQUIRE(ReSy::make_field_surface(soup, field_surface) == ReSy::Error_code::OK);
  const ReSy::Surface& surface = field_surface->surface();
  const ReSy::Corner_geometry geometry = ReSy::corner_geometry(surface);
  REQUIRE(geometry.corners.size() == surface.number_of_faces());
  CHECK(ReSy::check_corner_geometry(surface, geometry) == ReSy::Error_code::OK);
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f)
    for(double angle : {0., 0.7, 2.5}) {
      const auto a = ReSy::face_frame_direction(geometry, f, angle);
      const auto b = field_surface->face_direction(f, angle);
      for(int d = 0; d < 3; ++d)
        CHECK(a[d] == Approx(b[d]).margin(1e-12));
    }
  // quotient models glue isometrically
  const param_test::Quotient_surface rp2 = param_test::hemicube_rp2(4, 0.35, 0.45, 0);
  CHECK(ReSy::check_corner_geometry(*param_test::surface_of(rp2), rp2.geometry) == ReSy::Error_code::OK);
  // failures
  ReSy::Corner_geometry bad = geometry;
  bad.corners.pop_back();
  ReSy::Error_detail detail;
  CHECK(ReSy::check_corner_geometry(surface, bad, 1e-9, &detail) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  bad = geometry;
  bad.corners[2][1][2] = std::nan("");
  CHECK(ReSy::check_corner_geometry(surface, bad, 1e-9, &detail) == ReSy::Error_code::ERROR_NON_FINITE_COORDINATE);
  bad = geometry;
  bad.corners[2][1][2] += 0.1;
  CHECK(ReSy::check_corner_geometry(surface, bad, 1e-9, &detail) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("length") != std::string::npos);
}
