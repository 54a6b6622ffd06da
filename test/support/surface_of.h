// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TEST_SUPPORT_SURFACE_OF_H
#define RESY_TEST_SUPPORT_SURFACE_OF_H

#include <ReSy/surface/Surface.h>

#include <catch2/catch.hpp>

#include <memory>

namespace ReSy_test {

/// the one surface value of `soup` (default requirements); the test fails if it cannot be built
inline std::shared_ptr<const ReSy::Surface> surface_of(const ReSy::Triangle_soup& soup)
{
  std::shared_ptr<const ReSy::Surface> surface;
  ReSy::Error_detail detail;
  const ReSy::Error_code code = ReSy::make_surface(soup, surface, ReSy::Surface_requirements(), &detail);
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  return surface;
}

} // namespace ReSy_test

#endif // RESY_TEST_SUPPORT_SURFACE_OF_H
