// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// resy view: the folder it writes, and the page in headless Chromium (pixels, design elements,
// loops, frames), checked against the mesh and against what resy field computes.
#include "view_test_support.h"

#include <ReSy/IO/read_triangle_soup.h>
#include <ReSy/IO/write_triangle_soup.h>
#include <ReSy/field/Field_surface.h>
#include <ReSy/field/field_io.h>
#include <ReSy/field/singularities.h>
#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/render/Image.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>

using namespace ReSy_view_test;

namespace {

/// the folder of the built-in Klein bottle with its smoothest 4-ReSy field, written once
const fs::path& klein_folder()
{
  static const fs::path dir = [] {
    const fs::path d = temporary_folder("view-klein");
    const Run r = resy("view -o " + d.string() + " --json");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    return d;
  }();
  return dir;
}

std::vector<std::uint8_t> base64_decode(const std::string& s)
{
  std::vector<std::uint8_t> out;
  std::uint32_t buffer = 0;
  int bits = 0;
  for(const char c : s) {
    int v = c >= 'A' && c <= 'Z'   ? c - 'A'
            : c >= 'a' && c <= 'z' ? c - 'a' + 26
            : c >= '0' && c <= '9' ? c - '0' + 52
            : c == '+'             ? 62
            : c == '/'             ? 63
                                   : -1;
    if(v < 0)
      continue;
    buffer = (buffer << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if(bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<std::uint8_t>((buffer >> bits) & 0xff));
    }
  }
  return out;
}

/// the object a data script hands to the page
Json data_script(const fs::path& file)
{
  const std::string text = slurp(file.string());
  const std::string prefix = "RESY_VIEW.add(";
  REQUIRE(text.rfind(prefix, 0) == 0);
  const auto end = text.rfind(");");
  REQUIRE(end != std::string::npos);
  return Json::parse(text.substr(prefix.size(), end - prefix.size()));
}

template <typename T>
std::vector<T> buffer(const Json& packed)
{
  const auto bytes = base64_decode(packed["data"].get<std::string>());
  REQUIRE(bytes.size() == packed["count"].get<std::size_t>() * sizeof(T));
  std::vector<T> values(bytes.size() / sizeof(T));
  std::memcpy(values.data(), bytes.data(), bytes.size());
  return values;
}

ReSy::Triangle_soup read_mesh(const fs::path& path)
{
  ReSy::Triangle_soup soup;
  ReSy::Read_report report;
  REQUIRE(ReSy::read_triangle_soup(path.string(), soup, report) == ReSy::Error_code::OK);
  return soup;
}

struct Pixel_counts
{
  std::size_t total = 0, covered = 0, orange = 0, blue = 0, green = 0;
};

/// classifies the pixels of a screenshot: the two side colours (orange #ec9646, blue #508cd4, both
/// shaded), the seam colour (#00a03c, unlit) and everything that is not the white background
Pixel_counts count_pixels(const std::string& png)
{
  ReSy::Image image;
  REQUIRE(ReSy::read_png(png, image) == ReSy::Error_code::OK);
  Pixel_counts c;
  for(std::size_t i = 0; i + 3 < image.pixels.size(); i += 4) {
    const int r = image.pixels[i], g = image.pixels[i + 1], b = image.pixels[i + 2];
    ++c.total;
    if(r < 245 || g < 245 || b < 245)
      ++c.covered;
    if(r > g + 25 && g > b + 25)
      ++c.orange;
    if(b > r + 50 && b > g + 25)
      ++c.blue;
    if(g > r + 80 && g > b + 50)
      ++c.green;
  }
  return c;
}

std::string page_url(const fs::path& dir, const std::string& query)
{
  return "file://" + dir.string() + "/index.html?" + query;
}

} // namespace

