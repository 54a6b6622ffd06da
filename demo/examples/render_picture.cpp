// Draws Boy's surface with two-sided shading and its seam into a PNG: the side each shown
// triangle faces is orange, the other blue, so a one-sided surface shows both.
#include <ReSy/render/Image.h>
#include <ReSy/render/render_surface.h>
#include <ReSy/shapes/generate_shape.h>
#include <ReSy/surface/Surface.h>

#include <cstdlib>
#include <iostream>

int main(int argc, char** argv)
{
  ReSy::Triangle_soup soup;
  ReSy::Shape_info info;
  if(ReSy::generate_shape("boy", soup, info) != ReSy::Error_code::OK)
    return EXIT_FAILURE;
  const std::string output = argc > 1 ? argv[1] : "boy.png";

  std::shared_ptr<const ReSy::Surface> surface;
  if(ReSy::make_surface(soup, surface) != ReSy::Error_code::OK)
    return EXIT_FAILURE;
  const ReSy::Section section = ReSy::display_section(*surface); // short seam
  ReSy::Render_options options;
  options.width = options.height = 400;
  options.draw_seams = true;
  ReSy::Image image;
  ReSy::Render_report report;
  if(ReSy::render_surface(*surface, section, options, image, &report) != ReSy::Error_code::OK ||
     ReSy::write_png(output, image) != ReSy::Error_code::OK)
  {
    std::cerr << "cannot render " << output << "\n";
    return EXIT_FAILURE;
  }
  std::cout << output << ": " << report.covered_fraction * 100 << "% of the picture shows the surface, "
            << report.front_fraction * 100 << "% of that its front side, " << report.seam_edges << " seam edges\n";
  // A one-sided surface cannot show a single colour from every side: both must appear.
  return report.front_fraction > 0. && report.front_fraction < 1. ? EXIT_SUCCESS : EXIT_FAILURE;
}
