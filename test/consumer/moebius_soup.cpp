// A CGAL user's program: a Moebius band read with CGAL::IO::read_polygon_soup (a halfedge mesh
// cannot hold it) goes straight into ReSy's soup overload, which writes a unit Vector_3 per point;
// prints the index sum = N chi.
#include <ReSy/IO/write_triangle_soup.h>
#include <ReSy/field/compute_reflection_field.h>
#include <ReSy/shapes/generate_shape.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <cmath>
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
  // One unit direction per point (the N members follow from it), the singularities in a report.
  std::vector<CGAL::Epick::Vector_3> directions(points.size());
  ReSy::Singularity_report singularities;
  if(ReSy::compute_reflection_field(points, polygons, CGAL::make_property_map(directions),
                                    ReSy::parameters::symmetry_order(4)
                                        // no boundary turning: the indices sum to N chi
                                        .boundary_condition(ReSy::Boundary_condition::ALIGNED)
                                        .singularity_report(singularities)) != ReSy::Error_code::OK)
    return EXIT_FAILURE;
  for(const auto& d : directions)
    if(std::abs(d.squared_length() - 1.) > 1e-9)
      return EXIT_FAILURE;
  const long chi = singularities.euler_characteristic;
  std::cout << "Moebius band: " << polygons.size() << " triangles, chi = " << chi
            << ", index sum = " << singularities.numerator_sum << "/4 (N chi = " << 4 * chi << ")\n";
  return singularities.numerator_sum == 4 * chi ? EXIT_SUCCESS : EXIT_FAILURE;
}
