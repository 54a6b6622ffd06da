// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/curvature_field.h>
#include <ReSy/topology/edit_singularities.h>

#include "topology_test_support.h"

#include <algorithm>
#include <random>
#include <set>
#include <tuple>

using namespace topology_test;

namespace {

/// on the flat unit square, the field whose representative in the global xy frame is `u(z)`
ReSy::Reflection_field planar_field(const std::shared_ptr<const ReSy::Field_surface>& surface, int n,
                                    const std::function<std::complex<double>(std::complex<double>)>& u)
{
  ReSy::Reflection_field field(surface, n);
  for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v) {
    if(!surface->is_used_vertex(v))
      continue;
    const auto& p = surface->soup().points[v];
    const std::complex<double> value = u({p[0], p[1]});
    const double a = std::arg(value) / n;
    const double psi = surface->vertex_angle_of_direction(v, {std::cos(a), std::sin(a), 0.});
    field.set_representative(v, std::polar(std::abs(value), n * psi));
  }
  return field;
}

/// the singularity nearest to the planar point z
std::size_t nearest_singularity(const ReSy::Singularity_report& report, std::complex<double> z)
{
  std::size_t best = 0;
  double d = 1e300;
  for(std::size_t i = 0; i < report.singularities.size(); ++i) {
    const auto& p = report.singularities[i].position;
    const double e = std::hypot(p[0] - z.real(), p[1] - z.imag());
    if(e < d) {
      d = e;
      best = i;
    }
  }
  return best;
}

/// vertices that some triangle outside the region uses (their values must not change)
std::vector<std::uint32_t> outside_vertices(const ReSy::Field_surface& surface,
                                            const std::vector<std::uint32_t>& region)
{
  std::vector<std::uint8_t> in(surface.number_of_faces(), 0);
  for(std::uint32_t f : region)
    in[f] = 1;
  std::set<std::uint32_t> out;
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f)
    if(!in[f])
      for(std::uint32_t v : surface.soup().triangles[f])
        out.insert(v);
  return {out.begin(), out.end()};
}

double max_change(const ReSy::Reflection_field& a, const ReSy::Reflection_field& b,
                  const std::vector<std::uint32_t>& vertices)
{
  double worst = 0.;
  for(std::uint32_t v : vertices)
    worst = std::max(worst, std::abs(a.representative(v) - b.representative(v)));
  return worst;
}

void check_unchanged_outside(const ReSy::Reflection_field& before, const ReSy::Reflection_field& after,
                             const ReSy::Edit_report& report)
{
  const auto outside = outside_vertices(before.surface(), report.region_faces);
  CHECK(outside.size() > 0);
  CHECK(max_change(before, after, outside) <= 1e-12);
  // and so are the indices of every triangle outside the region
  const auto a = singularities_of(before), b = singularities_of(after);
  std::vector<std::uint8_t> in(before.surface().number_of_faces(), 0);
  for(std::uint32_t f : report.region_faces)
    in[f] = 1;
  for(std::uint32_t f = 0; f < in.size(); ++f)
    if(!in[f])
      CHECK(a.face_numerators[f] == b.face_numerators[f]);
}

} // namespace

TEST_CASE("region_topology: disks, annuli and closed surfaces")
{
  const auto torus = surface_of(shape("torus", 12));
  std::vector<std::uint32_t> all(torus->number_of_faces());
  for(std::uint32_t f = 0; f < all.size(); ++f)
    all[f] = f;
  auto t = ReSy::region_topology(*torus, all);
  CHECK(t.euler_characteristic == 0);
  CHECK(t.boundary_loops == 0);
  CHECK(!t.is_disk());
  t = ReSy::region_topology(*torus, {0});
  CHECK(t.is_disk());
  CHECK(t.vertices == 3);
  CHECK(t.edges == 3);
  // The star of a vertex is a disk.
  std::vector<std::uint32_t> star;
  for(auto it = torus->fan_begin(5); it != torus->fan_end(5); ++it)
    star.push_back(*it / 3);
  t = ReSy::region_topology(*torus, star);
  CHECK(t.is_disk());
  CHECK(t.faces == star.size());
  // A band of triangles around the tube (one column of the parameter grid) is an annulus.
  const auto& soup = torus->soup();
  std::vector<std::uint32_t> band;
  for(std::uint32_t f = 0; f < torus->number_of_faces(); ++f) {
    bool touches = true;
    for(std::uint32_t v : soup.triangles[f]) {
      const auto& p = soup.points[v];
      const double angle = std::atan2(p[1], p[0]);
      touches = touches && angle > -1e-9 && angle < 2 * pi / 24 + 1e-9;
    }
    if(touches)
      band.push_back(f);
  }
  t = ReSy::region_topology(*torus, band);
  CHECK(t.euler_characteristic == 0);
  CHECK(t.boundary_loops == 2);
  CHECK(t.components == 1);
  CHECK(!t.is_disk());
  // Two triangles meeting at one vertex only: two components.
  const auto disk = surface_of(ReSy_test::grid_surface("disk", 4, 4));
  std::vector<std::uint32_t> pinched;
  for(auto it = disk->fan_begin(12); it != disk->fan_end(12); ++it)
    pinched.push_back(*it / 3);
  REQUIRE(pinched.size() == 6);
  t = ReSy::region_topology(*disk, {pinched[0], pinched[3]});
  CHECK(t.components == 2);
  CHECK(!t.is_disk());
  // A Möbius band as a whole: χ = 0 and a single boundary loop.
  const auto mobius = surface_of(shape("mobius", 16));
  std::vector<std::uint32_t> every(mobius->number_of_faces());
  for(std::uint32_t f = 0; f < every.size(); ++f)
    every[f] = f;
  t = ReSy::region_topology(*mobius, every);
  CHECK(t.euler_characteristic == 0);
  CHECK(t.boundary_loops == 1);
  CHECK(!t.is_disk());
}

