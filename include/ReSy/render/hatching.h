// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_RENDER_HATCHING_H
#define RESY_RENDER_HATCHING_H

#include <ReSy/Error_code.h>
#include <ReSy/render/Image.h>
#include <ReSy/render/field_drawing.h>
#include <ReSy/render/render_surface.h>

#include <array>
#include <string>
#include <vector>

namespace ReSy {

/// A pen stroke in output pixel coordinates.
struct Stroke
{
  std::vector<std::array<double, 2>> points;
  Color_rgba8 color{0, 0, 0, 255};
  double width = 1.;
  bool closed = false;
};

/// A vector drawing: what `hatch_surface()` makes and `write_svg()` writes.
struct Vector_drawing
{
  int width = 0, height = 0;
  Color_rgba8 background{255, 255, 255, 255}; ///< alpha 0: no background rectangle
  std::vector<Stroke> strokes;                ///< drawn in order
};

/*!
 * \ingroup PkgReSyFunctions
 * writes `drawing` as SVG 1.1: one `polyline` per stroke (coordinates to 1/10 pixel), consecutive
 * strokes of one colour and width in one group.
 * \returns `Error_code::OK`, `ERROR_INVALID_ARGUMENT` for a drawing of size 0, or
 * `ERROR_CANNOT_WRITE_FILE` (a partly written file is removed)
 */
Error_code write_svg(const std::string& path, const Vector_drawing& drawing);

/// rasterizes the strokes of `drawing` (round caps, anti-aliased with `supersampling`² samples)
/// into an image of the drawing's size: a preview of the SVG without an SVG renderer
Image rasterize_drawing(const Vector_drawing& drawing, int supersampling = 3);

/// a curve on the surface as 3D points
using Surface_curve = std::vector<Point_3d>;

/*!
 * \ingroup PkgReSyFunctions
 * the smooth silhouette of the rasterized view (Hertzmann & Zorin): the zero set of
 * `g = n·(p − eye)` with `n` the oriented vertex normals interpolated linearly over each triangle,
 * chained across triangles. The normals of a triangle's corners are those of the cover vertices
 * its chosen copy contains, so `g` changes sign only together on a seam and the zero set, which
 * does not depend on the sign, runs across seams unbroken.
 */
std::vector<Surface_curve> silhouette_curves(const Surface_renderer& renderer);

/// the chains (`chain_edges()`) of `edges` as curves
std::vector<Surface_curve> edge_curves(const Surface& surface, const std::vector<std::uint32_t>& edges);

/// the visible pieces of `curves`, sampled every `step` output pixels (a hidden sample cuts the
/// curve; visibility as `Surface_renderer::is_visible(p, radius)`), in output pixel coordinates
std::vector<Screen_streamline> visible_parts(const Surface_renderer& renderer, const std::vector<Surface_curve>& curves,
                                             double step = 1., double radius = 1.5);

/// Knobs of `hatch_surface()`.
struct Hatching_options
{
  /// hatch placement; by default dense in shadow (d_sep = 6 px), sparser with brightness and
  /// none in highlights
  Screen_streamline_options lines = [] {
    Screen_streamline_options o;
    o.separation = 6.;
    o.tone_spread = 1.5;
    o.highlight = 0.93;
    return o;
  }();
  double hatch_width = 0.6;   ///< output pixels
  double outline_width = 1.6; ///< silhouettes and boundaries
  bool draw_silhouettes = true;
  bool draw_boundary = true;
  bool draw_seams = false; ///< the section's seam, in `seam_color`
  Color_rgba8 seam_color{0, 160, 60, 255};
  double seam_width = 1.2;
};

/// What `hatch_surface()` drew.
struct Hatching_report
{
  std::size_t hatch_lines = 0;
  std::size_t hatch_points = 0;
  std::size_t silhouette_curves = 0;
  std::size_t outline_strokes = 0;
  double seconds = 0.;
};

/*!
 * \ingroup PkgReSyFunctions
 * a pen-and-ink drawing of the rasterized surface in the manner of Hertzmann & Zorin (math.md
 * §7.1): hatches along every line family of `field`, evenly spaced by Jobard–Lefer in image
 * space with a spacing that grows with brightness, plus visible silhouettes and boundaries.
 * Hidden parts are removed by testing every point against the renderer's depth buffer.
 * \returns `Error_code::OK`, or `ERROR_INVALID_ARGUMENT` for an unrasterized renderer or widths
 * outside [0.05, 20]
 */
Error_code hatch_surface(const Surface_renderer& renderer, const Tangent_directions& field,
                         const Hatching_options& options, Vector_drawing& drawing, Hatching_report* report = nullptr);

} // namespace ReSy

#endif // RESY_RENDER_HATCHING_H
