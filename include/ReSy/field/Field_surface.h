// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_FIELD_SURFACE_H
#define RESY_FIELD_FIELD_SURFACE_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/surface/Surface.h>

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace ReSy {

/// a 3D vector as three doubles (same layout as `Point_3d`)
using Vector_3d = std::array<double, 3>;

namespace internal {
struct Field_surface_builder;
}

/*!
 * \ingroup PkgReSyClasses
 * The geometry behind per-vertex N-ReSy fields: one tangent frame per base vertex, the
 * seam-aware transport along every edge, cotangent weights and masses. It is independent of N.
 *
 * **Vertex frames.** Every used base vertex `v` picks one lift in the orientation double cover,
 * the cover vertex at corner (f,+) of the first triangle `f` (smallest index) containing `v`. The
 * one-ring of that lift is a consistently oriented fan; it is walked counter-clockwise in the
 * lift's orientation, starting at the first face for an interior vertex and at the boundary for a
 * boundary vertex. Its corner angles are scaled by `2π/Θ_v` (interior) or `π/Θ_v` (boundary), `Θ_v`
 * the cone angle, so the flattened one-ring is a disk or a half-disk. The *fan angle* of a corner
 * is the angle, in this flattened frame, of the first edge of the corner in fan order; the first
 * fan corner has fan angle 0.
 *
 * **Corner orientation.** `corner_orientation(c)` is +1 when the lift's fan traverses the triangle
 * of corner `c` in its stored vertex order, −1 when it traverses the reversed copy. Two frames
 * have the same handedness relative to a shared triangle iff their corner orientations agree.
 *
 * **Edge transport.** Along edge `e = (i, j)`, `i < j`, a tangent vector with complex coordinate
 * `z` in the frame of `i` becomes `exp(iκ_e)·z` in the frame of `j` (frames of equal handedness) or
 * `exp(iκ_e)·conj(z)` (`edge_flips(e)`, opposite handedness), with `κ_e = π + φ_ji ∓ φ_ij`, where `φ_ij`
 * is the angle of the edge i→j in the frame of i (math.md §2.2, "With seams"). On an orientable
 * mesh whose triangles are stored consistently no edge flips, and every formula of the field
 * layer reduces to the usual N-RoSy one.
 *
 * **Face frames.** `e1 = (p1−p0)/|p1−p0|`, `n` from the stored order, `e2 = n × e1`. A vertex value
 * is brought into a face frame by the rotation that maps the bisector of the corner in the
 * flattened vertex frame to the bisector of the corner in the face plane (with a conjugation when
 * the corner orientation is −1): `vertex_to_face_angle()`.
 *
 * Build it with `make_field_surface()` from a `Surface`, which it shares (no copy of the soup, the
 * same edge numbering); surfaces without a tangent plane at some vertex are refused.
 */
class Field_surface
{
public:
  static constexpr std::uint32_t invalid = std::numeric_limits<std::uint32_t>::max();

  /// an empty surface; use `make_field_surface()` to build one
  Field_surface() = default;

  /// the surface the frames belong to
  const Surface& surface() const { return *m_surface; }
  const std::shared_ptr<const Surface>& surface_pointer() const { return m_surface; }
  const Triangle_soup& soup() const { return m_surface->soup(); }
  std::size_t number_of_vertices() const { return m_surface->number_of_vertices(); }
  std::size_t number_of_faces() const { return m_surface->number_of_faces(); }
  std::size_t number_of_edges() const { return m_surface->number_of_edges(); }
  /// vertices referenced by some triangle (the others carry no field)
  std::size_t number_of_used_vertices() const { return m_number_of_used_vertices; }

  // ---- vertices -------------------------------------------------------------------------
  bool is_used_vertex(std::uint32_t v) const { return m_fan_offsets[v] != m_fan_offsets[v + 1]; }
  bool is_boundary_vertex(std::uint32_t v) const { return m_vertex_boundary[v] != 0; }
  /// the cover vertex whose one-ring defines the frame of `v` (see the class comment)
  std::uint32_t vertex_lift(std::uint32_t v) const { return m_vertex_lift[v]; }
  /// the corners `3f+k` of the fan of `v`, counter-clockwise in the lift's orientation
  const std::uint32_t* fan_begin(std::uint32_t v) const { return m_fan_corners.data() + m_fan_offsets[v]; }
  const std::uint32_t* fan_end(std::uint32_t v) const { return m_fan_corners.data() + m_fan_offsets[v + 1]; }
  std::size_t fan_size(std::uint32_t v) const { return m_fan_offsets[v + 1] - m_fan_offsets[v]; }
  /// the sum of the corner angles at `v`
  double cone_angle(std::uint32_t v) const { return m_cone_angle[v]; }
  /// the barycentric area (a third of the incident triangle areas, floored for degenerate stars)
  double vertex_mass(std::uint32_t v) const { return m_vertex_mass[v]; }
  /// connected component (faces joined through edges) of a used vertex, or `invalid`
  std::uint32_t vertex_component(std::uint32_t v) const { return m_vertex_component[v]; }
  /// the edges incident to `v`, as a pointer range
  const std::uint32_t* vertex_edges_begin(std::uint32_t v) const
  {
    return m_vertex_edges.data() + m_vertex_edge_offsets[v];
  }
  const std::uint32_t* vertex_edges_end(std::uint32_t v) const
  {
    return m_vertex_edges.data() + m_vertex_edge_offsets[v + 1];
  }

  // ---- corners (c = 3f+k: vertex k of triangle f) -----------------------------------------
  static std::uint32_t corner_face(std::uint32_t c) { return c / 3; }
  std::uint32_t corner_vertex(std::uint32_t c) const { return m_surface->corner_vertex(c); }
  /// +1 if the fan of the corner's vertex traverses the triangle in its stored order, else −1
  int corner_orientation(std::uint32_t c) const { return m_corner_orientation[c]; }
  /// the Euclidean corner angle
  double corner_angle(std::uint32_t c) const { return m_corner_angle[c]; }
  /// the corner angle in the flattened vertex frame (scaled so that the fan closes)
  double flattened_corner_angle(std::uint32_t c) const { return m_flattened_angle[c]; }
  /// the angle, in the vertex frame, of the first edge of the corner in fan order
  double fan_angle(std::uint32_t c) const { return m_fan_angle[c]; }
  /// the angle, in the frame of the corner's vertex `v_k`, of the edge `v_k -> v_{k+1}`
  double edge_angle_next(std::uint32_t c) const
  {
    return m_corner_orientation[c] > 0 ? m_fan_angle[c] : m_fan_angle[c] + m_flattened_angle[c];
  }
  /// the angle, in the frame of the corner's vertex `v_k`, of the edge `v_k -> v_{k+2}`
  double edge_angle_previous(std::uint32_t c) const
  {
    return m_corner_orientation[c] > 0 ? m_fan_angle[c] + m_flattened_angle[c] : m_fan_angle[c];
  }
  /// `γ_c`: a vertex value `u` (N-th power representative) in the face frame is
  /// `exp(iNγ_c)·u` if the corner orientation is +1, `exp(iNγ_c)·conj(u)` otherwise
  double vertex_to_face_angle(std::uint32_t c) const { return m_vertex_to_face_angle[c]; }

  // ---- faces ---------------------------------------------------------------------------
  double face_area(std::uint32_t f) const { return m_face_area[f]; }
  /// `K_f = Σ_corners flattened angle − π`; the sum over all faces is 2πχ
  double face_curvature(std::uint32_t f) const { return m_face_curvature[f]; }
  const Vector_3d& face_e1(std::uint32_t f) const { return m_face_frame[3 * f]; }
  const Vector_3d& face_e2(std::uint32_t f) const { return m_face_frame[3 * f + 1]; }
  /// the unit normal from the stored vertex order (orientation dependent: use for projections only)
  const Vector_3d& face_normal(std::uint32_t f) const { return m_face_frame[3 * f + 2]; }
  /// the edge under side `3f+k` (from `v_k` to `v_{k+1}`)
  std::uint32_t edge_of_side(std::uint32_t side) const { return m_surface->connectivity().edge_of_side(side); }

  // ---- edges ---------------------------------------------------------------------------
  /// the two vertices of edge `e`, smaller index first
  std::array<std::uint32_t, 2> edge_vertices(std::uint32_t e) const
  {
    const auto ends = m_surface->connectivity().edge_vertices(e);
    return {ends.first, ends.second};
  }
  bool is_boundary_edge(std::uint32_t e) const { return m_edge_boundary[e] != 0; }
  /// true when the frames of the two endpoints have opposite handedness relative to the edge's triangles
  bool edge_flips(std::uint32_t e) const { return m_edge_flip[e] != 0; }
  /// `κ_e` of the class comment
  double edge_transport_angle(std::uint32_t e) const { return m_edge_transport[e]; }
  /// the angle of edge `e`, leaving its endpoint `edge_vertices(e)[end]`, in that endpoint's frame
  double edge_angle(std::uint32_t e, int end) const { return m_edge_angle[2 * e + end]; }
  /// `(cot α + cot β)/2` over the corners opposite to `e`, each cotangent clamped to
  /// `[−max_cotangent, max_cotangent]`, the sum clamped to `[min_edge_weight, max_edge_weight]`
  double edge_cotan_weight(std::uint32_t e) const { return m_edge_cotan[e]; }

  /// bound on one cotangent (angles below ~0.06° or above ~179.94° are clamped)
  static constexpr double max_cotangent = 1e3;
  /// lower clamp of an edge weight: keeps the weight graph connected, so Dirichlet problems are definite
  static constexpr double min_edge_weight = 1e-3;
  /// upper clamp of an edge weight
  static constexpr double max_edge_weight = 1e3;

  // ---- components and boundary ----------------------------------------------------------
  std::size_t number_of_components() const { return m_component_has_boundary.size(); }
  bool component_has_boundary(std::uint32_t component) const { return m_component_has_boundary[component] != 0; }
  /// base boundary loops (each lifts to two loops of the double cover)
  std::size_t number_of_boundary_loops() const { return m_number_of_boundary_loops; }
  /// the base boundary loop of a boundary edge, or `invalid`
  std::uint32_t boundary_loop(std::uint32_t e) const { return m_edge_loop[e]; }
  /// for a boundary vertex: the angle, in its frame, of the boundary edge leaving it in the travel
  /// direction of its loop (the loop is travelled as its lower-numbered cover lift runs)
  double boundary_tangent_angle(std::uint32_t v) const { return m_boundary_tangent[v]; }
  /// `V − E + F` over the used vertices
  long euler_characteristic() const { return m_euler_characteristic; }

  // ---- tangent directions -----------------------------------------------------------------
  /// the 3D unit vector of the tangent direction with angle `psi` in the frame of `v`: found in the
  /// fan triangle whose flattened wedge contains `psi` and unscaled there (at a boundary vertex,
  /// angles in (π, 2π) give the opposite of the direction at `psi − π`)
  Vector_3d vertex_direction(std::uint32_t v, double psi) const;
  /// the inverse of `vertex_direction()` for a 3D direction `d` near the tangent plane of `v`:
  /// `d` (or `−d`) is located in the fan triangle whose corner wedge contains its projection
  /// best, and its in-wedge angle is scaled into the flattened frame
  double vertex_angle_of_direction(std::uint32_t v, const Vector_3d& d) const;
  /// the 3D unit vector with angle `theta` in the frame of face `f`
  Vector_3d face_direction(std::uint32_t f, double theta) const;
  /// the angle of the projection of `d` in the frame of face `f`
  double face_angle_of_direction(std::uint32_t f, const Vector_3d& d) const;
  /// the mean edge length (0 for an empty surface)
  double mean_edge_length() const { return m_mean_edge_length; }

private:
  friend struct internal::Field_surface_builder;
  double corner_wedge_angle(std::uint32_t c, const Vector_3d& d, double& in_plane) const;
  Vector_3d corner_wedge_direction(std::uint32_t c, double lambda) const;

  std::shared_ptr<const Surface> m_surface;
  std::size_t m_number_of_used_vertices = 0;
  long m_euler_characteristic = 0;
  double m_mean_edge_length = 0.;
  std::vector<std::uint32_t> m_fan_offsets{0};
  std::vector<std::uint32_t> m_fan_corners;
  std::vector<std::uint32_t> m_vertex_lift;
  std::vector<std::uint8_t> m_vertex_boundary;
  std::vector<double> m_cone_angle;
  std::vector<double> m_vertex_mass;
  std::vector<std::uint32_t> m_vertex_component;
  std::vector<std::uint32_t> m_vertex_edge_offsets{0};
  std::vector<std::uint32_t> m_vertex_edges;
  std::vector<double> m_boundary_tangent;
  std::vector<std::int8_t> m_corner_orientation;
  std::vector<double> m_corner_angle;
  std::vector<double> m_flattened_angle;
  std::vector<double> m_fan_angle;
  std::vector<double> m_vertex_to_face_angle;
  std::vector<double> m_face_area;
  std::vector<double> m_face_curvature;
  std::vector<Vector_3d> m_face_frame;
  std::vector<std::uint8_t> m_edge_boundary;
  std::vector<std::uint8_t> m_edge_flip;
  std::vector<double> m_edge_transport;
  std::vector<double> m_edge_angle;
  std::vector<double> m_edge_cotan;
  std::vector<std::uint32_t> m_edge_loop;
  std::vector<std::uint8_t> m_component_has_boundary;
  std::size_t m_number_of_boundary_loops = 0;
};

/*!
 * \ingroup PkgReSyFunctions
 * builds the frames, transports and weights of `surface`, which must be a non-empty manifold
 * (`Surface_requirements::manifold()`: no triangle with a repeated vertex, no edge with three or more
 * triangles, one fan per vertex).
 * \returns `OK`, or the error of `Surface::check()` for the first requirement `surface` violates
 * (`ERROR_EMPTY_MESH`, `ERROR_DEGENERATE_POLYGON`, `ERROR_NON_MANIFOLD_EDGE`, `ERROR_NON_MANIFOLD_VERTEX`),
 * with `detail` naming the element. On failure `field_surface` is reset.
 */
Error_code make_field_surface(const std::shared_ptr<const Surface>& surface,
                              std::shared_ptr<const Field_surface>& field_surface, Error_detail* detail = nullptr);

/*!
 * \ingroup PkgReSyFunctions
 * the same for a soup: `make_surface()` (which validates it) followed by the function above.
 * \returns also the errors of `make_surface()`
 */
Error_code make_field_surface(const Triangle_soup& soup, std::shared_ptr<const Field_surface>& field_surface,
                              Error_detail* detail = nullptr);

} // namespace ReSy

#endif // RESY_FIELD_FIELD_SURFACE_H
