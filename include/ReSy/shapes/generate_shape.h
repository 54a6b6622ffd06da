// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SHAPES_GENERATE_SHAPE_H
#define RESY_SHAPES_GENERATE_SHAPE_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>

#include <string>
#include <vector>

namespace ReSy {

/// Knobs of `generate_shape()`.
struct Shape_options
{
  int resolution = 32; ///< grid subdivisions along the main parameter; the triangle count grows as its square
  int genus = 2;       ///< `genus` shape only
  int p = 2, q = 3;    ///< `torus-knot` and `mobius-knot`: the (p,q) torus knot followed by the tube or band
};

/// The topology a generated shape has by construction (textbook values), for checks and reports.
struct Shape_info
{
  std::string name;
  int euler_characteristic = 0;
  bool orientable = true;
  int boundary_loops = 0;
  bool immersion = false;               ///< true when the shape meets itself in space
  int pinch_points = 0;                 ///< Whitney umbrellas of the formula (Roman surface, cross-cap)
  double max_identification_error = 0.; ///< largest distance between positions of identified grid nodes
};

/// the names `generate_shape()` accepts, in a stable order
std::vector<std::string> shape_names();

/*!
 * \ingroup PkgReSyFunctions
 * builds the canonical surface `name` (see `shape_names()`) as a triangle soup stitched by index
 * identification of a parameter grid, never by welding positions.
 *
 * With n = `options.resolution` the parameter grids are (cells along x across):
 * | name | surface | grid |
 * |---|---|---|
 * | `disk` | unit disk, polar | 2n x max(2, n/2) |
 * | `sphere` | unit sphere | 2n x n |
 * | `torus` | R = 1, r = 0.4 | 2n x n |
 * | `genus` | `options.genus` tori (R = 1, r = 0.4) in a row along x, joined by straight tubes glued to rectangular
 * holes | per torus 4⌈n/2⌉ x 2⌈n/2⌉ | | `cylinder` | unit radius, z in [-1,1], two boundary loops | 2n x max(2, n/2) |
 * | `mobius` | Möbius band | 2n x max(2, n/4) |
 * | `klein-figure8` | figure-8 Klein bottle, R = 3 | 2n x n |
 * | `klein-bottle` | the classic bottle immersion | n x 2n |
 * | `cross-cap`, `roman` | even maps of the upper hemisphere, equator glued antipodally | 2n x max(2, n/2) |
 * | `boy` | Boy's surface, Apéry form | 2n x n |
 * | `boy-bryant-kusner` | Boy's surface, Bryant–Kusner form on the unit disk, polar | 2n x n |
 * | `cross-handle` | `klein-figure8` minus a rectangular block of cells (a disk) | 2n x n |
 * | `torus-knot` | tube around the (p,q) torus knot (R = 2, r = 0.8) | n(abs(p)+abs(q)) x max(4, n/2) |
 * | `mobius-knot` | Möbius band along the (p,q) torus knot | n(abs(p)+abs(q)) x max(2, n/4) |
 *
 * Parameters whose identification rule needs an even count are sampled with 2n cells, so every
 * resolution in range is valid, odd ones included, and nothing is rounded. At n = 32 a shape has
 * 1000 to 8000 triangles. Every triangle is ordered counter-clockwise in its parameter domain:
 * orientable shapes come out coherently oriented, non-orientable ones have seams only where an
 * identification reverses orientation.
 *
 * \returns `Error_code::OK` or `ERROR_INVALID_ARGUMENT`: unknown name, resolution outside
 * [4, 4096], `genus` outside [2, 32] for `genus`, and for the knots p or q zero, larger than 64 in
 * absolute value, or not coprime (that would be a link). `soup` and `info` are left unchanged
 * on failure.
 */
Error_code generate_shape(const std::string& name, Triangle_soup& soup, Shape_info& info,
                          const Shape_options& options = Shape_options());

} // namespace ReSy

#endif // RESY_SHAPES_GENERATE_SHAPE_H
