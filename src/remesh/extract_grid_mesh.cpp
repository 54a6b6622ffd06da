// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/remesh/extract_grid_mesh.h>

#include <ReSy/surface/Topology_report.h>

#include "internal/geometry.h"
#include "remesh/lattice_cells.h"
#include "remesh/map_validity.h"
#include "remesh/polygon_edges.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <string>
#include <tuple>

namespace ReSy {

namespace {

using namespace internal;
constexpr std::uint32_t none = Surface::invalid;
using Labels = std::array<std::int8_t, 4>;

struct Piece
{
  std::uint32_t face;
  Cell cell;
};

bool cell_less(const Cell& a, const Cell& b) { return a.s0 < b.s0 || (a.s0 == b.s0 && a.s1 < b.s1); }

// a glued neighbour: label k of this piece's cell is label perm[k] of the neighbour's
struct Glue
{
  std::uint32_t from, to;
  Labels perm;
};

// a cell corner found inside (or on) the piece's triangle, and the output vertex it is
struct Sighting
{
  std::uint32_t piece;
  int label;
  std::uint32_t vertex;
};

// The state of one extraction: pieces, glues, grid points.
struct Extraction
{
  Extraction(const Surface& s, const Corner_geometry& g, const Seamless_map& m)
    : surface(s)
    , geometry(g)
    , map(m)
    , grid{m.n}
  {}

  const Surface& surface;
  const Corner_geometry& geometry;
  const Seamless_map& map;
  Grid_shape grid;
  std::vector<Piece> pieces;
  std::vector<std::uint32_t> face_begin; // pieces of face f: [face_begin[f], face_begin[f+1]), sorted by cell
  std::vector<Glue> glues;
  std::vector<Sighting> sightings;
  std::vector<Point_3d> points;
  std::vector<std::uint32_t> vertex_of_input_vertex;
  std::map<std::tuple<std::uint32_t, Int128, Int128>, std::uint32_t> vertex_on_edge;
  std::map<std::tuple<std::uint32_t, std::int64_t, std::int64_t>, std::uint32_t> vertex_in_face;
  std::size_t missing_images = 0; // glued cells without a piece on the other side (an inconsistent map)

