// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_RENDER_RENDER_SURFACE_H
#define RESY_RENDER_RENDER_SURFACE_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/render/Camera.h>
#include <ReSy/render/Image.h>
#include <ReSy/render/Surface_frame.h>
#include <ReSy/surface/Section.h>
#include <ReSy/surface/Surface.h>

#include <array>
#include <vector>

namespace ReSy {

/// Knobs of `render_surface()` and `Surface_renderer`.
struct Render_options
{
  int width = 800, height = 800; ///< output size in pixels, each in [1, 16384]
  View_options view;
  /// samples per pixel along each axis (anti-aliasing), in [1, 8]; lowered automatically (down to
  /// 1) while the sample raster exceeds 2^26 samples. Buffers take about 16 bytes per sample, so
  /// 16384 x 16384 at one sample per pixel needs about 4 GB
  int supersampling = 2;
  int threads = 0;               ///< worker threads, 0 = hardware concurrency (at most 8)
  bool draw_seams = false;       ///< the section's seam edges (where the side colour flips)
  bool draw_boundary = false;    ///< boundary edges (one triangle)
  bool draw_nonmanifold = false; ///< edges with three or more triangles
  /// per-pixel normals interpolated from oriented one-rings (never averaged across the seam);
  /// false: one normal per triangle
  bool smooth_shading = true;
  bool transparent_background = false;
  Color_rgba8 background{255, 255, 255, 255};
  Color_rgba8 front_color{236, 150, 70, 255}; ///< side of the chosen copy its normal points to (warm)
  Color_rgba8 back_color{80, 140, 212, 255};  ///< the other side (cool)
  Color_rgba8 seam_color{0, 160, 60, 255};
  Color_rgba8 boundary_color{20, 20, 20, 255};
  Color_rgba8 nonmanifold_color{220, 20, 60, 255};
  double line_width = 3.; ///< seam/boundary width in output pixels, in [0.5, 64]
  double ambient = 0.3;   ///< light that reaches every point, in [0, 1]
  double specular = 0.15; ///< strength of the white highlight, in [0, 1]
  /// how far behind the visible surface a line may be and still show, as a fraction of the
  /// bounding radius (lines lie on the surface, so they need a little slack)
  double line_depth_tolerance = 0.01;
};

/// What `render_surface()` drew.
struct Render_report
{
  int width = 0, height = 0;
  int supersampling = 0;     ///< the factor used (after the memory bound)
  std::size_t triangles = 0; ///< triangles with three distinct vertices
  std::size_t visible_triangles = 0;
  std::size_t seam_edges = 0; ///< seam edges of the section (drawn if `draw_seams`)
  std::size_t boundary_edges = 0;
  std::size_t nonmanifold_edges = 0;
  double covered_fraction = 0.; ///< share of samples showing the surface
  double front_fraction = 0.;   ///< share of the covered samples showing the front side
  double seconds = 0.;
};

/// A polyline drawn over the surface with a depth test (streamlines, cut graphs, hatches).
struct Render_polyline
{
  std::vector<Point_3d> points;
  Color_rgba8 color{0, 0, 0, 255};
  double width = 2.; ///< in output pixels
  bool closed = false;
};

/// A dot drawn over the surface where its centre is visible (singularities, picked points).
struct Render_marker
{
  Point_3d position{0., 0., 0.};
  Color_rgba8 color{200, 30, 30, 255};
  double radius = 5.; ///< in output pixels
  Color_rgba8 outline{255, 255, 255, 255};
  double outline_width = 1.5; ///< in output pixels, 0 for none
};

/*!
 * \ingroup PkgReSyClasses
 * The renderer in steps, so that field layers can add to a picture: `rasterize()` builds the
 * visibility buffer (available as `frame()`), then optional per-sample intensities (an LIC
 * texture) and overlays are added, and `finish()` shades, draws and downsamples.
 *
 * Shading is two-sided because a one-sided surface has no outside: each sample is coloured by
 * which side of the *chosen copy* (the section) faces the eye, `front_color` if the copy's normal
 * (from its vertex order) points towards the eye, `back_color` otherwise. Across a seam edge the
 * chosen copies disagree, so the colour flips there. Lighting is Lambert plus ambient and a small
 * highlight from a light above-left of the eye, with the normal turned towards the eye.
 */
class Surface_renderer
{
public:
  /// `surface` and `section` must outlive the renderer
  Surface_renderer(const Surface& surface, const Section& section, const Render_options& options);

