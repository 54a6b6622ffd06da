// Chooses vertex orders with a short seam and writes the result; nothing is cut or duplicated.
#include <ReSy/IO/read_triangle_soup.h>
#include <ReSy/IO/write_triangle_soup.h>
#include <ReSy/shapes/generate_shape.h>
#include <ReSy/surface/Section.h>
#include <ReSy/surface/Soup_connectivity.h>

#include <cstdlib>
#include <iostream>

int main(int argc, char** argv)
{
  ReSy::Triangle_soup soup;
  ReSy::Shape_info info;
  if(ReSy::generate_shape("klein-figure8", soup, info) != ReSy::Error_code::OK)
    return EXIT_FAILURE;
  const std::string output = argc > 1 ? argv[1] : "oriented.off";

  const ReSy::Soup_connectivity connectivity(soup);
  ReSy::Section section;
  const ReSy::Orientation_report report = ReSy::orient_with_few_seams(connectivity, section);

  std::cout << "seam edges: " << report.seam_edges_before << " as stored, " << report.seam_edges_after
            << " after orientation (length " << report.seam_length_after << ")\n";
  if(ReSy::write_triangle_soup(output, section.applied_to(soup)) != ReSy::Error_code::OK) {
    std::cerr << "cannot write " << output << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
