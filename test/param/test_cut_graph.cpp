// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/param/cut_graph.h>

#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/shapes/generate_shape.h>

#include "param_test_support.h"
#include "test_data.h"

#include <catch2/catch.hpp>

#include <set>
#include <string>

namespace {

struct Case
{
  std::shared_ptr<const ReSy::Field_surface> surface;
  ReSy::Reflection_field field;
  ReSy::Face_matchings matchings;
};

Case make_case(const ReSy::Triangle_soup& soup, int n)
{
  Case c;
  ReSy::Error_detail detail;
  REQUIRE(ReSy::make_field_surface(soup, c.surface, &detail) == ReSy::Error_code::OK);
  ReSy::Field_options options;
  options.n = n;
  ReSy::Field_report report;
  REQUIRE(ReSy::compute_smoothest_field(c.surface, options, c.field, report) == ReSy::Error_code::OK);
  REQUIRE(ReSy::compute_face_matchings(*c.surface, c.field, c.matchings, &detail) == ReSy::Error_code::OK);
  return c;
}

void check_cut(const ReSy::Surface& surface, const ReSy::Face_matchings& m, const ReSy::Cut_graph& cut)
{
  const auto& connectivity = surface.connectivity();
  const int n = m.n;
  std::size_t seams = 0, reflections = 0;
  for(std::uint32_t e = 0; e < surface.number_of_edges(); ++e) {
    const bool seam = cut.section.is_seam_edge(connectivity, e);
    seams += seam ? 1 : 0;
    if(seam)
      CHECK(cut.is_cut[e]); // every seam edge of the section lies on the cut
    if(!cut.is_cut[e]) {
      CHECK(cut.transition[e] == ReSy::Dihedral_element());
      continue;
    }
    // det M_e = -1 exactly on the seam edges of the section
    CHECK(cut.transition[e].l == (seam ? 1 : 0));
    reflections += cut.transition[e].l;
  }
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f)
    if(cut.tree_edge[f] != ReSy::Cut_graph::invalid)
      CHECK(!cut.is_cut[cut.tree_edge[f]]);
  CHECK(seams == cut.seam_edges);
  CHECK(reflections == cut.reflection_transitions);
  // closed surface cut to a disk along a graph G: chi(G) = chi(S) - 1 (per component)
  long graph_vertices = 0;
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v)
    graph_vertices += cut.cut_valence[v] > 0 ? 1 : 0;
  CHECK(graph_vertices - static_cast<long>(cut.cut_edges.size()) ==
        m.euler_characteristic - static_cast<long>(cut.components));
  for(std::uint32_t v : cut.cones)
    CHECK(cut.cut_valence[v] >= 1);
  // the transitions composed around every vertex are the rotation by its index (tree edges are identities)
  std::vector<ReSy::Surface::Oriented_corner> fan;
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v) {
    bool closed = false;
    surface.oriented_fan(*surface.lifts_begin(v), fan, closed);
    REQUIRE(closed);
    ReSy::Dihedral_element total;
    for(std::size_t i = 0; i < fan.size(); ++i) {
      const std::uint32_t f = fan[i].corner / 3, g = fan[(i + 1) % fan.size()].corner / 3;
      for(int k = 0; k < 3; ++k) {
        const auto& t = surface.triangles()[f];
        if((t[k] == v || t[(k + 1) % 3] == v) && surface.across(3 * f + k).side / 3 == g) {
          const std::uint32_t e = connectivity.edge_of_side(3 * f + k);
          const ReSy::Dihedral_element tau =
              f == m.edge_from[e] ? cut.transition[e] : ReSy::inverse(cut.transition[e], n);
          total = ReSy::compose(tau, total, n);
          break;
        }
      }
    }
    // the walk sees the first face as its section copy or the other one
    const bool reversed = fan[0].reversed != cut.section.is_reversed(fan[0].corner / 3);
    const int k = reversed ? -m.vertex_numerator[v] : m.vertex_numerator[v];
    INFO("vertex " << v);
    CHECK(total == ReSy::Dihedral_element{((k % n) + n) % n, 0});
  }
}

} // namespace

