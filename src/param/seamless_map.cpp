// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include <ReSy/param/seamless_map.h>

#include "param/mixed_integer.h"
#include "param/param_charts.h"
#include "param/param_solver.h"
#include "param/param_system.h"
#include "param/param_validity.h"

#include <Eigen/Sparse>

#include <chrono>
#include <cmath>
#include <string>

namespace ReSy {

std::array<int, 4> transition_matrix(const Dihedral_element& g, int n) { return internal::lattice_matrix(g, n); }

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// relative weight of the ridge that pins the free translation of a component without cones
constexpr double anchor_ridge = 1e-6;
/// relative weight of the ridge on every continuous unknown (keeps degenerate stars definite)
constexpr double global_ridge = 1e-12;
/// relative weight given to integer unknowns that no corner uses (fixed by the constraints alone)
constexpr double unused_ridge = 1e-6;

enum Kind : std::uint8_t
{
  CONTINUOUS = 0,
  INTEGER = 1,
  FIXED = 2
};

// The least-squares form of the MIQ energy, ‖G z − r‖², 4 rows per face (u, v gradient components).
void assemble_energy(const Surface& surface, const internal::Param_charts& charts, const Cut_graph& cut,
                     const internal::Param_system& system, double h, const std::vector<double>& stiffness,
                     Eigen::SparseMatrix<double>& G, Eigen::VectorXd& r)
{
  const std::uint32_t F = static_cast<std::uint32_t>(surface.number_of_faces());
  const double B[2][2] = {{1., system.n == 6 ? 0.5 : 0.}, {0., system.n == 6 ? 0.5 * std::sqrt(3.) : 1.}};
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(24 * F);
  r.setZero(4 * F);
  for(std::uint32_t f = 0; f < F; ++f) {
    const double flip = cut.section.is_reversed(f) ? -1. : 1.;
    internal::Chart_point q[3];
    for(int k = 0; k < 3; ++k)
      q[k] = {charts.corner(f, k)[0], flip * charts.corner(f, k)[1]};
    const double a2 = (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[1][1] - q[0][1]) * (q[2][0] - q[0][0]);
    if(!(std::abs(a2) > 0.))
      continue;
    const double w = std::sqrt(0.5 * std::abs(a2) * stiffness[f]);
    double grad[3][2];
    for(int k = 0; k < 3; ++k) {
      const auto& p = q[(k + 1) % 3];
      const auto& s = q[(k + 2) % 3];
      grad[k][0] = -(s[1] - p[1]) / a2;
      grad[k][1] = (s[0] - p[0]) / a2;
    }
    const double alpha = cut.combed_angle[f];
    const double target[2][2] = {{std::cos(alpha), std::sin(alpha)}, {-std::sin(alpha), std::cos(alpha)}};
    for(int c = 0; c < 2; ++c)
      for(int d = 0; d < 2; ++d) {
        const Eigen::Index row = 4 * f + 2 * c + d;
        r(row) = w * h * target[c][d];
        for(int k = 0; k < 3; ++k)
          for(std::uint32_t i = system.corner_offset[3 * f + k]; i < system.corner_offset[3 * f + k + 1]; ++i) {
            const internal::Expression_term& t = system.terms[i];
            for(int j = 0; j < 2; ++j) {
              const double bm = B[c][0] * t.matrix[j] + B[c][1] * t.matrix[2 + j];
              if(bm != 0.)
                triplets.emplace_back(row, 2 * t.block + j, w * grad[k][d] * bm);
            }
          }
      }
  }
  G.resize(4 * F, static_cast<Eigen::Index>(2 * system.number_of_blocks()));
  G.setFromTriplets(triplets.begin(), triplets.end());
}

// Which unknowns are integers (translations, cone coordinates), fixed (the first cone of a component)
// or continuous; `anchors` are the masters pinned by a ridge in components without cones.
void classify_unknowns(const Surface& surface, const Face_matchings& m, const internal::Param_system& system,
                       std::vector<std::uint8_t>& kind, std::vector<std::uint8_t>& is_cone,
                       std::vector<std::uint32_t>& anchors)
{
  const Soup_connectivity& connectivity = surface.connectivity();
  const std::size_t V = system.vertex_blocks;
  kind.assign(2 * system.number_of_blocks(), CONTINUOUS);
  is_cone.assign(kind.size(), 0);
  std::vector<std::uint32_t> vertex_face(V, Cut_graph::invalid);
  for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f)
    for(std::uint32_t v : surface.triangles()[f])
      vertex_face[v] = f;
  std::vector<std::uint32_t> first_cone(connectivity.number_of_components(), Cut_graph::invalid);
  std::vector<std::uint32_t> first_vertex(connectivity.number_of_components(), Cut_graph::invalid);
  for(std::uint32_t v = 0; v < V; ++v) {
    if(vertex_face[v] == Cut_graph::invalid) {
      kind[2 * v] = kind[2 * v + 1] = FIXED;
      continue;
    }
    const std::uint32_t c = connectivity.face_component(vertex_face[v]);
    if(first_vertex[c] == Cut_graph::invalid)
      first_vertex[c] = v;
    if(m.vertex_numerator[v] != 0) {
      const bool first = first_cone[c] == Cut_graph::invalid;
      if(first)
        first_cone[c] = v;
      kind[2 * v] = kind[2 * v + 1] = first ? FIXED : INTEGER;
      is_cone[2 * v] = is_cone[2 * v + 1] = 1;
    }
  }
  for(std::size_t b = V; b < system.number_of_blocks(); ++b)
    kind[2 * b] = kind[2 * b + 1] = INTEGER;
  anchors.clear();
  for(std::size_t c = 0; c < first_cone.size(); ++c)
    if(first_cone[c] == Cut_graph::invalid && first_vertex[c] != Cut_graph::invalid)
      anchors.push_back(first_vertex[c]);
}