  /*!
   * checks the options and rasterizes.
   * \returns `Error_code::OK`; `ERROR_INVALID_ARGUMENT` for an option out of range or a section
   * whose size differs from the number of triangles; `ERROR_EMPTY_MESH` when no triangle has three
   * distinct vertices; `ERROR_NON_FINITE_COORDINATE` for a point that projects to infinity
   */
  Error_code rasterize();
  /// the visibility buffer at the sample resolution (`width * s` x `height * s`)
  const Surface_frame& frame() const { return m_frame; }
  int supersampling() const { return m_supersampling; }

  /// the bounding radius of the soup in camera units (`Camera`; the unit of `line_depth_tolerance`)
  double bounding_radius() const { return m_radius; }
  /// the depth slack of overlays (`line_depth_tolerance` times the bounding radius)
  double depth_tolerance() const { return m_options.line_depth_tolerance * m_radius; }
  /// true if `p` projects into the raster and lies in front of (or within `depth_tolerance()`
  /// behind) the surface seen at its sample, or at some sample within `radius` output pixels
  /// (silhouettes need that: beside the rim the surface is much nearer than the rim itself); an
  /// empty sample hides nothing
  bool is_visible(const Point_3d& p, double radius = 0.) const;
  /*!
   * the surface point seen at sample coordinates (x, y) of `frame()`: its face and barycentric
   * coordinates (weights of the face's stored vertices, perspective-correct, clamped into the
   * triangle); false where the sample shows no surface
   */
  bool surface_point_at(double x, double y, std::uint32_t& face, std::array<double, 3>& barycentric) const;
  /// the unit vector towards the light (above and left of the eye) used for shading and hatching tone
  Point_3d light_direction() const;
  const Surface& surface() const { return *m_surface; }
  const Soup_connectivity& connectivity() const { return m_surface->connectivity(); }
  const Section& section() const { return *m_section; }
  const Render_options& options() const { return m_options; }

  /// multiplies the shaded colour of every sample by `intensity[sample]` (clamped to [0, 2])
  void set_sample_intensity(std::vector<float> intensity) { m_intensity = std::move(intensity); }
  /// replaces the side colour (`front_color` / `back_color`) of every sample whose entry has a nonzero
  /// alpha by `colors[sample]` (textures), lit like the side colours; one entry per sample of `frame()`
  /// (a vector of another size is ignored)
  void set_sample_colors(std::vector<Color_rgba8> colors) { m_colors = std::move(colors); }
  void add_polyline(Render_polyline polyline) { m_polylines.push_back(std::move(polyline)); }
  void add_marker(const Render_marker& marker) { m_markers.push_back(marker); }

  /// shades, draws edges, polylines and markers, and downsamples into `image`
  Error_code finish(Image& image, Render_report* report = nullptr);

private:
  const Surface* m_surface;
  const Section* m_section;
  Render_options m_options;
  int m_supersampling = 1;
  bool m_rasterized = false;
  double m_radius = 1.;
  Surface_frame m_frame;
  std::vector<float> m_intensity;
  std::vector<Color_rgba8> m_colors;
  std::vector<Render_polyline> m_polylines;
  std::vector<Render_marker> m_markers;
  double m_start_seconds = 0.;
};

/*!
 * \ingroup PkgReSyFunctions
 * renders `surface` with the chosen copies of `section` into `image` (see `Surface_renderer`).
 * \returns as `Surface_renderer::rasterize()`
 */
Error_code render_surface(const Surface& surface, const Section& section, const Render_options& options, Image& image,
                          Render_report* report = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * the section a picture should show: few seam edges (`orient_with_few_seams()`), and every
 * closed orientable component turned so that its front side is its outside (positive enclosed
 * volume). Non-orientable components have no outside; they keep the short seam.
 */
Section display_section(const Surface& surface);

} // namespace ReSy

#endif // RESY_RENDER_RENDER_SURFACE_H
