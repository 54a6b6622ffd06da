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
  bool immersion = false;                 ///< true when the shape meets itself in space
  int pinch_points = 0;                   ///< Whitney umbrellas of the formula (Roman surface, cross-cap)
  double max_identification_error = 0.;   ///< largest distance between positions of identified grid nodes
};

/// the names `generate_shape()` accepts, in a stable order
std::vector<std::string> shape_names();

/*!
 * \ingroup PkgReSyFunctions
 * builds the canonical surface `name` (see `shape_names()`) as a triangle soup stitched by index
 * identification of a parameter grid, never by welding positions.
 * \returns `Error_code::OK` or `ERROR_INVALID_ARGUMENT` (unknown name, resolution out of range)
 */
Error_code generate_shape(const std::string& name,
                          Triangle_soup& soup,
                          Shape_info& info,
                          const Shape_options& options = Shape_options());

} // namespace ReSy

#endif // RESY_SHAPES_GENERATE_SHAPE_H