struct Partition
{
  std::vector<std::uint8_t> kind;  // per unknown
  std::vector<Eigen::Index> index; // position among the continuous or the integer unknowns
  Eigen::Index continuous = 0, integers = 0;
};

Partition make_partition(const std::vector<std::uint8_t>& kind)
{
  Partition p;
  p.kind = kind;
  p.index.assign(kind.size(), -1);
  for(std::size_t i = 0; i < kind.size(); ++i)
    if(kind[i] == CONTINUOUS)
      p.index[i] = p.continuous++;
    else if(kind[i] == INTEGER)
      p.index[i] = p.integers++;
  return p;
}

// H = GᵀG and b = Gᵀr split into the continuous (y) and integer (s) blocks; fixed unknowns are 0.
struct Split_system
{
  Eigen::SparseMatrix<double> yy, ys;
  Eigen::MatrixXd ss;
  Eigen::VectorXd by, bs;
};

void split_system(const Eigen::SparseMatrix<double>& G, const Eigen::VectorXd& r, const Partition& p,
                  const std::vector<std::uint32_t>& anchors, Split_system& out)
{
  const Eigen::SparseMatrix<double> H = (G.transpose() * G).pruned();
  const Eigen::VectorXd b = G.transpose() * r;
  std::vector<Eigen::Triplet<double>> yy, ys;
  out.ss.setZero(p.integers, p.integers);
  out.by.setZero(p.continuous);
  out.bs.setZero(p.integers);
  double trace = 0.;
  Eigen::Index count = 0;
  for(Eigen::Index j = 0; j < H.outerSize(); ++j)
    for(Eigen::SparseMatrix<double>::InnerIterator it(H, j); it; ++it) {
      const Eigen::Index i = it.row();
      const std::uint8_t ki = p.kind[i], kj = p.kind[j];
      if(ki == CONTINUOUS && kj == CONTINUOUS) {
        yy.emplace_back(p.index[i], p.index[j], it.value());
        if(i == j) {
          trace += it.value();
          ++count;
        }
      } else if(ki == CONTINUOUS && kj == INTEGER) {
        ys.emplace_back(p.index[i], p.index[j], it.value());
      } else if(ki == INTEGER && kj == INTEGER) {
        out.ss(p.index[i], p.index[j]) = it.value();
      }
    }
  const double mean = count > 0 ? trace / static_cast<double>(count) : 1.;
  for(Eigen::Index i = 0; i < p.continuous; ++i)
    yy.emplace_back(i, i, global_ridge * mean);
  for(std::uint32_t v : anchors)
    for(int c = 0; c < 2; ++c)
      if(p.kind[2 * v + c] == CONTINUOUS)
        yy.emplace_back(p.index[2 * v + c], p.index[2 * v + c], anchor_ridge * mean);
  out.yy.resize(p.continuous, p.continuous);
  out.yy.setFromTriplets(yy.begin(), yy.end());
  out.ys.resize(p.continuous, p.integers);
  out.ys.setFromTriplets(ys.begin(), ys.end());
  for(Eigen::Index i = 0; i < b.size(); ++i)
    if(p.kind[i] == CONTINUOUS)
      out.by(p.index[i]) = b(i);
    else if(p.kind[i] == INTEGER)
      out.bs(p.index[i]) = b(i);
  // integer unknowns no corner uses get a small ridge (the constraints fix them)
  const double ss_mean = p.integers > 0 ? std::max(out.ss.diagonal().cwiseAbs().mean(), mean) : 1.;
  for(Eigen::Index i = 0; i < p.integers; ++i)
    if(!(out.ss(i, i) > 1e-14 * ss_mean))
      out.ss(i, i) += unused_ridge * ss_mean;
}

