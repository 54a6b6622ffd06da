// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/synthesis/Lattice_pattern.h>

#include <ReSy/param/seamless_map.h>

#include "internal/geometry.h"

#include <algorithm>
#include <cmath>

namespace ReSy {

namespace {

using internal::pi;
using internal::two_pi;
using Lattice = std::array<double, 2>;

const double sqrt3 = std::sqrt(3.);

double smoothstep(double lo, double hi, double x)
{
  const double t = std::clamp((x - lo) / (hi - lo), 0., 1.);
  return t * t * (3. - 2. * t);
}

/// distance of `x` to the nearest integer, in [0, 1/2] (exactly symmetric: d(−x) = d(x))
double distance_to_integer(double x) { return std::fabs(x - std::round(x)); }

/// a line of width `w` (full inside w/2, fading to 0 at w) at distance `d`
double line_profile(double d, double w) { return 1. - smoothstep(0.5 * w, w, d); }

/// a thread of half-width `r` centred at distance `d`: a parabolic cross-section
double thread_profile(double d, double r)
{
  const double t = d / r;
  return t < 1. ? 1. - t * t : 0.;
}

/// the three linear forms whose integer levels are the triangle grid (N = 6): a, b, a + b
std::array<double, 3> triangle_forms(const Lattice& x) { return {x[0], x[1], x[0] + x[1]}; }

/// N = 6: the smallest hexagonal norm max_k |⟨z − p, e_k⟩| over the lattice points p at the
/// corners of the lattice cell of `x` (the nearest lattice point is one of them), in [0, 1/2]
double hexagonal_distance(const Lattice& x)
{
  const double a0 = std::floor(x[0]), b0 = std::floor(x[1]);
  double best = 1.;
  for(int i = 0; i < 2; ++i)
    for(int j = 0; j < 2; ++j) {
      const double a = x[0] - (a0 + i), b = x[1] - (b0 + j);
      // z = a + bω = (a + b/2, b√3/2); its products with the unit vectors at 0°, 60° and 120°
      const double p0 = a + 0.5 * b;        // ⟨z, e_0⟩
      const double p1 = 0.5 * a + b;        // ⟨z, e_60⟩
      const double p2 = -0.5 * a + 0.5 * b; // ⟨z, e_120⟩
      best = std::min(best, std::max({std::fabs(p0), std::fabs(p1), std::fabs(p2)}));
    }
  return best;
}

/// the generic lattice-periodic function projected for the N = 6 pseudo-scalar
double generic_periodic(const Lattice& x)
{
  return std::sin(two_pi * (x[0] + 2. * x[1]) + 0.3) + 0.6 * std::cos(two_pi * (3. * x[0] - x[1]) + 1.1);
}

Lattice mapped(const std::array<int, 4>& m, const Lattice& x)
{
  return {m[0] * x[0] + m[1] * x[1], m[2] * x[0] + m[3] * x[1]};
}

double pseudo_n6_raw(const Lattice& x)
{
  double sum = 0.;
  for(int l = 0; l < 2; ++l)
    for(int m = 0; m < 6; ++m)
      sum += (l ? -1. : 1.) * generic_periodic(mapped(transition_matrix(Dihedral_element{m, l}, 6), x));
  return sum;
}

} // namespace

struct Lattice_pattern_builder
{
  static void procedural(Lattice_pattern& p, Pattern_kind kind, int n, const std::string& name,
                         const Pattern_options& options)
  {
    p = Lattice_pattern();
    p.m_kind = kind;
    p.m_n = n;
    p.m_name = name;
    p.m_options = options;
    if(kind == Pattern_kind::PSEUDO) {
      if(n == 4) {
        p.m_pseudo_normalization = 3. * sqrt3 / 4.; // max |sin sin (cos − cos)| = 4/(3√3)
      } else {
        double peak = 0.;
        const int samples = 192;
        for(int i = 0; i < samples; ++i)
          for(int j = 0; j < samples; ++j)
            peak = std::max(peak, std::fabs(pseudo_n6_raw({(i + 0.5) / samples, (j + 0.5) / samples})));
        p.m_pseudo_normalization = 1. / peak;
      }
    }
  }
  static void set_tile(Lattice_pattern& p, int size, int channels, double scale, std::vector<std::int32_t> tile)
  {
    p.m_tile_size = size;
    p.m_tile_channels = channels;
    p.m_tile_scale = scale;
    p.m_tile = std::move(tile);
  }
};

double Lattice_pattern::tile_channel(const std::array<double, 2>& x, int channel) const
{
  const int s = m_tile_size, C = m_tile_channels;
  const double fx = x[0] * s, fy = x[1] * s;
  const double i0 = std::floor(fx), j0 = std::floor(fy);
  const double u = fx - i0, v = fy - j0;
  auto wrap = [s](double i) {
    long k = static_cast<long>(std::fmod(i, static_cast<double>(s)));
    return static_cast<std::size_t>(k < 0 ? k + s : k);
  };
  const std::size_t i = wrap(i0), j = wrap(j0), i1 = (i + 1) % s, j1 = (j + 1) % s;
  auto at = [&](std::size_t a, std::size_t b) { return static_cast<double>(m_tile[(b * s + a) * C + channel]); };
  double value;
  if(m_n == 4) {
    // bilinear: commutes with the symmetries of the square grid
    value = (1. - u) * (1. - v) * at(i, j) + u * (1. - v) * at(i1, j) + (1. - u) * v * at(i, j1) + u * v * at(i1, j1);
  } else if(u + v <= 1.) {
    // linear on the triangles cut by the lines a + b ∈ Z/size: commutes with D6
    value = (1. - u - v) * at(i, j) + u * at(i1, j) + v * at(i, j1);
  } else {
    value = (u + v - 1.) * at(i1, j1) + (1. - v) * at(i1, j) + (1. - u) * at(i, j1);
  }
  return value * m_tile_scale;
}

double Lattice_pattern::scalar(const std::array<double, 2>& x) const
{
  const double w = m_options.line_width;
  switch(m_kind) {
  case Pattern_kind::GRID:
    if(m_n == 4)
      return std::max(line_profile(distance_to_integer(x[0]), w), line_profile(distance_to_integer(x[1]), w));
    else {
      double s = 0.;
      for(double form : triangle_forms(x))
        s = std::max(s, line_profile(0.5 * sqrt3 * distance_to_integer(form), w)); // lines √3/2 apart
      return s;
    }
  case Pattern_kind::CHECKER: {
    const double k = m_options.sharpness;
    double c;
    if(m_n == 4) {
      c = std::cos(two_pi * x[0]) * std::cos(two_pi * x[1]);
    } else {
      const auto f = triangle_forms(x);
      c = (std::cos(two_pi * f[0]) + std::cos(two_pi * f[1]) + std::cos(two_pi * f[2]) - 0.75) / 2.25;
    }
    return std::tanh(k * c) / std::tanh(k);
  }
  case Pattern_kind::HEX: return line_profile(0.5 - hexagonal_distance(x), w);
  case Pattern_kind::WEAVE: {
    double first = 0., second = 0.; // the two largest thread heights
    if(m_n == 4) {
      // threads centred at u, v ∈ Z + 1/2 (one per cell side), half-width 0.4
      const double a = thread_profile(distance_to_integer(x[0] + 0.5), 0.4);
      const double b = thread_profile(distance_to_integer(x[1] + 0.5), 0.4);
      first = std::max(a, b);
      second = std::min(a, b);
    } else {
      // threads centred at a, b, a + b ∈ Z + 1/2 (the kagome lines), half-width 0.3 in lattice units
      for(double form : triangle_forms(x)) {
        const double t = thread_profile(0.5 * sqrt3 * distance_to_integer(form + 0.5), 0.3);
        if(t > first) {
          second = first;
          first = t;
        } else if(t > second) {
          second = t;
        }
      }
    }
    return first - 0.35 * first * second; // a dip where two threads cross
  }
  case Pattern_kind::PSEUDO: {
    double h;
    if(m_n == 4)
      h = std::sin(two_pi * x[0]) * std::sin(two_pi * x[1]) * (std::cos(two_pi * x[0]) - std::cos(two_pi * x[1]));
    else
      h = pseudo_n6_raw(x);
    return std::clamp(h * m_pseudo_normalization, -1., 1.);
  }
  case Pattern_kind::IMAGE: {
    double g = 0.;
    for(int c = 0; c < 3; ++c)
      g += tile_channel(x, c);
    return 2. * g / 3. - 1.;
  }
  case Pattern_kind::PSEUDO_IMAGE: return std::clamp(tile_channel(x, 0), -1., 1.);
  }
  return 0.;
}

std::array<double, 3> Lattice_pattern::color(const std::array<double, 2>& x) const
{
  if(m_kind == Pattern_kind::IMAGE)
    return {tile_channel(x, 0), tile_channel(x, 1), tile_channel(x, 2)};
  double s = scalar(x);
  if(m_kind == Pattern_kind::CHECKER)
    s = 0.5 + 0.5 * s;
  else if(m_kind == Pattern_kind::WEAVE)
    s = 1. - s; // light threads over dark gaps
  else if(is_pseudo_scalar())
    s = std::fabs(s);
  std::array<double, 3> out;
  for(int c = 0; c < 3; ++c)
    out[c] = ((1. - s) * m_options.paper[c] + s * m_options.ink[c]) / 255.;
  return out;
}

double Lattice_pattern::height(const std::array<double, 2>& x) const
{
  switch(m_kind) {
  case Pattern_kind::HEX: {
    // domes over the hexagons, low on the honeycomb lines
    const double d = 2. * hexagonal_distance(x);
    return 1. - 2. * d * d;
  }
  default: return std::clamp(scalar(x), -1., 1.);
  }
}

Color_rgba8 Lattice_pattern::color8(const std::array<double, 2>& x) const
{
  const std::array<double, 3> c = color(x);
  Color_rgba8 out{0, 0, 0, 255};
  for(int k = 0; k < 3; ++k)
    out[k] = static_cast<std::uint8_t>(std::clamp(std::floor(255. * c[k] + 0.5), 0., 255.));
  return out;
}

std::vector<std::string> pattern_names(int n)
{
  if(n == 6)
    return {"grid", "checker", "hex", "weave", "pseudo", "image:FILE", "pseudo-image:FILE"};
  return {"grid", "checker", "weave", "pseudo", "image:FILE", "pseudo-image:FILE"};
}

namespace {

/// composites over white and returns the channel in [0, 255]
int opaque_channel(const Image& image, int x, int y, int c)
{
  const Color_rgba8 p = image.at(x, y);
  return (p[c] * p[3] + 255 * (255 - p[3]) + 127) / 255;
}

/// the tile as `size` x `size` RGB integers; lattice pixel (i, j) is image column i, row (size − j) mod size
std::vector<int> square_tile(const Image& image, int size, bool& resampled)
{
  std::vector<int> tile(static_cast<std::size_t>(size) * size * 3);
  resampled = !(image.width == size && image.height == size);
  for(int j = 0; j < size; ++j)
    for(int i = 0; i < size; ++i) {
      const int row = (size - j) % size; // lattice row j sits at image row size − j (mod size)
      for(int c = 0; c < 3; ++c) {
        int value;
        if(!resampled) {
          value = opaque_channel(image, i, row, c);
        } else {
          const double fx = (i + 0.) * image.width / size, fy = (row + 0.) * image.height / size;
          const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
          const int x1 = (x0 + 1) % image.width, y1 = (y0 + 1) % image.height;
          const double u = fx - x0, v = fy - y0;
          value = static_cast<int>(std::floor(
              (1 - u) * (1 - v) * opaque_channel(image, x0, y0, c) + u * (1 - v) * opaque_channel(image, x1, y0, c) +
              (1 - u) * v * opaque_channel(image, x0, y1, c) + u * v * opaque_channel(image, x1, y1, c) + 0.5));
        }
        tile[(static_cast<std::size_t>(j) * size + i) * 3 + c] = value;
      }
    }
  return tile;
}

} // namespace

Error_code make_tile_pattern(const Image& image, int n, bool pseudo_scalar, const Pattern_options& options,
                             Lattice_pattern& pattern, Tile_report* tile_report, Error_detail* detail)
{
  if(n != 4 && n != 6)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "patterns are made for N = 4 or N = 6");
  if(image.empty() || image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the tile image is empty");
  if(options.tile_size < 0 || options.tile_size > 4096)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the tile size must be in [0, 4096]");
  const int size = options.tile_size > 0 ? options.tile_size : std::min(1024, std::max(image.width, image.height));
  Tile_report report;
  report.image_width = image.width;
  report.image_height = image.height;
  report.tile_size = size;
  report.group_order = 2 * n;
  const std::vector<int> tile = square_tile(image, size, report.resampled);
  std::vector<std::array<int, 4>> group;
  for(int l = 0; l < 2; ++l)
    for(int m = 0; m < n; ++m)
      group.push_back(transition_matrix(Dihedral_element{m, l}, n));
  const int channels = pseudo_scalar ? 1 : 3;
  std::vector<std::int32_t> sums(static_cast<std::size_t>(size) * size * channels, 0);
  auto wrap = [size](long v) {
    v %= size;
    return static_cast<std::size_t>(v < 0 ? v + size : v);
  };
  for(int j = 0; j < size; ++j)
    for(int i = 0; i < size; ++i) {
      const std::size_t p = static_cast<std::size_t>(j) * size + i;
      for(std::size_t g = 0; g < group.size(); ++g) {
        const auto& M = group[g];
        const std::size_t q = wrap(static_cast<long>(M[2]) * i + static_cast<long>(M[3]) * j) * size +
                              wrap(static_cast<long>(M[0]) * i + static_cast<long>(M[1]) * j);
        for(int c = 0; c < 3; ++c)
          report.asymmetry = std::max(report.asymmetry, std::abs(tile[3 * q + c] - tile[3 * p + c]));
        if(pseudo_scalar) {
          const int gray = tile[3 * q] + tile[3 * q + 1] + tile[3 * q + 2];
          sums[p] += (g < static_cast<std::size_t>(n) ? 1 : -1) * gray;
        } else {
          for(int c = 0; c < 3; ++c)
            sums[3 * p + c] += tile[3 * q + c];
        }
      }
    }
  double scale = 1. / (static_cast<double>(group.size()) * 255.);
  if(pseudo_scalar) {
    std::int32_t peak = 0;
    for(std::int32_t s : sums)
      peak = std::max(peak, std::abs(s));
    if(peak == 0)
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "the tile has no pseudo-scalar part: it is symmetric under a reflection of the group, so Σ "
                            "det(g) T(g x) vanishes");
    scale = 1. / peak;
    report.symmetrized = true;
  } else if(!options.symmetrize && report.asymmetry > 0) {
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          std::string("the tile is not ") + (n == 4 ? "p4m" : "p6m") +
                              "-invariant (it differs from one of its " + std::to_string(group.size()) +
                              " images under the group by " + std::to_string(report.asymmetry) +
                              " of 255): it would jump at the seam; let it be symmetrized or supply an invariant tile");
  } else {
    report.symmetrized = report.asymmetry > 0;
  }
  Lattice_pattern_builder::procedural(pattern, pseudo_scalar ? Pattern_kind::PSEUDO_IMAGE : Pattern_kind::IMAGE, n,
                                      pseudo_scalar ? "pseudo-image" : "image", options);
  Lattice_pattern_builder::set_tile(pattern, size, channels, scale, std::move(sums));
  if(tile_report)
    *tile_report = report;
  return Error_code::OK;
}

