// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_RENDER_FIELD_DRAWING_H
#define RESY_RENDER_FIELD_DRAWING_H

#include <ReSy/Error_code.h>
#include <ReSy/render/render_surface.h>
#include <ReSy/surface/Surface.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace ReSy {

/*!
 * \ingroup PkgReSyConcepts
 * What the render layer needs to know about an N-direction field: its directions at a point of
 * a triangle, so that pictures can draw any field: `Reflection_field_directions`
 * (render/reflection_field_directions.h) adapts a `Reflection_field`, tests use analytic fields.
 * Directions are 3D unit vectors in the triangle's plane, a set with no preferred member or sign
 * convention, so a one-sided surface poses no problem.
 */
class Tangent_directions
{
public:
  virtual ~Tangent_directions() = default;
  /// the symmetry order N (the number of directions `directions()` returns)
  virtual int symmetry() const = 0;
  /// the N directions at barycentric coordinates `b` (weights of the stored vertices) of `face`;
  /// false where the field has no direction (at and near singularities)
  virtual bool directions(std::uint32_t face, const std::array<double, 3>& b, std::vector<Point_3d>& out) const = 0;
};

/// the number of line families of an N-direction field: N/2 for even N (directions come in
/// opposite pairs), N for odd N
inline int line_families(int n) { return n % 2 == 0 ? n / 2 : n; }

/// A singularity to mark: where it is and its index numerator k (the index is k/N).
struct Marked_singularity
{
  Point_3d position{0., 0., 0.};
  int index_numerator = 0;
};

/// Looks of `singularity_markers()`.
struct Singularity_marker_options
{
  double radius = 4.5;                    ///< output pixels for |index| = 1/N; grows as sqrt(|k|)
  Color_rgba8 positive{215, 25, 28, 255}; ///< positive index (red)
  Color_rgba8 negative{40, 40, 170, 255}; ///< negative index (dark blue)
  Color_rgba8 outline{255, 255, 255, 255};
  double outline_width = 1.5;
};

/// one marker per singularity: coloured by the sign of the index, sized by its magnitude
std::vector<Render_marker> singularity_markers(
    const std::vector<Marked_singularity>& singularities,
    const Singularity_marker_options& options = Singularity_marker_options());

/// A point on the soup: a triangle and barycentric coordinates of its stored vertices.
struct Surface_point
{
  std::uint32_t face = 0;
  std::array<double, 3> barycentric{{1. / 3, 1. / 3, 1. / 3}};
};

/*!
 * \ingroup PkgReSyClasses
 * Moves points along the surface: straight in a triangle, and across an edge into the
 * neighbouring triangle with the direction turned by the hinge map (the two triangles unfolded
 * into one plane: the in-plane perpendicular pointing out of the first triangle becomes the one
 * pointing into the second). That needs no normals, so it is the same on a one-sided surface and
 * across seams. It is the walk of `Streamline_tracer` (topology/streamlines.h): one core in the
 * field layer, with exact orientation tests in per-triangle charts deciding where a path leaves a
 * triangle. It works on any soup: a path stops at boundary and non-manifold edges and in
 * triangles with a repeated vertex or without area.
 */
class Surface_tracer
{
public:
  /// `surface` must outlive the tracer; builds the charts of its triangles
  explicit Surface_tracer(const Surface& surface);
  ~Surface_tracer();
  Surface_tracer(Surface_tracer&&) noexcept;
  Surface_tracer& operator=(Surface_tracer&&) noexcept;
  Surface_tracer(const Surface_tracer&) = delete;
  Surface_tracer& operator=(const Surface_tracer&) = delete;

  Point_3d position(const Surface_point& p) const;
  /// projects `d` into the plane of `face` (unnormalized)
  Point_3d tangential(std::uint32_t face, const Point_3d& d) const;
  /*!
   * moves `p` by the arc length `distance` along `direction` (a vector in the plane of `p`'s
   * triangle, updated to the plane of the triangle where `p` ends). Returns false when the path
   * reaches a boundary or non-manifold edge or a degenerate triangle; `p` then stops at the edge.
   */
  bool move(Surface_point& p, Point_3d& direction, double distance) const;

private:
  struct Walk; // the charts and the walker of the surface
  const Surface* m_surface;
  std::unique_ptr<const Walk> m_walk;
};

/// Knobs of `place_streamlines()`, in output pixels.
struct Screen_streamline_options
{
  double separation = 10.; ///< Jobard–Lefer d_sep between neighbouring lines of one family
  double test_ratio = 0.5; ///< d_test / d_sep: a line stops when it comes this close to another
  double step = 0.;        ///< integration step, 0 = separation / 5
  double min_length = 0.;  ///< shorter lines are dropped, 0 = 2 separation
  int max_steps = 5000;    ///< per direction of one line
  std::size_t max_lines = 100000;
  /// with tone spacing the separation at a point is `separation * (1 + tone_spread * tone)`, tone =
  /// Lambert term in [0, 1], so dark parts get dense lines; lines stop where tone > `highlight`
  double tone_spread = 0.;
  double highlight = 2.; ///< above 1: never stop for brightness
};

/// A streamline: its visible points on the surface and in output pixel coordinates.
struct Screen_streamline
{
  std::vector<Point_3d> points;
  std::vector<std::array<double, 2>> pixels;
};

/*!
 * \ingroup PkgReSyFunctions
 * evenly spaced streamlines of all line families (Jobard & Lefer 1997), traced on the surface
 * with `Surface_tracer` and spaced in image space over the visible surface: a line stops where it
 * becomes hidden, leaves the surface, reaches a point without direction, turns by more than 60
 * degrees in one step, or comes closer than d_test to a line of the same family (a family is
 * local: lines whose screen tangents differ by less than 90/F degrees, F = `line_families(N)`).
 * New seeds sit at d_sep on both sides of accepted lines, then on a coarse grid over the picture,
 * so every visible part gets lines. Deterministic. `renderer` must be rasterized.
 */
std::vector<Screen_streamline> place_streamlines(
    const Surface_renderer& renderer, const Tangent_directions& field,
    const Screen_streamline_options& options = Screen_streamline_options());

/// Knobs of `compute_lic()`.
struct Lic_options
{
  double kernel_length = 10.; ///< output pixels along the line on each side of a sample
  double noise_scale = 1.;    ///< size of the surface-attached noise cells, in output pixels (at the centre depth)
  double contrast = 0.45;     ///< the intensity spans [1 − contrast, 1 + contrast]
  std::uint32_t seed = 1;
};

/*!
 * \ingroup PkgReSyFunctions
 * image-space line integral convolution of every line family (math.md §7.2): per sample of the
 * renderer's frame, a box filter of object-space white noise along the screen-space streamline
 * through it, choosing at each step the field line closest to the previous step (no combing),
 * stopping at silhouettes (depth jumps) and where the field has no direction. The F family
 * images are blended with the contrast fix `(Σ v_j)/√F` of normalized values, so the result has
 * the contrast of one image. `intensity` gets one factor per sample for
 * `Surface_renderer::set_sample_intensity()`.
 * \returns `Error_code::OK`, or `ERROR_INVALID_ARGUMENT` for an unrasterized renderer or options
 * out of range (kernel in [1, 200], noise scale in [0.25, 20], contrast in [0, 1])
 */
Error_code compute_lic(const Surface_renderer& renderer, const Tangent_directions& field, const Lic_options& options,
                       std::vector<float>& intensity);

} // namespace ReSy

#endif // RESY_RENDER_FIELD_DRAWING_H
