// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_REMESH_REMESH_SURFACE_H
#define RESY_REMESH_REMESH_SURFACE_H

#include <ReSy/Error_code.h>
#include <ReSy/field/Field_surface.h>
#include <ReSy/field/Reflection_field.h>
#include <ReSy/param/seamless_map.h>
#include <ReSy/remesh/Polygon_soup.h>
#include <ReSy/remesh/extract_grid_mesh.h>
#include <ReSy/remesh/surface_distance.h>

namespace ReSy {

/// Knobs of `remesh_surface()`.
struct Remesh_options
{
  Param_options param; ///< the seamless map (`scale` or `target_faces`)
  Grid_mesh_options extraction;
  bool measure_distance = true;      ///< the one-sided Hausdorff distance of the result to the input
  Surface_distance_options distance; ///< spacing 0: an eighth of the target edge length `1/scale`
};

/// What `remesh_surface()` did, stage by stage.
struct Remesh_report
{
  Grid_mesh_report mesh;
  Surface_distance_report distance; ///< output → input (0 samples if not measured)
  double target_edge_length = 0.;   ///< `1/scale`, in the units of the stored points
  double seconds_matchings = 0., seconds_map = 0., seconds_extraction = 0., seconds_distance = 0., seconds = 0.;
};

/*!
 * \ingroup PkgReSyFunctions
 * remeshes a closed surface along a 4-ReSy (quads) or 6-ReSy (triangles) field: face matchings,
 * seamless map (`compute_seamless_map()`), extraction (`extract_grid_mesh()`), and the one-sided
 * Hausdorff distance of the result to the input. `map` receives the seamless map (also on failure
 * of the extraction, to report it).
 * \returns `OK`; the errors of `compute_face_matchings()` and `compute_seamless_map()`;
 * `ERROR_NOT_CONVERGED` when the map is not exactly seamless; the refusals of `extract_grid_mesh()`
 */
Error_code remesh_surface(const Field_surface& surface, const Reflection_field& field, const Remesh_options& options,
                          Polygon_soup& output, Seamless_map& map, Remesh_report& report,
                          Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_REMESH_REMESH_SURFACE_H
