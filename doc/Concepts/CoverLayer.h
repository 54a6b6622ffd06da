// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Documentation only: this file is not compiled.

/*!
\ingroup PkgReSyConcepts
\cgalConcept

A `CoverLayer` map receives, for every face of an N-fold branched cover, where the face lies:
its *layer* (the copy of the base it belongs to once the cover is cut along its essential cut
graph, `ReSy::Cover_cut_graph::layer_of()`), its *sheet* (its direction label in its base face), its
base face and the input face under it, as a `ReSy::Cover_face_label`. `ReSy::put_cover_layers()`
writes it with `put(map, c, label)` for every cover face index `c`; `ReSy::copy_cover_to_mesh()`
writes it for every face descriptor it creates. Viewers colour the layers from it; layouts group
faces by it.

Layers are what a picture of a cover shows as different colours: within a layer the lifted vector
field is continuous and the layer is consistently oriented (off the cut), and crossing a cut path
moves a face to the layer given by the path's jump. A sheet label alone is not coherent across
edges (the matchings renumber it), which is why the map gets both.

\cgalRefines `WritablePropertyMap`

\cgalHasModel `CGAL::Pointer_property_map<ReSy::Cover_face_label>::type` (from
`CGAL::make_property_map(std::vector<ReSy::Cover_face_label>&)`), key `std::size_t` \cgalHasModel
`CGAL::Surface_mesh<P>::Property_map<Face_index, ReSy::Cover_face_label>`, key `Face_index` \cgalHasModel any
`boost::associative_property_map` over a map from the key type to `ReSy::Cover_face_label`
*/
class CoverLayer
{
public:
  /// the cover face index (`std::size_t`) or `boost::graph_traits<PolygonMesh>::face_descriptor`
  typedef unspecified_type key_type;
  /// any type assignable from `ReSy::Cover_face_label`
  typedef unspecified_type value_type;
  typedef unspecified_type reference;
  typedef boost::writable_property_map_tag category;

  /// stores the label of face `k`
  friend void put(CoverLayer map, key_type k, const ReSy::Cover_face_label& label);
};
