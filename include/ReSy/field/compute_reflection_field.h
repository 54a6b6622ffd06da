// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_COMPUTE_REFLECTION_FIELD_H
#define RESY_FIELD_COMPUTE_REFLECTION_FIELD_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/field/Design_element.h>
#include <ReSy/field/Field_surface.h>
#include <ReSy/field/Reflection_field.h>
#include <ReSy/field/solve_reflection_field.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <ReSy/internal/gather_triangle_soup.h>

#include <complex>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace ReSy {

namespace internal {

inline Error_code solve_on_soup(const Triangle_soup& soup, const Field_options& options,
                                const std::vector<Design_element>& elements, Reflection_field& field,
                                Field_report& report, Error_detail* detail)
{
  std::shared_ptr<const Field_surface> surface;
  if(const Error_code code = make_field_surface(soup, surface, detail); code != Error_code::OK)
    return code;
  return elements.empty() ? compute_smoothest_field(surface, options, field, report, detail)
                          : compute_designed_field(surface, elements, options, field, report, detail);
}

} // namespace internal

/*!
 * \ingroup PkgReSyFunctions
 *
 * computes an N-ReSy field of a triangle soup and writes, for every vertex used by a triangle,
 * its power representative into `field_map` (`put(field_map, i, u)`, `i` the point index). With
 * no `elements` the field is the smoothest one (`compute_smoothest_field()`), otherwise the
 * designed one (`compute_designed_field()`); element locations index `points` and `triangles`.
 *
 * \tparam PointRange a model of `RandomAccessRange` whose value type is a point with `x()`, `y()`, `z()`
 * \tparam TriangleRange a model of `RandomAccessRange` whose value type is a range of three indices
 * \tparam ReflectionFieldMap a model of `ReflectionFieldMap` (doc/Concepts/ReflectionFieldMap.h) with
 *         `std::size_t` as key type
 *
 * \param points the soup's points
 * \param triangles the soup's triangles, as stored
 * \param field_map receives the power representative of every used vertex
 * \param options the symmetry order and solver knobs
 * \param elements design elements (empty: the smoothest field)
 * \param report optional output: the solver report
 * \param field optional output: the field with its frames (for directions and interpolation)
 * \param detail optional output: a one-line description of a failure
 * \returns `OK`, the input errors of `make_field_surface()`, or the solver errors
 */
template <typename PointRange, typename TriangleRange, typename ReflectionFieldMap,
          // keeps `compute_reflection_field(mesh, map, options)` unambiguous
          typename = std::enable_if_t<!std::is_same<std::decay_t<ReflectionFieldMap>, Field_options>::value>>
Error_code compute_reflection_field(const PointRange& points, const TriangleRange& triangles,
                                    ReflectionFieldMap field_map, const Field_options& options = Field_options(),
                                    const std::vector<Design_element>& elements = std::vector<Design_element>(),
                                    Field_report* report = nullptr, Reflection_field* field = nullptr,
                                    Error_detail* detail = nullptr)
{
  Triangle_soup soup;
  if(const Error_code code = internal::gather_triangle_soup(points, triangles, soup); code != Error_code::OK)
    return code;
  Reflection_field result;
  Field_report local_report;
  const Error_code code = internal::solve_on_soup(soup, options, elements, result, local_report, detail);
  if(report)
    *report = local_report;
  if(code != Error_code::OK)
    return code;
  for(std::uint32_t v = 0; v < result.number_of_vertices(); ++v)
    if(result.surface().is_used_vertex(v))
      put(field_map, static_cast<std::size_t>(v), result.representative(v));
  if(field)
    *field = std::move(result);
  return Error_code::OK;
}

/*!
 * \ingroup PkgReSyFunctions
 *
 * the same on a triangle mesh: `put(field_map, v, u)` for every vertex `v` of `mesh` that lies on a
 * face. The mesh is read as a soup (vertices numbered in the order of `vertices(mesh)`, faces in
 * the order of `faces(mesh)`; design element locations use these numbers); a `FaceGraph` is
 * orientable by construction, so the result is an ordinary N-RoSy field there, but the same call
 * works on the cut-open section of a non-orientable surface.
 *
 * \tparam TriangleMesh a model of `FaceListGraph` with triangle faces
 * \tparam VertexFieldMap a model of `ReflectionFieldMap` with
 *         `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type
 * \tparam NamedParameters a sequence of named parameters among `vertex_point_map`
 */
template <typename TriangleMesh, typename VertexFieldMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Error_code compute_reflection_field(const TriangleMesh& mesh, VertexFieldMap field_map,
                                    const Field_options& options = Field_options(),
                                    const std::vector<Design_element>& elements = std::vector<Design_element>(),
                                    Field_report* report = nullptr, Reflection_field* field = nullptr,
                                    Error_detail* detail = nullptr,
                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  const auto vpm =
      CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                         get_const_property_map(CGAL::vertex_point, mesh));
  Triangle_soup soup;
  std::vector<vertex_descriptor> descriptors;
  std::unordered_map<vertex_descriptor, std::uint32_t> index;
  for(vertex_descriptor v : vertices(mesh)) {
    index.emplace(v, static_cast<std::uint32_t>(descriptors.size()));
    descriptors.push_back(v);
    const auto& p = get(vpm, v);
    soup.points.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
  }
  for(const auto f : faces(mesh)) {
    std::array<std::uint32_t, 3> t{};
    std::size_t n = 0;
    for(const auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh)) {
      if(n == 3)
        return Error_code::ERROR_DEGENERATE_POLYGON;
      t[n++] = index.at(target(h, mesh));
    }
    if(n != 3)
      return Error_code::ERROR_DEGENERATE_POLYGON;
    soup.triangles.push_back(t);
  }
  Reflection_field result;
  Field_report local_report;
  const Error_code code = internal::solve_on_soup(soup, options, elements, result, local_report, detail);
  if(report)
    *report = local_report;
  if(code != Error_code::OK)
    return code;
  for(std::uint32_t v = 0; v < result.number_of_vertices(); ++v)
    if(result.surface().is_used_vertex(v))
      put(field_map, descriptors[v], result.representative(v));
  if(field)
    *field = std::move(result);
  return Error_code::OK;
}

} // namespace ReSy

#endif // RESY_FIELD_COMPUTE_REFLECTION_FIELD_H
