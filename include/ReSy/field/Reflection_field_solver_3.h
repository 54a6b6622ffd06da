// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_FIELD_REFLECTION_FIELD_SOLVER_3_H
#define RESY_FIELD_REFLECTION_FIELD_SOLVER_3_H

#include <ReSy/Error_code.h>
#include <ReSy/Triangle_soup.h>
#include <ReSy/field/Design_element.h>
#include <ReSy/field/Field_surface.h>
#include <ReSy/field/Reflection_field.h>
#include <ReSy/field/Reflection_field_solver.h>
#include <ReSy/field/singularities.h>
#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/field/vertex_tangent_direction.h>
#include <ReSy/internal/gather_triangle_soup.h>
#include <ReSy/internal/parameters.h>
#include <ReSy/surface/glue_triangle_soup.h>

#include <CGAL/Default.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ReSy {

/*!
 * \ingroup PkgReSyClasses
 * A singularity of a field as the CGAL facades report it through their output iterator (the value
 * type of a `SingularityOutputIterator`): a face, the point in it where the interpolated field
 * vanishes, and the index numerator. `std::make_pair(s.face, s.barycentric)` is a
 * `CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, double>`.
 *
 * \tparam FaceDescriptor `boost::graph_traits<TriangleMesh>::%face_descriptor`, or `std::size_t` (a triangle of a soup)
 * \tparam Point_3 the point type of the traits
 */
template <typename FaceDescriptor, typename Point_3>
struct Singular_point
{
  FaceDescriptor face; ///< the face (for a soup: the triangle index, see `compute_reflection_field()`)
  std::array<double, 3>
      barycentric; ///< weights of `source(halfedge(face))`, `target(halfedge(face))`, `target(next(halfedge(face)))`
                   ///< (for a soup: of the triangle's vertices as stored)
  Point_3 point;   ///< the same point in space
  int index_numerator; ///< `k`: the index of the singularity is `k/N`
};

namespace internal {

/// the field knobs of `np` over `options`: `field_options` first, then the single knobs
template <typename NamedParameters>
Field_options field_options(const NamedParameters& np, Field_options options = Field_options())
{
  if constexpr(has_parameter<NamedParameters, internal_np::field_options_t>())
    options = get_parameter_or_default<Field_options>(np, internal_np::field_options);
  options.n = get_parameter_or<int>(np, internal_np::symmetry_order, options.n);
  options.boundary = get_parameter_or<Boundary_condition>(np, internal_np::boundary_condition, options.boundary);
  options.weights = get_parameter_or<Laplacian_weights>(np, internal_np::laplacian_weights, options.weights);
  options.solver = get_parameter_or<Linear_solver_kind>(np, internal_np::linear_solver, options.solver);
  options.tolerance = get_parameter_or<double>(np, internal_np::eigen_tolerance, options.tolerance);
  options.linear_tolerance = get_parameter_or<double>(np, internal_np::linear_tolerance, options.linear_tolerance);
  options.max_iterations = get_parameter_or<int>(np, internal_np::number_of_iterations, options.max_iterations);
  options.seed = get_parameter_or<std::uint32_t>(np, internal_np::random_seed, options.seed);
  return options;
}

template <typename GeomTraits>
typename GeomTraits::Vector_3 to_vector_3(const GeomTraits& traits, const Vector_3d& d)
{
  using FT = typename GeomTraits::FT;
  return traits.construct_vector_3_object()(FT(d[0]), FT(d[1]), FT(d[2]));
}

template <typename GeomTraits>
typename GeomTraits::Point_3 to_point_3(const GeomTraits& traits, const Point_3d& p)
{
  using FT = typename GeomTraits::FT;
  return traits.construct_point_3_object()(FT(p[0]), FT(p[1]), FT(p[2]));
}

/// What the facades keep between solves, independent of the user's types: the core solver, the
/// last field, and how the user's vertices map to the surface's.
struct Field_facade_core
{
  Reflection_field_solver solver;
  std::shared_ptr<const Field_surface> surface;
  Reflection_field field;
  Field_options options;
  std::vector<std::uint32_t> soup_vertex; ///< per user vertex: its vertex of the (glued) surface
  std::vector<std::int8_t> orientation;   ///< per user vertex: +1 if the user's face orientation agrees with the lift's

