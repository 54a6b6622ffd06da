// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SURFACE_GLUE_TRIANGLE_SOUP_H
#define RESY_SURFACE_GLUE_TRIANGLE_SOUP_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>

#include <array>
#include <cstdint>
#include <vector>

namespace ReSy {

/// Two boundary edges of a soup glued into one edge: point `first[k]` becomes point `second[k]` (k = 0, 1).
struct Edge_gluing
{
  std::array<std::uint32_t, 2> first{{0, 0}};
  std::array<std::uint32_t, 2> second{{0, 0}};
};

/*!
 * \ingroup PkgReSyFunctions
 * glues boundary edges of a soup in pairs: the points that the gluings identify (transitively)
 * become one point of `glued`, numbered by first appearance in `cut` and placed where its member of
 * smallest index is; the triangles keep their order and their stored vertex order. Whether a
 * gluing reverses the orientation follows from the stored orders (the glued edge is then a seam as
 * stored, `Soup_connectivity::is_seam_as_stored()`); this function only identifies points, so a cut-open
 * Klein bottle glued back is the Klein bottle, whatever its triangles' orders.
 *
 * \param cut the soup to glue, for example the faces of a cut-open `CGAL::Surface_mesh`
 * \param gluings each glues the edge `(first[0], first[1])` of `cut` to its edge `(second[0], second[1])`;
 *        both must be boundary edges of `cut` (one triangle each); a gluing may be listed twice, either way round
 * \param glued receives the glued soup
 * \param point_of receives, for every point of `cut`, its point in `glued`
 * \param detail optional: names the offending gluing
 * \returns `OK`; `ERROR_INDEX_OUT_OF_RANGE` for a point index past `cut.points`; `ERROR_INVALID_ARGUMENT`
 *          for an edge that is not a boundary edge of `cut`, an edge glued to itself, an edge glued
 *          in two different ways, or gluings that make two edges of `cut` one edge without naming
 *          them as a pair (a soup knows an edge by its two points only; this includes every gluing that
 *          merges two vertices of one triangle). Nothing else is checked: `make_surface()` validates the result.
 */
Error_code glue_triangle_soup(const Triangle_soup& cut, const std::vector<Edge_gluing>& gluings, Triangle_soup& glued,
                              std::vector<std::uint32_t>& point_of, Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_SURFACE_GLUE_TRIANGLE_SOUP_H
