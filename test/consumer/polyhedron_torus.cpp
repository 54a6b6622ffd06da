// A CGAL user's program: the smoothest 4-field of a torus held in a CGAL::Polyhedron_3, written into
// the user's vertex map as unit Vector_3 directions; prints the index sum = N chi = 0.
#include <ReSy/field/compute_reflection_field.h>
#include <ReSy/shapes/generate_shape.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <boost/property_map/property_map.hpp>

#include <cstdlib>
#include <iostream>
#include <map>
#include <vector>

using Kernel = CGAL::Epick;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;

int main()
{
  ReSy::Triangle_soup soup;
  ReSy::Shape_info info;
  if(ReSy::generate_shape("torus", soup, info) != ReSy::Error_code::OK)
    return EXIT_FAILURE;
  std::vector<Kernel::Point_3> points;
  for(const auto& p : soup.points)
    points.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t>> polygons;
  for(const auto& t : soup.triangles)
    polygons.push_back({t[0], t[1], t[2]});
  Polyhedron torus;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, torus);

  using vertex_descriptor = boost::graph_traits<Polyhedron>::vertex_descriptor;
  std::map<vertex_descriptor, Kernel::Vector_3> directions;
  ReSy::Singularity_report singularities;
  if(ReSy::compute_reflection_field(torus, boost::make_assoc_property_map(directions),
                                    ReSy::parameters::symmetry_order(4).singularity_report(singularities)) !=
     ReSy::Error_code::OK)
    return EXIT_FAILURE;
  std::cout << "Polyhedron_3 torus: " << torus.size_of_facets() << " faces, " << directions.size()
            << " vertex values, index sum = " << singularities.numerator_sum
            << "/4 (N chi = " << 4 * singularities.euler_characteristic << ")\n";
  return singularities.numerator_sum == 4 * singularities.euler_characteristic &&
                 directions.size() == torus.size_of_vertices()
             ? EXIT_SUCCESS
             : EXIT_FAILURE;
}
