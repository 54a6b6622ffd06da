// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_RENDER_CAMERA_H
#define RESY_RENDER_CAMERA_H

#include <ReSy/Triangle_soup.h>

#include <array>
#include <cmath>

namespace ReSy {

/// Knobs of `fit_camera()`: where the camera looks from. World z is up.
struct View_options
{
  double azimuth_degrees = 30.;   ///< rotation of the eye about the world z axis, from +x towards +y
  double elevation_degrees = 25.; ///< angle of the eye above the xy plane, in [-90, 90]
  bool orthographic = false;      ///< parallel projection instead of the default mild perspective
  double margin = 0.04;           ///< empty border on each side, as a fraction of the image size
};

/*!
 * \ingroup PkgReSyClasses
 * A pinhole (or parallel) camera mapping world points to pixel coordinates of a `width` x
 * `height` raster: x to the right, y down, pixel (i, j) covers [i, i+1) x [j, j+1). `depth` is
 * the distance along the viewing direction, positive in front of the eye.
 *
 * **Units.** The camera works in *camera units*: world coordinates divided by `2^unit_exponent`
 * (exact), chosen by `fit_camera()` so that the scene's extent is about 1. `eye` and `depth` are in
 * camera units; `project()` and `ray()` take and give world coordinates. So a scene at 1e-200 or
 * 1e200 gives the same picture as at 1 (depth keys are floats).
 */
struct Camera
{
  int width = 0, height = 0;
  bool orthographic = false;
  Point_3d eye{0., 0., 0.};
  Point_3d right{1., 0., 0.}, up{0., 1., 0.}, forward{0., 0., -1.}; ///< orthonormal, right = forward x up
  double scale = 1.;                               ///< pixels per unit of the image plane (at depth 1 for perspective)
  double plane_center_u = 0., plane_center_v = 0.; ///< image-plane point shown at the raster centre
  int unit_exponent = 0;                           ///< world coordinates = camera units × 2^unit_exponent

  struct Projection
  {
    double x, y, depth;
  };
  /// the pixel coordinates and depth (camera units) of world point `p`
  Projection project(const Point_3d& p) const;
  /// world point `p` in camera units
  Point_3d to_camera_units(const Point_3d& p) const
  {
    return {std::ldexp(p[0], -unit_exponent), std::ldexp(p[1], -unit_exponent), std::ldexp(p[2], -unit_exponent)};
  }
  /// a length in camera units as a world length
  double to_world_length(double length) const { return std::ldexp(length, unit_exponent); }
  /// the ray through pixel coordinates (x, y): origin (world coordinates) and unit direction
  void ray(double x, double y, Point_3d& origin, Point_3d& direction) const;
  /// the same view on a raster `factor` times larger in each direction (supersampling)
  Camera scaled(int factor) const;
};

/*!
 * \ingroup PkgReSyFunctions
 * a camera looking at the triangles of `soup` from the direction of `view`, fitted so that every
 * point used by a triangle projects inside the raster with the requested margin (the fit is
 * computed in the image plane, so it is tight, not a bounding-sphere guess). The eye sits at four
 * bounding radii from the bounding-box centre. A soup without triangles gives a camera looking at
 * the origin.
 */
Camera fit_camera(const Triangle_soup& soup, int width, int height, const View_options& view = View_options());

} // namespace ReSy

#endif // RESY_RENDER_CAMERA_H