// the Schur complement of the continuous unknowns: Q = Hss − Hsy Hyy⁻¹ Hys, q = bs − Hsy Hyy⁻¹ by
void reduce(const Split_system& system, const internal::Param_spd_solver& solver, Eigen::MatrixXd& Q,
            Eigen::VectorXd& q)
{
  const Eigen::Index p = system.ss.rows();
  q = system.bs - system.ys.transpose() * solver.solve(system.by);
  Q = system.ss;
  constexpr Eigen::Index block = 64;
  for(Eigen::Index start = 0; start < p; start += block) {
    const Eigen::Index width = std::min(block, p - start);
    const Eigen::MatrixXd rhs = Eigen::MatrixXd(system.ys.middleCols(start, width));
    const Eigen::MatrixXd w = solver.solve(rhs);
    Q.middleCols(start, width) -= system.ys.transpose() * w;
  }
  Q = 0.5 * (Q + Q.transpose()).eval();
}

// the closure rows as dense rows over the integer unknowns; false if one involves a continuous unknown
bool closure_rows(const internal::Param_system& system, const Partition& p, std::vector<Eigen::VectorXd>& rows,
                  std::vector<std::vector<std::pair<Eigen::Index, int>>>& integer_rows)
{
  rows.clear();
  integer_rows.clear();
  for(const auto& closure : system.closures)
    for(int c = 0; c < 2; ++c) {
      Eigen::VectorXd row = Eigen::VectorXd::Zero(p.integers);
      std::vector<std::pair<Eigen::Index, int>> exact;
      for(const internal::Expression_term& t : closure)
        for(int j = 0; j < 2; ++j) {
          const int coefficient = t.matrix[2 * c + j];
          const std::size_t unknown = 2 * t.block + j;
          if(coefficient == 0 || p.kind[unknown] == FIXED)
            continue;
          if(p.kind[unknown] == CONTINUOUS)
            return false;
          row(p.index[unknown]) += coefficient;
          exact.emplace_back(p.index[unknown], coefficient);
        }
      if(!exact.empty()) {
        rows.push_back(row);
        integer_rows.push_back(exact);
      }
    }
  return true;
}

double energy_of(const Eigen::SparseMatrix<double>& G, const Eigen::VectorXd& r, const Partition& p,
                 const Eigen::VectorXd& y, const Eigen::VectorXd& s)
{
  Eigen::VectorXd z = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(p.kind.size()));
  for(std::size_t i = 0; i < p.kind.size(); ++i)
    if(p.kind[i] == CONTINUOUS)
      z(static_cast<Eigen::Index>(i)) = y(p.index[i]);
    else if(p.kind[i] == INTEGER)
      z(static_cast<Eigen::Index>(i)) = s(p.index[i]);
  return (G * z - r).squaredNorm();
}

} // namespace

