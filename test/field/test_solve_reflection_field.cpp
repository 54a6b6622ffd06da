// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/field/singularities.h>

#include "field_test_support.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

using field_test::pi;

namespace {

using V3 = ReSy::Vector_3d;

V3 sub(const ReSy::Point_3d& a, const ReSy::Point_3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(const V3& a, const V3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
V3 unit(const V3& a)
{
  const double n = std::sqrt(dot(a, a));
  return {a[0] / n, a[1] / n, a[2] / n};
}

/// a unit vector in the plane of face f, computed from positions only
V3 in_face_plane(const ReSy::Triangle_soup& soup, std::uint32_t f, double angle)
{
  const auto& t = soup.triangles[f];
  const V3 a = unit(sub(soup.points[t[1]], soup.points[t[0]]));
  const V3 n = unit(cross(sub(soup.points[t[1]], soup.points[t[0]]), sub(soup.points[t[2]], soup.points[t[0]])));
  const V3 b = cross(n, a);
  return {std::cos(angle) * a[0] + std::sin(angle) * b[0], std::cos(angle) * a[1] + std::sin(angle) * b[1],
          std::cos(angle) * a[2] + std::sin(angle) * b[2]};
}

/// the largest cosine between `d` and a member of `set`
double best_match(const std::vector<V3>& set, const V3& d)
{
  double best = -2.;
  for(const V3& e : set)
    best = std::max(best, dot(e, d));
  return best;
}

ReSy::Error_code design(const std::shared_ptr<const ReSy::Field_surface>& surface,
                        const std::vector<ReSy::Design_element>& elements, int n, ReSy::Reflection_field& field,
                        ReSy::Field_report& report)
{
  ReSy::Field_options options;
  options.n = n;
  return ReSy::compute_designed_field(surface, elements, options, field, report);
}

long numerator_sum_over(const ReSy::Singularity_report& s, const ReSy::Triangle_soup& soup,
                        const std::vector<std::uint32_t>& vertices, bool inside)
{
  const std::set<std::uint32_t> region(vertices.begin(), vertices.end());
  long sum = 0;
  for(std::uint32_t f = 0; f < soup.triangles.size(); ++f) {
    bool all = true;
    for(auto v : soup.triangles[f])
      all &= region.count(v) > 0;
    if(all == inside)
      sum += s.face_numerators[f];
  }
  return sum;
}

} // namespace

TEST_CASE("compute_designed_field: regular elements are reproduced and the free values are harmonic",
          "[field][nonorientable]")
{
  const auto soup = ReSy_test::randomly_reversed(field_test::shape("klein-bottle", 16), 0.4, 12);
  const auto surface = field_test::surface_of(soup);
  const std::uint32_t F = static_cast<std::uint32_t>(soup.triangles.size());
  for(int n : {1, 2, 4}) {
    INFO("N = " << n);
    std::vector<ReSy::Design_element> elements;
    const std::vector<std::uint32_t> faces = {3, F / 3, (2 * F) / 3};
    for(std::size_t q = 0; q < faces.size(); ++q)
      elements.push_back(ReSy::Design_element::regular(ReSy::Surface_location::in_face(faces[q], {0.2, 0.5, 0.3}),
                                                       in_face_plane(soup, faces[q], 0.7 + q)));
    // A vertex element whose direction lies inside a corner of one of its triangles.
    const std::uint32_t g = F / 2, vg = soup.triangles[g][1];
    const V3 towards_next = unit(sub(soup.points[soup.triangles[g][2]], soup.points[vg]));
    const V3 towards_prev = unit(sub(soup.points[soup.triangles[g][0]], soup.points[vg]));
    const V3 inside_corner =
        unit({0.7 * towards_next[0] + 0.3 * towards_prev[0], 0.7 * towards_next[1] + 0.3 * towards_prev[1],
              0.7 * towards_next[2] + 0.3 * towards_prev[2]});
    elements.push_back(ReSy::Design_element::regular(ReSy::Surface_location::at_vertex(vg), inside_corner));

    for(const auto solver : {ReSy::Linear_solver_kind::DIRECT, ReSy::Linear_solver_kind::ITERATIVE}) {
      const bool direct = solver == ReSy::Linear_solver_kind::DIRECT;
      INFO((direct ? "direct" : "iterative") << " solver");
      ReSy::Field_options options;
      options.n = n;
      options.solver = solver;
      ReSy::Reflection_field field;
      ReSy::Field_report report;
      REQUIRE(ReSy::compute_designed_field(surface, elements, options, field, report) == ReSy::Error_code::OK);
      CHECK(report.direct_solver == direct);
      REQUIRE(report.element_vertices.size() == elements.size());
      CHECK(report.element_vertices[0].size() == 3);
      CHECK(report.element_vertices[3] == std::vector<std::uint32_t>{vg});
      for(std::size_t q = 0; q < faces.size(); ++q) {
        // Interpolation in the element's face gives back its direction exactly.
        CHECK(best_match(field.member_directions_in_face(faces[q], {0.2, 0.5, 0.3}), elements[q].direction) ==
              Approx(1.).epsilon(1e-12));
        CHECK(best_match(field.member_directions_in_face(faces[q], {1., 0., 0.}), elements[q].direction) ==
              Approx(1.).epsilon(1e-12));
        for(std::uint32_t v : report.element_vertices[q])
          CHECK(std::abs(field.representative(v)) == Approx(1.).epsilon(1e-12));
      }
      CHECK(best_match(field.member_directions(vg), inside_corner) == Approx(1.).epsilon(1e-9));

      // Free vertices satisfy (L u)_v = 0: the Dirichlet problem was solved, not approximated.
      std::vector<ReSy::Matrix_entry> entries;
      std::vector<double> mass;
      ReSy::assemble_connection_laplacian(*surface, n, ReSy::Laplacian_weights::COTAN, entries, mass);
      std::vector<double> Lu(2 * surface->number_of_vertices(), 0.), scale(2 * surface->number_of_vertices(), 0.);
      for(const auto& e : entries) {
        const auto u = field.representative(e.column / 2);
        const double x = e.column % 2 == 0 ? u.real() : u.imag();
        Lu[e.row] += e.value * x;
        scale[e.row] += std::abs(e.value * x);
      }
      std::set<std::uint32_t> constrained;
      for(const auto& list : report.element_vertices)
        constrained.insert(list.begin(), list.end());
      CHECK(report.constrained_vertices == constrained.size());
      double worst = 0.;
      for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v)
        if(!constrained.count(v))
          for(int c = 0; c < 2; ++c)
            worst = std::max(worst, std::abs(Lu[2 * v + c]) / (scale[2 * v + c] + 1e-300));
      // Exact with the factorization; to the conjugate-gradient tolerance (1e-8 of the right-hand side) otherwise.
      CHECK(worst < (direct ? 1e-9 : 1e-5));
    }
  }
}

TEST_CASE("compute_designed_field: a singular element of index k/N yields that index in its neighbourhood",
          "[field][nonorientable]")
{
  const std::vector<field_test::Named_soup> cases = {
      {"sphere", field_test::octahedral_sphere(4), 2},
      {"torus grid", ReSy_test::grid_surface("torus", 40, 24), 0},
      {"klein grid", ReSy_test::randomly_reversed(ReSy_test::grid_surface("klein", 40, 24), 0.5, 2), 0}};
  for(const auto& c : cases) {
    const auto surface = field_test::surface_of(c.soup);
    const auto F = static_cast<std::uint32_t>(c.soup.triangles.size());
    for(int n : {1, 2, 4, 6})
      for(int k : {1, -1, 2, -2, n, -n}) {
        INFO(c.name << ", N = " << n << ", k = " << k);
        const std::vector<ReSy::Design_element> elements = {
            ReSy::Design_element::singular(ReSy::Surface_location::in_face(F / 3, {0.3, 0.3, 0.4}), k)};
        ReSy::Reflection_field field;
        ReSy::Field_report report;
        REQUIRE(design(surface, elements, n, field, report) == ReSy::Error_code::OK);
        ReSy::Singularity_report s;
        REQUIRE(ReSy::compute_singularities(field, s) == ReSy::Error_code::OK);
        CHECK(s.numerator_sum == n * c.euler_characteristic);
        CHECK(numerator_sum_over(s, c.soup, report.element_vertices[0], true) == k);
        // The rest of N·χ appears elsewhere.
        CHECK(numerator_sum_over(s, c.soup, report.element_vertices[0], false) == n * c.euler_characteristic - k);
        if(std::abs(k) == 1) {
          // A ±1/N singularity sits in one triangle: the element's own.
          CHECK(s.face_numerators[F / 3] == k);
        }
      }
  }
}

TEST_CASE("compute_designed_field: one +1 element on a sphere leaves index +1 elsewhere", "[field]")
{
  const auto soup = field_test::octahedral_sphere(4);
  const auto surface = field_test::surface_of(soup);
  for(int n : {1, 2, 4}) {
    const std::vector<ReSy::Design_element> elements = {
        ReSy::Design_element::singular(ReSy::Surface_location::in_face(17, {1. / 3, 1. / 3, 1. / 3}), n)};
    ReSy::Reflection_field field;
    ReSy::Field_report report;
    REQUIRE(design(surface, elements, n, field, report) == ReSy::Error_code::OK);
    ReSy::Singularity_report s;
    REQUIRE(ReSy::compute_singularities(field, s) == ReSy::Error_code::OK);
    CHECK(s.numerator_sum == 2 * n);
    long outside = numerator_sum_over(s, soup, report.element_vertices[0], false);
    CHECK(outside == n);
    // ... carried by singular triangles away from the element.
    long positive_outside = 0;
    const std::set<std::uint32_t> region(report.element_vertices[0].begin(), report.element_vertices[0].end());
    for(const auto& sing : s.singularities) {
      bool in = true;
      for(auto v : soup.triangles[sing.face])
        in &= region.count(v) > 0;
      if(!in && sing.index_numerator > 0)
        positive_outside += sing.index_numerator;
    }
    CHECK(positive_outside >= n);
  }
}

TEST_CASE("compute_designed_field: storing faces reversed changes neither directions nor singularities",
          "[field][nonorientable]")
{
  const std::vector<std::pair<std::string, ReSy::Triangle_soup>> cases = {
      {"klein-bottle", field_test::shape("klein-bottle", 16)},
      {"boy", field_test::shape("boy", 16)},
      {"klein grid", ReSy_test::grid_surface("klein", 20, 12)},
      {"sphere", field_test::octahedral_sphere(3)},
      {"moebius grid", ReSy_test::grid_surface("mobius", 24, 6)}};
  for(const auto& [name, clean] : cases)
    for(int n : {1, 3, 4})
      for(int aligned = 0; aligned < 2; ++aligned) {
        INFO(name << ", N = " << n << (aligned ? ", aligned boundary" : ""));
        const auto F = static_cast<std::uint32_t>(clean.triangles.size());
        const auto flipped = ReSy_test::randomly_reversed(clean, 0.5, 99);
        auto elements_for = [&](const ReSy::Triangle_soup& soup) {
          std::vector<ReSy::Design_element> elements;
          auto location = [&](std::uint32_t f, std::array<double, 3> b) {
            if(soup.triangles[f] != clean.triangles[f])
              std::swap(b[1], b[2]); // randomly_reversed swaps the last two vertices
            return ReSy::Surface_location::in_face(f, b);
          };
          elements.push_back(ReSy::Design_element::regular(location(5, {0.5, 0.3, 0.2}), in_face_plane(clean, 5, 0.4)));
          elements.push_back(
              ReSy::Design_element::regular(location(F / 2, {0.1, 0.1, 0.8}), in_face_plane(clean, F / 2, 2.)));
          elements.push_back(ReSy::Design_element::singular(location((3 * F) / 4, {0.2, 0.3, 0.5}), 1));
          elements.push_back(ReSy::Design_element::regular(ReSy::Surface_location::at_vertex(clean.triangles[F / 5][0]),
                                                           in_face_plane(clean, F / 5, 1.)));
          return elements;
        };
        ReSy::Field_options options;
        options.n = n;
        options.boundary = aligned ? ReSy::Boundary_condition::ALIGNED : ReSy::Boundary_condition::FREE;
        ReSy::Reflection_field a, b;
        ReSy::Field_report ra, rb;
        const auto sa = field_test::surface_of(clean), sb = field_test::surface_of(flipped);
        REQUIRE(ReSy::compute_designed_field(sa, elements_for(clean), options, a, ra) == ReSy::Error_code::OK);
        REQUIRE(ReSy::compute_designed_field(sb, elements_for(flipped), options, b, rb) == ReSy::Error_code::OK);
        ReSy::Singularity_report xa, xb;
        REQUIRE(ReSy::compute_singularities(a, xa) == ReSy::Error_code::OK);
        REQUIRE(ReSy::compute_singularities(b, xb) == ReSy::Error_code::OK);
        CHECK(xa.face_numerators == xb.face_numerators);
        CHECK(ra.energy == Approx(rb.energy).epsilon(1e-9));
        double worst = 1.;
        for(std::uint32_t v = 0; v < clean.points.size(); ++v) {
          CHECK(std::abs(a.representative(v)) == Approx(std::abs(b.representative(v))).epsilon(1e-8).margin(1e-12));
          const auto da = a.member_directions(v), db = b.member_directions(v);
          REQUIRE(da.size() == db.size());
          for(const auto& d : da)
            worst = std::min(worst, best_match(db, d));
        }
        CHECK(worst > 1. - 1e-9);
      }
}

TEST_CASE("compute_designed_field: soft constraints approach the hard ones as the weight grows", "[field]")
{
  const auto soup = ReSy_test::randomly_reversed(ReSy_test::grid_surface("klein", 24, 12), 0.3, 4);
  const auto surface = field_test::surface_of(soup);
  auto elements = [&](double weight) {
    return std::vector<ReSy::Design_element>{
        ReSy::Design_element::regular(ReSy::Surface_location::in_face(40, {0.3, 0.3, 0.4}),
                                      in_face_plane(soup, 40, 0.3), weight),
        ReSy::Design_element::regular(ReSy::Surface_location::in_face(300, {0.3, 0.3, 0.4}),
                                      in_face_plane(soup, 300, 1.3), weight)};
  };
  ReSy::Reflection_field hard;
  ReSy::Field_report report;
  REQUIRE(design(surface, elements(0.), 4, hard, report) == ReSy::Error_code::OK);
  double previous = std::numeric_limits<double>::infinity();
  for(double weight : {1., 1e2, 1e4, 1e6}) {
    ReSy::Reflection_field soft;
    REQUIRE(design(surface, elements(weight), 4, soft, report) == ReSy::Error_code::OK);
    CHECK(report.constrained_vertices == 0);
    CHECK(report.soft_vertices == 6);
    double deviation = 0.;
    for(std::uint32_t f : {40u, 300u})
      for(std::uint32_t v : soup.triangles[f])
        deviation = std::max(
            deviation, std::abs(soft.representative(v) / std::abs(soft.representative(v)) - hard.representative(v)));
    CHECK(deviation < previous);
    previous = deviation;
  }
  CHECK(previous < 1e-3);
}

TEST_CASE("compute_designed_field: a component without elements gets the smoothest field", "[field]")
{
  ReSy::Triangle_soup both = field_test::octahedral_sphere(2);
  const auto klein = ReSy_test::grid_surface("klein", 10, 8);
  const auto offset = static_cast<std::uint32_t>(both.points.size());
  for(auto p : klein.points)
    both.points.push_back({p[0] + 10., p[1], p[2]});
  for(auto t : klein.triangles)
    both.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  const auto surface = field_test::surface_of(both);
  ReSy::Reflection_field field, klein_field;
  ReSy::Field_report report, klein_report;
  REQUIRE(design(surface, {ReSy::Design_element::singular(ReSy::Surface_location::in_face(3, {0.3, 0.3, 0.4}), 1)}, 4,
                 field, report) == ReSy::Error_code::OK);
  CHECK(std::isnan(report.component_eigenvalues[0]));
  ReSy::Field_options options;
  REQUIRE(ReSy::compute_smoothest_field(field_test::surface_of(klein), options, klein_field, klein_report) ==
          ReSy::Error_code::OK);
  CHECK(report.component_eigenvalues[1] == Approx(klein_report.eigenvalue).epsilon(1e-8));
}

TEST_CASE("compute_designed_field: invalid elements are refused with a message", "[field][robustness]")
{
  const auto surface = field_test::surface_of(ReSy_test::octahedron());
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  ReSy::Field_options options;
  ReSy::Error_detail detail;
  const auto face = ReSy::Surface_location::in_face(0, {0.3, 0.3, 0.4});
  auto refused = [&](const ReSy::Design_element& e, const char* words) {
    detail.message.clear();
    CHECK(ReSy::compute_designed_field(surface, {e}, options, field, report, &detail) ==
          ReSy::Error_code::ERROR_INVALID_ARGUMENT);
    INFO(detail.message);
    CHECK(detail.message.find(words) != std::string::npos);
  };
  refused(ReSy::Design_element::regular(ReSy::Surface_location::in_face(8, {1, 0, 0}), {1, 0, 0}),
          "face 8 does not exist");
  refused(ReSy::Design_element::regular(ReSy::Surface_location::at_vertex(6), {1, 0, 0}), "vertex 6");
  refused(ReSy::Design_element::regular(face, {0, 0, 0}), "nonzero direction");
  refused(ReSy::Design_element::regular(face, {std::numeric_limits<double>::quiet_NaN(), 0, 0}), "not finite");
  refused(ReSy::Design_element::regular(face, {1, 0, 0}, -1.), "weight");
  refused(ReSy::Design_element::singular(face, 0), "nonzero index");
  refused(ReSy::Design_element::regular(ReSy::Surface_location::in_face(0, {-0.5, 1, 0.5}), {1, 0, 0}), "barycentric");
}

TEST_CASE("compute_smoothest_field: an aligned boundary makes a Dirichlet problem on the bounded components",
          "[field][boundary]")
{
  const auto surface = field_test::surface_of(ReSy_test::grid_surface("mobius", 20, 5));
  ReSy::Field_options options;
  options.boundary = ReSy::Boundary_condition::ALIGNED;
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  REQUIRE(ReSy::compute_smoothest_field(surface, options, field, report) == ReSy::Error_code::OK);
  std::size_t boundary_vertices = 0;
  for(std::uint32_t v = 0; v < surface->number_of_vertices(); ++v)
    boundary_vertices += surface->is_boundary_vertex(v);
  CHECK(report.constrained_vertices == boundary_vertices);
  CHECK(boundary_vertices == 40);
  CHECK(std::isnan(report.eigenvalue));
  CHECK(report.iterations == 0);
}

namespace {

/// the N directions of the field at v as 3D unit vectors
std::vector<V3> directions(const ReSy::Reflection_field& field, std::uint32_t v)
{
  std::vector<V3> out;
  const int n = field.symmetry();
  const double psi = std::arg(field.representative(v)) / n;
  for(int k = 0; k < n; ++k)
    out.push_back(field.surface().vertex_direction(v, psi + 2 * pi * k / n));
  return out;
}

} // namespace

TEST_CASE("compute_smoothest_field: the same surface stored otherwise gives the same directions (geometric gauge)",
          "[field][nonorientable]")
{
  const std::vector<std::pair<std::string, ReSy::Triangle_soup>> cases{
      {"torus grid", ReSy_test::grid_surface("torus", 16, 10)},
      {"moebius grid", ReSy_test::grid_surface("mobius", 16, 5)},
      {"boy", field_test::shape("boy", 16)},
      {"genus", field_test::shape("genus", 12)},
      {"roman", field_test::shape("roman", 16)},
      {"mobius-knot", field_test::shape("mobius-knot", 16)}};
  for(const auto& [name, soup] : cases)
    for(int n : {1, 2, 4}) {
      // The torus of revolution's λ₁ for N = 4 is a double complex eigenvalue (4-fold in the real
      // form, by its dense spectrum): no global factor can fix a vector of a 2D eigenspace.
      // On the genus-2 shape for N = 4 the alignment with every axis vanishes by its symmetry (a
      // tie the gauge leaves alone).
      if((name == "torus grid" || name == "genus") && n == 4)
        continue;
      INFO(name << ", N = " << n);
      ReSy::Field_options options;
      options.n = n;
      options.tolerance = 1e-11; // the eigenvector to ~1e-9, far below the comparison below
      options.max_iterations = 5000;
      std::vector<std::uint32_t> old_of_new;
      const auto a = field_test::surface_of(soup);
      const auto b = field_test::surface_of(field_test::restored(soup, 17, old_of_new));
      ReSy::Reflection_field fa, fb;
      ReSy::Field_report ra, rb;
      REQUIRE(ReSy::compute_smoothest_field(a, options, fa, ra) == ReSy::Error_code::OK);
      REQUIRE(ReSy::compute_smoothest_field(b, options, fb, rb) == ReSy::Error_code::OK);
      REQUIRE(ra.converged);
      REQUIRE(rb.converged);
      // Directions are compared where the field does not nearly vanish (near a zero they are ill-defined).
      double largest = 0.;
      for(std::uint32_t v = 0; v < old_of_new.size(); ++v)
        largest = std::max(largest, std::abs(fb.representative(v)));
      double worst = 0.;
      std::uint32_t worst_v = 0;
      for(std::uint32_t v = 0; v < old_of_new.size(); ++v) {
        if(std::abs(fb.representative(v)) < 1e-2 * largest)
          continue;
        const V3 first = directions(fb, v).front();
        const double miss = 1. - best_match(directions(fa, old_of_new[v]), first);
        if(miss > worst) {
          worst = miss;
          worst_v = v;
        }
      }
      INFO("worst vertex " << worst_v << ", |u| " << std::abs(fb.representative(worst_v)) / largest
                           << " of the largest");
      CHECK(worst < 1e-10); // 1 − cos: directions equal to ~1e-5 rad
    }
}

namespace {

/// the largest angle between a member direction of `a` and the nearest member of `b`, over vertices
double max_direction_gap(const ReSy::Reflection_field& a, const ReSy::Reflection_field& b)
{
  double worst = 0.;
  for(std::uint32_t v = 0; v < a.surface().number_of_vertices(); ++v) {
    const auto da = a.member_directions(v), db = b.member_directions(v);
    if(da.empty() || db.empty())
      continue;
    double best = pi;
    for(const auto& y : db) // atan2 of |sin| and cos: acos near 1 would turn rounding into 1e-8
      best = std::min(best, std::atan2(std::sqrt(dot(cross(da[0], y), cross(da[0], y))), dot(da[0], y)));
    worst = std::max(worst, best);
  }
  return worst;
}

} // namespace

TEST_CASE("compute_smoothest_field: the same field at every scale from 1e-150 to 1e150", "[field][robustness][scale]")
{
  // Before the solver worked in the normalized frame, coordinates near 1e60 crashed the eigensolver
  // and near 1e-85 gave a different field. Now the singular triangles, their numerators and every
  // direction are those of the unscaled mesh, and lambda scales as 1/length^2; from a random start
  // and from the multilevel start (on from one vertex here).
  const std::vector<std::pair<std::string, ReSy::Triangle_soup>> shapes = {
      {"sphere", field_test::octahedral_sphere(2)},
      {"torus", field_test::shape("torus", 12)},
      {"klein", ReSy_test::randomly_reversed(field_test::shape("klein-figure8", 10), 0.4, 2)}};
  for(const std::size_t multilevel : {std::size_t(0), std::size_t(1)})
    for(const auto& [name, soup] : shapes) {
      ReSy::Field_options options;
      options.n = 4;
      options.multilevel_vertices = multilevel;
      ReSy::Reflection_field reference;
      ReSy::Field_report reference_report;
      REQUIRE(ReSy::compute_smoothest_field(field_test::surface_of(soup), options, reference, reference_report) ==
              ReSy::Error_code::OK);
      ReSy::Singularity_report reference_singularities;
      REQUIRE(ReSy::compute_singularities(reference, reference_singularities) == ReSy::Error_code::OK);
      for(double factor : {1e-150, 1e-85, 1e-60, 3e-7, 1e39, 1e60, 1e150}) {
        INFO(name << " scaled by " << factor << (multilevel > 0 ? ", multilevel start" : ""));
        ReSy::Reflection_field field;
        ReSy::Field_report report;
        REQUIRE(ReSy::compute_smoothest_field(field_test::surface_of(field_test::scaled(soup, factor)), options, field,
                                              report) == ReSy::Error_code::OK);
        CHECK(report.converged == reference_report.converged);
        CHECK(report.coarse_levels == reference_report.coarse_levels);
        CHECK((multilevel == 0) == (report.coarse_levels == 0));
        CHECK(std::abs(report.eigenvalue * factor * factor - reference_report.eigenvalue) <=
              1e-9 * std::abs(reference_report.eigenvalue) + 1e-12);
        ReSy::Singularity_report singularities;
        REQUIRE(ReSy::compute_singularities(field, singularities) == ReSy::Error_code::OK);
        REQUIRE(singularities.singularities.size() == reference_singularities.singularities.size());
        for(std::size_t i = 0; i < singularities.singularities.size(); ++i) {
          CHECK(singularities.singularities[i].face == reference_singularities.singularities[i].face);
          CHECK(singularities.singularities[i].index_numerator ==
                reference_singularities.singularities[i].index_numerator);
        }
        CHECK(max_direction_gap(field, reference) < 1e-9);
      }
    }
}