TEST_CASE("cancel_singularity_pair: a planar +-1/4 pair disappears and nothing outside the region changes")
{
  const auto surface = surface_of(ReSy_test::grid_surface("disk", 24, 24));
  const std::complex<double> a(0.41, 0.52), b(0.6, 0.47);
  const auto field = planar_field(surface, 4, [&](std::complex<double> z) { return (z - a) * std::conj(z - b); });
  const auto before = singularities_of(field);
  const std::size_t i = nearest_singularity(before, a), j = nearest_singularity(before, b);
  REQUIRE(before.singularities[i].index_numerator == 1);
  REQUIRE(before.singularities[j].index_numerator == -1);
  ReSy::Reflection_field result;
  ReSy::Edit_report report;
  REQUIRE(ReSy::cancel_singularity_pair(field, i, j, ReSy::Edit_options(), result, report) == ReSy::Error_code::OK);
  INFO(report.reason);
  REQUIRE(report.success);
  CHECK(ReSy::region_topology(*surface, report.region_faces).is_disk());
  CHECK(report.free_vertices > 0);
  CHECK(report.singularities_after == report.singularities_before - 2);
  CHECK(report.numerator_sum_after == report.numerator_sum_before);
  const auto after = singularities_of(result);
  CHECK(after.numerator_sum == before.numerator_sum);
  for(const auto& s : after.singularities)
    CHECK(std::hypot(s.position[0] - 0.5, s.position[1] - 0.5) > 0.3); // only the corner triangles remain
  check_unchanged_outside(field, result, report);
}