  void section_points(std::uint32_t f, Lattice_point u[3]) const
  {
    const auto c = section_corners(map.cut.section, f);
    for(int m = 0; m < 3; ++m)
      u[m] = map.corner_numerator[c[m]];
  }
  std::uint32_t find_piece(std::uint32_t f, const Cell& c) const
  {
    const auto first = pieces.begin() + face_begin[f], last = pieces.begin() + face_begin[f + 1];
    const auto it =
        std::lower_bound(first, last, c, [](const Piece& p, const Cell& x) { return cell_less(p.cell, x); });
    return it != last && it->cell == c ? static_cast<std::uint32_t>(it - pieces.begin()) : none;
  }
};

// the number of cells in the triangles' bounding boxes (what enumerate_pieces() tests)
double candidate_cells(const Surface& surface, const Seamless_map& map)
{
  double total = 0.;
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f) {
    double cells = map.n == 4 ? 1. : 2.;
    for(int d = 0; d < 2; ++d) {
      const std::int64_t a = std::min(
          {map.corner_numerator[3 * f][d], map.corner_numerator[3 * f + 1][d], map.corner_numerator[3 * f + 2][d]});
      const std::int64_t b = std::max(
          {map.corner_numerator[3 * f][d], map.corner_numerator[3 * f + 1][d], map.corner_numerator[3 * f + 2][d]});
      cells *= static_cast<double>(floor_div(b + lattice_unit - 1, lattice_unit) - floor_div(a, lattice_unit));
    }
    total += cells;
  }
  return total;
}

// 1. the cells meeting each triangle's interior
void enumerate_pieces(Extraction& x)
{
  const std::size_t F = x.surface.number_of_faces();
  x.face_begin.assign(F + 1, 0);
  for(std::uint32_t f = 0; f < F; ++f) {
    x.face_begin[f] = static_cast<std::uint32_t>(x.pieces.size());
    Lattice_point u[3];
    x.section_points(f, u);
    std::int64_t lo[2], hi[2];
    for(int d = 0; d < 2; ++d) {
      const std::int64_t a = std::min({u[0][d], u[1][d], u[2][d]}), b = std::max({u[0][d], u[1][d], u[2][d]});
      lo[d] = floor_div(a, lattice_unit);
      hi[d] = floor_div(b + lattice_unit - 1, lattice_unit);
    }
    for(std::int64_t i = lo[0]; i < hi[0]; ++i)
      for(std::int64_t j = lo[1]; j < hi[1]; ++j)
        for(int s = 0; s < (x.grid.n == 4 ? 1 : 2); ++s) {
          const Cell c = make_cell(x.grid, i, j, s == 1);
          if(cell_meets_open_triangle(x.grid, c, u))
            x.pieces.push_back({f, c});
        }
    std::sort(x.pieces.begin() + x.face_begin[f], x.pieces.end(),
              [](const Piece& a, const Piece& b) { return cell_less(a.cell, b.cell); });
  }
  x.face_begin[F] = static_cast<std::uint32_t>(x.pieces.size());
}

// label k of cell c is label perm[k] of T(c); false if T(c) is no cell with those corners
bool carry_labels(const Grid_shape& g, const Lattice_map& T, const Cell& c, Labels& perm)
{
  std::array<Lattice_point, 4> from, to;
  const int m = cell_corners(g, c, from);
  const Cell image = T.apply(g, c);
  if(!is_cell(g, image))
    return false;
  cell_corners(g, image, to);
  perm = {-1, -1, -1, -1};
  for(int k = 0; k < m; ++k) {
    const Lattice_point y = T.apply(from[k]);
    for(int l = 0; l < m; ++l)
      if(to[l] == y)
        perm[k] = static_cast<std::int8_t>(l);
    if(perm[k] < 0)
      return false;
  }
  return true;
}

// 2. glue pieces across every triangle side through the open cell (the seam enters through T only)
void glue_pieces(Extraction& x)
{
  const Soup_connectivity& connectivity = x.surface.connectivity();
  for(std::uint32_t f = 0; f < x.surface.number_of_faces(); ++f)
    for(std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t side = 3 * f + k, other = connectivity.opposite_side(side);
      if(other == none)
        continue; // a boundary side: the pieces along it end there
      const std::uint32_t g = other / 3;
      const Lattice_map T = transition_from(x.surface, x.map, connectivity.edge_of_side(side), f);
      const Lattice_point& a = x.map.corner_numerator[side];
      const Lattice_point& b = x.map.corner_numerator[3 * f + (k + 1) % 3];
      for(std::uint32_t p = x.face_begin[f]; p < x.face_begin[f + 1]; ++p) {
        if(!segment_meets_open_cell(x.grid, x.pieces[p].cell, a, b))
          continue;
        Labels perm;
        const std::uint32_t q =
            carry_labels(x.grid, T, x.pieces[p].cell, perm) ? x.find_piece(g, T.apply(x.grid, x.pieces[p].cell)) : none;
        if(q == none) {
          ++x.missing_images;
          continue;
        }
        if(f < g) {
          Labels back{-1, -1, -1, -1};
          for(int l = 0; l < x.grid.corners(); ++l)
            back[perm[l]] = static_cast<std::int8_t>(l);
          x.glues.push_back({p, q, perm});
          x.glues.push_back({q, p, back});
        }
      }
    }
}

// the output vertex of lattice point `X` (units of 2^-20) in the closed triangle f, with the
// orientations `o` (o[m] = orient(U[m+1], U[m+2], X), all >= 0): keyed by vertex, edge and λ, or face
std::uint32_t grid_vertex(Extraction& x, std::uint32_t f, const Int128 o[3], const Lattice_point& X)
{
  const auto sec = section_corners(x.map.cut.section, f);
  const auto& corners = x.geometry.corners[f];
  const int zeros = (o[0] == 0) + (o[1] == 0) + (o[2] == 0);
  auto make = [&](const Point_3d& p) {
    x.points.push_back(p);
    return static_cast<std::uint32_t>(x.points.size() - 1);
  };
  if(zeros == 2) {
    const int m = o[0] != 0 ? 0 : (o[1] != 0 ? 1 : 2);
    std::uint32_t& id = x.vertex_of_input_vertex[x.surface.corner_vertex(sec[m])];
    if(id == none)
      id = make(corners[sec[m] % 3]);
    return id;
  }
  if(zeros == 1) {
    const int m = o[0] == 0 ? 0 : (o[1] == 0 ? 1 : 2);
    const std::uint32_t ca = sec[(m + 1) % 3], cb = sec[(m + 2) % 3];
    const std::uint32_t va = x.surface.corner_vertex(ca), vb = x.surface.corner_vertex(cb);
    const Int128 wa = o[(m + 1) % 3], wb = o[(m + 2) % 3];
    // the side of f between the two corners, and λ = the weight of the larger vertex
    const std::uint32_t ka = ca % 3, kb = cb % 3;
    const std::uint32_t side = 3 * f + (kb == (ka + 1) % 3 ? ka : kb);
    Int128 p = va > vb ? wa : wb, q = wa + wb;
    const Int128 d = gcd128(p, q);
    p /= d;
    q /= d;
    const auto key = std::make_tuple(x.surface.connectivity().edge_of_side(side), p, q);
    const auto it = x.vertex_on_edge.find(key);
    if(it != x.vertex_on_edge.end())
      return it->second;
    const double t = static_cast<double>(wb) / static_cast<double>(wa + wb); // weight of b
    const std::uint32_t id = make(internal::lerp(corners[ka], corners[kb], t));
    x.vertex_on_edge.emplace(key, id);
    return id;
  }
  const auto key = std::make_tuple(f, floor_div(X[0], lattice_unit), floor_div(X[1], lattice_unit));
  const auto it = x.vertex_in_face.find(key);
  if(it != x.vertex_in_face.end())
    return it->second;
  const double total = static_cast<double>(o[0] + o[1] + o[2]);
  Point_3d p{0., 0., 0.};
  for(int m = 0; m < 3; ++m)
    for(int d = 0; d < 3; ++d)
      p[d] += static_cast<double>(o[m]) / total * corners[sec[m] % 3][d];
  const std::uint32_t id = make(p);
  x.vertex_in_face.emplace(key, id);
  return id;
}

// 4. the cell corners that lie in each piece's closed triangle
void find_grid_points(Extraction& x)
{
  x.vertex_of_input_vertex.assign(x.surface.number_of_vertices(), none);
  for(std::uint32_t p = 0; p < x.pieces.size(); ++p) {
    const std::uint32_t f = x.pieces[p].face;
    Lattice_point u[3];
    x.section_points(f, u);
    std::array<Lattice_point, 4> corners;
    const int m = cell_corners(x.grid, x.pieces[p].cell, corners);
    for(int k = 0; k < m; ++k) {
      const Lattice_point X{corners[k][0] * lattice_unit, corners[k][1] * lattice_unit};
      const Int128 o[3] = {orient(u[1], u[2], X), orient(u[2], u[0], X), orient(u[0], u[1], X)};
      if(o[0] < 0 || o[1] < 0 || o[2] < 0)
        continue;
      x.sightings.push_back({p, k, grid_vertex(x, f, o, X)});
    }
  }
}

// What assembling the polygons found wrong (each would make a hole or a non-manifold output).
struct Assembly_faults
{
  std::size_t twisted = 0;     ///< a class whose labels disagree around a cycle of glues
  std::size_t conflicting = 0; ///< a corner label that two different grid points claim
  std::size_t incomplete = 0;  ///< polygons with a corner not found or a repeated corner
};

// 3. classes of glued pieces are the polygons; labels carried from the first piece of each class
void assemble_polygons(const Extraction& x, Polygon_soup& out, Assembly_faults& faults,
                       std::vector<Vec3>& reference_normal)
{
  const std::size_t P = x.pieces.size();
  std::vector<std::uint32_t> begin(P + 1, 0), order;
  for(const Glue& g : x.glues)
    ++begin[g.from + 1];
  for(std::size_t p = 0; p < P; ++p)
    begin[p + 1] += begin[p];
  std::vector<std::uint32_t> next(begin.begin(), begin.end() - 1);
  std::vector<std::uint32_t> adjacency(x.glues.size());
  for(std::uint32_t i = 0; i < x.glues.size(); ++i)
    adjacency[next[x.glues[i].from]++] = i;
  std::vector<std::uint32_t> class_of(P, none);
  std::vector<Labels> labels(P); // labels[p][r]: the label in p's cell of the class root's label r
  std::vector<std::uint32_t> root_face;
  for(std::uint32_t root = 0; root < P; ++root) {
    if(class_of[root] != none)
      continue;
    const std::uint32_t cls = static_cast<std::uint32_t>(root_face.size());
    root_face.push_back(x.pieces[root].face);
    class_of[root] = cls;
    labels[root] = {0, 1, 2, static_cast<std::int8_t>(x.grid.corners() == 4 ? 3 : -1)};
    order.assign(1, root);
    for(std::size_t head = 0; head < order.size(); ++head) {
      const std::uint32_t p = order[head];
      for(std::uint32_t i = begin[p]; i < begin[p + 1]; ++i) {
        const Glue& g = x.glues[adjacency[i]];
        Labels carried{-1, -1, -1, -1};
        for(int r = 0; r < x.grid.corners(); ++r)
          carried[r] = g.perm[labels[p][r]];
        if(class_of[g.to] == none) {
          class_of[g.to] = cls;
          labels[g.to] = carried;
          order.push_back(g.to);
        } else if(labels[g.to] != carried) {
          ++faults.twisted;
        }
      }
    }
  }
  const int m = x.grid.corners();
  out.polygons.assign(root_face.size(), std::vector<std::uint32_t>(m, none));
  out.polygon_origin = root_face;
  // the surface normal of each polygon in its own orientation: the section normals of its pieces'
  // triangles, each turned by whether the piece's labels run in the root's cyclic order
  reference_normal.assign(root_face.size(), Vec3{0., 0., 0.});
  for(std::uint32_t p = 0; p < P; ++p) {
    const std::uint32_t f = x.pieces[p].face;
    const auto sec = section_corners(x.map.cut.section, f);
    const auto& c = x.geometry.corners[f];
    Vec3 normal = triangle_normal(c[sec[0] % 3], c[sec[1] % 3], c[sec[2] % 3]);
    if(!normalize(normal))
      continue;
    const bool same = labels[p][1] == (labels[p][0] + 1) % m;
    reference_normal[class_of[p]] = add(reference_normal[class_of[p]], scale(normal, same ? 1. : -1.));
  }
  for(const Sighting& s : x.sightings) {
    const std::uint32_t cls = class_of[s.piece];
    int r = 0;
    while(r < m && labels[s.piece][r] != s.label)
      ++r;
    std::uint32_t& slot = out.polygons[cls][r];
    if(slot != none && slot != s.vertex)
      ++faults.conflicting;
    slot = s.vertex;
  }
  for(const auto& polygon : out.polygons) {
    bool ok = true;
    for(int k = 0; k < m; ++k)
      ok = ok && polygon[k] != none && std::count(polygon.begin(), polygon.end(), polygon[k]) == 1;
    faults.incomplete += !ok;
  }
}

// the map's cones with their numerators: from the cut graph, or from the uv angle sums
void find_cones(const Surface& surface, const Seamless_map& map, std::vector<Grid_mesh_cone>& cones)
{
  cones.clear();
  if(!map.cut.cones.empty()) {
    for(std::size_t i = 0; i < map.cut.cones.size(); ++i)
      cones.push_back({map.cut.cones[i], map.cut.cone_numerator[i], none, 0});
    return;
  }
  std::vector<double> angle(surface.number_of_vertices(), 0.);
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f)
    for(std::uint32_t k = 0; k < 3; ++k) {
      const auto& p = map.corner_uv[3 * f + k];
      const auto& q = map.corner_uv[3 * f + (k + 1) % 3];
      const auto& r = map.corner_uv[3 * f + (k + 2) % 3];
      const double ax = q[0] - p[0], ay = q[1] - p[1], bx = r[0] - p[0], by = r[1] - p[1];
      angle[surface.corner_vertex(3 * f + k)] += std::abs(std::atan2(ax * by - ay * bx, ax * bx + ay * by));
    }
  const Soup_connectivity& connectivity = surface.connectivity();
  std::vector<std::uint8_t> on_boundary(surface.number_of_vertices(), 0);
  for(std::uint32_t e = 0; e < connectivity.number_of_edges(); ++e)
    if(connectivity.is_boundary_edge(e))
      on_boundary[connectivity.edge_vertices(e).first] = on_boundary[connectivity.edge_vertices(e).second] = 1;
  for(std::uint32_t v = 0; v < surface.number_of_vertices(); ++v) {
    if(on_boundary[v] || angle[v] == 0.)
      continue;
    const long corners = std::lround(angle[v] / (2 * internal::pi / map.n));
    if(corners != map.n)
      cones.push_back({v, static_cast<int>(map.n - corners), none, 0});
  }
}