Error_code compute_seamless_map(const Field_surface& surface, const Reflection_field& field,
                                const Param_options& options, Seamless_map& map, Error_detail* detail)
{
  map = Seamless_map();
  Face_matchings matchings;
  if(const Error_code code = compute_face_matchings(surface, field, matchings, detail); code != Error_code::OK)
    return code;
  return compute_seamless_map(surface.surface(), corner_geometry(surface.surface()), matchings, options, map, detail);
}

} // namespace ReSy

namespace ReSy {

namespace {

Error_code check_options(const Face_matchings& m, const Param_options& options, Error_detail* detail)
{
  if(m.n != 4 && m.n != 6)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "seamless maps are made for N = 4 (quads) or N = 6 (triangles), not N = " +
                              std::to_string(m.n));
  if(!(options.scale >= 0.) || !std::isfinite(options.scale))
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the scale must be a finite number >= 0");
  if(!(options.batch_threshold > 0. && options.batch_threshold <= 0.5))
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the batch threshold must be in (0, 0.5]");
  if(options.stiffening_iterations < 0 || options.stiffening_iterations > 1000)
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail, "the stiffening iterations must be in [0, 1000]");
  return Error_code::OK;
}

// h from the options: the scale itself, or the one that gives the wanted number of cells
double grid_scale(const internal::Param_charts& charts, int n, const Param_options& options)
{
  if(options.scale > 0.)
    return options.scale;
  double area = 0.;
  for(std::uint32_t f = 0; f < charts.number_of_faces(); ++f)
    area += charts.area(f);
  const double cells = options.target_faces > 0 ? static_cast<double>(options.target_faces)
                                                : std::max(1., static_cast<double>(charts.number_of_faces()) / 8.);
  const double cell_area = n == 6 ? 0.25 * std::sqrt(3.) : 1.;
  return area > 0. ? std::sqrt(cells * cell_area / area) : 1.;
}

// the block values in units of 2^-20 (integers exact, continuous ones rounded); false if too large
bool quantize(const Partition& p, const Eigen::VectorXd& y, const std::vector<long>& s, std::vector<std::int64_t>& z)
{
  constexpr double bound = 1099511627776.; // 2^40: corner sums stay far below 2^53 and 2^63
  z.assign(p.kind.size(), 0);
  for(std::size_t i = 0; i < p.kind.size(); ++i) {
    if(p.kind[i] == CONTINUOUS) {
      const double x = y(p.index[i]) * static_cast<double>(internal::quantization_unit);
      if(!(std::abs(x) < bound))
        return false;
      z[i] = static_cast<std::int64_t>(std::llround(x));
    } else if(p.kind[i] == INTEGER) {
      if(std::abs(s[static_cast<std::size_t>(p.index[i])]) > (1l << 19))
        return false;
      z[i] = s[static_cast<std::size_t>(p.index[i])] * internal::quantization_unit;
    }
  }
  return true;
}

// the largest |row · s| over the closure rows, exact
long closure_residual(const std::vector<std::vector<std::pair<Eigen::Index, int>>>& integer_rows,
                      const std::vector<long>& s)
{
  long residual = 0;
  for(const auto& row : integer_rows) {
    long sum = 0;
    for(const auto& [index, coefficient] : row)
      sum += coefficient * s[static_cast<std::size_t>(index)];
    residual = std::max(residual, std::abs(sum));
  }
  return residual;
}