TEST_CASE("compute_cut_graph: a disk per component - reflections exactly on the section's seam - monodromy = index",
          "[unit][param][nonorientable]")
{
  for(const char* name : {"sphere", "torus", "genus", "klein-figure8", "klein-bottle", "cross-cap", "boy",
                          "boy-bryant-kusner", "torus-knot"})
    for(int n : {4, 6}) {
      INFO(name << ", N = " << n);
      const Case c = make_case(ReSy_test::randomly_reversed(param_test::shape(name, 10), 0.45, 3), n);
      ReSy::Cut_graph cut;
      ReSy::Error_detail detail;
      const ReSy::Error_code code = ReSy::compute_cut_graph(c.surface->surface(), c.matchings, cut, &detail);
      INFO(detail.message);
      REQUIRE(code == ReSy::Error_code::OK);
      CHECK(cut.components == 1);
      check_cut(c.surface->surface(), c.matchings, cut);
    }
}

TEST_CASE("compute_cut_graph: reversing stored triangles keeps the cut - the seam and the transitions",
          "[unit][param][nonorientable]")
{
  const ReSy::Triangle_soup soup = param_test::shape("klein-figure8", 12);
  const Case a = make_case(soup, 4);
  ReSy::Cut_graph cut_a;
  REQUIRE(ReSy::compute_cut_graph(a.surface->surface(), a.matchings, cut_a) == ReSy::Error_code::OK);
  for(std::uint32_t seed : {1u, 2u, 3u}) {
    // reversal only (same numbering), with the field carried over so that it is the same field
    const param_test::Scrambled s = param_test::reversed_only(soup, 0.45, seed);
    std::shared_ptr<const ReSy::Field_surface> surface;
    REQUIRE(ReSy::make_field_surface(s.soup, surface) == ReSy::Error_code::OK);
    const ReSy::Reflection_field field = param_test::transferred(a.field, surface, s);
    ReSy::Face_matchings m;
    REQUIRE(ReSy::compute_face_matchings(*surface, field, m) == ReSy::Error_code::OK);
    ReSy::Cut_graph cut;
    REQUIRE(ReSy::compute_cut_graph(surface->surface(), m, cut) == ReSy::Error_code::OK);
    check_cut(surface->surface(), m, cut);
    auto ends = [](const ReSy::Field_surface& fs, const ReSy::Cut_graph& g) {
      std::set<std::array<std::uint32_t, 2>> out;
      for(std::uint32_t e : g.cut_edges)
        out.insert(fs.edge_vertices(e));
      return out;
    };
    CHECK(ends(*surface, cut) == ends(*a.surface, cut_a));
    CHECK(cut.reflection_transitions == cut_a.reflection_transitions);
    for(std::uint32_t e = 0; e < surface->number_of_edges(); ++e)
      CHECK(cut.section.is_seam_edge(surface->surface().connectivity(), e) ==
            cut_a.section.is_seam_edge(a.surface->surface().connectivity(), e));
    // the combed labels differ by the relabelling c of the root face (a reflection if it was reversed)
    const ReSy::Dihedral_element c = param_test::relabelling(ReSy::corner_geometry(a.surface->surface()), a.matchings,
                                                             0, ReSy::corner_geometry(surface->surface()), m, 0);
    CHECK(c.l == (s.soup.triangles[0] != soup.triangles[0] ? 1 : 0));
    for(std::uint32_t e : cut.cut_edges)
      CHECK(cut.transition[e] == ReSy::compose(c, ReSy::compose(cut_a.transition[e], ReSy::inverse(c, 4), 4), 4));
  }
}

TEST_CASE("compute_cut_graph: surfaces with boundary are refused with a message", "[unit][param]")
{
  for(const char* name : {"mobius", "cylinder", "disk"}) {
    const Case c = make_case(param_test::shape(name, 8), 4);
    ReSy::Cut_graph cut;
    ReSy::Error_detail detail;
    CHECK(ReSy::compute_cut_graph(c.surface->surface(), c.matchings, cut, &detail) ==
          ReSy::Error_code::ERROR_INVALID_ARGUMENT);
    CHECK(detail.message.find("boundary") != std::string::npos);
  }
  const Case c = make_case(param_test::shape("torus", 8), 4);
  const Case other = make_case(param_test::shape("torus", 6), 4);
  ReSy::Cut_graph cut;
  CHECK(ReSy::compute_cut_graph(c.surface->surface(), other.matchings, cut) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
}