  /// builds the surface of `soup` and binds the solver; `user_triangles` (the user's faces as
  /// triangles of user vertices) gives the orientation per user vertex, else it is +1
  Error_code bind(const Triangle_soup& soup, std::vector<std::uint32_t> user_to_soup,
                  const std::vector<Triangle_indices>* user_triangles, Error_detail* detail)
  {
    surface.reset();
    field = Reflection_field();
    if(const Error_code code = make_field_surface(soup, surface, detail); code != Error_code::OK)
      return code;
    if(const Error_code code = solver.set_surface(surface, options, detail); code != Error_code::OK)
      return code;
    soup_vertex = std::move(user_to_soup);
    if(soup_vertex.empty())
      for(std::uint32_t v = 0; v < soup.points.size(); ++v)
        soup_vertex.push_back(v);
    orientation.assign(soup_vertex.size(), 1);
    if(user_triangles)
      for(std::uint32_t t = 0; t < user_triangles->size(); ++t)
        for(std::uint32_t k = 0; k < 3; ++k)
          orientation[(*user_triangles)[t][k]] = static_cast<std::int8_t>(surface->corner_orientation(3 * t + k));
    return Error_code::OK;
  }

  /// an element located in the user's numbering, brought to the surface's
  Design_element to_surface(Design_element e) const
  {
    if(e.location.kind == Surface_location::Kind::VERTEX)
      e.location.index = e.location.index < soup_vertex.size() ? soup_vertex[e.location.index] : Field_surface::invalid;
    return e;
  }
};

/// solves, then writes the outputs `np` asks for: one direction per user vertex on a face
/// (`put(directions, key_of(i), d)`), the normals, the singularities, the reports and the field
template <typename GeomTraits, typename FaceKey, typename KeyOf, typename FaceOf, typename DirectionMap,
          typename NamedParameters>
Error_code solve_and_write(Field_facade_core& core, const GeomTraits& traits, KeyOf key_of, FaceOf face_of,
                           DirectionMap directions, const NamedParameters& np)
{
  using Key = decltype(key_of(std::size_t(0)));
  using Vector_3 = typename GeomTraits::Vector_3;
  Error_detail* detail = get_output<Error_detail>(np, internal_np::error_detail);
  Field_report local_report;
  Field_report* report = get_output<Field_report>(np, internal_np::solver_report);
  if(!core.surface)
    return fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "no mesh was set");
  if(const Error_code code = core.solver.solve(core.field, report ? *report : local_report, detail);
     code != Error_code::OK)
    return code;
  auto normals = vertex_normal_output<Key, Vector_3>(np);
  for(std::size_t i = 0; i < core.soup_vertex.size(); ++i) {
    Vector_3d n, d;
    if(!vertex_tangent_direction(core.field, core.soup_vertex[i], n, d))
      continue;
    const double sign = core.orientation[i];
    put(directions, key_of(i), to_vector_3(traits, d));
    put(normals, key_of(i), to_vector_3(traits, {sign * n[0], sign * n[1], sign * n[2]}));
  }
  Singularity_report* singularity_report = get_output<Singularity_report>(np, internal_np::singularity_report);
  if(has_parameter<NamedParameters, internal_np::singularity_output_iterator_t>() || singularity_report) {
    Singularity_report local;
    Singularity_report& s = singularity_report ? *singularity_report : local;
    if(const Error_code code = compute_singularities(core.field, s); code != Error_code::OK)
      return code;
    auto out = singularity_output(np);
    for(const Singularity& x : s.singularities)
      *out++ = Singular_point<FaceKey, typename GeomTraits::Point_3>{face_of(x.face), x.barycentric,
                                                                     to_point_3(traits, x.position), x.index_numerator};
  }
  if(Reflection_field* field = get_output<Reflection_field>(np, internal_np::reflection_field))
    *field = core.field;
  return Error_code::OK;
}

/// the traits of `Reflection_field_solver_3`: the given ones, or the kernel of the mesh's points
template <typename TriangleMesh, typename GeomTraits>
struct Solver_traits
{
  using type = GeomTraits;
};
template <typename TriangleMesh>
struct Solver_traits<TriangleMesh, CGAL::Default>
{
  using type = typename Mesh_geometry<TriangleMesh, CGAL::parameters::Default_named_parameters>::Geom_traits;
};

} // namespace internal

