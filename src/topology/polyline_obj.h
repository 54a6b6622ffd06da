// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TOPOLOGY_POLYLINE_OBJ_H
#define RESY_TOPOLOGY_POLYLINE_OBJ_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>

#include <cstddef>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace ReSy {
namespace internal {

/*!
 * writes `count` polylines as an OBJ file: the comment `# header`, every point of every polyline as
 * a `v` record (10 significant digits), then per polyline what `describe(i, out)` writes (groups,
 * comments) followed by its `l` record: one with all its points, or with `segments` one 2-point
 * record per segment (what MeshLab and meshio read). Polylines of fewer than two points get no record.
 * \returns `OK` or `ERROR_CANNOT_WRITE_FILE`
 */
Error_code write_polylines_obj(const std::string& path, const std::string& header, std::size_t count,
                               const std::function<const std::vector<Point_3d>&(std::size_t)>& points,
                               const std::function<void(std::size_t, std::ostream&)>& describe, bool segments);

} // namespace internal
} // namespace ReSy

#endif // RESY_TOPOLOGY_POLYLINE_OBJ_H