std::string count_text(std::size_t count, const char* what) { return std::to_string(count) + " " + what; }

// the refusals before extraction
Error_code check_input(const Surface& surface, const Corner_geometry& geometry, const Seamless_map& map,
                       Map_validity& validity, Error_detail* detail)
{
  if(map.n != 4 && map.n != 6)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "grid meshes are extracted for N = 4 (quads) or N = 6 (triangles), not N = " +
                              std::to_string(map.n));
  if(!map_fits(surface, map) || geometry.corners.size() != surface.number_of_faces())
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the map or the corner geometry does not fit the surface");
  if(const Error_code e = surface.check(Surface_requirements::manifold(), detail); e != Error_code::OK)
    return e;
  for(const auto& x : map.corner_numerator)
    if(std::abs(x[0]) > (std::int64_t(1) << 40) || std::abs(x[1]) > (std::int64_t(1) << 40))
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "a corner value exceeds 2^20 lattice units");
  validity = check_map(surface, map);
  if(validity.flipped > 0 || validity.degenerate > 0)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the map has " + count_text(validity.flipped, "flipped and ") +
                              count_text(validity.degenerate, "degenerate") +
                              " uv triangles: extraction needs a flip-free map (v1 does not repair fold-overs)");
  if(validity.inexact_edges > 0 || validity.wrong_handedness > 0)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the map is not seamless: the transition fails on " +
                              count_text(validity.inexact_edges, "edges") + " and has the wrong handedness on " +
                              count_text(validity.wrong_handedness, "edges"));
  if(validity.unaligned_boundary > 0)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          count_text(validity.unaligned_boundary, "boundary edges") +
                              " lie on no grid line: a boundary is kept only by a boundary-aligned map");
  return Error_code::OK;
}

