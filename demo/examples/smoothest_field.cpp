// The smoothest 4-ReSy field of a Klein bottle stored with a random half of its triangles
// reversed, its singularities, and Poincare-Hopf: the index numerators add up to N chi exactly.
#include <ReSy/field/Field_surface.h>
#include <ReSy/field/singularities.h>
#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/shapes/generate_shape.h>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <random>

int main()
{
  ReSy::Triangle_soup soup;
  ReSy::Shape_info info;
  if(ReSy::generate_shape("klein-bottle", soup, info) != ReSy::Error_code::OK)
    return EXIT_FAILURE;
  std::mt19937 rng(7);
  for(auto& t : soup.triangles) // the field does not care how the triangles are stored
    if(rng() % 2)
      std::swap(t[1], t[2]);

  std::shared_ptr<const ReSy::Field_surface> surface;
  ReSy::Error_detail detail;
  if(ReSy::make_field_surface(soup, surface, &detail) != ReSy::Error_code::OK) {
    std::cerr << detail.message << "\n";
    return EXIT_FAILURE;
  }
  ReSy::Field_options options;
  options.n = 4;
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  if(ReSy::compute_smoothest_field(surface, options, field, report, &detail) != ReSy::Error_code::OK) {
    std::cerr << detail.message << "\n";
    return EXIT_FAILURE;
  }

  ReSy::Singularity_report singularities;
  if(ReSy::compute_singularities(field, singularities) != ReSy::Error_code::OK)
    return EXIT_FAILURE;
  for(const auto& s : singularities.singularities)
    std::cout << "triangle " << s.face << ": index " << s.index_numerator << "/" << options.n << "\n";
  std::cout << singularities.singularities.size() << " singularities, numerators sum to " << singularities.numerator_sum
            << ", N chi = " << options.n * singularities.euler_characteristic << " (eigenvalue " << report.eigenvalue
            << ")\n";
  return singularities.numerator_sum == options.n * singularities.euler_characteristic ? EXIT_SUCCESS : EXIT_FAILURE;
}
