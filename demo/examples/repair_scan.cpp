// Repairs a soup as a scanner leaves it (here: an unwelded Klein bottle grid whose seams are
// duplicated points), and reports the topology before and after: welding changes it on purpose.
#include <ReSy/repair/repair_triangle_soup.h>
#include <ReSy/shapes/generate_shape.h>

#include <cstdlib>
#include <iostream>

int main()
{
  ReSy::Triangle_soup soup;
  ReSy::Shape_info info;
  if(ReSy::generate_shape("klein-figure8", soup, info) != ReSy::Error_code::OK)
    return EXIT_FAILURE;
  // Unweld: every triangle gets its own three copies of its points.
  ReSy::Triangle_soup unwelded;
  for(const auto& t : soup.triangles) {
    const auto first = static_cast<std::uint32_t>(unwelded.points.size());
    for(std::uint32_t v : t)
      unwelded.points.push_back(soup.points[v]);
    unwelded.triangles.push_back({first, first + 1, first + 2});
  }

  ReSy::Repair_options options;
  options.weld_tolerance = 1e-9; // relative to the bounding-box diagonal
  ReSy::Repair_report report;
  if(ReSy::repair_triangle_soup(unwelded, report, options) != ReSy::Error_code::OK)
    return EXIT_FAILURE;

  std::cout << "merged " << report.merged_points << " points; " << report.before.classification << " -> "
            << report.after.classification << " (chi " << report.after.euler_characteristic << ")\n";
  return report.after.classification == "Klein bottle" ? EXIT_SUCCESS : EXIT_FAILURE;
}
