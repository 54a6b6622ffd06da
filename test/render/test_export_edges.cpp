// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/render/export_edges.h>

#include <ReSy/render/render_surface.h>

#include "test_data.h"

#include "surface_of.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

namespace {

std::size_t closed_chains(const std::vector<ReSy::Vertex_chain>& chains)
{
  std::size_t n = 0;
  for(const auto& c : chains)
    n += c.size() > 2 && c.front() == c.back();
  return n;
}

} // namespace

TEST_CASE("chain_edges: boundary loops come out as closed chains", "[render]")
{
  // The Möbius band has one boundary circle, the cylinder two, the Klein bottle none.
  for(const auto& [kind, loops] : {std::pair<const char*, std::size_t>{"mobius", 1}, {"cylinder", 2}, {"klein", 0}}) {
    INFO(kind);
    const auto soup = ReSy_test::grid_surface(kind, 20, 6);
    const auto c_surface = ReSy_test::surface_of(soup);
    const ReSy::Surface& c = *c_surface;
    const auto boundary = ReSy::select_edges(c, ReSy::Section(soup.triangles.size()), ReSy::Edge_class::BOUNDARY);
    const auto chains = ReSy::chain_edges(c, boundary);
    CHECK(chains.size() == loops);
    CHECK(closed_chains(chains) == loops);
    std::size_t edges = 0;
    for(const auto& chain : chains)
      edges += chain.size() - 1;
    CHECK(edges == boundary.size());
  }
}

TEST_CASE("chain_edges: the seam of a Klein bottle section is covered once by closed chains", "[render][nonorientable]")
{
  const auto soup = ReSy_test::grid_surface("klein", 24, 10);
  const auto c_surface = ReSy_test::surface_of(soup);
  const ReSy::Surface& c = *c_surface;
  const ReSy::Section section = ReSy::display_section(c);
  const auto seams = ReSy::select_edges(c, section, ReSy::Edge_class::SEAM);
  REQUIRE(!seams.empty());
  const auto chains = ReSy::chain_edges(c, seams);
  // A seam is a cocycle on a closed surface: even degree everywhere, so every chain closes.
  CHECK(closed_chains(chains) == chains.size());
  std::size_t edges = 0;
  for(const auto& chain : chains)
    edges += chain.size() - 1;
  CHECK(edges == seams.size());
}

TEST_CASE("write_edges_obj: polylines name the seam and boundary vertices", "[render]")
{
  const auto soup = ReSy_test::grid_surface("mobius", 20, 4);
  const auto c_surface = ReSy_test::surface_of(soup);
  const ReSy::Surface& c = *c_surface;
  const ReSy::Section section = ReSy::display_section(c);
  const auto seams = ReSy::select_edges(c, section, ReSy::Edge_class::SEAM);
  const auto boundary = ReSy::select_edges(c, section, ReSy::Edge_class::BOUNDARY);
  const std::string path = ReSy_test::temporary_path(".obj");
  REQUIRE(ReSy::write_edges_obj(path, c, {{"seams", seams}, {"boundary", boundary}}) == ReSy::Error_code::OK);
  std::ifstream in(path);
  std::string line;
  std::size_t vertices = 0, segments = 0, groups = 0;
  while(std::getline(in, line)) {
    if(line.rfind("v ", 0) == 0)
      ++vertices;
    if(line.rfind("g ", 0) == 0)
      ++groups;
    if(line.rfind("l ", 0) == 0) {
      std::istringstream s(line.substr(2));
      std::size_t index, count = 0;
      while(s >> index) {
        CHECK(index >= 1);
        CHECK(index <= vertices);
        ++count;
      }
      segments += count - 1;
    }
  }
  CHECK(groups == 2);
  CHECK(segments == seams.size() + boundary.size());
  CHECK(ReSy::write_edges_obj("/nonexistent-directory/x.obj", c, {{"seams", seams}}) ==
        ReSy::Error_code::ERROR_CANNOT_WRITE_FILE);
  CHECK(ReSy::write_edges_obj(path, c, {{"bad", {static_cast<std::uint32_t>(c.number_of_edges())}}}) ==
        ReSy::Error_code::ERROR_INVALID_ARGUMENT);
}

TEST_CASE("write_colored_ply: a binary PLY whose faces are the chosen copies", "[render]")
{
  const auto soup = ReSy_test::grid_surface("klein", 12, 6);
  const auto c_surface = ReSy_test::surface_of(soup);
  const ReSy::Surface& c = *c_surface;
  const ReSy::Section section = ReSy::display_section(c);
  const auto colors = ReSy::edge_class_vertex_colors(c, section);
  // Seam vertices are coloured, the others plain.
  const auto seams = ReSy::select_edges(c, section, ReSy::Edge_class::SEAM);
  const ReSy::Vertex_color_options palette;
  CHECK(colors[c.connectivity().edge_vertices(seams.front()).first] == palette.seam);
  CHECK(std::count(colors.begin(), colors.end(), palette.plain) > 0);

  const std::string path = ReSy_test::temporary_path(".ply");
  REQUIRE(ReSy::write_colored_ply(path, soup, section, colors) == ReSy::Error_code::OK);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto end = bytes.find("end_header\n");
  REQUIRE(end != std::string::npos);
  const std::size_t body = bytes.size() - end - 11;
  CHECK(body == soup.points.size() * 16 + soup.triangles.size() * 13);
  // The first face as written is the chosen copy of face 0.
  const std::size_t face0 = end + 11 + soup.points.size() * 16;
  auto index = [&](std::size_t at) {
    std::uint32_t v = 0;
    for(int k = 3; k >= 0; --k)
      v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
    return v;
  };
  ReSy::Triangle_indices t = soup.triangles[0];
  if(section.is_reversed(0))
    std::swap(t[1], t[2]);
  CHECK(static_cast<unsigned char>(bytes[face0]) == 3);
  CHECK(index(face0 + 1) == t[0]);
  CHECK(index(face0 + 5) == t[1]);
  CHECK(index(face0 + 9) == t[2]);
  CHECK(ReSy::write_colored_ply(path, soup, section, {}) == ReSy::Error_code::ERROR_INVALID_ARGUMENT);
}
