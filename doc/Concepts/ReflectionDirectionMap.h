// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Documentation only: this file is not compiled.

/*!
\ingroup PkgReSyConcepts
\cgalConcept

A `ReflectionFieldMap` receives one N-ReSy field value per vertex: the complex power
representative `u = z^N` of the field's N directions, expressed in the vertex frame of
`ReSy::Field_surface` (the flattened one-ring of the vertex's chosen lift in the orientation
double cover). `ReSy::compute_reflection_field()` writes it with `put(map, key, u)` for every vertex
that lies on a triangle; other keys are not touched.

The value alone is not a direction: it needs the frame convention (`Reflection_field::frame_convention`)
and the mesh. To get 3D directions, ask for the `ReSy::Reflection_field` output as well, or rebuild it
from the values with `ReSy::Reflection_field(surface, n, values)`.

\cgalRefines `WritablePropertyMap`

\cgalHasModel `CGAL::Pointer_property_map<std::complex<double>>::type` (from `CGAL::make_property_map(std::vector<std::complex<double>>&)`), key `std::size_t`
\cgalHasModel `CGAL::Surface_mesh<P>::Property_map<Vertex_index, std::complex<double>>`, key `Vertex_index`
\cgalHasModel any `boost::associative_property_map` over a map from the key type to `std::complex<double>`
*/
class ReflectionFieldMap
{
public:
  /// the vertex index (`std::size_t` for soups) or `boost::graph_traits<TriangleMesh>::vertex_descriptor`
  typedef unspecified_type key_type;
  /// any type assignable from `std::complex<double>`, e.g. `std::complex<double>` itself, or a small
  /// struct with a converting constructor
  typedef unspecified_type value_type;
  typedef unspecified_type reference;
  typedef boost::writable_property_map_tag category;

  /// stores the representative `u` of vertex `k`
  friend void put(ReflectionFieldMap map, key_type k, const std::complex<double>& u);
};