// Greedy rounding in the integer unknowns (cones first, retry); if it ends infeasible, greedy
// rounding again in the coordinates of an integer basis of the solution lattice of the closure
// rows, where every rounding is feasible.
void round_integers(const Eigen::MatrixXd& Q, const Eigen::VectorXd& q, const std::vector<Eigen::VectorXd>& rows,
                    const std::vector<std::vector<std::pair<Eigen::Index, int>>>& integer_rows,
                    const std::vector<std::uint8_t>& is_cone, const Param_options& options, std::vector<long>& s,
                    Eigen::VectorXd& relaxed, internal::Rounding_result& rounded, Param_report& report)
{
  const Eigen::Index p = Q.rows();
  internal::Greedy_rounding rounding(Q, q);
  for(const auto& row : rows)
    rounding.add_constraint(row, rounded);
  relaxed = rounding.solution();
  internal::Rounding_options rounding_options;
  rounding_options.batch = options.rounding == Param_rounding::GREEDY_BATCH;
  rounding_options.batch_threshold = options.batch_threshold;
  rounding_options.cones_first = options.cones_first;
  rounding_options.retry = options.retry;
  rounding.round(is_cone, rounding_options, rounded);
  s.assign(static_cast<std::size_t>(p), 0);
  for(Eigen::Index i = 0; i < p; ++i)
    s[static_cast<std::size_t>(i)] = std::lround(rounding.solution()(i));
  report.constraint_residual = closure_residual(integer_rows, s);
  report.rounding_failures = rounded.failures + rounded.inconsistent_rows;
  std::vector<std::vector<long long>> basis;
  if(report.constraint_residual == 0 || !options.lattice_fallback || !internal::integer_kernel(integer_rows, p, basis))
    return;
  const Eigen::Index d = static_cast<Eigen::Index>(basis.size());
  Eigen::MatrixXd K(p, d);
  for(Eigen::Index j = 0; j < d; ++j)
    for(Eigen::Index i = 0; i < p; ++i)
      K(i, j) = static_cast<double>(basis[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)]);
  internal::Greedy_rounding lattice(K.transpose() * Q * K, K.transpose() * q);
  internal::Rounding_result second;
  rounding_options.cones_first = false;
  lattice.round(std::vector<std::uint8_t>(static_cast<std::size_t>(d), 0), rounding_options, second);
  std::vector<long> t(static_cast<std::size_t>(p), 0);
  for(Eigen::Index j = 0; j < d; ++j) {
    const long w = std::lround(lattice.solution()(j));
    for(Eigen::Index i = 0; i < p; ++i)
      t[static_cast<std::size_t>(i)] +=
          w * static_cast<long>(basis[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)]);
  }
  const long residual = closure_residual(integer_rows, t);
  if(residual != 0)
    return;
  s = t;
  report.constraint_residual = 0;
  report.lattice_rounding = true;
  rounded.steps += second.steps;
}

} // namespace