// polygons whose Newell normal points against the surface normal of their pieces
std::size_t count_inverted(const Polygon_soup& out, const std::vector<Vec3>& reference_normal)
{
  std::size_t inverted = 0;
  for(std::size_t p = 0; p < out.polygons.size(); ++p) {
    const auto& polygon = out.polygons[p];
    Vec3 normal{0., 0., 0.};
    const Point_3d& o = out.points[polygon[0]];
    for(std::size_t k = 1; k + 1 < polygon.size(); ++k)
      normal = add(normal, triangle_normal(o, out.points[polygon[k]], out.points[polygon[k + 1]]));
    inverted += dot(normal, reference_normal[p]) <= 0.;
  }
  return inverted;
}

bool same_topology(const Topology_report& a, const Topology_report& b)
{
  return a.euler_characteristic == b.euler_characteristic && a.orientable == b.orientable &&
         a.components == b.components && a.boundary_loops == b.boundary_loops;
}

// the checks of the result (refusal messages), and the report entries they give
Error_code check_output(const Surface& surface, const Polygon_soup& out, const Grid_mesh_options& options,
                        Grid_mesh_report& report, Error_detail* detail)
{
  if(const Error_code e = describe_polygon_soup(out, report.output, detail); e != Error_code::OK)
    return e;
  const Polygon_soup_report& r = report.output;
  report.faces = r.faces;
  report.vertices = r.vertices;
  report.edges = r.edges;
  report.seam_edges = r.topology.seam_edges;
  const Topology_report input = compute_topology_report(surface);
  report.topology_preserved = same_topology(input, r.topology);
  const bool closed = input.boundary_loops == 0;
  std::string problem;
  if(r.nonmanifold_edges > 0 || r.topology.nonmanifold_vertices > 0)
    problem = count_text(r.nonmanifold_edges, "non-manifold edges and ") +
              count_text(r.topology.nonmanifold_vertices, "non-manifold vertices");
  else if(closed && r.boundary_edges > 0)
    problem = count_text(r.boundary_edges, "boundary edges") + " on a closed surface";
  else if(report.expected_faces >= 0 && static_cast<long>(r.faces) != report.expected_faces)
    problem = std::to_string(r.faces) + " cells where the uv area promises " + report.expected_faces_exact;
  else if(options.check_topology && !report.topology_preserved)
    problem = "Euler characteristic " + std::to_string(r.topology.euler_characteristic) + " (input " +
              std::to_string(input.euler_characteristic) + "), " + std::to_string(r.topology.components) +
              " components, " + std::to_string(r.topology.boundary_loops) + " boundary loops";
  if(!problem.empty())
    return internal::fail(
        Error_code::ERROR_INVALID_ARGUMENT, detail,
        "the extracted grid mesh is not valid (" + problem +
            "): the grid is too coarse for the mesh (where a tube is less than about two cells around, two grid "
            "edges join the same two grid points) or the map winds; a finer grid may do");
  return Error_code::OK;
}

} // namespace

