// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/synthesis/displacement.h>

#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/render/render_surface.h>
#include <ReSy/surface/Topology_report.h>

#include "synthesis_test_support.h"
#include "surface_of.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <cmath>

namespace {

using synthesis_test::mapped;
using synthesis_test::shape;

ReSy::Lattice_pattern pattern(const std::string& name, int n)
{
  ReSy::Lattice_pattern p;
  REQUIRE(ReSy::make_pattern(name, n, ReSy::Pattern_options(), p) == ReSy::Error_code::OK);
  return p;
}

} // namespace

TEST_CASE("refine_with_map: 1-to-4 splits keep the topology - the refined map stays exactly seamless",
          "[unit][synthesis][nonorientable]")
{
  const auto m = mapped(ReSy_test::randomly_reversed(shape("klein-figure8", 10), 0.4, 5), 4);
  const ReSy::Topology_report before = ReSy::compute_topology_report(m.base());
  for(int levels = 0; levels <= 3; ++levels) {
    INFO("levels " << levels);
    ReSy::Refined_surface refined;
    REQUIRE(ReSy::refine_with_map(m.base(), m.uv, levels, refined) == ReSy::Error_code::OK);
    CHECK(refined.soup.triangles.size() == (m.base().number_of_faces() << (2 * levels)));
    CHECK(refined.map.quantization_bits == 20 + levels);
    const auto surface = ReSy_test::surface_of(refined.soup);
    const ReSy::Topology_report after = ReSy::compute_topology_report(*surface);
    CHECK(after.euler_characteristic == before.euler_characteristic);
    CHECK(after.orientable == before.orientable);
    CHECK(after.components == before.components);
    CHECK(after.classification == before.classification);
    // V − E + F: every level adds E vertices and replaces each face by four, each edge by two plus three per face
    ReSy::Uv_map_check check;
    REQUIRE(ReSy::check_corner_uv_map(*surface, refined.map, check) == ReSy::Error_code::OK);
    CHECK(check.seamless);
    CHECK(check.seam_edges == m.map.report.seam_edges << levels);
    CHECK(check.flipped_triangles == m.map.report.flipped_triangles << (2 * levels));
    // the refined corners are the exact barycentric combinations of the coarse ones
    for(std::uint32_t g = 0; g < refined.soup.triangles.size(); g += 97)
      for(int k = 0; k < 3; ++k) {
        const auto& beta = refined.coarse_barycentric[3 * g + k];
        REQUIRE(beta[0] + beta[1] + beta[2] == (1u << levels));
        const std::uint32_t f = refined.coarse_face[g];
        for(int d = 0; d < 2; ++d) {
          std::int64_t sum = 0;
          for(int j = 0; j < 3; ++j)
            sum += beta[j] * m.uv.corner_numerator[3 * f + j][d];
          REQUIRE(sum == refined.map.corner_numerator[3 * g + k][d]);
        }
      }
  }
  ReSy::Refined_surface refined;
  CHECK(ReSy::refine_with_map(m.base(), m.uv, 7, refined) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
}

TEST_CASE("displace_surface: a pseudo-scalar height leaves no tear on a one-sided surface - the topology is kept",
          "[unit][synthesis][nonorientable]")
{
  for(int n : {4, 6}) {
    INFO("N = " << n);
    const auto m = mapped(ReSy_test::randomly_reversed(shape("klein-figure8", 12), 0.45, 8), n);
    ReSy::Displacement_options options;
    options.amplitude = 0.08;
    options.levels = 2;
    ReSy::Triangle_soup out;
    ReSy::Displacement_report report;
    ReSy::Error_detail detail;
    const ReSy::Error_code code =
        ReSy::displace_surface(m.base(), m.uv, pattern("pseudo", n), options, out, report, &detail);
    INFO(detail.message);
    REQUIRE(code == ReSy::Error_code::OK);
    CHECK(report.pseudo_scalar);
    CHECK(report.seam_edges > 0);
    CHECK(report.max_corner_gap <= 1e-12);
    CHECK(report.max_displacement > 0.5 * options.amplitude);
    CHECK(report.same_topology);
    CHECK(report.output_topology.euler_characteristic == 0);
    CHECK(report.output_topology.orientable == ReSy::Tristate::NO);
    CHECK(report.output_faces == 16 * m.base().number_of_faces());
    // the output's own report, from scratch
    const auto displaced = ReSy_test::surface_of(out);
    CHECK(ReSy::compute_topology_report(*displaced).classification == report.input_topology.classification);
    WARN("N=" << n << ": corners of a vertex agree to " << report.max_corner_gap << " (amplitude " << options.amplitude
              << ")");
  }
}

TEST_CASE("displace_surface: an ordinary height on a non-orientable surface is refused without a seam band",
          "[unit][synthesis][nonorientable]")
{
  const auto m = mapped(shape("klein-figure8", 12), 4);
  ReSy::Displacement_options options;
  options.levels = 1;
  ReSy::Triangle_soup out;
  ReSy::Displacement_report report;
  ReSy::Error_detail detail;
  CHECK(ReSy::displace_surface(m.base(), m.uv, pattern("checker", 4), options, out, report, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("tear") != std::string::npos);
  CHECK(detail.message.find("non-orientable") != std::string::npos);
  CHECK(out.triangles.empty());
  // with a band of two rings the height fades to 0 at the seam: no tear
  options.seam_band = 2;
  REQUIRE(ReSy::displace_surface(m.base(), m.uv, pattern("checker", 4), options, out, report) == ReSy::Error_code::OK);
  CHECK(report.max_corner_gap <= 1e-12);
  CHECK(report.faded_vertices > 0);
  CHECK(report.same_topology);
  // moving the seam (another section) moves the band; the displacement is still continuous
  const ReSy::Section display = ReSy::display_section(m.base());
  options.section = &display;
  REQUIRE(ReSy::displace_surface(m.base(), m.uv, pattern("weave", 4), options, out, report) == ReSy::Error_code::OK);
  CHECK_FALSE(report.map_section);
  CHECK(report.seam_edges == display.number_of_seam_edges(m.base().connectivity()));
  CHECK(report.max_corner_gap <= 1e-12);
}

TEST_CASE("displace_surface: an ordinary height on an orientable surface needs no band", "[unit][synthesis]")
{
  const auto m = mapped(shape("torus", 10), 4);
  ReSy::Displacement_options options;
  options.levels = 1;
  options.amplitude = 0.05;
  ReSy::Triangle_soup out;
  ReSy::Displacement_report report;
  REQUIRE(ReSy::displace_surface(m.base(), m.uv, pattern("grid", 4), options, out, report) == ReSy::Error_code::OK);
  CHECK(report.seam_edges == 0);
  CHECK(report.max_corner_gap <= 1e-12);
  CHECK(report.output_topology.classification == "torus");
}

TEST_CASE("displace_surface: reversing stored triangles changes no count and no displaced point",
          "[unit][synthesis][nonorientable]")
{
  const auto soup = shape("klein-figure8", 10);
  ReSy::Displacement_options options;
  options.levels = 1;
  options.amplitude = 0.05;
  std::vector<std::size_t> faces, vertices;
  std::vector<long> chi;
  std::vector<ReSy::Triangle_soup> outputs;
  const auto base = mapped(soup, 4);
  ReSy::Field_options field_options;
  ReSy::Reflection_field field;
  ReSy::Field_report field_report;
  REQUIRE(ReSy::compute_smoothest_field(base.surface, field_options, field, field_report) == ReSy::Error_code::OK);
  for(std::uint32_t seed : {0u, 1u, 2u}) {
    std::shared_ptr<const ReSy::Field_surface> surface;
    REQUIRE(ReSy::make_field_surface(seed == 0 ? soup : ReSy_test::randomly_reversed(soup, 0.5, seed), surface) ==
            ReSy::Error_code::OK);
    // the same field on every copy (a recomputed one may differ: the eigenvalue is not simple on a symmetric shape)
    const auto m = mapped(surface, synthesis_test::transferred(field, surface));
    ReSy::Triangle_soup out;
    ReSy::Displacement_report report;
    REQUIRE(ReSy::displace_surface(m.base(), m.uv, pattern("pseudo", 4), options, out, report) == ReSy::Error_code::OK);
    CHECK(report.max_corner_gap <= 1e-12);
    faces.push_back(report.output_faces);
    vertices.push_back(report.output_vertices);
    chi.push_back(report.output_topology.euler_characteristic);
    outputs.push_back(out);
  }
  // The map changes only by relabelling (param layer), a pseudo-scalar height by det of it and the
  // section's normal with it: the displaced points are the same, whatever the stored orders.
  double moved = 0.;
  for(std::size_t k = 1; k < outputs.size(); ++k)
    for(std::size_t v = 0; v < outputs[0].points.size(); ++v)
      for(int d = 0; d < 3; ++d)
        moved = std::max(moved, std::fabs(outputs[k].points[v][d] - outputs[0].points[v][d]));
  WARN("displaced points differ by " << moved << " between stored orders (amplitude " << options.amplitude << ")");
  CHECK(moved < 1e-6 * options.amplitude);
  CHECK(faces[0] == faces[1]);
  CHECK(faces[0] == faces[2]);
  CHECK(vertices[0] == vertices[1]);
  CHECK(vertices[0] == vertices[2]);
  CHECK(chi[0] == chi[1]);
  CHECK(chi[0] == chi[2]);
}

TEST_CASE("displace_surface: bad options and maps that would tear are refused", "[unit][synthesis][robustness]")
{
  const auto m = mapped(shape("klein-figure8", 8), 4);
  ReSy::Triangle_soup out;
  ReSy::Displacement_report report;
  ReSy::Displacement_options options;
  options.amplitude = std::nan("");
  CHECK(ReSy::displace_surface(m.base(), m.uv, pattern("pseudo", 4), options, out, report) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  options = ReSy::Displacement_options();
  options.levels = 9;
  CHECK(ReSy::displace_surface(m.base(), m.uv, pattern("pseudo", 4), options, out, report) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  options = ReSy::Displacement_options();
  CHECK(ReSy::displace_surface(m.base(), m.uv, pattern("pseudo", 6), options, out, report) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  ReSy::Corner_uv_map broken = m.uv;
  broken.corner_numerator[5][1] += 3;
  ReSy::Error_detail detail;
  CHECK(ReSy::displace_surface(m.base(), broken, pattern("pseudo", 4), options, out, report, &detail) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(detail.message.find("not seamless") != std::string::npos);
}
