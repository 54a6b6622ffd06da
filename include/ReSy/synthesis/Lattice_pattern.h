// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#ifndef RESY_SYNTHESIS_LATTICE_PATTERN_H
#define RESY_SYNTHESIS_LATTICE_PATTERN_H

#include <ReSy/Error_code.h>
#include <ReSy/render/Image.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ReSy {

/// The patterns `make_pattern()` builds.
enum class Pattern_kind
{
  GRID = 0, ///< grid lines: u, v ∈ Z (N = 4), the three families of the triangle grid (N = 6)
  CHECKER =
      1, ///< N = 4: smooth checker of cos 2πu · cos 2πv (four squares per cell); N = 6: cos 2πa + cos 2πb + cos 2π(a+b)
  HEX = 2,         ///< N = 6 only: honeycomb, one hexagon around every lattice point
  WEAVE = 3,       ///< threads along the grid directions, equal at crossings (see `doc/synthesis.md`)
  IMAGE = 4,       ///< a user tile averaged over the group
  PSEUDO = 5,      ///< a pseudo-scalar height, `h(Mx + t) = det(M) h(x)`
  PSEUDO_IMAGE = 6 ///< the sign-representation projection of a user tile (pseudo-scalar)
};

/// Knobs of `make_pattern()`.
struct Pattern_options
{
  double line_width = 0.08;              ///< grid and hex: line width in cell sides (in (0, 0.5])
  double sharpness = 3.;                 ///< checker: steepness of the smooth colour change (in [0.1, 20])
  Color_rgba8 ink{70, 35, 25, 255};      ///< line / dark colour
  Color_rgba8 paper{240, 228, 205, 255}; ///< background / light colour
  /// image tiles: average over the group (true) or refuse a tile that is not exactly invariant (false)
  bool symmetrize = true;
  /// image tiles are resampled to a square of this many pixels per side (0: the larger side of the
  /// image, at most 1024); a square image of that size is used as is
  int tile_size = 0;
};

/// What `make_pattern()` did with a user tile.
struct Tile_report
{
  int image_width = 0, image_height = 0;
  int tile_size = 0;      ///< pixels per side of the square tile used
  bool resampled = false; ///< the image was not square of `tile_size` and was resampled (bilinear)
  int group_order = 0;    ///< 8 (p4m) or 12 (p6m)
  /// max over pixels, channels and group elements of |T(g x) − T(x)| in 8-bit units, before
  /// symmetrization: 0 for a tile that is already invariant
  int asymmetry = 0;
  bool symmetrized = false; ///< the tile was averaged (or, pseudo-scalar, projected)
};

/*!
 * \ingroup PkgReSyClasses
 * A colour texture and a height on the parameter plane of an N = 4 or N = 6 map, evaluated at
 * lattice coordinates (those of `Corner_uv_map`). Every pattern but the pseudo-scalar ones is
 * invariant under the whole transition group, `T(Lx + t) = T(x)` for L in D_N and t in the lattice
 * (p4m for N = 4, p6m for N = 6), so it is continuous across every edge of a seamless map,
 * reflections included. A pseudo-scalar pattern has a height with `h(Lx + t) = det(L) h(x)`
 * (what a displacement along the section's normal needs, since that normal flips where the
 * transitions reflect); its colour is drawn from |h|, which is invariant.
 *
 * Every value is a continuous function of the point with a moderate Lipschitz constant, so the
 * colour jump across an edge is of the order of the rounding of the interpolated uv (about 1e-15).
 */
class Lattice_pattern
{
public:
  Pattern_kind kind() const { return m_kind; }
  int symmetry() const { return m_n; }
  const std::string& name() const { return m_name; }
  bool is_pseudo_scalar() const { return m_kind == Pattern_kind::PSEUDO || m_kind == Pattern_kind::PSEUDO_IMAGE; }
  /// the colour at lattice coordinates `x`, each channel in [0, 1]
  std::array<double, 3> color(const std::array<double, 2>& x) const;
  /// the height at lattice coordinates `x`, in [−1, 1]
  double height(const std::array<double, 2>& x) const;
  /// the colour as 8-bit RGBA (opaque)
  Color_rgba8 color8(const std::array<double, 2>& x) const;

private:
  friend struct Lattice_pattern_builder;
  double scalar(const std::array<double, 2>& x) const;
  double tile_channel(const std::array<double, 2>& x, int channel) const;

  Pattern_kind m_kind = Pattern_kind::GRID;
  int m_n = 4;
  std::string m_name;
  Pattern_options m_options;
  double m_pseudo_normalization = 1.;
  int m_tile_size = 0;
  int m_tile_channels = 0;
  double m_tile_scale = 1.;         ///< divides the integer sums
  std::vector<std::int32_t> m_tile; ///< per pixel and channel: the sum over the group (exact)
};

/*!
 * \ingroup PkgReSyFunctions
 * builds the pattern named `spec` for N = `n`: `grid`, `checker`, `hex` (N = 6 only), `weave`,
 * `pseudo`, `image:FILE` or `pseudo-image:FILE` (a PNG read with `read_png()`, transparent pixels
 * composited over white). A user tile covers the lattice cell [0,1)² (N = 6: the rhombus spanned by 1
 * and ω, so the image is that rhombus sheared to a square): the pixel in column i and row y (top
 * row 0) is the sample at lattice point (i, (size − y) mod size)/size. It is
 * averaged over the 8 or 12 linear elements of the group acting on the pixel grid (exact integer
 * sums), or refused when `options.symmetrize` is false and it is not exactly invariant. A
 * pseudo-scalar tile is the projection `Σ det(g) gray(g x)`, normalized to [−1, 1].
 * \returns `OK`; `ERROR_INVALID_ARGUMENT` for an unknown name, N other than 4 or 6, `hex` with N = 4
 * (hexagons have no 4-fold symmetry), options out of range, a tile that is not invariant when
 * symmetrizing is off, or a tile whose pseudo-scalar part vanishes; the errors of `read_png()`
 */
Error_code make_pattern(const std::string& spec, int n, const Pattern_options& options, Lattice_pattern& pattern,
                        Tile_report* tile_report = nullptr, Error_detail* detail = nullptr);

/// the same for a tile already in memory (`pseudo_scalar`: the projection instead of the average)
Error_code make_tile_pattern(const Image& tile, int n, bool pseudo_scalar, const Pattern_options& options,
                             Lattice_pattern& pattern, Tile_report* tile_report = nullptr,
                             Error_detail* detail = nullptr);

/// the names `make_pattern()` accepts for N = `n` (the file forms as `image:FILE`, `pseudo-image:FILE`)
std::vector<std::string> pattern_names(int n);

/*!
 * \ingroup PkgReSyFunctions
 * renders one lattice cell of the pattern as a square `size` x `size` picture (row 0 at the top,
 * lattice coordinates (i + ½, size − j − ½)/size at pixel (i, j)): the texture that `write_textured_obj()`
 * writes beside the OBJ, tiled by viewers that repeat textures
 */
Image pattern_tile_image(const Lattice_pattern& pattern, int size);

} // namespace ReSy

#endif // RESY_SYNTHESIS_LATTICE_PATTERN_H