Error_code extract_grid_mesh(const Surface& surface, const Corner_geometry& geometry, const Seamless_map& map,
                             const Grid_mesh_options& options, Polygon_soup& output, Grid_mesh_report& report,
                             Error_detail* detail)
{
  const auto start = std::chrono::steady_clock::now();
  output = Polygon_soup();
  report = Grid_mesh_report();
  report.n = map.n;
  Map_validity validity;
  if(const Error_code e = check_input(surface, geometry, map, validity, detail); e != Error_code::OK)
    return e;
  report.expected_faces_exact = expected_cells(map.n, validity.orientation_sum, report.expected_faces);
  const double cells = static_cast<double>(validity.orientation_sum) /
                       (static_cast<double>(lattice_unit) * static_cast<double>(lattice_unit) * (map.n == 4 ? 2. : 1.));
  const double candidates = candidate_cells(surface, map);
  if(cells > static_cast<double>(options.max_faces) ||
     candidates > 16. * static_cast<double>(options.max_faces + surface.number_of_faces()))
    return internal::fail(Error_code::ERROR_SIZE_LIMIT, detail,
                          "the grid has " + report.expected_faces_exact + " cells (" +
                              std::to_string(static_cast<long long>(candidates)) + " to test) beyond the limit of " +
                              std::to_string(options.max_faces) + ": lower the scale");
  Extraction x(surface, geometry, map);
  enumerate_pieces(x);
  glue_pieces(x);
  find_grid_points(x);
  report.pieces = x.pieces.size();
  report.glued_sides = x.glues.size() / 2;
  report.grid_points_on_edges = x.vertex_on_edge.size();
  report.grid_points_in_faces = x.vertex_in_face.size();
  report.grid_points_at_vertices = x.points.size() - x.vertex_on_edge.size() - x.vertex_in_face.size();
  Polygon_soup soup;
  Assembly_faults faults;
  std::vector<Vec3> reference_normal;
  assemble_polygons(x, soup, faults, reference_normal);
  if(x.missing_images > 0 || faults.twisted > 0 || faults.conflicting > 0 || faults.incomplete > 0)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the grid cells do not close up (" + count_text(x.missing_images, "unmatched sides, ") +
                              count_text(faults.twisted, "twisted gluings, ") +
                              count_text(faults.conflicting, "conflicting corners, ") +
                              count_text(faults.incomplete, "incomplete cells") +
                              "): the grid is too coarse for the mesh or the map winds");
  soup.points = std::move(x.points);
  if(const Error_code e = check_output(surface, soup, options, report, detail); e != Error_code::OK)
    return e;
  report.inverted_faces = count_inverted(soup, reference_normal);
  find_cones(surface, map, report.cones);
  std::vector<Polygon_edge> edges;
  polygon_edges(soup, edges);
  std::vector<std::uint32_t> valence;
  std::vector<std::uint8_t> on_boundary;
  vertex_valences(soup, edges, valence, on_boundary);
  for(Grid_mesh_cone& cone : report.cones) {
    cone.output_vertex = x.vertex_of_input_vertex[cone.vertex];
    cone.valence = cone.output_vertex == none ? 0 : valence[cone.output_vertex];
  }
  output = std::move(soup);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return Error_code::OK;
}

} // namespace ReSy
