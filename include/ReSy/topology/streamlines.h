// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_TOPOLOGY_STREAMLINES_H
#define RESY_TOPOLOGY_STREAMLINES_H

#include <ReSy/Error_code.h>
#include <ReSy/field/Reflection_field.h>
#include <ReSy/field/singularities.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace ReSy {

/// Why one end of a streamline stopped.
enum class Streamline_stop
{
  LENGTH_LIMIT = 0,   ///< `Streamline_options::max_length` reached
  BOUNDARY = 1,       ///< reached a boundary edge of the surface
  SINGULAR_FACE = 2,  ///< entered a triangle with a nonzero index
  WEAK_FIELD = 3,     ///< the interpolated representative is too small to carry a direction
  SHARP_TURN = 4,     ///< the direction turned by more than `max_turn_degrees` in one step
  CLOSED = 5,         ///< came back to its seed point in its seed direction (a closed line)
  STEP_LIMIT = 6,     ///< `max_steps` steps or `max_crossings` edge crossings
  REVISITS = 7,       ///< entered one triangle more than `max_face_visits` times
  STUCK = 8,          ///< no progress (the field points back across the edge it just crossed)
  DEGENERATE_FACE = 9 ///< a triangle of zero area
};

/// the stable name of a stop reason (for JSON), e.g. `"BOUNDARY"`
const char* streamline_stop_name(Streamline_stop stop);

/// Knobs of the tracer. Lengths are absolute; 0 means the automatic value.
struct Streamline_options
{
  double step = 0.;              ///< integration step; 0: a quarter of the mean edge length
  double max_length = 0.;        ///< per direction; 0: 10·√(surface area)
  int max_steps = 200000;        ///< per direction
  int max_crossings = 1000000;   ///< edge crossings per direction
  int max_face_visits = 64;      ///< per triangle and streamline (guards against endless spirals)
  double max_turn_degrees = 45.; ///< per step
  double weak_field = 1e-6;      ///< a representative below this fraction of the RMS vertex modulus has no direction
  bool stop_at_singular_faces = true;
  bool detect_closed = true; ///< stop when the line returns to its seed (within a tenth of a step)
};

/// Where to start: a point in a triangle and which of the N directions to follow there.
struct Streamline_seed
{
  std::uint32_t face = 0;
  std::array<double, 3> barycentric{{1. / 3, 1. / 3, 1. / 3}};
  int member = 0;              ///< j: the direction `arg(U)/N + 2πj/N` of the interpolated representative U
  bool both_directions = true; ///< also trace backwards from the seed
};

/*!
 * \ingroup PkgReSyClasses
 * One streamline as a polyline on the surface. `faces[i]` is the triangle that holds the
 * segment `points[i] -> points[i+1]`; consecutive segments in different triangles meet on the
 * shared edge. The seed is `points[seed_point]`; the part before it was traced backwards.
 */
struct Streamline
{
  std::vector<Point_3d> points;
  std::vector<std::uint32_t> faces;
  std::size_t seed_point = 0;
  std::uint32_t seed_face = 0;
  int member = 0; ///< the member followed at the seed
  int family = 0; ///< `member mod line_families` (a local notion: families are not global on a non-combable field)
  Streamline_stop stop_backward = Streamline_stop::LENGTH_LIMIT; ///< at `points.front()`
  Streamline_stop stop_forward = Streamline_stop::LENGTH_LIMIT;  ///< at `points.back()`
  double length = 0.;
  std::size_t seam_crossings = 0; ///< crossings of edges whose two triangles are stored with the same traversal
  std::size_t edge_crossings = 0;
};

/// the number of distinct lines through a point: N/2 for even N (opposite directions share a line), N for odd N
inline int streamline_families(int n) { return n % 2 == 0 ? n / 2 : n; }