TEST_CASE("resy view: a self-contained folder with the page, three.js and the data", "[view][tool][nonorientable]")
{
  const fs::path& dir = klein_folder();
  for(const char* file : {"index.html", "viewer.js", "viewer.css", "lib/three.min.js", "lib/OrbitControls.js",
                          "scene.js", "view.json", "mesh.ply", "data/surface.js", "data/field.js"})
    CHECK(fs::is_regular_file(dir / file));
  // No network at run time: the page loads its scripts from the folder only.
  for(const char* file : {"index.html", "scene.js"}) {
    const std::string text = slurp((dir / file).string());
    CHECK(text.find("http://") == std::string::npos);
    CHECK(text.find("https://") == std::string::npos);
  }
  const std::string html = slurp((dir / "index.html").string());
  CHECK(html.find("src=\"lib/three.min.js\"") != std::string::npos);
  // The mesh is the soup as stored (constraint files refer to its faces and stored vertex orders).
  const Run info = resy("info " + (dir / "mesh.ply").string() + " --json");
  REQUIRE(info.exit_code == 0);
  const Json topology = Json::parse(info.out);
  CHECK(topology["classification"] == "Klein bottle");
  const Json manifest = Json::parse(slurp((dir / "view.json").string()));
  CHECK(manifest["faces"] == topology["faces"]);
  CHECK(manifest["euler_characteristic"] == 0);
  CHECK(manifest["n"] == 4);
}

TEST_CASE("resy view: the surface buffers show one copy per triangle, glued except across the seam",
          "[view][tool][nonorientable]")
{
  const fs::path& dir = klein_folder();
  const ReSy::Triangle_soup soup = read_mesh(dir / "mesh.ply");
  const Json surface = data_script(dir / "data" / "surface.js");
  const auto index = buffer<std::uint32_t>(surface["buffers"]["index"]);
  const auto base = buffer<std::uint32_t>(surface["buffers"]["base_vertex"]);
  const auto bits = buffer<std::uint8_t>(surface["buffers"]["reversed_bits"]);
  const auto seam = buffer<std::uint32_t>(surface["buffers"]["seam"]);
  REQUIRE(index.size() == 3 * soup.triangles.size());
  // Face f of the buffer is the stored triangle f, in its stored or reversed vertex order.
  for(std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const bool reversed = (bits[f / 8] >> (f % 8)) & 1;
    const auto& t = soup.triangles[f];
    const std::array<std::uint32_t, 3> shown{base[index[3 * f]], base[index[3 * f + 1]], base[index[3 * f + 2]]};
    const std::array<std::uint32_t, 3> expected = reversed ? std::array<std::uint32_t, 3>{t[0], t[2], t[1]} : t;
    REQUIRE(shown == expected);
  }
  // Two triangles over one edge share both buffer vertices (and traverse the edge oppositely:
  // the shown copies are glued in the orientation double cover) exactly where the edge is not seam.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::pair<std::uint32_t, std::uint32_t>>> by_edge;
  for(std::size_t f = 0; f < soup.triangles.size(); ++f)
    for(int k = 0; k < 3; ++k) {
      const std::uint32_t a = index[3 * f + k], b = index[3 * f + (k + 1) % 3];
      by_edge[{std::min(base[a], base[b]), std::max(base[a], base[b])}].push_back({a, b});
    }
  std::set<std::pair<std::uint32_t, std::uint32_t>> seam_edges;
  for(std::size_t i = 0; i + 1 < seam.size(); i += 2)
    seam_edges.insert({std::min(base[seam[i]], base[seam[i + 1]]), std::max(base[seam[i]], base[seam[i + 1]])});
  std::size_t glued = 0, cut = 0;
  for(const auto& [edge, sides] : by_edge) {
    REQUIRE(sides.size() == 2); // a closed manifold surface
    const bool opposite = sides[0].first == sides[1].second && sides[0].second == sides[1].first;
    CHECK(opposite == (seam_edges.count(edge) == 0));
    (opposite ? glued : cut)++;
  }
  CHECK(cut == seam_edges.size());
  CHECK(cut > 0); // a Klein bottle has no seamless section
  // Every vertex of a simple closed seam appears twice (once per side), every other vertex once.
  const Json manifest = Json::parse(slurp((dir / "view.json").string()));
  CHECK(manifest["buffer_vertices"].get<std::size_t>() == soup.points.size() + seam_edges.size());
}

