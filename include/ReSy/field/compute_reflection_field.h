// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_COMPUTE_REFLECTION_FIELD_H
#define RESY_FIELD_COMPUTE_REFLECTION_FIELD_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/field/Design_element.h>
#include <ReSy/field/Reflection_field_solver_3.h>
#include <ReSy/internal/gather_triangle_soup.h>
#include <ReSy/internal/parameters.h>

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace ReSy {

namespace internal {

/// adds the `design_elements` of `np` (if any) with `add`
template <typename NamedParameters, typename Add>
void add_design_elements(const NamedParameters& np, Add add)
{
  if constexpr(has_parameter<NamedParameters, internal_np::design_elements_t>()) {
    const auto elements = CGAL::parameters::get_parameter(np, internal_np::design_elements);
    for(const Design_element& e : elements)
      add(e);
  }
}

template <typename DirectionMap, typename NamedParameters>
constexpr bool is_map_then_parameters()
{
  return !is_named_parameters<DirectionMap>::value && is_named_parameters<NamedParameters>::value;
}

} // namespace internal

/*!
 * \ingroup PkgReSyFunctions
 *
 * computes an N-ReSy field of a triangle mesh and writes one unit direction per vertex into
 * `directions`. With no `design_elements` the field is the smoothest one
 * (`compute_smoothest_field()`), otherwise the designed one (`compute_designed_field()`).
 *
 * **What the mesh is.** The mesh is read as it is: its faces, traversed as their halfedges run,
 * form a consistently oriented surface, and no check of orientability is needed because a
 * halfedge mesh cannot hold anything else (`CGAL::Surface_mesh` and `CGAL::Polyhedron_3` refuse a
 * face whose orientation clashes with its neighbours'). A non-orientable surface comes in either
 * as a polygon soup (the overload taking `points` and `polygons`, e.g. from
 * `CGAL::IO::read_polygon_soup()`, which reads a Klein bottle that `CGAL::IO::read_polygon_mesh()`
 * refuses), or cut open into a mesh together with its gluing (the overload taking `glued` and `seam`).
 *
 * **What is written.** For every vertex `v` on a face, `put(directions, v, d)` with `d` a unit
 * `Vector_3` of the traits: the first of the field's N directions at `v`, in the tangent plane
 * orthogonal to the unit normal `n` written to `vertex_normal_map` (if given). The N directions are
 * `d` rotated about `n` by `2πj/N`, j = 0..N−1 (the set is the same for `−n`); `n` agrees with the
 * orientation of the mesh's faces around `v`. Vertices on no face are not written.
 * `vertex_tangent_direction()` says how this relates to the field's own frames.
 *
 * \tparam TriangleMesh a model of `FaceListGraph` with triangle faces
 * \tparam VertexDirectionMap a model of `ReflectionDirectionMap` with
 *         `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type
 * \tparam NamedParameters a sequence of named parameters: `ReSy::parameters::...` (all names below,
 *         in any order) or `CGAL::parameters::...` (only CGAL's names)
 *
 * \param tmesh the triangle mesh
 * \param directions receives one unit direction per vertex on a face
 * \param np an optional sequence of named parameters among the ones listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{the points of the vertices of `tmesh`}
 *     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key type and `%Point_3` as value
 * type} \cgalParamDefault{`get(CGAL::vertex_point, tmesh)`} \cgalParamNEnd \cgalParamNBegin{geom_traits}
 *     \cgalParamDescription{an instance of a geometric traits class}
 *     \cgalParamType{a model of `ReflectionFieldTraits_3`}
 *     \cgalParamDefault{the CGAL kernel of the point type, from `CGAL::Kernel_traits`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_index_map, face_index_map}
 *     \cgalParamDescription{the numberings used by the locations of `design_elements`}
 *     \cgalParamType{models of `ReadablePropertyMap` with `vertex_descriptor` (`face_descriptor`) as key type and an
 * integer value type, a numbering 0..n-1} \cgalParamDefault{`CGAL::get_initialized_vertex_index_map(tmesh)`,
 * `CGAL::get_initialized_face_index_map(tmesh)`} \cgalParamNEnd \cgalParamNBegin{symmetry_order}
 *     \cgalParamDescription{the symmetry order N (`Field_options::n`)}
 *     \cgalParamType{`int`, 1 ≤ N ≤ `Field_options::max_symmetry`}
 *     \cgalParamDefault{4}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{boundary_condition}
 *     \cgalParamDescription{what happens at the boundary}
 *     \cgalParamType{`ReSy::Boundary_condition`}
 *     \cgalParamDefault{`Boundary_condition::FREE`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{laplacian_weights}
 *     \cgalParamType{`ReSy::Laplacian_weights`}
 *     \cgalParamDefault{`Laplacian_weights::COTAN`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{linear_solver}
 *     \cgalParamType{`ReSy::Linear_solver_kind`}
 *     \cgalParamDefault{`Linear_solver_kind::AUTOMATIC`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{eigen_tolerance, linear_tolerance}
 *     \cgalParamDescription{`Field_options::tolerance` and `Field_options::linear_tolerance`}
 *     \cgalParamType{`double`}
 *     \cgalParamDefault{`1e-8`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{number_of_iterations, random_seed}
 *     \cgalParamDescription{`Field_options::max_iterations` and `Field_options::seed` (CGAL's names)}
 *     \cgalParamDefault{500 and 1}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{field_options}
 *     \cgalParamDescription{all knobs at once, read before the single knobs above (which override it)}
 *     \cgalParamType{`ReSy::Field_options`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{design_elements}
 *     \cgalParamDescription{constraints of a designed field, their locations in the numbering of
 *       `vertex_index_map` and `face_index_map` (face locations: barycentric coordinates in the order
 *       of `CGAL::Polygon_mesh_processing::Face_location`); `Reflection_field_solver_3` makes them from descriptors}
 *     \cgalParamType{a range of `ReSy::Design_element` (copied)}
 *     \cgalParamDefault{none: the smoothest field}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{singularity_output_iterator}
 *     \cgalParamDescription{receives every face of nonzero index as a `ReSy::Singular_point<face_descriptor, Point_3>`}
 *     \cgalParamType{a model of `SingularityOutputIterator`}
 *     \cgalParamDefault{none: singularities are not computed}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_normal_map}
 *     \cgalParamDescription{receives the unit normal `n` of each vertex's tangent plane (see above)}
 *     \cgalParamType{a model of `WritablePropertyMap` with `vertex_descriptor` as key type and `Vector_3` as value
 * type} \cgalParamNEnd \cgalParamNBegin{solver_report, singularity_report, reflection_field, error_detail}
 *     \cgalParamDescription{receive the `ReSy::Field_report`, the `ReSy::Singularity_report`, the
 *       `ReSy::Reflection_field` itself (for interpolation, streamlines, files) and a failure's one-line description}
 *     \cgalParamType{a reference to the object (kept by reference)}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \returns `OK`; `ERROR_DEGENERATE_POLYGON` for a face that is not a triangle or has a repeated
 * vertex; `ERROR_NON_MANIFOLD_EDGE` for two edges between the same two vertices (ReSy knows an edge
 * by its vertices); `ERROR_INVALID_ARGUMENT` for bad knobs, index maps or elements; the errors of
 * `make_field_surface()` and of the solvers. Nothing is written on failure.
 * \warning The field is computed in `double` (coordinates through `CGAL::to_double()`), whatever the kernel.
 * \sa `Reflection_field_solver_3` to solve repeatedly on one mesh
 */
template <typename TriangleMesh, typename VertexDirectionMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters,
          std::enable_if_t<internal::is_named_parameters<NamedParameters>::value, int> = 0>
Error_code compute_reflection_field(const TriangleMesh& tmesh, VertexDirectionMap directions,
                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  using Geometry = internal::Mesh_geometry<TriangleMesh, NamedParameters>;
  Reflection_field_solver_3<TriangleMesh, typename Geometry::Geom_traits> solver(Geometry::traits(np));
  if(const Error_code code = solver.set_mesh(tmesh, np); code != Error_code::OK)
    return code;
  internal::add_design_elements(np, [&](const Design_element& e) { solver.add_design_element(e); });
  return solver.solve(directions, np);
}

/*!
 * \ingroup PkgReSyFunctions
 *
 * the same on a mesh that is cut open, with the gluing of its border edges: the surface is `tmesh`
 * with every border halfedge `h` glued to the border halfedge `get(glued, h)`, with a flip where
 * `get(seam, edge(h, tmesh))` is `true` (see `Reflection_field_solver_3::set_mesh()`). A Klein
 * bottle is a cylinder whose two border loops are glued with a flip. The field lives on the glued
 * surface: two vertices of `tmesh` that the gluing identifies get the same direction, and normals
 * that follow the orientation of `tmesh` around each of them. Singularities are faces of `tmesh`.
 *
 * \tparam BorderGluingMap a model of `ReadablePropertyMap` with `halfedge_descriptor` as key and
 *         value type: `null_halfedge()` except at glued border halfedges
 * \tparam SeamEdgeMap a model of `ReadablePropertyMap` with `edge_descriptor` as key type and `bool` as value type
 *
 * Named parameters as above. \returns also the gluing errors of `Reflection_field_solver_3::set_mesh()`.
 */
template <typename TriangleMesh, typename BorderGluingMap, typename SeamEdgeMap, typename VertexDirectionMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters,
          std::enable_if_t<internal::is_map_then_parameters<VertexDirectionMap, NamedParameters>(), int> = 0>
Error_code compute_reflection_field(const TriangleMesh& tmesh, BorderGluingMap glued, SeamEdgeMap seam,
                                    VertexDirectionMap directions,
                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  using Geometry = internal::Mesh_geometry<TriangleMesh, NamedParameters>;
  Reflection_field_solver_3<TriangleMesh, typename Geometry::Geom_traits> solver(Geometry::traits(np));
  if(const Error_code code = solver.set_mesh(tmesh, glued, seam, np); code != Error_code::OK)
    return code;
  internal::add_design_elements(np, [&](const Design_element& e) { solver.add_design_element(e); });
  return solver.solve(directions, np);
}

/*!
 * \ingroup PkgReSyFunctions
 *
 * the same on a polygon soup, which may be non-orientable and stored with any vertex orders: the
 * points and polygons of `CGAL::IO::read_polygon_soup()` go in as they are. Polygons with more than
 * three vertices are split as ReSy's readers split them (`ReSy::triangulate_polygons()`), keeping
 * their vertex order; the triangle numbers of singularities and of `design_elements` are those of
 * that split (the polygons' own numbers when all are triangles). `put(directions, i, d)` for every
 * point index `i` used by a polygon; the normal at `i` agrees with the stored orientation of the
 * first polygon (smallest number) containing `i`.
 *
 * \tparam PointRange a model of `RandomAccessRange` (e.g. `std::vector<Point_3>`)
 * \tparam PolygonRange a model of `RandomAccessRange` whose value type is a range of indices into `points`
 * \tparam PointDirectionMap a model of `ReflectionDirectionMap` with `std::size_t` as key type
 *
 * Named parameters as above, with `point_map` instead of `vertex_point_map` (a model of
 * `ReadablePropertyMap` whose key type is the value type of `PointRange`; default: the identity)
 * and without the index maps. Singularities are `ReSy::Singular_point<std::size_t, Point_3>`.
 *
 * \returns `OK`; `ERROR_INDEX_OUT_OF_RANGE` for an index past `points`; `ERROR_DEGENERATE_POLYGON` for a
 * polygon with fewer than three vertices or a repeated one; the errors of `make_field_surface()`
 * (for example `ERROR_NON_MANIFOLD_EDGE`) and of the solvers
 */
template <typename PointRange, typename PolygonRange, typename PointDirectionMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters,
          std::enable_if_t<internal::is_map_then_parameters<PointDirectionMap, NamedParameters>(), int> = 0>
Error_code compute_reflection_field(const PointRange& points, const PolygonRange& polygons,
                                    PointDirectionMap directions,
                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  using Geometry = internal::Soup_geometry<PointRange, NamedParameters>;
  const typename Geometry::Geom_traits traits = Geometry::traits(np);
  Error_detail* detail = internal::get_output<Error_detail>(np, internal_np::error_detail);
  Triangle_soup soup;
  if(const Error_code code =
         internal::gather_polygon_soup(points, polygons, Geometry::point_map(np), traits, soup, nullptr, detail);
     code != Error_code::OK)
    return code;
  internal::Field_facade_core core;
  core.options = internal::field_options(np);
  if(const Error_code code = core.bind(soup, {}, nullptr, detail); code != Error_code::OK)
    return code;
  internal::add_design_elements(np, [&](const Design_element& e) { core.solver.add_design_element(e); });
  return internal::solve_and_write<typename Geometry::Geom_traits, std::size_t>(
      core, traits, [](std::size_t i) { return i; }, [](std::uint32_t t) { return static_cast<std::size_t>(t); },
      directions, np);
}

} // namespace ReSy

#endif // RESY_FIELD_COMPUTE_REFLECTION_FIELD_H
