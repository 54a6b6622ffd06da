// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Documentation only: this file is not compiled.

/*!
\ingroup PkgReSyConcepts
\cgalConcept

The geometric traits of ReSy's CGAL facade (`ReSy::compute_reflection_field()`,
`ReSy::Reflection_field_solver_3`, `ReSy::triangulate_polygons()`,
`ReSy::build_orientation_double_cover()`). The facade computes in `double`: it reads the
coordinates of the input points through the coordinate functors and `CGAL::to_double()`, and
constructs the output points and vectors from `double` coordinates. No predicate is needed.

\cgalHasModel every CGAL kernel, e.g. `CGAL::Exact_predicates_inexact_constructions_kernel`,
`CGAL::Exact_predicates_exact_constructions_kernel`, `CGAL::Simple_cartesian<double>`

The archetype is `archetype::Traits` in `test/field/test_field_concept_archetypes.cpp`.
*/
class ReflectionFieldTraits_3
{
public:
  /// a number type constructible from `double`, accepted by `CGAL::to_double()`
  typedef unspecified_type FT;
  /// the point type: the value type of the input point maps and of `ReSy::Singular_point::point`
  typedef unspecified_type Point_3;
  /// the vector type of the directions and normals written
  typedef unspecified_type Vector_3;

  /// function objects with `FT operator()(const Point_3&)` and `FT operator()(const Vector_3&)`
  /// returning the x, y and z coordinate
  typedef unspecified_type Compute_x_3;
  typedef unspecified_type Compute_y_3;
  typedef unspecified_type Compute_z_3;
  /// a function object with `Point_3 operator()(const FT& x, const FT& y, const FT& z)`
  typedef unspecified_type Construct_point_3;
  /// a function object with `Vector_3 operator()(const FT& x, const FT& y, const FT& z)`
  typedef unspecified_type Construct_vector_3;

  Compute_x_3 compute_x_3_object() const;
  Compute_y_3 compute_y_3_object() const;
  Compute_z_3 compute_z_3_object() const;
  Construct_point_3 construct_point_3_object() const;
  Construct_vector_3 construct_vector_3_object() const;
};