TEST_CASE("resy view page: the Klein bottle shows both side colours, and the seam layer its green pixels",
          "[view][chromium][nonorientable]")
{
  RESY_REQUIRE_CHROMIUM();
  const fs::path& dir = klein_folder();
  const std::string with = ReSy_test::temporary_path("-with-seam.png"),
                    without = ReSy_test::temporary_path("-without-seam.png");
  run_chromium(page_url(dir, "test=render&bare=1&hide=streamlines,singularities"), "--screenshot=" + with);
  run_chromium(page_url(dir, "test=render&bare=1&hide=streamlines,singularities&toggle=seam"),
               "--screenshot=" + without); // its checkbox
  const Pixel_counts a = count_pixels(with), b = count_pixels(without);
  INFO("covered " << a.covered << " orange " << a.orange << " blue " << a.blue << " green " << a.green
                  << " / without seam: green " << b.green);
  CHECK(a.covered > a.total / 10); // not blank
  CHECK(a.orange > a.total / 100); // the front of the shown copy
  CHECK(a.blue > a.total / 100);   // its back: a one-sided surface shows both
  CHECK(a.green > 40);             // the seam, where the colour flips
  CHECK(b.green * 10 < a.green);   // toggling the seam layer removes them
  CHECK(b.covered > a.total / 10);
  // The same split of sides as the CPU renderer from the same direction (both pictures show the
  // section of display_section(); framing and lighting differ, the side of each triangle does not).
  const std::string cpu = ReSy_test::temporary_path("-cpu.png");
  const Run r = resy("render -o " + cpu + " --size 580x700 --json");
  REQUIRE(r.exit_code == 0);
  const double cpu_front = Json::parse(r.out)["front_fraction"].get<double>();
  const double page_front = static_cast<double>(a.orange) / static_cast<double>(a.orange + a.blue);
  CHECK(std::abs(cpu_front - page_front) < 0.04); // 0.005 seen; swapped sides would give about 0.4
}