/*!
 * \ingroup PkgReSyClasses
 *
 * computes N-ReSy fields on a triangle mesh, keeping its work between solves (the pattern of
 * `CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3`): bind a mesh once with `set_mesh()`,
 * add, change or remove design elements, and `solve()` as often as needed. It is a thin generic
 * layer over the compiled `ReSy::Reflection_field_solver`, which reuses the factorization while
 * the constrained vertices stay the same (see there). `compute_reflection_field()` on a mesh is a
 * one-shot use of this class.
 *
 * The mesh is read once by `set_mesh()`: either as it is (an orientable surface, which is all a
 * halfedge mesh can hold), or cut open, together with how its border edges are glued back
 * (`set_mesh(tmesh, glued, seam)`), which is how a non-orientable surface comes in as a
 * `CGAL::Surface_mesh` or `CGAL::Polyhedron_3`. The mesh must stay unchanged while the solver is used
 * (its descriptors are kept).
 *
 * \tparam TriangleMesh a model of `FaceListGraph` with triangle faces
 * \tparam GeomTraits a model of `ReflectionFieldTraits_3` (doc/Concepts/ReflectionFieldTraits_3.h);
 *         `CGAL::Default`: the kernel of the point type of the internal `vertex_point` map of `TriangleMesh`
 *
 * \warning The field is computed in `double`, whatever the kernel.
 */
template <typename TriangleMesh, typename GeomTraits = CGAL::Default>
class Reflection_field_solver_3
{
public:
  using Geom_traits = typename internal::Solver_traits<TriangleMesh, GeomTraits>::type;
  using FT = typename Geom_traits::FT;
  using Point_3 = typename Geom_traits::Point_3;
  using Vector_3 = typename Geom_traits::Vector_3;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  /// the value type of the singularity output iterator of `solve()`
  using Singular_point = ReSy::Singular_point<face_descriptor, Point_3>;

  explicit Reflection_field_solver_3(const Geom_traits& traits = Geom_traits())
    : m_traits(traits)
  {}

  /*!
   * binds `tmesh` as it is: its faces, traversed as their halfedges run, form a consistently
   * oriented, orientable surface. No check of orientability is needed (a halfedge mesh cannot hold
   * anything else), but ReSy identifies edges by their two vertices, so a mesh with two edges
   * between the same two vertices is refused. Forgets the design elements.
   *
   * \cgalNamedParamsBegin
   *   \cgalParamNBegin{vertex_point_map}
   *     \cgalParamDescription{the points of the vertices}
   *     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key type and `Point_3` as value
   * type} \cgalParamDefault{`get(CGAL::vertex_point, tmesh)`} \cgalParamNEnd \cgalParamNBegin{vertex_index_map}
   *     \cgalParamDescription{the numbering of the vertices used by `Design_element` locations}
   *     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key type and an integer value type:
   * a numbering 0..n-1} \cgalParamDefault{`CGAL::get_initialized_vertex_index_map(tmesh)`} \cgalParamNEnd
   *   \cgalParamNBegin{face_index_map}
   *     \cgalParamDescription{the numbering of the faces used by `Design_element` locations}
   *     \cgalParamType{as `vertex_index_map`, with `face_descriptor` as key type}
   *     \cgalParamDefault{`CGAL::get_initialized_face_index_map(tmesh)`}
   *   \cgalParamNEnd
   *   \cgalParamNBegin{symmetry_order, boundary_condition, laplacian_weights, linear_solver, eigen_tolerance,
   * linear_tolerance, number_of_iterations, random_seed, field_options} \cgalParamDescription{the field knobs, as in
   * `compute_reflection_field()`} \cgalParamNEnd \cgalParamNBegin{error_detail} \cgalParamDescription{receives a
   * one-line description of a failure} \cgalParamType{`ReSy::Error_detail&`} \cgalParamNEnd \cgalNamedParamsEnd
   *
   * \returns `OK`; `ERROR_DEGENERATE_POLYGON` for a face that is not a triangle or has a repeated
   * vertex; `ERROR_NON_MANIFOLD_EDGE` for two edges between the same vertices; `ERROR_INVALID_ARGUMENT`
   * for bad knobs or index maps; the errors of `make_field_surface()`
   */
  template <typename NamedParameters = CGAL::parameters::Default_named_parameters>
  Error_code set_mesh(const TriangleMesh& tmesh, const NamedParameters& np = CGAL::parameters::default_values())
  {
    Error_detail* detail = internal::get_output<Error_detail>(np, internal_np::error_detail);
    Triangle_soup soup;
    if(const Error_code code = gather(tmesh, np, soup, detail); code != Error_code::OK)
      return code;
    const std::vector<Triangle_indices> triangles = soup.triangles;
    if(const Error_code code = m_core.bind(soup, {}, &triangles, detail); code != Error_code::OK)
      return code;
    const Soup_connectivity& edges = m_core.surface->surface().connectivity();
    if(edges.number_of_edges() != static_cast<std::size_t>(num_edges(tmesh))) {
      m_core.surface.reset();
      return internal::fail(
          Error_code::ERROR_NON_MANIFOLD_EDGE, detail,
          "the mesh has two edges between the same two vertices; ReSy identifies an edge by its vertices");
    }
    return Error_code::OK;
  }

