// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_COVER_COVER_MESH_H
#define RESY_COVER_COVER_MESH_H

#include <ReSy/Error_code.h>
#include <ReSy/cover/Branched_cover.h>
#include <ReSy/cover/cover_cut_graph.h>
#include <ReSy/surface/Section.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>

#include <array>
#include <cstdint>
#include <vector>

namespace ReSy {

/// What a face of a branched cover is: the value type of a `CoverLayer` map (doc/Concepts/CoverLayer.h).
struct Cover_face_label
{
  int layer = 0;                ///< its layer: `Cover_cut_graph::layer_of()`
  std::uint32_t sheet = 0;      ///< its label in its base face (`Branched_cover::sheet`)
  std::uint32_t base_face = 0;  ///< its face of the cover base (`Branched_cover::base_face`)
  std::uint32_t input_face = 0; ///< the input face under it (`Cover_base::input_face`)
};

/// the label of cover face `c`
inline Cover_face_label cover_face_label(const Branched_cover& cover, const Cover_cut_graph& cut, std::uint32_t c)
{
  return {cut.layer_of(c), cover.sheet[c], cover.base_face[c], cover.base.input_face[cover.base_face[c]]};
}

/*!
 * \ingroup PkgReSyFunctions
 * writes the label of every face of `cover` into `layers`: `put(layers, c, label)` for the cover
 * face index `c` (as `std::size_t`).
 * \tparam CoverLayerMap a model of `CoverLayer` with `std::size_t` as key type
 */
template <typename CoverLayerMap>
void put_cover_layers(const Branched_cover& cover, const Cover_cut_graph& cut, CoverLayerMap layers)
{
  for(std::uint32_t c = 0; c < cover.number_of_faces(); ++c)
    put(layers, static_cast<std::size_t>(c), cover_face_label(cover, cut, c));
}

/*!
 * \ingroup PkgReSyFunctions
 * copies an orientable cover into a mesh (a `CGAL::Surface_mesh`, say): one vertex per cover vertex at
 * its point of `cover.soup`, one face per cover face with the vertex order of a section without seam
 * (`orient_with_few_seams()` on the cover), and `put(layers, f, label)` for every new face `f`.
 * \tparam PolygonMesh a model of `MutableFaceGraph`, empty on entry
 * \tparam CoverLayerMap a model of `CoverLayer` with `boost::graph_traits<PolygonMesh>::%face_descriptor` as key type
 * \tparam NamedParameters a sequence of named parameters among `vertex_point_map` (of `mesh`)
 * \returns `OK`; `ERROR_INVALID_ARGUMENT` when the cover is not orientable (a `FaceGraph` cannot hold
 * it: use the soup, or its orientation double cover), `cut` belongs to another cover, or a face
 * cannot be added (`mesh` is then cleared)
 */
template <typename PolygonMesh, typename CoverLayerMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Error_code copy_cover_to_mesh(const Branched_cover& cover, const Cover_cut_graph& cut, PolygonMesh& mesh,
                              CoverLayerMap layers, Error_detail* detail = nullptr,
                              const NamedParameters& np = CGAL::parameters::default_values())
{
  using vertex_descriptor = typename boost::graph_traits<PolygonMesh>::vertex_descriptor;
  using face_descriptor = typename boost::graph_traits<PolygonMesh>::face_descriptor;
  using VPM = typename CGAL::GetVertexPointMap<PolygonMesh, NamedParameters>::type;
  using Point = typename boost::property_traits<VPM>::value_type;
  if(!cover.surface || cut.n != cover.n || cut.gauge.size() != cover.base.number_of_faces())
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the cut graph does not belong to this cover");
  if(cover.topology.orientable != Tristate::YES)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the cover is not orientable: a FaceGraph cannot hold it");
  Section section(cover.number_of_faces());
  const Orientation_report oriented = orient_with_few_seams(cover.surface->connectivity(), section);
  if(oriented.seam_edges_after != 0)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the cover keeps seam edges");
  const VPM vpm = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point), get_property_map(CGAL::vertex_point, mesh));
  std::vector<vertex_descriptor> vertices(cover.number_of_vertices());
  for(std::uint32_t w = 0; w < vertices.size(); ++w) {
    vertices[w] = add_vertex(mesh);
    const Point_3d& p = cover.soup.points[w];
    put(vpm, vertices[w], Point(p[0], p[1], p[2]));
  }
  for(std::uint32_t c = 0; c < cover.number_of_faces(); ++c) {
    const Triangle_indices& t = cover.soup.triangles[c];
    const std::array<vertex_descriptor, 3> cycle =
        section.is_reversed(c) ? std::array<vertex_descriptor, 3>{vertices[t[0]], vertices[t[2]], vertices[t[1]]}
                               : std::array<vertex_descriptor, 3>{vertices[t[0]], vertices[t[1]], vertices[t[2]]};
    const face_descriptor f = CGAL::Euler::add_face(cycle, mesh);
    if(f == boost::graph_traits<PolygonMesh>::null_face()) {
      clear(mesh);
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "cover face " + std::to_string(c) + " cannot be added to the mesh");
    }
    put(layers, f, cover_face_label(cover, cut, c));
  }
  return Error_code::OK;
}

} // namespace ReSy

#endif // RESY_COVER_COVER_MESH_H
