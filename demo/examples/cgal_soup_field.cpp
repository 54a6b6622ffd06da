// A Klein bottle read with CGAL::IO::read_polygon_soup goes straight into ReSy: no orientation
// (there is none), no conversion to a mesh (CGAL::IO::read_polygon_mesh refuses it). One unit
// Vector_3 per point comes out, and the singularities, whose numerators add up to N chi = 0.
#include <ReSy/field/compute_reflection_field.h>
#include <ReSy/shapes/generate_shape.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <iostream>
#include <iterator>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

int main()
{
  // The file: a Klein bottle from ReSy's generator, as some other program would have written it.
  const char* path = "cgal_soup_field_klein.off";
  {
    ReSy::Triangle_soup klein;
    ReSy::Shape_info info;
    if(ReSy::generate_shape("klein-bottle", klein, info) != ReSy::Error_code::OK)
      return EXIT_FAILURE;
    std::vector<Kernel::Point_3> points;
    for(const auto& p : klein.points)
      points.emplace_back(p[0], p[1], p[2]);
    std::vector<std::vector<std::size_t>> triangles;
    for(const auto& t : klein.triangles)
      triangles.push_back({t[0], t[1], t[2]});
    if(!CGAL::IO::write_polygon_soup(path, points, triangles))
      return EXIT_FAILURE;
  }

  // A halfedge mesh cannot hold it: reading it as one fails.
  CGAL::Surface_mesh<Kernel::Point_3> mesh;
  const bool read_as_mesh = CGAL::IO::read_polygon_mesh(path, mesh);
  std::cout << "read as a Surface_mesh: " << (read_as_mesh ? "yes" : "no, it is one-sided") << "\n";

  // The CGAL user's side.
  std::vector<Kernel::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  if(!CGAL::IO::read_polygon_soup(path, points, polygons))
    return EXIT_FAILURE;
  std::vector<Kernel::Vector_3> directions(points.size()), normals(points.size());
  std::vector<ReSy::Singular_point<std::size_t, Kernel::Point_3>> singular;
  ReSy::Singularity_report report;
  ReSy::Error_detail detail;
  const int n = 4;
  if(ReSy::compute_reflection_field(points, polygons, CGAL::make_property_map(directions),
                                    ReSy::parameters::symmetry_order(n)
                                        .vertex_normal_map(CGAL::make_property_map(normals))
                                        .singularity_output_iterator(std::back_inserter(singular))
                                        .singularity_report(report)
                                        .error_detail(detail)) != ReSy::Error_code::OK)
  {
    std::cerr << detail.message << "\n";
    return EXIT_FAILURE;
  }
  std::cout << points.size() << " points, " << polygons.size() << " polygons; point 0: direction " << directions[0]
            << ", normal " << normals[0] << "\n";
  int sum = 0;
  for(const auto& s : singular) {
    std::cout << "triangle " << s.face << " at " << s.point << ": index " << s.index_numerator << "/" << n << "\n";
    sum += s.index_numerator;
  }
  std::cout << singular.size() << " singularities, numerators sum to " << sum
            << ", N chi = " << n * report.euler_characteristic << "\n";
  return !read_as_mesh && report.euler_characteristic == 0 && sum == n * report.euler_characteristic ? EXIT_SUCCESS
                                                                                                     : EXIT_FAILURE;
}
