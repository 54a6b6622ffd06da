// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SURFACE_BUILD_ORIENTATION_DOUBLE_COVER_H
#define RESY_SURFACE_BUILD_ORIENTATION_DOUBLE_COVER_H

#include <ReSy/Error_code.h>
#include <ReSy/internal/gather_triangle_soup.h>
#include <ReSy/internal/parameters.h>
#include <ReSy/surface/Surface.h>
#include <ReSy/Triangle_soup.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <array>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace ReSy {

namespace internal {

/// `p` as a point of the cover: a copy if the types agree, else built from its coordinates as doubles
template <typename CoverPoint, typename Point, typename GeomTraits>
CoverPoint cover_point(const Point& p, const GeomTraits& traits)
{
  if constexpr(std::is_same<std::decay_t<Point>, CoverPoint>::value)
    return p;
  else {
    const Point_3d q = point_coordinates(traits, p);
    return CoverPoint(q[0], q[1], q[2]);
  }
}

} // namespace internal

/*!
 * \ingroup PkgReSyFunctions
 *
 * builds the orientation double cover of a polygon soup into a caller's mesh: every triangle of
 * the soup becomes two faces of `cover` (its stored vertex order and the reverse), glued so that
 * `cover` is consistently oriented, with vertices from the corner union-find (never by position).
 * The soup may be non-orientable or stored with any vertex orders: the points and polygons of
 * `CGAL::IO::read_polygon_soup()` go in as they are. Polygons with more than three vertices are
 * split as `triangulate_polygons()` splits them; `base_face` refers to those triangles.
 *
 * \tparam PointRange a model of `RandomAccessRange` (e.g. `std::vector<Point_3>`)
 * \tparam PolygonRange a model of `RandomAccessRange` whose value type is a range of indices into `points`
 * \tparam PolygonMesh a model of `MutableFaceGraph`, empty on entry
 * \tparam BaseFaceMap a model of `WritablePropertyMap` with `boost::graph_traits<PolygonMesh>::%face_descriptor`
 *         as key type and `std::size_t` (or any integer) as value type
 * \tparam ReversedMap a model of `WritablePropertyMap` with `face_descriptor` as key type and `bool` as value type
 * \tparam BaseVertexMap a model of `WritablePropertyMap` with `boost::graph_traits<PolygonMesh>::%vertex_descriptor`
 *         as key type and an integer value type
 * \tparam NamedParameters a sequence of named parameters (`ReSy::parameters::` or `CGAL::parameters::`)
 *
 * \param points the soup's points
 * \param polygons the soup's polygons, as stored
 * \param cover receives the double cover
 * \param base_face receives, for every face of `cover`, the index of its triangle
 * \param reversed receives `true` for the copy whose vertex order is the reverse of the stored one
 * \param base_vertex receives, for every vertex of `cover`, the index of its point in `points`
 * \param np an optional sequence of named parameters among the ones listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{point_map}
 *     \cgalParamDescription{the points of the soup}
 *     \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type of `PointRange`}
 *     \cgalParamDefault{the identity}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits}
 *     \cgalParamDescription{the traits of the soup's points}
 *     \cgalParamType{a model of `ReflectionFieldTraits_3`}
 *     \cgalParamDefault{the CGAL kernel of the soup's point type}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{the points of `cover` (written): copies of the soup's points if the types agree, else built
 * from their coordinates as doubles} \cgalParamType{a model of `WritablePropertyMap` with `vertex_descriptor` as key
 * type} \cgalParamDefault{`get(CGAL::vertex_point, cover)`} \cgalParamNEnd \cgalParamNBegin{error_detail}
 *     \cgalParamDescription{receives a one-line description of a failure}
 *     \cgalParamType{`ReSy::Error_detail&`}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \returns `Error_code::OK`; `ERROR_INDEX_OUT_OF_RANGE` or `ERROR_DEGENERATE_POLYGON` for bad polygons;
 * `ERROR_NON_MANIFOLD_EDGE` when an edge has three or more faces (no double cover exists); `cover` is then empty.
 * \sa `Surface::double_cover()`, the same cover as a `CGAL::Surface_mesh` inside the one surface value
 */
template <typename PointRange, typename PolygonRange, typename PolygonMesh, typename BaseFaceMap, typename ReversedMap,
          typename BaseVertexMap, typename NamedParameters = CGAL::parameters::Default_named_parameters>
Error_code build_orientation_double_cover(const PointRange& points, const PolygonRange& polygons, PolygonMesh& cover,
                                          BaseFaceMap base_face, ReversedMap reversed, BaseVertexMap base_vertex,
                                          const NamedParameters& np = CGAL::parameters::default_values())
{
  using vertex_descriptor = typename boost::graph_traits<PolygonMesh>::vertex_descriptor;
  using face_descriptor = typename boost::graph_traits<PolygonMesh>::face_descriptor;
  using Soup = internal::Soup_geometry<PointRange, NamedParameters>;
  using VPM = typename CGAL::GetVertexPointMap<PolygonMesh, NamedParameters>::type;
  using Point = typename boost::property_traits<VPM>::value_type;
  const VPM vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::vertex_point),
                                                     get_property_map(CGAL::vertex_point, cover));
  const auto point_map = Soup::point_map(np);
  const auto traits = Soup::traits(np);
  Error_detail* detail = internal::get_output<Error_detail>(np, internal_np::error_detail);

  // Gather into the compiled core's arrays; make_surface() validates them.
  Triangle_soup soup;
  if(const Error_code code = internal::gather_polygon_soup(points, polygons, point_map, traits, soup, nullptr, detail);
     code != Error_code::OK)
    return code;
  Surface_requirements requirements;
  requirements.allow_repeated_vertices = false;
  requirements.allow_nonmanifold_edges = false;
  std::shared_ptr<const Surface> surface;
  if(const Error_code code = make_surface(std::move(soup), surface, requirements, detail); code != Error_code::OK)
    return code;
  const Cover_connectivity& c = surface->cover_connectivity();

  // Scatter: one vertex per cover vertex, two faces per triangle, through CGAL's Euler operations
  // (the cover is an oriented manifold, so every add_face succeeds).
  std::vector<vertex_descriptor> vertices(c.number_of_vertices());
  for(std::uint32_t v = 0; v < c.number_of_vertices(); ++v) {
    vertices[v] = add_vertex(cover);
    put(vpm, vertices[v], internal::cover_point<Point>(get(point_map, points[c.base_vertex(v)]), traits));
    put(base_vertex, vertices[v], c.base_vertex(v));
  }
  for(std::uint32_t cf = 0; cf < c.number_of_faces(); ++cf) {
    const std::uint32_t h = 3 * cf;
    const std::array<vertex_descriptor, 3> cycle{vertices[c.source(h)], vertices[c.target(h)],
                                                 vertices[c.target(Cover_connectivity::next(h))]};
    const face_descriptor f = CGAL::Euler::add_face(cycle, cover);
    if(f == boost::graph_traits<PolygonMesh>::null_face()) {
      clear(cover);
      return internal::fail(Error_code::ERROR_NON_MANIFOLD_EDGE, detail, "the cover could not be built face by face");
    }
    put(base_face, f, cf / 2);
    put(reversed, f, cf % 2 == 1);
  }
  return Error_code::OK;
}

} // namespace ReSy

#endif // RESY_SURFACE_BUILD_ORIENTATION_DOUBLE_COVER_H
