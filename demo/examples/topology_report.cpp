// Reads a mesh as stored (or builds a Klein bottle) and prints its topology.
#include <ReSy/IO/read_triangle_soup.h>
#include <ReSy/shapes/generate_shape.h>
#include <ReSy/surface/Topology_report.h>

#include <cstdlib>
#include <iostream>

int main(int argc, char** argv)
{
  ReSy::Triangle_soup soup;
  if(argc > 1) {
    ReSy::Read_report read;
    if(ReSy::read_triangle_soup(argv[1], soup, read) != ReSy::Error_code::OK) {
      std::cerr << argv[1] << ": " << read.error.message << "\n";
      return EXIT_FAILURE;
    }
  } else {
    ReSy::Shape_info info;
    if(ReSy::generate_shape("klein-bottle", soup, info) != ReSy::Error_code::OK)
      return EXIT_FAILURE;
  }

  const ReSy::Topology_report report = ReSy::compute_topology_report(soup);

  std::cout << report.classification << ": chi = " << report.euler_characteristic << ", "
            << (report.orientable == ReSy::Tristate::YES ? "orientable" : "non-orientable") << ", "
            << report.boundary_loops << " boundary loops, " << report.seam_edges << " seam edges as stored\n";
  return report.classification == "invalid" ? EXIT_FAILURE : EXIT_SUCCESS;
}
