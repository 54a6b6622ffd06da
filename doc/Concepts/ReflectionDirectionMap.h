// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Documentation only: this file is not compiled.

/*!
\ingroup PkgReSyConcepts
\cgalConcept

A `ReflectionDirectionMap` receives one direction of an N-ReSy field per vertex: a unit
`Vector_3` of the traits (a model of `ReflectionFieldTraits_3`, by default the kernel of the
point type), the first of the field's N directions at the vertex. The other N−1 are it rotated
about the vertex normal by `2πj/N`; the normal is what the `vertex_normal_map` named parameter
receives, and the set of N directions is the same for either sign of it. On a non-orientable
surface no continuous choice of normals exists, so the directions alone are not continuous either:
only the sets of N lines are.

`ReSy::compute_reflection_field()` and `ReSy::Reflection_field_solver_3::solve()` write it with
`put(map, key, d)` for every vertex on a face (for a soup: every point index used by a polygon);
other keys are not touched, and nothing is written when the computation fails. The same concept
serves for the `vertex_normal_map` output.

\cgalRefines `WritablePropertyMap`

\cgalHasModel `CGAL::Pointer_property_map<Vector_3>::type` (from `CGAL::make_property_map(std::vector<Vector_3>&)`), key
`std::size_t` \cgalHasModel `CGAL::Surface_mesh<P>::Property_map<Vertex_index, Vector_3>`, key `Vertex_index`
\cgalHasModel any `boost::associative_property_map` over a map from the key type to `Vector_3`

The archetype is `archetype::Direction_map` in `test/field/test_field_concept_archetypes.cpp`.
*/
class ReflectionDirectionMap
{
public:
  /// `boost::graph_traits<TriangleMesh>::vertex_descriptor`, or `std::size_t` for soups
  typedef unspecified_type key_type;
  /// the traits' `Vector_3`
  typedef unspecified_type value_type;
  typedef unspecified_type reference;
  typedef boost::writable_property_map_tag category;

  /// stores the direction `d` of vertex `k`
  friend void put(ReflectionDirectionMap map, key_type k, const value_type& d);
};
