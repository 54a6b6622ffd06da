// A CGAL user's program: a Moebius band read with CGAL::IO::read_polygon_soup (a halfedge mesh
// cannot hold it) goes straight into ReSy's soup overload; prints the index sum = N chi.
#include <ReSy/IO/write_triangle_soup.h>
#include <ReSy/field/compute_reflection_field.h>
#include <ReSy/field/singularities.h>
#include <ReSy/shapes/generate_shape.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <complex>
#include <cstdlib>
#include <iostream>
#include <vector>

int main()
{
  ReSy::Triangle_soup band;
  ReSy::Shape_info info;
  if(ReSy::generate_shape("mobius", band, info) != ReSy::Error_code::OK ||
     ReSy::write_triangle_soup("consumer_mobius.off", band) != ReSy::Error_code::OK)
    return EXIT_FAILURE;

  std::vector<CGAL::Epick::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  if(!CGAL::IO::read_polygon_soup("consumer_mobius.off", points, polygons))
    return EXIT_FAILURE;
  std::vector<std::complex<double>> values(points.size());
  ReSy::Field_options options;
  options.n = 4;
  options.boundary = ReSy::Boundary_condition::ALIGNED; // no boundary turning: the indices sum to N chi
  ReSy::Reflection_field field;
  if(ReSy::compute_reflection_field(points, polygons, CGAL::make_property_map(values), options, {}, nullptr, &field) !=
     ReSy::Error_code::OK)
    return EXIT_FAILURE;
  ReSy::Singularity_report singularities;
  if(ReSy::compute_singularities(field, singularities) != ReSy::Error_code::OK)
    return EXIT_FAILURE;
  const long chi = singularities.euler_characteristic;
  std::cout << "Moebius band: " << polygons.size() << " triangles, chi = " << chi
            << ", index sum = " << singularities.numerator_sum << "/4 (N chi = " << 4 * chi << ")\n";
  return singularities.numerator_sum == 4 * chi ? EXIT_SUCCESS : EXIT_FAILURE;
}
