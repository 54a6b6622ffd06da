// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/repair/diagnose_welding.h>
#include <ReSy/repair/repair_triangle_soup.h>

#include "test_data.h"

#include <catch2/catch.hpp>

#include <memory>
#include <set>
#include <vector>

namespace {

std::shared_ptr<const ReSy::Surface> surface_of(const ReSy::Triangle_soup& soup)
{
  std::shared_ptr<const ReSy::Surface> surface;
  REQUIRE(ReSy::make_surface(soup, surface) == ReSy::Error_code::OK);
  return surface;
}

/// every triangle with its own copies of its points; the k-th copy of a point moved by k x `jitter`
ReSy::Triangle_soup unwelded(const ReSy::Triangle_soup& soup, double jitter)
{
  ReSy::Triangle_soup out;
  std::vector<int> copies(soup.points.size(), 0);
  for(const auto& t : soup.triangles) {
    const auto base = static_cast<std::uint32_t>(out.points.size());
    for(auto v : t) {
      auto p = soup.points[v];
      p[0] += jitter * copies[v]++;
      out.points.push_back(p);
    }
    out.triangles.push_back({base, base + 1, base + 2});
  }
  return out;
}

/// the number of distinct positions of the points that triangles use
std::size_t distinct_positions(const ReSy::Triangle_soup& soup)
{
  std::set<ReSy::Point_3d> positions;
  for(const auto& t : soup.triangles)
    for(auto v : t)
      positions.insert(soup.points[v]);
  return positions.size();
}

} // namespace

TEST_CASE("diagnose_welding: a soup of separate triangles looks unwelded, and the suggested weld restores it", "[unit]")
{
  const ReSy::Triangle_soup torus = ReSy_test::grid_surface("torus", 8, 6);
  const auto d = ReSy::diagnose_welding(*surface_of(unwelded(torus, 0.)));
  CHECK(d.boundary_vertices == 3 * torus.triangles.size());
  CHECK(d.boundary_vertices == d.used_vertices);
  // each grid point has 6 copies: all but one per point merge
  CHECK(d.coincident_boundary_points == d.boundary_vertices - distinct_positions(torus));
  CHECK(d.looks_unwelded);
  CHECK(d.suggestion == "resy repair");
  // the repair the suggestion names gives back the torus
  ReSy::Triangle_soup soup = unwelded(torus, 0.);
  ReSy::Repair_report report;
  REQUIRE(ReSy::repair_triangle_soup(soup, report) == ReSy::Error_code::OK);
  CHECK(report.after.classification == "torus");
}

TEST_CASE("diagnose_welding: nearly coincident copies ask for a weld tolerance", "[unit]")
{
  // (a torus: the figure-8 Klein bottle immersion has distinct vertices at one position on its double curve)
  const ReSy::Triangle_soup torus = ReSy_test::grid_surface("torus", 8, 6);
  const auto d = ReSy::diagnose_welding(*surface_of(unwelded(torus, 1e-9)));
  CHECK(d.coincident_boundary_points == 0);
  CHECK(d.close_boundary_points == d.boundary_vertices - distinct_positions(torus));
  CHECK(d.looks_unwelded);
  CHECK(d.suggestion == "resy repair --weld-tolerance 1e-06");
}

TEST_CASE("diagnose_welding: honest surfaces are not suspected", "[unit][nonorientable]")
{
  for(const std::string kind : {"disk", "cylinder", "mobius", "torus", "klein"}) {
    INFO(kind);
    const auto d = ReSy::diagnose_welding(*surface_of(ReSy_test::grid_surface(kind, 10, 7)));
    CHECK(d.coincident_boundary_points == 0);
    CHECK(d.close_boundary_points == 0);
    CHECK_FALSE(d.looks_unwelded);
    CHECK(d.suggestion.empty());
  }
}