  /*!
   * binds `tmesh` glued along border edges: the border halfedge `h` is glued to the border
   * halfedge `g = get(glued, h)` (`null_halfedge()`: `h` stays on the boundary). If
   * `get(seam, edge(h, tmesh))` is `false`, `h` and `g` become the two halves of one edge, as if
   * they were opposite halfedges (`source(h)` is identified with `target(g)`): the faces on both
   * sides keep agreeing orientations. If it is `true`, they are glued with a flip (`source(h)` with
   * `source(g)`): the glued edge is a seam across which the orientation reverses, which is how a
   * cut-open Klein bottle, Möbius band or projective plane is closed again. Setting one halfedge of
   * each pair suffices; if both are set they must describe the same gluing. The identified vertices
   * take the position of the one with the smallest index; they should coincide. Otherwise as `set_mesh(tmesh, np)`.
   *
   * \tparam BorderGluingMap a model of `ReadablePropertyMap` with `halfedge_descriptor` as key and value
   *         type; read at every halfedge, it must be `null_halfedge()` except at glued border halfedges
   * \tparam SeamEdgeMap a model of `ReadablePropertyMap` with `edge_descriptor` as key type and `bool`
   *         as value type, read at the edges of glued halfedges
   *
   * \returns also `ERROR_INVALID_ARGUMENT` for a gluing that names a halfedge that is not on the
   * border, an edge glued in two ways, or a gluing that would merge edges it does not name, such as
   * two vertices of one face (see `glue_triangle_soup()`)
   */
  template <typename BorderGluingMap, typename SeamEdgeMap,
            typename NamedParameters = CGAL::parameters::Default_named_parameters>
  Error_code set_mesh(const TriangleMesh& tmesh, BorderGluingMap glued, SeamEdgeMap seam,
                      const NamedParameters& np = CGAL::parameters::default_values())
  {
    Error_detail* detail = internal::get_output<Error_detail>(np, internal_np::error_detail);
    Triangle_soup cut;
    if(const Error_code code = gather(tmesh, np, cut, detail); code != Error_code::OK)
      return code;
    std::vector<Edge_gluing> gluings;
    if(const Error_code code = gluings_of(tmesh, glued, seam, gluings, detail); code != Error_code::OK)
      return code;
    Triangle_soup soup;
    std::vector<std::uint32_t> point_of;
    if(const Error_code code = glue_triangle_soup(cut, gluings, soup, point_of, detail); code != Error_code::OK)
      return code;
    return m_core.bind(soup, std::move(point_of), &cut.triangles, detail);
  }

  /// changes the field knobs (`symmetry_order`, ..., `field_options`, as in `compute_reflection_field()`);
  /// knobs not named keep their values. \returns `OK` or `ERROR_INVALID_ARGUMENT`
  template <typename NamedParameters>
  Error_code set_options(const NamedParameters& np)
  {
    const Field_options options = internal::field_options(np, m_core.options);
    Error_detail* detail = internal::get_output<Error_detail>(np, internal_np::error_detail);
    if(m_core.surface)
      if(const Error_code code = m_core.solver.set_options(options, detail); code != Error_code::OK)
        return code;
    m_core.options = options;
    return Error_code::OK;
  }
  const Field_options& options() const { return m_core.options; }

  /// \name Design elements
  /// Locations use the numbering of `set_mesh()` (its `vertex_index_map` and `face_index_map`);
  /// the functions below make elements from descriptors. Directions are 3D vectors, brought into
  /// the tangent plane by the solver.
  /// @{