Error_code compute_seamless_map(const Surface& surface, const Corner_geometry& geometry, const Face_matchings& m,
                                const Param_options& options, Seamless_map& map, Error_detail* detail)
{
  const auto start = Clock::now();
  map = Seamless_map();
  if(const Error_code code = check_options(m, options, detail); code != Error_code::OK)
    return code;
  if(const Error_code code = check_corner_geometry(surface, geometry, 1e-9, detail); code != Error_code::OK)
    return code;
  if(const Error_code code = compute_cut_graph(surface, m, map.cut, detail); code != Error_code::OK)
    return code;
  internal::Param_system system;
  if(const Error_code code = internal::build_param_system(surface, m, map.cut, system, detail); code != Error_code::OK)
    return code;
  const internal::Param_charts charts(surface, geometry);
  map.n = m.n;
  map.scale = grid_scale(charts, m.n, options);
  Param_report& report = map.report;
  std::vector<std::uint8_t> kind, is_cone_unknown;
  std::vector<std::uint32_t> anchors;
  classify_unknowns(surface, m, system, kind, is_cone_unknown, anchors);
  const Partition partition = make_partition(kind);
  std::vector<double> stiffness(surface.number_of_faces(), 1.);
  Eigen::SparseMatrix<double> G;
  Eigen::VectorXd r;
  assemble_energy(surface, charts, map.cut, system, map.scale, stiffness, G, r);
  Split_system split;
  split_system(G, r, partition, anchors, split);
  std::vector<Eigen::VectorXd> rows;
  std::vector<std::vector<std::pair<Eigen::Index, int>>> integer_rows;
  if(!closure_rows(system, partition, rows, integer_rows))
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "internal inconsistency: a closure row involves a continuous unknown");
  report.seconds_setup = seconds_since(start);

  auto clock = Clock::now();
  internal::Param_spd_solver solver;
  if(!solver.factorize(split.yy))
    return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail,
                          "the factorization of the reduced energy failed");
  const double factorization_seconds = seconds_since(clock);
  Eigen::MatrixXd Q;
  Eigen::VectorXd q;
  reduce(split, solver, Q, q);
  report.seconds_solve = seconds_since(clock);
  report.seconds_factorization = factorization_seconds;

  clock = Clock::now();
  std::vector<std::uint8_t> is_cone(static_cast<std::size_t>(partition.integers), 0);
  for(std::size_t i = 0; i < kind.size(); ++i)
    if(kind[i] == INTEGER)
      is_cone[static_cast<std::size_t>(partition.index[i])] = is_cone_unknown[i];
  std::vector<long> s;
  Eigen::VectorXd relaxed;
  internal::Rounding_result rounded;
  round_integers(Q, q, rows, integer_rows, is_cone, options, s, relaxed, rounded, report);
  Eigen::VectorXd s_double(partition.integers);
  for(Eigen::Index i = 0; i < partition.integers; ++i)
    s_double(i) = static_cast<double>(s[static_cast<std::size_t>(i)]);
  report.seconds_rounding = seconds_since(clock);

  clock = Clock::now();
  const Eigen::VectorXd y_relaxed = solver.solve(split.by - split.ys * relaxed);
  report.relaxed_energy = energy_of(G, r, partition, y_relaxed, relaxed);
  Eigen::VectorXd y = solver.solve(split.by - split.ys * s_double);
  std::vector<std::int64_t> z;
  if(!quantize(partition, y, s, z))
    return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                          "the map is too large to quantize (|uv| > 2^20): lower the scale");
  const auto validity_clock = Clock::now();
  internal::finish_exact_map(surface, charts, m, system, z, map);
  report.seconds_validity = seconds_since(validity_clock);
  for(int iteration = 0; iteration < options.stiffening_iterations && report.flipped_triangles > 0; ++iteration) {
    for(std::uint32_t f = 0; f < surface.number_of_faces(); ++f) {
      const bool reversed = map.cut.section.is_reversed(f);
      const auto& a = map.corner_uv[3 * f];
      const auto& b = map.corner_uv[reversed ? 3 * f + 2 : 3 * f + 1];
      const auto& c = map.corner_uv[reversed ? 3 * f + 1 : 3 * f + 2];
      const double o = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
      if(!(o > 0.))
        stiffness[f] += 5.;
    }
    assemble_energy(surface, charts, map.cut, system, map.scale, stiffness, G, r);
    split_system(G, r, partition, anchors, split);
    if(!solver.factorize(split.yy))
      return internal::fail(Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM, detail,
                            "the factorization of the stiffened energy failed");
    y = solver.solve(split.by - split.ys * s_double);
    if(!quantize(partition, y, s, z))
      return internal::fail(Error_code::ERROR_INVALID_ARGUMENT, detail,
                            "the map is too large to quantize (|uv| > 2^20): lower the scale");
    const Param_report keep = report;
    internal::finish_exact_map(surface, charts, m, system, z, map);
    report.constraint_residual = keep.constraint_residual;
    report.stiffening_iterations = iteration + 1;
  }
  std::fill(stiffness.begin(), stiffness.end(), 1.);
  assemble_energy(surface, charts, map.cut, system, map.scale, stiffness, G, r);
  report.energy = energy_of(G, r, partition, y, s_double);
  report.seconds_solve += seconds_since(clock) - report.seconds_validity;

  report.n = m.n;
  report.scale = map.scale;
  report.faces = surface.number_of_faces();
  report.cones = map.cut.cones.size();
  report.cut_edges = map.cut.cut_edges.size();
  report.seam_edges = map.cut.seam_edges;
  report.reflection_transitions = map.cut.reflection_transitions;
  report.branches = system.branch_blocks;
  report.integer_variables = static_cast<std::size_t>(partition.integers);
  report.constraint_rows = rows.size();
  report.rounding_steps = rounded.steps;
  report.rounding_retries = rounded.retries;
  report.max_translation_fraction = rounded.max_fraction;
  report.seconds = seconds_since(start);
  return Error_code::OK;
}

} // namespace ReSy
