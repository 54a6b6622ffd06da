// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_INTERNAL_GATHER_TRIANGLE_SOUP_H
#define RESY_INTERNAL_GATHER_TRIANGLE_SOUP_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/internal/triangulate_polygon.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace ReSy {
namespace internal {

/// the coordinates of `p` as doubles, through the traits' coordinate functors
template <typename GeomTraits, typename Point>
Point_3d point_coordinates(const GeomTraits& traits, const Point& p)
{
  return {CGAL::to_double(traits.compute_x_3_object()(p)), CGAL::to_double(traits.compute_y_3_object()(p)),
          CGAL::to_double(traits.compute_z_3_object()(p))};
}

/// Copies a CGAL polygon soup (a range of points read through `point_map`, a range of ranges of
/// indices) into the compiled core's arrays, converting coordinates with `CGAL::to_double`.
/// Polygons with more than three vertices are split by `append_triangulated()`, so triangle `t`
/// of the result belongs to the polygon `triangle_polygon[t]`. Returns `ERROR_INDEX_OUT_OF_RANGE`
/// for an index past the points and `ERROR_DEGENERATE_POLYGON` for a polygon with fewer than
/// three vertices or a repeated one, with `detail` naming the polygon.
template <typename PointRange, typename PolygonRange, typename PointMap, typename GeomTraits>
Error_code gather_polygon_soup(const PointRange& points, const PolygonRange& polygons, const PointMap& point_map,
                               const GeomTraits& traits, Triangle_soup& soup,
                               std::vector<std::size_t>* triangle_polygon, Error_detail* detail)
{
  soup.points.clear();
  soup.triangles.clear();
  soup.points.reserve(points.size());
  for(const auto& p : points)
    soup.points.push_back(point_coordinates(traits, get(point_map, p)));
  if(soup.points.size() > std::numeric_limits<std::uint32_t>::max())
    return fail(Error_code::ERROR_SIZE_LIMIT, detail, "more than 2^32 - 1 points");
  soup.triangles.reserve(polygons.size());
  std::vector<std::uint32_t> v;
  std::size_t ordinal = 0;
  for(const auto& polygon : polygons) {
    v.clear();
    for(const auto i : polygon) {
      if(static_cast<std::size_t>(i) >= soup.points.size())
        return fail(Error_code::ERROR_INDEX_OUT_OF_RANGE, detail,
                    "polygon " + std::to_string(ordinal) + " refers to point " + std::to_string(i) + " but there are " +
                        std::to_string(soup.points.size()) + " points");
      v.push_back(static_cast<std::uint32_t>(i));
    }
    bool repeated = false;
    for(std::size_t a = 0; a < v.size() && !repeated; ++a)
      for(std::size_t b = a + 1; b < v.size() && !repeated; ++b)
        repeated = v[a] == v[b];
    if(v.size() < 3 || repeated)
      return fail(
          Error_code::ERROR_DEGENERATE_POLYGON, detail,
          "polygon " + std::to_string(ordinal) +
              (repeated ? std::string(" has a repeated vertex") : " has " + std::to_string(v.size()) + " vertices"));
    if(v.size() == 3)
      soup.triangles.push_back({v[0], v[1], v[2]});
    else
      append_triangulated(v.data(), v.size(), soup.points, soup.triangles);
    if(triangle_polygon)
      triangle_polygon->resize(soup.triangles.size(), ordinal);
    ++ordinal;
  }
  return Error_code::OK;
}

/// Copies a triangle mesh into the compiled core's arrays: point `i` is the vertex whose index in
/// `vertex_index` is `i`, triangle `t` the face whose index in `face_index` is `t`, its corners
/// `source(h)`, `target(h)`, `target(next(h))` for `h = halfedge(f)` (the order of the barycentric
/// coordinates of `CGAL::Polygon_mesh_processing::Face_location`). The descriptors are recorded by
/// index. Returns `ERROR_INVALID_ARGUMENT` for an index map that is not a numbering 0..n-1, and
/// `ERROR_DEGENERATE_POLYGON` for a face that is not a triangle.
template <typename TriangleMesh, typename VertexPointMap, typename GeomTraits, typename VertexIndexMap,
          typename FaceIndexMap>
Error_code gather_mesh_soup(const TriangleMesh& tmesh, const VertexPointMap& vpm, const GeomTraits& traits,
                            const VertexIndexMap& vertex_index, const FaceIndexMap& face_index, Triangle_soup& soup,
                            std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& vertex_of,
                            std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>& face_of,
                            Error_detail* detail)
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  const std::size_t V = static_cast<std::size_t>(num_vertices(tmesh));
  const std::size_t F = static_cast<std::size_t>(num_faces(tmesh));
  if(V > std::numeric_limits<std::uint32_t>::max() || F > std::numeric_limits<std::uint32_t>::max())
    return fail(Error_code::ERROR_SIZE_LIMIT, detail, "more than 2^32 - 1 vertices or faces");
  soup.points.assign(V, Point_3d{{0., 0., 0.}});
  soup.triangles.assign(F, Triangle_indices{{0, 0, 0}});
  vertex_of.assign(V, boost::graph_traits<TriangleMesh>::null_vertex());
  face_of.assign(F, boost::graph_traits<TriangleMesh>::null_face());
  for(const vertex_descriptor v : vertices(tmesh)) {
    const std::size_t i = static_cast<std::size_t>(get(vertex_index, v));
    if(i >= V || vertex_of[i] != boost::graph_traits<TriangleMesh>::null_vertex())
      return fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the vertex index map is not a numbering 0..n-1");
    vertex_of[i] = v;
    soup.points[i] = point_coordinates(traits, get(vpm, v));
  }
  for(const face_descriptor f : faces(tmesh)) {
    const std::size_t t = static_cast<std::size_t>(get(face_index, f));
    if(t >= F || face_of[t] != boost::graph_traits<TriangleMesh>::null_face())
      return fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the face index map is not a numbering 0..n-1");
    face_of[t] = f;
    const auto h = halfedge(f, tmesh);
    const std::size_t degree = static_cast<std::size_t>(CGAL::halfedges_around_face(h, tmesh).size());
    if(degree != 3)
      return fail(Error_code::ERROR_DEGENERATE_POLYGON, detail,
                  "face " + std::to_string(t) + " has " + std::to_string(degree) +
                      " vertices; triangulate the mesh first (CGAL::Polygon_mesh_processing::triangulate_faces)");
    soup.triangles[t] = {static_cast<std::uint32_t>(get(vertex_index, source(h, tmesh))),
                         static_cast<std::uint32_t>(get(vertex_index, target(h, tmesh))),
                         static_cast<std::uint32_t>(get(vertex_index, target(next(h, tmesh), tmesh)))};
  }
  return Error_code::OK;
}

} // namespace internal
} // namespace ReSy

#endif // RESY_INTERNAL_GATHER_TRIANGLE_SOUP_H