  /// a prescribed direction at vertex `v` (`weight` 0: hard, else soft)
  Design_element regular_element(vertex_descriptor v, const Vector_3& direction, double weight = 0.) const
  {
    return Design_element::regular(Surface_location::at_vertex(vertex_index(v)), to_doubles(direction), weight);
  }
  /// a prescribed direction at a face location (`CGAL::Polygon_mesh_processing::Face_location`)
  template <typename LocationFT>
  Design_element regular_element(const std::pair<face_descriptor, std::array<LocationFT, 3>>& location,
                                 const Vector_3& direction, double weight = 0.) const
  {
    return Design_element::regular(surface_location(location), to_doubles(direction), weight);
  }
  /// a singularity of index `k/N` at vertex `v`
  Design_element singular_element(vertex_descriptor v, int k, double weight = 0.) const
  {
    return Design_element::singular(Surface_location::at_vertex(vertex_index(v)), k, weight);
  }
  /// a singularity of index `k/N` at a face location
  template <typename LocationFT>
  Design_element singular_element(const std::pair<face_descriptor, std::array<LocationFT, 3>>& location, int k,
                                  double weight = 0.) const
  {
    return Design_element::singular(surface_location(location), k, weight);
  }
  /// appends an element (checked when solving) and \returns its number
  std::size_t add_design_element(const Design_element& element)
  {
    m_elements.push_back(element);
    m_core.solver.add_design_element(m_core.to_surface(element));
    return m_elements.size() - 1;
  }
  /// replaces element `i`; \returns `ERROR_INVALID_ARGUMENT` if there is none
  Error_code set_design_element(std::size_t i, const Design_element& element)
  {
    if(i >= m_elements.size())
      return Error_code::ERROR_INVALID_ARGUMENT;
    m_elements[i] = element;
    return m_core.solver.set_design_element(i, m_core.to_surface(element));
  }
  /// removes element `i` (the later ones move down by one); \returns `ERROR_INVALID_ARGUMENT` if there is none
  Error_code remove_design_element(std::size_t i)
  {
    if(i >= m_elements.size())
      return Error_code::ERROR_INVALID_ARGUMENT;
    m_elements.erase(m_elements.begin() + static_cast<std::ptrdiff_t>(i));
    return m_core.solver.remove_design_element(i);
  }
  void clear_design_elements()
  {
    m_elements.clear();
    m_core.solver.clear_design_elements();
  }
  const std::vector<Design_element>& design_elements() const { return m_elements; }
  /// @}

  /*!
   * solves, and writes one unit direction per vertex on a face into `directions`: the first of
   * the field's N directions at the vertex, in the tangent plane orthogonal to the unit normal
   * that `vertex_normal_map` receives. The N directions are it rotated by `2πj/N`, j = 0..N−1,
   * about that normal (the set does not depend on the normal's sign; see `vertex_tangent_direction()`
   * for how this relates to the field's flattened frames). The normal follows the orientation of the mesh's
   * faces around the vertex (the mesh as given; for a glued mesh, the cut-open one, so the
   * normals at two copies of a vertex across a flipped seam are opposite).
   *
   * \tparam VertexDirectionMap a model of `ReflectionDirectionMap` with `vertex_descriptor` as key type
   *
   * \cgalNamedParamsBegin
   *   \cgalParamNBegin{singularity_output_iterator}
   *     \cgalParamDescription{receives every triangle of nonzero index as a `Singular_point`}
   *     \cgalParamType{a model of `SingularityOutputIterator`; copied, so use one whose copies write to the same place
   * (`std::back_inserter`)} \cgalParamDefault{none: singularities are not computed} \cgalParamNEnd
   *   \cgalParamNBegin{vertex_normal_map}
   *     \cgalParamDescription{receives the unit normal of the tangent plane of each direction}
   *     \cgalParamType{a model of `WritablePropertyMap` with `vertex_descriptor` as key type and `Vector_3` as value
   * type} \cgalParamDefault{none} \cgalParamNEnd \cgalParamNBegin{solver_report, singularity_report, reflection_field,
   * error_detail} \cgalParamDescription{receive the `Field_report`, the `Singularity_report` (with
   * `euler_characteristic` and `boundary_turning_sum`, in the surface's numbering), the `Reflection_field` itself, a
   * failure's description} \cgalParamType{a reference to the object, kept by reference} \cgalParamNEnd
   * \cgalNamedParamsEnd
   *
   * \returns `OK`; `ERROR_INVALID_ARGUMENT` before `set_mesh()` or for a bad element; the errors of
   * `Reflection_field_solver::solve()`. Nothing is written on failure.
   */
  template <typename VertexDirectionMap, typename NamedParameters = CGAL::parameters::Default_named_parameters>
  Error_code solve(VertexDirectionMap directions, const NamedParameters& np = CGAL::parameters::default_values())
  {
    return internal::solve_and_write<Geom_traits, face_descriptor>(
        m_core, m_traits, [this](std::size_t i) { return m_vertices[i]; },
        [this](std::uint32_t t) { return m_faces[t]; }, directions, np);
  }

