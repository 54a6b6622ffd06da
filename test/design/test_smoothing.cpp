// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/design/smoothing.h>

#include <ReSy/design/self_intersection_control.h>
#include <ReSy/surface/Section.h>
#include <ReSy/surface/Surface.h>
#include <ReSy/surface/Topology_report.h>
#include <ReSy/surface/self_intersections.h>

#include "design_test_support.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <cmath>

namespace {

using namespace design_test;

double max_difference(const std::vector<ReSy::Point_3d>& a, const std::vector<ReSy::Point_3d>& b)
{
  double d = 0.;
  for(std::size_t v = 0; v < a.size(); ++v)
    for(int k = 0; k < 3; ++k)
      d = std::max(d, std::abs(a[v][k] - b[v][k]));
  return d;
}

std::vector<std::vector<ReSy::Point_3d>> smooth(const ReSy::Surface& surface, const ReSy::Smoothing_options& options,
                                                ReSy::Smoothing_report* out = nullptr)
{
  std::vector<std::vector<ReSy::Point_3d>> frames;
  ReSy::Smoothing_report report;
  ReSy::Error_detail detail;
  const auto code =
      ReSy::smooth_surface(surface, ReSy::Section(surface.number_of_faces()), options, frames, report, &detail);
  INFO(detail.message);
  REQUIRE(code == ReSy::Error_code::OK);
  if(out)
    *out = report;
  return frames;
}

} // namespace

TEST_CASE("smooth_surface: every frame keeps the connectivity, chi and orientability bit for bit",
          "[design][unit][nonorientable]")
{
  for(const char* shape : {"klein-figure8", "boy", "torus"}) {
    const ReSy::Triangle_soup soup = shape_soup(shape, 12);
    const auto surface = ReSy_test::surface_of(soup);
    const ReSy::Topology_report before = ReSy::compute_topology_report(*surface);
    ReSy::Smoothing_options options;
    options.frames = 4;
    options.tau = 1e-3;
    ReSy::Smoothing_report report;
    const auto frames = smooth(*surface, options, &report);
    REQUIRE(frames.size() == 5);
    CHECK(frames[0] == soup.points);
    for(std::size_t k = 1; k < frames.size(); ++k) {
      const ReSy::Topology_report t = ReSy::compute_topology_report(ReSy::Triangle_soup{frames[k], soup.triangles});
      INFO(shape << " frame " << k);
      CHECK(t.euler_characteristic == before.euler_characteristic);
      CHECK(t.orientable == before.orientable);
      CHECK(t.components == before.components);
      CHECK(t.seam_edges == before.seam_edges);
      CHECK(t.classification == before.classification);
      CHECK(max_difference(frames[k], frames[k - 1]) > 0.); // it moves
      // the per-frame count is phase 1's exact count
      CHECK(report.frames[k].self_intersecting_pairs ==
            static_cast<long>(
                ReSy::count_self_intersections(ReSy::Triangle_soup{frames[k], soup.triangles}).intersecting_pairs));
    }
  }
}

TEST_CASE("smooth_surface: orientation-free smoothing ignores the stored orders, the seam terms do not",
          "[design][unit][nonorientable]")
{
  const ReSy::Triangle_soup soup = shape_soup("klein-figure8", 12);
  const auto surface = ReSy_test::surface_of(soup);
  const auto reversed = ReSy_test::surface_of(ReSy_test::randomly_reversed(soup, 0.5, 11));
  for(auto weights : {ReSy::Smoothing_weights::UNIFORM, ReSy::Smoothing_weights::COTANGENT}) {
    ReSy::Smoothing_options options;
    options.frames = 3;
    options.weights = weights;
    options.tau = weights == ReSy::Smoothing_weights::UNIFORM ? 0.3 : 1e-3;
    options.count_self_intersections = false;
    const auto a = smooth(*surface, options), b = smooth(*reversed, options);
    CHECK(max_difference(a.back(), b.back()) <= 1e-12);
    for(auto term : {ReSy::Seam_term::REFLECT, ReSy::Seam_term::PRESSURE}) {
      options.seam_term = term;
      const auto c = smooth(*surface, options), d = smooth(*reversed, options);
      CHECK(max_difference(c.back(), d.back()) > 1e-6); // the seam moved, so does the result
      CHECK(max_difference(c.back(), a.back()) > 1e-6); // and the term does something
      options.seam_term = ReSy::Seam_term::NONE;
    }
  }
}

TEST_CASE(
    "smooth_surface: with control on klein-figure8 and 3 rings around its double curve, no frame has a pair outside",
    "[design][unit][nonorientable]")
{
  const ReSy::Triangle_soup soup = shape_soup("klein-figure8", 16);
  const auto surface = ReSy_test::surface_of(soup);
  ReSy::Smoothing_options options;
  options.frames = 8;
  options.tau = 4e-3;
  options.control = true;
  options.allowed = ReSy::faces_near_double_curve(*surface, 3);
  std::size_t allowed = 0;
  for(auto a : options.allowed)
    allowed += a;
  REQUIRE(allowed > 0);
  REQUIRE(allowed < surface->number_of_faces());
  ReSy::Smoothing_report report;
  const auto frames = smooth(*surface, options, &report);
  for(std::size_t k = 0; k < frames.size(); ++k) {
    // checked here from scratch, not by the smoother's report
    std::vector<ReSy::Face_pair> pairs;
    ReSy::find_intersecting_pairs(frames[k], soup.triangles, pairs);
    INFO("frame " << k);
    CHECK(ReSy::count_pairs_outside(pairs, options.allowed) == 0);
    CHECK(report.frames[k].pairs_outside_allowed == 0);
    CHECK(!pairs.empty()); // a Klein bottle in space always meets itself
  }
  // Without control the same smoothing leaves the allowed set (so the test can fail)
  options.control = false;
  ReSy::Smoothing_report free_report;
  smooth(*surface, options, &free_report);
  long outside = 0;
  for(const auto& f : free_report.frames)
    outside += f.pairs_outside_allowed;
  CHECK(outside > 0);
}

TEST_CASE("smooth_surface: refusals", "[design][unit]")
{
  const auto surface = ReSy_test::surface_of(shape_soup("torus", 8));
  std::vector<std::vector<ReSy::Point_3d>> frames;
  ReSy::Smoothing_report report;
  ReSy::Smoothing_options options;
  options.tau = -1.;
  CHECK(ReSy::smooth_surface(*surface, ReSy::Section(surface->number_of_faces()), options, frames, report) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  options.tau = 1e-3;
  CHECK(ReSy::smooth_surface(*surface, ReSy::Section(3), options, frames, report) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  options.control = true;
  CHECK(ReSy::smooth_surface(*surface, ReSy::Section(surface->number_of_faces()), options, frames, report) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
}