Error_code make_pattern(const std::string& spec, int n, const Pattern_options& options, Lattice_pattern& pattern,
                        Tile_report* tile_report, Error_detail* detail)
{
  if(n != 4 && n != 6)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "patterns are made for N = 4 or N = 6, not " + std::to_string(n));
  if(!(options.line_width > 0. && options.line_width <= 0.5) || !(options.sharpness >= 0.1 && options.sharpness <= 20.))
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "line width must be in (0, 0.5], sharpness in [0.1, 20]");
  for(const char* prefix : {"image:", "pseudo-image:"}) {
    const std::string p(prefix);
    if(spec.compare(0, p.size(), p) == 0) {
      Image image;
      const std::string file = spec.substr(p.size());
      if(const Error_code code = read_png(file, image); code != Error_code::OK)
        return internal::fail(code, detail, "cannot read the tile " + file + " as PNG");
      return make_tile_pattern(image, n, p == "pseudo-image:", options, pattern, tile_report, detail);
    }
  }
  Pattern_kind kind;
  if(spec == "grid")
    kind = Pattern_kind::GRID;
  else if(spec == "checker")
    kind = Pattern_kind::CHECKER;
  else if(spec == "hex")
    kind = Pattern_kind::HEX;
  else if(spec == "weave")
    kind = Pattern_kind::WEAVE;
  else if(spec == "pseudo")
    kind = Pattern_kind::PSEUDO;
  else
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "unknown pattern '" + spec + "'");
  if(kind == Pattern_kind::HEX && n == 4)
    return internal::fail(
        Error_code::ERROR_INVALID_ARGUMENT, detail,
        "hexagons have no 4-fold symmetry, so they are not p4m-invariant: use a 6-map (-N 6) for 'hex'");
  Lattice_pattern_builder::procedural(pattern, kind, n, spec, options);
  return Error_code::OK;
}

Image pattern_tile_image(const Lattice_pattern& pattern, int size)
{
  Image image(size, size);
  for(int y = 0; y < size; ++y)
    for(int x = 0; x < size; ++x)
      image.set(x, y, pattern.color8({(x + 0.5) / size, (size - y - 0.5) / size}));
  return image;
}

} // namespace ReSy
