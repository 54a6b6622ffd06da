// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// libFuzzer target for the field-file and constraint-file readers on one fixed surface (a grid
// Klein bottle, stored with random vertex orders). The first byte chooses the reader: even, a field
// file (`read_reflection_field`, then the singularities of what it accepted); odd, a constraint file
// (`read_design_elements`, then, when bits 1 and 2 are set too, the designed field of a few elements). A reader must
// fail cleanly (a message, and a line within the file) or return values the rest of ReSy can use.
//
// With RESY_FUZZ_WRITE_SEEDS=DIR set, the target writes a valid field file and a constraint file
// for its surface into DIR and exits (run_fuzzers.sh uses this to seed the corpus).
#include <ReSy/field/Field_surface.h>
#include <ReSy/field/field_io.h>
#include <ReSy/field/singularities.h>
#include <ReSy/field/solve_reflection_field.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>

namespace {

// the identified grid of test/support (kept here: the fuzz build has no test support)
ReSy::Triangle_soup klein_grid(int nu, int nv)
{
  ReSy::Triangle_soup soup;
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i) {
      const double u = 6.283185307179586 * i / nu, v = 6.283185307179586 * j / nv;
      soup.points.push_back(
          {(2. + std::cos(v)) * std::cos(u), (2. + std::cos(v)) * std::sin(u), std::sin(v) + 0.1 * i});
    }
  auto id = [&](int i, int j) {
    // the u-seam is glued with a flip of v: a Klein bottle
    if(i == nu) {
      i = 0;
      j = (nv - j) % nv;
    }
    return static_cast<std::uint32_t>(((j % nv + nv) % nv) * nu + i);
  };
  std::mt19937 rng(5);
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i) {
      ReSy::Triangle_indices a{id(i, j), id(i + 1, j), id(i + 1, j + 1)}, b{id(i, j), id(i + 1, j + 1), id(i, j + 1)};
      if(rng() & 1)
        std::swap(a[1], a[2]);
      if(rng() & 1)
        std::swap(b[1], b[2]);
      soup.triangles.push_back(a);
      soup.triangles.push_back(b);
    }
  return soup;
}

const std::shared_ptr<const ReSy::Field_surface>& surface()
{
  static const std::shared_ptr<const ReSy::Field_surface> s = [] {
    std::shared_ptr<const ReSy::Field_surface> built;
    if(ReSy::make_field_surface(klein_grid(8, 6), built) != ReSy::Error_code::OK)
      std::abort();
    return built;
  }();
  return s;
}

void write_seeds(const std::string& dir)
{
  ReSy::Field_options options;
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  if(ReSy::compute_smoothest_field(surface(), options, field, report) != ReSy::Error_code::OK)
    std::abort();
  ReSy::Singularity_report singularities;
  std::ostringstream text;
  if(ReSy::compute_singularities(field, singularities) != ReSy::Error_code::OK ||
     ReSy::write_reflection_field(text, field, &singularities) != ReSy::Error_code::OK)
    std::abort();
  std::ofstream(dir + "/field_seed", std::ios::binary) << '\0' << text.str();
  std::ofstream(dir + "/field_seed_bom", std::ios::binary) << '\0' << "\xEF\xBB\xBF" << text.str();
  std::ofstream(dir + "/constraints_seed", std::ios::binary)
      << '\7' << "# design\nsymmetry 4\nsingular face 10 1 1 1 index 4\nregular vertex 20 direction 0 0 1\n"
      << "regular point 0.5 0.5 -0.0 direction 1 0 0 weight 10 rings 1\n";
  std::ofstream(dir + "/constraints_seed_bom", std::ios::binary)
      << '\1' << "\xEF\xBB\xBFregular face 3 0.2 0.3 0.5 direction -0 1 0\n";
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  if(const char* dir = std::getenv("RESY_FUZZ_WRITE_SEEDS")) {
    write_seeds(dir);
    std::exit(0);
  }
  surface();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size < 1)
    return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  const std::size_t lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  std::istringstream in(text);
  ReSy::Error_detail detail;
  if((data[0] & 1) == 0) {
    ReSy::Reflection_field field;
    ReSy::Field_file_info info;
    const ReSy::Error_code code = ReSy::read_reflection_field(in, surface(), field, detail, &info);
    if(code != ReSy::Error_code::OK) {
      if(detail.message.empty() || detail.line > lines)
        __builtin_trap();
      return 0;
    }
    if(field.number_of_vertices() != surface()->number_of_vertices())
      __builtin_trap();
    // a field read whole has the surface's vertices, so its singularities are defined
    ReSy::Singularity_report singularities;
    if(ReSy::compute_singularities(field, singularities) != ReSy::Error_code::OK)
      __builtin_trap();
    return 0;
  }
  std::vector<ReSy::Design_element> elements;
  int symmetry = 0;
  const ReSy::Error_code code = ReSy::read_design_elements(in, *surface(), elements, symmetry, detail);
  if(code != ReSy::Error_code::OK) {
    if(detail.message.empty() || detail.line > lines)
      __builtin_trap();
    return 0;
  }
  if(symmetry < 0 || symmetry > 360)
    __builtin_trap();
  // the designed field is a linear solve: only for a quarter of the inputs, so that the readers get
  // most of the executions
  if(!elements.empty() && elements.size() <= 6 && (data[0] & 6) == 6) {
    ReSy::Field_options options;
    options.n = symmetry > 0 ? symmetry : 4;
    ReSy::Reflection_field field;
    ReSy::Field_report report;
    if(ReSy::compute_designed_field(surface(), elements, options, field, report, &detail) == ReSy::Error_code::OK) {
      ReSy::Singularity_report singularities;
      if(ReSy::compute_singularities(field, singularities) != ReSy::Error_code::OK)
        __builtin_trap();
    }
  }
  return 0;
}