  /// the field of the last solve (empty before), with its surface (`field().surface().surface()`
  /// is the `Surface`: topology, double cover); its vertices are the glued ones
  const Reflection_field& field() const { return m_core.field; }
  /// sparse factorizations done so far (a measure of what was reused)
  std::size_t number_of_factorizations() const { return m_core.solver.number_of_factorizations(); }
  const Geom_traits& geom_traits() const { return m_traits; }

private:
  template <typename NamedParameters>
  Error_code gather(const TriangleMesh& tmesh, const NamedParameters& np, Triangle_soup& soup, Error_detail* detail)
  {
    m_core.surface.reset();
    m_elements.clear();
    m_core.options = internal::field_options(np, m_core.options);
    using Geometry = internal::Mesh_geometry<TriangleMesh, NamedParameters>;
    const auto vertex_index = internal::vertex_index_map(tmesh, np);
    const auto face_index = internal::face_index_map(tmesh, np);
    if(const Error_code code = internal::gather_mesh_soup(tmesh, Geometry::point_map(tmesh, np), m_traits, vertex_index,
                                                          face_index, soup, m_vertices, m_faces, detail);
       code != Error_code::OK)
      return code;
    m_vertex_index = [vertex_index](vertex_descriptor v) { return static_cast<std::size_t>(get(vertex_index, v)); };
    m_face_index = [face_index](face_descriptor f) { return static_cast<std::size_t>(get(face_index, f)); };
    return Error_code::OK;
  }

  template <typename BorderGluingMap, typename SeamEdgeMap>
  Error_code gluings_of(const TriangleMesh& tmesh, const BorderGluingMap& glued, const SeamEdgeMap& seam,
                        std::vector<Edge_gluing>& gluings, Error_detail* detail) const
  {
    const halfedge_descriptor none = boost::graph_traits<TriangleMesh>::null_halfedge();
    auto index = [&](vertex_descriptor v) { return static_cast<std::uint32_t>(m_vertex_index(v)); };
    for(const halfedge_descriptor h : halfedges(tmesh)) {
      const halfedge_descriptor g = get(glued, h);
      if(g == none)
        continue;
      if(!is_border(h, tmesh) || !is_border(g, tmesh))
        return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                              "a gluing names a halfedge that is not a border halfedge (from vertex " +
                                  std::to_string(index(source(h, tmesh))) + " to vertex " +
                                  std::to_string(index(target(h, tmesh))) + ")");
      const bool flip = get(seam, edge(h, tmesh));
      Edge_gluing e;
      e.first = {index(source(h, tmesh)), index(target(h, tmesh))};
      e.second = flip ? std::array<std::uint32_t, 2>{index(source(g, tmesh)), index(target(g, tmesh))}
                      : std::array<std::uint32_t, 2>{index(target(g, tmesh)), index(source(g, tmesh))};
      gluings.push_back(e);
    }
    return Error_code::OK;
  }

  std::uint32_t vertex_index(vertex_descriptor v) const
  {
    return m_vertex_index ? static_cast<std::uint32_t>(m_vertex_index(v)) : Field_surface::invalid;
  }
  template <typename LocationFT>
  Surface_location surface_location(const std::pair<face_descriptor, std::array<LocationFT, 3>>& location) const
  {
    const std::uint32_t t =
        m_face_index ? static_cast<std::uint32_t>(m_face_index(location.first)) : Field_surface::invalid;
    return Surface_location::in_face(t, {CGAL::to_double(location.second[0]), CGAL::to_double(location.second[1]),
                                         CGAL::to_double(location.second[2])});
  }
  Vector_3d to_doubles(const Vector_3& v) const
  {
    return {CGAL::to_double(m_traits.compute_x_3_object()(v)), CGAL::to_double(m_traits.compute_y_3_object()(v)),
            CGAL::to_double(m_traits.compute_z_3_object()(v))};
  }

  Geom_traits m_traits;
  internal::Field_facade_core m_core;
  std::vector<Design_element> m_elements; // as given (the user's numbering)
  std::vector<vertex_descriptor> m_vertices;
  std::vector<face_descriptor> m_faces;
  std::function<std::size_t(vertex_descriptor)> m_vertex_index;
  std::function<std::size_t(face_descriptor)> m_face_index;
};

} // namespace ReSy

#endif // RESY_FIELD_REFLECTION_FIELD_SOLVER_3_H