/*!
 * \ingroup PkgReSyClasses
 * Traces streamlines of every member direction of an N-ReSy field. The field is the one the field
 * layer defines: in each triangle the linear interpolation `U` of the vertex representatives
 * brought into the face frame, with directions `arg(U)/N + 2πj/N`. At each step the tracer takes
 * the member closest to the incoming direction (midpoint rule), moves straight in the triangle
 * chart, and crosses edges with exact orientation tests; across an edge the direction is carried
 * by the hinge map (the unfolding of the two triangles into one plane), so orientation seams need
 * no special case. The walk is the one of the render layer's `Surface_tracer` (one core in the
 * field layer).
 * Every trace ends: by the length, step and crossing caps, by the per-triangle visit cap, at a
 * boundary, a singular or degenerate triangle, a weak field, a sharp turn, no progress, or when it
 * closes on its seed.
 */
class Streamline_tracer
{
public:
  /// `field` must outlive the tracer; its singular triangles are computed here
  explicit Streamline_tracer(const Reflection_field& field, const Streamline_options& options = Streamline_options());
  ~Streamline_tracer();
  Streamline_tracer(const Streamline_tracer&) = delete;
  Streamline_tracer& operator=(const Streamline_tracer&) = delete;

  const Reflection_field& field() const { return *m_field; }
  const Streamline_options& options() const { return m_options; }
  double step() const { return m_step; }
  double max_length() const { return m_max_length; }
  const Singularity_report& singularities() const { return m_singularities; }
  /// the point at barycentric coordinates `b` (weights of the stored vertices) of `face` (the
  /// origin for a face that is not one of the surface, or an empty field)
  Point_3d point(std::uint32_t face, const std::array<double, 3>& b) const;
  /// true for a triangle the tracer cannot enter: its chart (the triangle in its face frame) has
  /// no positive area (exact test)
  bool is_degenerate(std::uint32_t face) const;

  /// \returns `OK`, or `ERROR_INVALID_ARGUMENT` for a seed outside the mesh or a negative coordinate
  Error_code trace(const Streamline_seed& seed, Streamline& line) const;

  /*!
   * traces from the point `barycentric` of `face` moving along `sign·d`, `d` a chart direction of
   * the field (the member followed; the chart is the face frame). The start face is only tested
   * for being singular when the tracer comes back into it, and with `leave_straight` the first
   * step goes straight along `sign·d` (used at a zero of the field). Appends points and faces to
   * `line` (its first point must already be there) and adds to its length and crossing counts.
   */
  Streamline_stop trace_from(std::uint32_t face, const std::array<double, 3>& barycentric, std::array<double, 2> d,
                             int sign, bool leave_straight, Streamline& line) const;

  /// the member of the interpolated field at `b` in `face` closest to chart direction `d`; false where weak
  bool closest_member(std::uint32_t face, const std::array<double, 3>& b, const std::array<double, 2>& d,
                      std::array<double, 2>& member) const;

private:
  struct Walk;  // the charts and the walker of the field's surface
  struct Trace; // one trace from a seed
  const Reflection_field* m_field;
  Streamline_options m_options;
  std::unique_ptr<const Walk> m_walk;
  Singularity_report m_singularities;
  double m_step = 0.;
  double m_max_length = 0.;
  double m_weak = 0.;
};

/// Knobs of `trace_streamlines()`.
struct Streamline_placement
{
  std::size_t lines = 200; ///< how many lines (each family of each seed is one line)
  std::uint32_t seed = 1;  ///< of the order in which triangles are tried as seeds
};

/*!
 * \ingroup PkgReSyFunctions
 * streamlines of all families: triangles are tried in a deterministic random order, and the
 * centroid of a triangle seeds every family that no earlier line has crossed that triangle in.
 * \returns `OK`, or `ERROR_INVALID_ARGUMENT` for an empty field
 */
Error_code trace_streamlines(const Reflection_field& field, const Streamline_placement& placement,
                             const Streamline_options& options, std::vector<Streamline>& lines);

/*!
 * \ingroup PkgReSyFunctions
 * writes polylines as an OBJ file of `v` and `l` records (one `l` per line, or with `segments` one
 * 2-point `l` per segment, which MeshLab and meshio read), with a comment line per line naming its
 * family and stop reasons.
 * \returns `OK` or `ERROR_CANNOT_WRITE_FILE`
 */
Error_code write_streamlines_obj(const std::string& path, const std::vector<Streamline>& lines, bool segments = false);

} // namespace ReSy

#endif // RESY_TOPOLOGY_STREAMLINES_H
