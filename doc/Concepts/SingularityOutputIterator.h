// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Documentation only: this file is not compiled.

/*!
\ingroup PkgReSyConcepts
\cgalConcept

An output iterator that receives the singularities of a field, one
`ReSy::Singular_point<FaceDescriptor, Point_3>` per face of nonzero index: the face, the
barycentric coordinates of the point where the interpolated field vanishes (in the order of
`CGAL::Polygon_mesh_processing::Face_location`), the same point in space, and the index numerator
`k` (the index is `k/N`). On a closed surface the numerators add up to N·χ (Poincaré–Hopf); with a
boundary, to N·χ plus the boundary's turning (`ReSy::Singularity_report::boundary_turning_sum`).

`ReSy::compute_reflection_field()` and `ReSy::Reflection_field_solver_3::solve()` take it as the
`singularity_output_iterator` named parameter, copy it, and write with `*out++ = s`. Use an
iterator whose copies write to the same place.

`FaceDescriptor` is `boost::graph_traits<TriangleMesh>::face_descriptor`, or `std::size_t` (a
triangle number) for soups; `Point_3` is the traits' point type (`ReflectionFieldTraits_3`).

\cgalRefines `OutputIterator`

\cgalHasModel `std::back_insert_iterator<std::vector<ReSy::Singular_point<FaceDescriptor, Point_3>>>`

The archetype is `archetype::Singularity_output` in `test/field/test_field_concept_archetypes.cpp`.
*/
class SingularityOutputIterator
{};
