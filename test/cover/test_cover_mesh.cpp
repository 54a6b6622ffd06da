// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/cover/cover_mesh.h>

#include "cover_test_support.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <catch2/catch.hpp>

#include <map>

namespace {

// The archetype of the CoverLayer concept (doc/Concepts/CoverLayer.h): only what the concept promises.
template <typename Key>
struct Cover_layer_archetype
{
  using key_type = Key;
  using value_type = ReSy::Cover_face_label;
  using reference = ReSy::Cover_face_label;
  using category = boost::writable_property_map_tag;

  std::map<Key, ReSy::Cover_face_label>* labels;

  friend void put(Cover_layer_archetype map, key_type k, const ReSy::Cover_face_label& label)
  {
    (*map.labels)[k] = label;
  }
};

using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

} // namespace

TEST_CASE("put_cover_layers: the archetype of CoverLayer receives every cover face", "[unit][concept]")
{
  const auto c = cover_test::sphere_with_two_groups(3, 16, 0.3, 2);
  const ReSy::Branched_cover cover = cover_test::cover_of(c);
  const ReSy::Cover_cut_graph cut = cover_test::cut_of(cover, false);
  std::map<std::size_t, ReSy::Cover_face_label> labels;
  ReSy::put_cover_layers(cover, cut, Cover_layer_archetype<std::size_t>{&labels});
  REQUIRE(labels.size() == cover.number_of_faces());
  // every base face has one face on each layer
  std::map<std::uint32_t, std::vector<int>> layers_of_face;
  for(const auto& [k, label] : labels) {
    CHECK(label.base_face == cover.base_face[k]);
    CHECK(label.sheet == cover.sheet[k]);
    layers_of_face[label.base_face].push_back(label.layer);
  }
  for(auto& [f, layers] : layers_of_face) {
    std::sort(layers.begin(), layers.end());
    CHECK(layers == std::vector<int>{0, 1, 2});
  }
  // and a vector property map is a model too
  std::vector<ReSy::Cover_face_label> vector_labels(cover.number_of_faces());
  ReSy::put_cover_layers(cover, cut, CGAL::make_property_map(vector_labels));
  CHECK(vector_labels.back().base_face == cover.base_face.back());
}

TEST_CASE("copy_cover_to_mesh: orientable covers become valid closed Surface_mesh with the cover's chi",
          "[unit][concept]")
{
  const std::vector<cover_test::Field_case> cases{cover_test::sphere_with_two_groups(4, 16, 0.4, 1),
                                                  cover_test::flat_klein_field(2, {0., 1., 0.}, 0.4, 3)};
  for(const auto& c : cases) {
    INFO(c.name);
    const ReSy::Branched_cover cover = cover_test::cover_of(c);
    const ReSy::Cover_cut_graph cut = cover_test::cut_of(cover, false);
    Mesh mesh;
    std::map<Mesh::Face_index, ReSy::Cover_face_label> labels;
    REQUIRE(ReSy::copy_cover_to_mesh(cover, cut, mesh, Cover_layer_archetype<Mesh::Face_index>{&labels}) ==
            ReSy::Error_code::OK);
    CHECK(CGAL::is_valid_polygon_mesh(mesh));
    CHECK(CGAL::is_closed(mesh));
    CHECK(labels.size() == cover.number_of_faces());
    const long chi = long(num_vertices(mesh)) - long(num_edges(mesh)) + long(num_faces(mesh));
    CHECK(chi == cover.riemann_hurwitz.predicted);
    // the layer map as a Surface_mesh property map
    Mesh again;
    auto layer_map = again.add_property_map<Mesh::Face_index, ReSy::Cover_face_label>("f:resy_cover_layer").first;
    REQUIRE(ReSy::copy_cover_to_mesh(cover, cut, again, layer_map) == ReSy::Error_code::OK);
    std::size_t on_layer_0 = 0;
    for(const auto f : faces(again))
      on_layer_0 += layer_map[f].layer == 0 ? 1 : 0;
    CHECK(on_layer_0 == cover.base.number_of_faces());
  }
}

TEST_CASE("copy_cover_to_mesh: a non-orientable cover is refused", "[unit][nonorientable]")
{
  const ReSy::Branched_cover cover = cover_test::cover_of(cover_test::hemicube_cross_field(4, 0.3, 0., 1));
  Mesh mesh;
  std::map<Mesh::Face_index, ReSy::Cover_face_label> labels;
  ReSy::Error_detail detail;
  CHECK(ReSy::copy_cover_to_mesh(cover, cover_test::cut_of(cover, false), mesh,
                                 Cover_layer_archetype<Mesh::Face_index>{&labels},
                                 &detail) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
  CHECK(num_faces(mesh) == 0);
}
