// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SYNTHESIS_TEXTURE_H
#define RESY_SYNTHESIS_TEXTURE_H

#include <ReSy/Error_code.h>
#include <ReSy/render/Image.h>
#include <ReSy/render/render_surface.h>
#include <ReSy/surface/Surface.h>
#include <ReSy/synthesis/Corner_uv_map.h>
#include <ReSy/synthesis/Lattice_pattern.h>

#include <cstdint>
#include <string>

namespace ReSy {

/// How far a pattern read through a map is from continuous across the edges of the surface.
struct Pattern_jump_report
{
  std::size_t interior_edges = 0;
  std::size_t cut_edges = 0; ///< interior edges whose two sides have different uv
  std::size_t samples_per_edge = 0;
  double max_color_jump = 0.; ///< max over cut edges and samples of the largest channel difference (colours in [0, 1])
  /// max over cut edges of |h_g − s h_f|, s = det of the transition for a pseudo-scalar pattern (−1
  /// exactly on the seam of the map's section), else 1
  double max_height_jump = 0.;
  double max_color_jump_uncut = 0.; ///< the same over the uncut interior edges (rounding of the lattice shift only)
  std::uint32_t worst_edge = Surface::invalid;
};

/*!
 * \ingroup PkgReSyFunctions
 * evaluates `pattern` on both sides of every interior edge of `surface` at `samples` points
 * (endpoints included), each side interpolating its own corners' lattice coordinates
 * (`Corner_uv_map::reduced_face_lattice()`), and records the largest differences: the test that
 * a texture is not torn at the seam.
 * \returns `OK`; `ERROR_INVALID_ARGUMENT` when the map does not fit the surface or the pattern is
 * made for another N, or `samples` is not in [2, 1000]
 */
Error_code measure_pattern_jumps(const Surface& surface, const Corner_uv_map& map, const Lattice_pattern& pattern,
                                 int samples, Pattern_jump_report& report, Error_detail* detail = nullptr);

/// Knobs of `render_texture()`.
struct Texture_options
{
  Render_options render; ///< size, view, lighting; `render.draw_seams` draws the map's seam (green)
  Texture_options() { render.draw_seams = true; }
};

/// What `render_texture()` drew.
struct Texture_report
{
  Render_report render;
  std::size_t textured_samples = 0; ///< samples coloured by the pattern
  double seconds_texture = 0.;      ///< evaluating the pattern at the samples
};

/*!
 * \ingroup PkgReSyFunctions
 * renders `surface` with `pattern` read through `map`: every sample's (face, barycentric)
 * interpolates the face's corner lattice coordinates, the pattern's colour replaces the side
 * colours (`Surface_renderer::set_sample_colors()`), and lighting is applied as usual. The
 * renderer shows the map's section, so with `draw_seams` the green line is where the transitions
 * reflect and the pattern runs across it.
 * \returns `OK`; `ERROR_INVALID_ARGUMENT` when the map does not fit the surface or the pattern is
 * for another N; the errors of `Surface_renderer::rasterize()`
 */
Error_code render_texture(const Surface& surface, const Corner_uv_map& map, const Lattice_pattern& pattern,
                          const Texture_options& options, Image& image, Texture_report* report = nullptr,
                          Error_detail* detail = nullptr);

/// The files `write_textured_obj()` wrote.
struct Textured_obj_files
{
  std::string obj, mtl, texture;
};

/*!
 * \ingroup PkgReSyFunctions
 * writes `surface` as an OBJ that other viewers texture: `obj_path` with the points, one `vt` per
 * corner (the lattice coordinates: N = 4 the plane, N = 6 the coordinates (a, b) of `a + bω`, so that
 * the square tile is the lattice cell sheared), faces `f v/vt` in the stored order and a `usemtl`;
 * beside it `STEM.mtl` (`map_Kd STEM_texture.png`) and `STEM_texture.png`, one cell of the pattern
 * (`pattern_tile_image()`, `tile_size` pixels per side). Viewers must repeat the texture (the usual
 * default). Every file is written to a temporary file and renamed.
 * \returns `OK`; `ERROR_INVALID_ARGUMENT` (the map does not fit, `tile_size` not in [8, 4096], a path
 * that does not end in `.obj`); `ERROR_CANNOT_WRITE_FILE`
 */
Error_code write_textured_obj(const std::string& obj_path, const Surface& surface, const Corner_uv_map& map,
                              const Lattice_pattern& pattern, int tile_size, Textured_obj_files* files = nullptr,
                              Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_SYNTHESIS_TEXTURE_H
