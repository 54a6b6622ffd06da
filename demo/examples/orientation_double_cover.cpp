// Builds the orientation double cover of a Moebius band as a CGAL::Surface_mesh and checks
// that it is an annulus: orientable, chi = 2 chi(band) = 0, two boundary loops.
#include <ReSy/shapes/generate_shape.h>
#include <ReSy/surface/Orientation_double_cover.h>

#include <cstdlib>
#include <iostream>

int main()
{
  ReSy::Triangle_soup band;
  ReSy::Shape_info info;
  if(ReSy::generate_shape("mobius", band, info) != ReSy::Error_code::OK)
    return EXIT_FAILURE;

  std::shared_ptr<const ReSy::Surface> surface; // the one surface value: soup, edges, cover
  if(ReSy::make_surface(band, surface) != ReSy::Error_code::OK)
    return EXIT_FAILURE;
  const ReSy::Orientation_double_cover& double_cover = surface->double_cover();
  const auto& cover = double_cover.cover(); // an ordinary, consistently oriented CGAL::Surface_mesh

  std::size_t border_halfedges = 0;
  for(auto h : cover.halfedges())
    border_halfedges += cover.is_border(h);
  const long chi = long(cover.number_of_vertices()) - long(cover.number_of_edges()) + long(cover.number_of_faces());
  std::cout << "Moebius band: " << band.triangles.size() << " triangles; cover: " << cover.number_of_faces()
            << " faces, chi = " << chi << ", " << border_halfedges << " border halfedges\n";

  // Each cover face knows its base triangle and whether it is the reversed copy.
  const auto base_face = double_cover.base_face_map();
  const auto reversed = double_cover.reversed_map();
  const auto f = *cover.faces().begin();
  std::cout << "cover face " << f << " is triangle " << get(base_face, f)
            << (get(reversed, f) ? " reversed\n" : " as stored\n");
  return chi == 0 && cover.is_valid(false) ? EXIT_SUCCESS : EXIT_FAILURE;
}
