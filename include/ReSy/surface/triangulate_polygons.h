// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SURFACE_TRIANGULATE_POLYGONS_H
#define RESY_SURFACE_TRIANGULATE_POLYGONS_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/internal/gather_triangle_soup.h>
#include <ReSy/internal/parameters.h>

#include <array>
#include <cstddef>
#include <vector>

namespace ReSy {

/*!
 * \ingroup PkgReSyFunctions
 *
 * splits the polygons of a soup into triangles as ReSy's readers and the soup overloads of the CGAL
 * facades do: a triangle stays as it is, a quad is split along its shorter diagonal, any other
 * polygon into a fan from its first vertex; every triangle keeps the polygon's vertex order (its
 * orientation as stored). The triangles of polygon `p` come before those of `p + 1`. Call it to know
 * the triangle numbers that `compute_reflection_field()` and `build_orientation_double_cover()` use
 * for a soup with larger polygons.
 *
 * \tparam PointRange a model of `RandomAccessRange` (e.g. `std::vector<Point_3>`)
 * \tparam PolygonRange a model of `RandomAccessRange` whose value type is a range of indices into `points`
 *
 * \param points the soup's points
 * \param polygons the soup's polygons, as stored
 * \param triangles receives the triangles, as indices into `points`
 * \param polygon_of receives, for every triangle, the index of its polygon
 * \param np optional named parameters among `point_map` (default: the identity), `geom_traits` (a
 *        model of `ReflectionFieldTraits_3`, default: the kernel of the point type) and `error_detail`
 *
 * \returns `OK`; `ERROR_INDEX_OUT_OF_RANGE` or `ERROR_DEGENERATE_POLYGON` (fewer than three vertices, a
 * repeated vertex), with `error_detail` naming the polygon; the outputs are then incomplete
 */
template <typename PointRange, typename PolygonRange,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Error_code triangulate_polygons(const PointRange& points, const PolygonRange& polygons,
                                std::vector<std::array<std::size_t, 3>>& triangles,
                                std::vector<std::size_t>& polygon_of,
                                const NamedParameters& np = CGAL::parameters::default_values())
{
  using Geometry = internal::Soup_geometry<PointRange, NamedParameters>;
  Triangle_soup soup;
  polygon_of.clear();
  const Error_code code =
      internal::gather_polygon_soup(points, polygons, Geometry::point_map(np), Geometry::traits(np), soup, &polygon_of,
                                    internal::get_output<Error_detail>(np, internal_np::error_detail));
  triangles.clear();
  triangles.reserve(soup.triangles.size());
  for(const auto& t : soup.triangles)
    triangles.push_back({t[0], t[1], t[2]});
  return code;
}

} // namespace ReSy

#endif // RESY_SURFACE_TRIANGULATE_POLYGONS_H