TEST_CASE("resy view page: placed design elements make a constraint file that resy field reads and reproduces",
          "[view][chromium][field]")
{
  RESY_REQUIRE_CHROMIUM();
  const fs::path& dir = klein_folder();
  const std::uint32_t face = 1000, face2 = 5000;
  const Page_result page =
      page_result(page_url(dir, "test=place-element&face=1000&bary=0.2,0.3,0.5&face2=5000&bary2=0.3,0.3,0.4&k=1"));
  REQUIRE(page.title == "RESY_TEST_DONE");
  const Json& placed = page.output["placed"];
  // The clicks at the projected points hit the intended triangles at the intended points
  // (through the picking, the shown copy and back to the stored vertex order).
  REQUIRE(placed[0]["face"] == face);
  const std::array<double, 3> bary{0.2, 0.3, 0.5};
  for(int k = 0; k < 3; ++k)
    CHECK(std::abs(placed[0]["bary"][k].get<double>() - bary[k]) < 1e-4);
  REQUIRE(placed[2]["face"] == face2);

  const std::string constraints = page.output["constraints"].get<std::string>();
  INFO(constraints);
  const std::string file = ReSy_test::temporary_path("-constraints.txt"),
                    field_file = ReSy_test::temporary_path("-field.txt");
  std::ofstream(file) << constraints;
  const Run r = resy("field " + (dir / "mesh.ply").string() + " --method design --constraints " + file + " -o " +
                     field_file + " --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Json j = Json::parse(r.out);
  CHECK(j["design_elements"] == 2);
  CHECK(j["n"] == 4);
  CHECK(j["index_sum_numerator"].get<long>() == 4 * j["euler_characteristic"].get<long>());

  // The designed field has the elements: the regular direction at its point (exactly, by
  // interpolation in that face), and the singular element's winding in its neighbourhood.
  std::shared_ptr<const ReSy::Field_surface> surface;
  REQUIRE(ReSy::make_field_surface(read_mesh(dir / "mesh.ply"), surface) == ReSy::Error_code::OK);
  std::vector<ReSy::Design_element> elements;
  int symmetry = 0;
  ReSy::Error_detail detail;
  std::istringstream text(constraints);
  REQUIRE(ReSy::read_design_elements(text, *surface, elements, symmetry, detail) == ReSy::Error_code::OK);
  REQUIRE(elements.size() == 2);
  REQUIRE(elements[0].kind == ReSy::Design_element_kind::REGULAR);
  REQUIRE(elements[1].kind == ReSy::Design_element_kind::SINGULAR);
  CHECK(elements[1].index_numerator == 1);
  // The page's direction is the second click minus the first, along the face's first edge.
  const auto& t = surface->soup().triangles[face];
  const auto& p0 = surface->soup().points[t[0]];
  const auto& p1 = surface->soup().points[t[1]];
  ReSy::Vector_3d edge{p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
  const auto& d = elements[0].direction;
  const double cosine = (edge[0] * d[0] + edge[1] * d[1] + edge[2] * d[2]) /
                        std::sqrt((edge[0] * edge[0] + edge[1] * edge[1] + edge[2] * edge[2]) *
                                  (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
  CHECK(cosine > 0.99);

  ReSy::Reflection_field field;
  ReSy::Error_detail read_detail;
  REQUIRE(ReSy::read_reflection_field(field_file, surface, field, read_detail) == ReSy::Error_code::OK);
  const double theta = surface->face_angle_of_direction(face, d);
  const auto members = field.member_directions_in_face(face, elements[0].location.barycentric);
  double best = 10.;
  for(const auto& m : members)
    best = std::min(best, std::abs(std::remainder(surface->face_angle_of_direction(face, m) - theta, 2. * M_PI)));
  CHECK(best < 1e-6);

  ReSy::Field_options options;
  ReSy::Reflection_field check;
  ReSy::Field_report report;
  REQUIRE(ReSy::compute_designed_field(surface, elements, options, check, report) == ReSy::Error_code::OK);
  const std::set<std::uint32_t> ring(report.element_vertices[1].begin(), report.element_vertices[1].end());
  ReSy::Singularity_report singularities;
  REQUIRE(ReSy::compute_singularities(field, singularities) == ReSy::Error_code::OK);
  // The constrained ring around the element winds once: the triangles it encloses (the element's
  // face and every triangle with a vertex strictly inside the ring) carry numerators summing to 1.
  long enclosed = 0;
  std::set<std::uint32_t> inside;
  for(std::uint32_t f = 0; f < surface->number_of_faces(); ++f) {
    const auto& tri = surface->soup().triangles[f];
    std::size_t on_ring = 0;
    for(const auto v : tri)
      on_ring += ring.count(v);
    if(on_ring == 3 || f == face2)
      inside.insert(f);
  }
  for(const auto f : inside)
    enclosed += singularities.face_numerators[f];
  CHECK(enclosed == 1);
}

TEST_CASE("resy view page: a loop clicked on vertices is a closed edge path through them", "[view][chromium]")
{
  RESY_REQUIRE_CHROMIUM();
  const fs::path& dir = klein_folder();
  const std::vector<std::uint32_t> clicks{100, 900, 2000};
  const Page_result page = page_result(page_url(dir, "test=draw-loop&vertices=100,900,2000"));
  REQUIRE(page.title == "RESY_TEST_DONE");
  for(std::size_t i = 0; i < clicks.size(); ++i)
    CHECK(page.output["clicked"][i] == clicks[i]);
  std::istringstream text(page.output["loop"].get<std::string>());
  std::string line;
  std::vector<std::string> header;
  std::vector<std::uint32_t> ids;
  std::map<std::string, long> keys;
  REQUIRE(std::getline(text, line));
  CHECK(line == "RESY_LOOP 1");
  long count = -1;
  while(std::getline(text, line)) {
    if(line.empty() || line[0] == '#')
      continue;
    std::istringstream tokens(line);
    std::string key;
    long value = 0;
    if(count < 0) {
      tokens >> key >> value;
      keys[key] = value;
      if(key == "count")
        count = value;
      continue;
    }
    ids.push_back(static_cast<std::uint32_t>(std::stoul(line)));
  }
  const ReSy::Triangle_soup soup = read_mesh(dir / "mesh.ply");
  CHECK(keys["vertices"] == static_cast<long>(soup.points.size()));
  CHECK(keys["faces"] == static_cast<long>(soup.triangles.size()));
  CHECK(keys["closed"] == 1);
  REQUIRE(count == static_cast<long>(ids.size()));
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for(const auto& t : soup.triangles)
    for(int k = 0; k < 3; ++k)
      edges.insert({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
  for(std::size_t i = 0; i < ids.size(); ++i) {
    const std::uint32_t a = ids[i], b = ids[(i + 1) % ids.size()];
    CHECK(edges.count({std::min(a, b), std::max(a, b)}) == 1);
  }
  CHECK(std::set<std::uint32_t>(ids.begin(), ids.end()).size() == ids.size()); // simple
  std::size_t at = 0;
  for(const auto c : clicks) { // the clicked vertices, in order
    while(at < ids.size() && ids[at] != c)
      ++at;
    CHECK(at < ids.size());
  }
}

TEST_CASE("resy view: frame meshes in the folder play as an animation of the surface", "[view][chromium]")
{
  const fs::path dir = temporary_folder("view-frames");
  const ReSy::Triangle_soup soup = read_mesh(klein_folder() / "mesh.ply");
  ReSy::Triangle_soup scaled = soup;
  for(auto& p : scaled.points)
    for(auto& x : p)
      x *= 1.6;
  REQUIRE(ReSy::write_triangle_soup((dir / "frame_0000.obj").string(), soup) == ReSy::Error_code::OK);
  REQUIRE(ReSy::write_triangle_soup((dir / "frame_0001.obj").string(), scaled) == ReSy::Error_code::OK);
  REQUIRE(ReSy::write_triangle_soup((dir / "frame_0003.obj").string(), scaled) ==
          ReSy::Error_code::OK); // after a gap: not read
  const Run r = resy("view " + (klein_folder() / "mesh.ply").string() + " --field none -o " + dir.string() + " --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Json j = Json::parse(r.out);
  REQUIRE(j["sequences"].size() == 1);
  CHECK(j["sequences"][0]["name"] == "frame");
  CHECK(j["sequences"][0]["count"] == 2);
  CHECK(data_script(dir / "data" / "frame_0001.js")["kind"] == "positions"); // same triangles: the surface moves
  RESY_REQUIRE_CHROMIUM();
  const std::string first = ReSy_test::temporary_path("-frame0.png"), second = ReSy_test::temporary_path("-frame1.png");
  run_chromium(page_url(dir, "test=frame&sequence=frame&index=0&bare=1"), "--screenshot=" + first);
  run_chromium(page_url(dir, "test=frame&sequence=frame&index=1&bare=1"), "--screenshot=" + second);
  const Pixel_counts a = count_pixels(first), b = count_pixels(second);
  INFO("covered at frame 0: " << a.covered << ", at frame 1: " << b.covered);
  // Frame 1 is the surface scaled by 1.6 about the origin, seen by the same camera: it covers more.
  CHECK(b.covered > a.covered * 3 / 2);
}

TEST_CASE("resy view --remesh: a quad soup is a layer with its quad edges, not the split diagonals", "[view][tool]")
{
  // A 4 x 3 grid of quads with every other quad stored in the opposite order.
  const int nx = 4, ny = 3;
  std::ostringstream obj;
  for(int j = 0; j <= ny; ++j)
    for(int i = 0; i <= nx; ++i)
      obj << "v " << i << " " << j << " " << 0.1 * i * j << "\n";
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i + 1, b = a + 1, c = a + nx + 2, d = a + nx + 1;
      obj << ((i + j) % 2 ? "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + " " +
                                std::to_string(d)
                          : "f " + std::to_string(d) + "/1 " + std::to_string(c) + "/2 " + std::to_string(b) + "//3 " +
                                std::to_string(a))
          << "\n";
    }
  const std::string quads = ReSy_test::temporary_path("-quads.obj");
  std::ofstream(quads) << obj.str();
  const fs::path dir = temporary_folder("view-remesh");
  const Run r = resy("view --field none --remesh " + quads + " -o " + dir.string() + " --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Json j = Json::parse(r.out);
  REQUIRE(j["soups"].size() == 1);
  CHECK(j["soups"][0]["faces"] == 2 * nx * ny);
  CHECK(j["soups"][0]["edges"] == nx * (ny + 1) + ny * (nx + 1));
  const Json layer = data_script(dir / "data" / "soup_remesh.js");
  CHECK(buffer<std::uint32_t>(layer["buffers"]["edges"]).size() ==
        2 * static_cast<std::size_t>(nx * (ny + 1) + ny * (nx + 1)));
  RESY_REQUIRE_CHROMIUM();
  const Page_result page = page_result(page_url(dir, "test=render"));
  REQUIRE(page.title == "RESY_TEST_DONE");
  bool has = false;
  for(const auto& name : page.output["layers"])
    has = has || name == "remesh";
  CHECK(has);
}

TEST_CASE("resy view: refusals", "[view][tool]")
{
  const fs::path dir = temporary_folder("view-refusals");
  const fs::path mesh = dir / "mesh.ply";
  REQUIRE(ReSy::write_triangle_soup(mesh.string(), read_mesh(klein_folder() / "mesh.ply"), {true, 17}) ==
          ReSy::Error_code::OK);
  // the output would overwrite the input
  Run r = resy("view " + mesh.string() + " --field none -o " + dir.string());
  CHECK(r.exit_code == ReSy::exit_code(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  CHECK(r.err.find("writes") != std::string::npos);
  // no output folder
  r = resy("view --field none");
  CHECK(r.exit_code == ReSy::exit_code(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  // a field file of another mesh
  const std::string field = ReSy_test::temporary_path("-other.txt");
  std::ofstream(field)
      << "RESY_FIELD 1\nsymmetry 4\nframe resy-flattened-lift-1\nvertices 3\nfaces 1\nvalues\n1 0\n1 0\n1 0\n";
  r = resy("view --field " + field + " -o " + (dir / "out").string());
  CHECK(r.exit_code == ReSy::exit_code(ReSy::Error_code::ERROR_INVALID_ARGUMENT));
  CHECK(resy("view --help").exit_code == 0);
}

TEST_CASE("resy view page: hovering a singularity shows its index k/N, the clipping plane cuts the surface",
          "[view][chromium][field]")
{
  RESY_REQUIRE_CHROMIUM();
  const fs::path& dir = klein_folder();
  const Page_result page = page_result(page_url(dir, "test=hover"));
  REQUIRE(page.title == "RESY_TEST_DONE");
  // The same singular triangles and indices as resy field computes for the smoothest 4-ReSy field.
  const Run r = resy("field " + (dir / "mesh.ply").string() + " -N 4 --json");
  REQUIRE(r.exit_code == 0);
  std::set<std::string> expected, shown;
  const Json field = Json::parse(r.out);
  for(const auto& s : field["singularities"])
    expected.insert("index " + s["index_fraction"].get<std::string>() + "  (triangle " +
                    std::to_string(s["face"].get<int>()) + ")");
  for(const auto& t : page.output["tooltips"])
    if(t.is_string())
      shown.insert(t.get<std::string>());
  CHECK(page.output["tooltips"].size() == expected.size());
  CHECK(shown == expected);
  CHECK(expected.size() > 0);

  const std::string whole = ReSy_test::temporary_path("-whole.png"),
                    clipped = ReSy_test::temporary_path("-clipped.png");
  run_chromium(page_url(dir, "test=render&bare=1"), "--screenshot=" + whole);
  run_chromium(page_url(dir, "test=render&bare=1&clip=z,0.1"), "--screenshot=" + clipped);
  const Pixel_counts a = count_pixels(whole), b = count_pixels(clipped);
  INFO("covered " << a.covered << " whole, " << b.covered << " clipped above z = centre + 0.1 r");
  CHECK(b.covered < a.covered * 3 / 4);
  CHECK(b.covered > a.total / 50);
}