TEST_CASE("cancel_singularity_pair: refuses what it cannot do, with a reason, and leaves the field alone")
{
  const auto surface = surface_of(ReSy_test::grid_surface("disk", 24, 24));
  const std::complex<double> a(0.3, 0.5), b(0.7, 0.5), c(0.5, 0.51), d(0.5, 0.3);
  // + at a and c, − at b and d: cancelling a with b would sweep over c.
  const auto field = planar_field(
      surface, 4, [&](std::complex<double> z) { return (z - a) * (z - c) * std::conj(z - b) * std::conj(z - d); });
  const auto before = singularities_of(field);
  const std::size_t ia = nearest_singularity(before, a), ib = nearest_singularity(before, b);
  const std::size_t ic = nearest_singularity(before, c);
  ReSy::Reflection_field result;
  ReSy::Edit_report report;
  ReSy::Edit_options options;
  options.initial_rings = 3;
  options.max_rings = 3;
  REQUIRE(ReSy::cancel_singularity_pair(field, ia, ib, options, result, report) == ReSy::Error_code::OK);
  INFO(report.reason);
  CHECK(!report.success);
  CHECK(report.reason.find("another singularity") != std::string::npos);
  CHECK(result.representatives() == field.representatives());
  // Same signs, the same singularity twice, an index out of range: invalid requests.
  CHECK(ReSy::cancel_singularity_pair(field, ia, ic, options, result, report) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(report.reason.find("do not cancel") != std::string::npos);
  CHECK(ReSy::cancel_singularity_pair(field, ia, ia, options, result, report) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(ReSy::cancel_singularity_pair(field, ia, 1000, options, result, report) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  // The neighbours c and b cancel (the region around their short path avoids a and d).
  REQUIRE(ReSy::cancel_singularity_pair(field, ic, ib, ReSy::Edit_options(), result, report) == ReSy::Error_code::OK);
  INFO(report.reason);
  CHECK(report.success);
  CHECK(report.numerator_sum_after == report.numerator_sum_before);
  check_unchanged_outside(field, result, report);
}

TEST_CASE("cancel_singularity_pair: pairs of smoothest fields on non-orientable surfaces, Poincare-Hopf kept")
{
  // A smoothest field is nearly harmonic, so a linear re-solve of the representatives would give
  // the pair back; the lifted-angle re-solve removes it. The twelve closest opposite pairs are tried:
  // each either disappears (and nothing else changes) or is refused for a stated reason.
  for(const std::string name : {"klein-bottle", "boy", "klein-figure8"}) {
    const auto surface = surface_of(ReSy_test::randomly_reversed(shape(name, 24), 0.3, 9));
    const int n = 4;
    const auto field = smoothest(surface, n);
    const auto before = singularities_of(field);
    REQUIRE(before.numerator_sum == n * surface->euler_characteristic());
    std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
    for(std::size_t i = 0; i < before.singularities.size(); ++i)
      for(std::size_t j = 0; j < before.singularities.size(); ++j)
        if(before.singularities[i].index_numerator == 1 && before.singularities[j].index_numerator == -1)
          pairs.emplace_back(distance(before.singularities[i].position, before.singularities[j].position), i, j);
    std::sort(pairs.begin(), pairs.end());
    REQUIRE(!pairs.empty());
    int succeeded = 0;
    for(std::size_t q = 0; q < std::min<std::size_t>(12, pairs.size()); ++q) {
      const auto [d, i, j] = pairs[q];
      ReSy::Reflection_field result;
      ReSy::Edit_report report;
      REQUIRE(ReSy::cancel_singularity_pair(field, i, j, ReSy::Edit_options(), result, report) == ReSy::Error_code::OK);
      INFO(name << ": pair at distance " << d << ": " << report.reason);
      const auto after = singularities_of(result);
      CHECK(after.numerator_sum == n * surface->euler_characteristic());
      CHECK(report.numerator_sum_after == report.numerator_sum_before);
      if(report.success) {
        ++succeeded;
        CHECK(after.singularities.size() == before.singularities.size() - 2);
        CHECK(after.face_numerators[before.singularities[i].face] == 0);
        CHECK(after.face_numerators[before.singularities[j].face] == 0);
        check_unchanged_outside(field, result, report);
      } else {
        CHECK(report.reason.find("another singularity") != std::string::npos);
        CHECK(result.representatives() == field.representatives());
      }
    }
    INFO(name);
    CHECK(succeeded >= 1);
  }
}

TEST_CASE("move_singularity: the zero lands exactly on the target and nothing outside the region changes")
{
  const auto surface = surface_of(ReSy_test::grid_surface("disk", 24, 24));
  for(int k : {+1, -1}) {
    const std::complex<double> a(0.43, 0.48);
    const auto field =
        planar_field(surface, 4, [&](std::complex<double> z) { return k > 0 ? z - a : std::conj(z - a); });
    const auto before = singularities_of(field);
    const std::size_t i = nearest_singularity(before, a);
    REQUIRE(before.singularities[i].index_numerator == k);
    const ReSy::Point_3d target{0.61, 0.57, 0.};
    ReSy::Reflection_field result;
    ReSy::Edit_report report;
    REQUIRE(ReSy::move_singularity(field, i, target, ReSy::Edit_options(), result, report) == ReSy::Error_code::OK);
    INFO("k = " << k << ": " << report.reason);
    REQUIRE(report.success);
    const auto after = singularities_of(result);
    CHECK(after.numerator_sum == before.numerator_sum);
    CHECK(after.singularities.size() == before.singularities.size());
    const std::size_t moved = nearest_singularity(after, {target[0], target[1]});
    CHECK(after.singularities[moved].index_numerator == k);
    CHECK(after.singularities[moved].face == report.target_face);
    CHECK(distance(after.singularities[moved].position, target) < 1e-9);
    CHECK(after.face_numerators[before.singularities[i].face] == 0);
    check_unchanged_outside(field, result, report);
  }
}

TEST_CASE("move_singularity: on a sphere and a Klein bottle the index set is kept")
{
  for(const std::string name : {"sphere", "klein-bottle"}) {
    const auto surface = surface_of(name == "sphere" ? subdivided_sphere(5) : shape(name, 40));
    const auto field = smoothest(surface, 4);
    const auto before = singularities_of(field);
    REQUIRE(!before.singularities.empty());
    // Move the most isolated simple singularity about one edge length along the surface: to the
    // farthest neighbour of one of its corners.
    std::size_t index = before.singularities.size();
    double isolation = -1.;
    for(std::size_t i = 0; i < before.singularities.size(); ++i) {
      if(std::abs(before.singularities[i].index_numerator) != 1)
        continue;
      double nearest = 1e300;
      for(std::size_t j = 0; j < before.singularities.size(); ++j)
        if(j != i)
          nearest = std::min(nearest, distance(before.singularities[i].position, before.singularities[j].position));
      if(nearest > isolation) {
        isolation = nearest;
        index = i;
      }
    }
    REQUIRE(index < before.singularities.size());
    const auto& s = before.singularities[index];
    const std::uint32_t v = surface->soup().triangles[s.face][0];
    ReSy::Point_3d target = s.position;
    double farthest = 0.;
    for(auto it = surface->vertex_edges_begin(v); it != surface->vertex_edges_end(v); ++it) {
      const auto& e = surface->edge_vertices(*it);
      const std::uint32_t w = e[0] == v ? e[1] : e[0];
      const auto& p = surface->soup().points[w];
      const double d = distance(p, s.position);
      bool clear = true; // not a corner of another singular triangle
      for(auto f = surface->fan_begin(w); f != surface->fan_end(w); ++f)
        clear = clear && (*f / 3 == s.face || before.face_numerators[*f / 3] == 0);
      if(clear && d > farthest) {
        farthest = d;
        target = p;
      }
    }
    ReSy::Reflection_field result;
    ReSy::Edit_report report;
    REQUIRE(ReSy::move_singularity(field, index, target, ReSy::Edit_options(), result, report) == ReSy::Error_code::OK);
    INFO(name << ": " << report.reason);
    const auto after = singularities_of(result);
    CHECK(after.numerator_sum == before.numerator_sum);
    if(report.success) {
      CHECK(after.singularities.size() == before.singularities.size());
      CHECK(after.face_numerators[report.target_face] == s.index_numerator);
      check_unchanged_outside(field, result, report);
    } else
      CHECK(result.representatives() == field.representatives());
    CHECK(report.success);
  }
}

TEST_CASE("reduce_singularities: noise pairs on a torus with Gaussian vertex noise")
{
  ReSy::Triangle_soup soup = shape("torus", 32);
  std::mt19937 rng(4);
  {
    const auto clean = surface_of(soup);
    std::normal_distribution<double> noise(0., 0.2 * clean->mean_edge_length());
    for(auto& p : soup.points)
      for(double& x : p)
        x += noise(rng);
  }
  const auto surface = surface_of(soup);
  ReSy::Curvature_field_options options;
  options.field.n = 4;
  options.alignment_weight = 1.;
  ReSy::Reflection_field field;
  ReSy::Curvature_field_report curvature_report;
  REQUIRE(ReSy::compute_curvature_aligned_field(surface, options, field, curvature_report) == ReSy::Error_code::OK);
  const auto before = singularities_of(field);
  REQUIRE(before.numerator_sum == 0);
  ReSy::Reflection_field reduced;
  ReSy::Reduction_report report;
  REQUIRE(ReSy::reduce_singularities(field, ReSy::Reduction_options(), reduced, report) == ReSy::Error_code::OK);
  const auto after = singularities_of(reduced);
  INFO("torus with noise 0.2 h: " << report.singularities_before << " singular triangles before, "
                                  << report.singularities_after << " after, " << report.cancellations
                                  << " cancellations, " << report.refused_pairs << " refused, threshold "
                                  << report.max_distance << ", " << report.seconds << " s");
  CHECK(report.singularities_before == before.singularities.size());
  CHECK(report.singularities_after == after.singularities.size());
  // Measured (threshold 4 h): σ = 0.2 h 146 -> 4 in 54 cancellations, 0.3 h 464 -> 10, 0.5 h 797 -> 237
  // (the remaining ones are farther than 4 h from a partner).
  CHECK(report.singularities_before >= 50); // the noise makes pairs
  CHECK(report.singularities_after <= report.singularities_before / 10);
  CHECK(report.singularities_before - report.singularities_after >= 2 * report.cancellations);
  CHECK(after.numerator_sum == 0);
  CHECK(report.numerator_sum_after == report.numerator_sum_before);
}
