// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
#include "field/multilevel_start.h"

#include <algorithm>
#include <cmath>

namespace ReSy {
namespace internal {

namespace {

using Block = std::array<double, 4>; // row-major 2×2

/// the off-diagonal block A(2j.., 2i..) of a vertex j ≠ i in the columns of vertex i
struct Neighbour_block
{
  std::uint32_t j;
  Block a;
};

/// the off-diagonal blocks of the block column of vertex i, by increasing j
void column_blocks(const Sparse_matrix& full, Eigen::Index i, std::vector<Neighbour_block>& out)
{
  out.clear();
  for(int s = 0; s < 2; ++s) {
    std::size_t k = 0;
    for(Sparse_matrix::InnerIterator it(full, 2 * i + s); it; ++it) {
      const auto j = static_cast<std::uint32_t>(it.row() / 2);
      if(j == i)
        continue;
      while(k < out.size() && out[k].j < j)
        ++k;
      if(k == out.size() || out[k].j != j)
        out.insert(out.begin() + static_cast<std::ptrdiff_t>(k), Neighbour_block{j, Block{0., 0., 0., 0.}});
      out[k].a[2 * (it.row() % 2) + s] = it.value();
    }
  }
}

/// the orthogonal factor Q of the polar decomposition of −a (a = −wQ for an edge of weight w > 0,
/// u_j ≈ Q u_i) and its strength (the larger of the rotation and reflection parts)
Block transport_of(const Block& a, double& strength)
{
  const double p = -0.5 * (a[0] + a[3]), q = -0.5 * (a[2] - a[1]); // rotation-scaling part
  const double r = -0.5 * (a[0] - a[3]), s = -0.5 * (a[1] + a[2]); // reflection-scaling part
  const double rho = std::hypot(p, q), sigma = std::hypot(r, s);
  strength = std::max(rho, sigma);
  if(!(strength > 0.))
    return Block{1., 0., 0., 1.};
  if(rho >= sigma)
    return Block{p / rho, -q / rho, q / rho, p / rho};
  return Block{r / sigma, s / sigma, s / sigma, -r / sigma};
}

Block multiply(const Block& x, const Block& y)
{
  return Block{x[0] * y[0] + x[1] * y[2], x[0] * y[1] + x[1] * y[3], x[2] * y[0] + x[3] * y[2],
               x[2] * y[1] + x[3] * y[3]};
}

Block transposed(const Block& x) { return Block{x[0], x[2], x[1], x[3]}; }

constexpr double strong_fraction = 0.25;
/// strengths within this relative margin count as equal, and the smaller vertex index wins: on
/// regular meshes many edges tie, and rounding (of a scaled copy, say) must not decide the aggregates
constexpr double tie_margin = 1e-9;

/// a strong connection: at least the threshold, up to the tie margin
bool is_strong(double strength, double threshold) { return strength > 0. && strength >= threshold * (1. - tie_margin); }

} // namespace

Vertex_aggregation aggregate_vertices(const Sparse_matrix& full, const std::vector<Block_range>& ranges)
{
  constexpr std::uint32_t invalid = Vertex_aggregation::invalid;
  const auto n = static_cast<std::size_t>(full.rows() / 2);
  Vertex_aggregation g;
  g.aggregate.assign(n, invalid);
  g.transport.assign(n, Block{1., 0., 0., 1.});
  std::vector<std::uint8_t> in_blocks(n, 0), root_pass(n, 0);
  for(const Block_range& r : ranges)
    std::fill(in_blocks.begin() + r.begin / 2, in_blocks.begin() + (r.begin + r.size) / 2, std::uint8_t(1));
  std::vector<Neighbour_block> blocks;
  std::vector<double> strength;
  std::vector<Block> transport;
  const auto neighbours = [&](std::uint32_t i) {
    column_blocks(full, i, blocks);
    strength.resize(blocks.size());
    transport.resize(blocks.size());
    double strongest = 0.;
    for(std::size_t k = 0; k < blocks.size(); ++k) {
      transport[k] = transport_of(blocks[k].a, strength[k]);
      if(!in_blocks[blocks[k].j])
        strength[k] = 0.;
      strongest = std::max(strongest, strength[k]);
    }
    return strong_fraction * strongest;
  };
  // Pass 1: a vertex whose strong neighbours are all free starts an aggregate with them.
  for(const Block_range& r : ranges) {
    const auto first = g.count;
    for(auto i = static_cast<std::uint32_t>(r.begin / 2); i < (r.begin + r.size) / 2; ++i) {
      if(g.aggregate[i] != invalid)
        continue;
      const double threshold = neighbours(i);
      bool free = true;
      for(std::size_t k = 0; k < blocks.size() && free; ++k)
        free = !is_strong(strength[k], threshold) || g.aggregate[blocks[k].j] == invalid;
      if(!free)
        continue;
      const std::uint32_t a = g.count++;
      g.aggregate[i] = a;
      root_pass[i] = 1;
      for(std::size_t k = 0; k < blocks.size(); ++k)
        if(is_strong(strength[k], threshold)) {
          g.aggregate[blocks[k].j] = a;
          g.transport[blocks[k].j] = transport[k];
          root_pass[blocks[k].j] = 1;
        }
    }
    g.ranges.push_back({2 * static_cast<Eigen::Index>(first), 2 * static_cast<Eigen::Index>(g.count - first)});
  }
  // Pass 2: the others join the aggregate of their strongest neighbour of pass 1 (x_i = Qᵀ x_j).
  for(const Block_range& r : ranges)
    for(auto i = static_cast<std::uint32_t>(r.begin / 2); i < (r.begin + r.size) / 2; ++i) {
      if(g.aggregate[i] != invalid)
        continue;
      neighbours(i);
      std::size_t best = blocks.size();
      for(std::size_t k = 0; k < blocks.size(); ++k)
        // by increasing index j: a tie keeps the smaller
        if(root_pass[blocks[k].j] && strength[k] > 0. &&
           (best == blocks.size() || strength[k] > strength[best] * (1. + tie_margin)))
          best = k;
      // none cannot happen: pass 1 left i because a strong neighbour was taken
      if(best == blocks.size())
        return Vertex_aggregation();
      const std::uint32_t j = blocks[best].j;
      g.aggregate[i] = g.aggregate[j];
      g.transport[i] = multiply(transposed(transport[best]), g.transport[j]);
    }
  return g;
}

Sparse_matrix prolongation(const Vertex_aggregation& aggregation, Eigen::Index rows)
{
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(4 * aggregation.aggregate.size());
  for(std::size_t v = 0; v < aggregation.aggregate.size(); ++v) {
    const std::uint32_t a = aggregation.aggregate[v];
    if(a == Vertex_aggregation::invalid)
      continue;
    const Block& t = aggregation.transport[v];
    for(int r = 0; r < 2; ++r)
      for(int s = 0; s < 2; ++s)
        triplets.emplace_back(static_cast<Eigen::Index>(2 * v + r), static_cast<Eigen::Index>(2 * a + s), t[2 * r + s]);
  }
  Sparse_matrix P(rows, 2 * static_cast<Eigen::Index>(aggregation.count));
  P.setFromTriplets(triplets.begin(), triplets.end());
  return P;
}

Eigen::Index block_vertices(const std::vector<Block_range>& ranges)
{
  Eigen::Index vertices = 0;
  for(const Block_range& r : ranges)
    vertices += r.size / 2;
  return vertices;
}

Sparse_matrix galerkin_operator(const Sparse_matrix& full, const Vertex_aggregation& aggregation)
{
  constexpr std::uint32_t invalid = Vertex_aggregation::invalid;
  const std::uint32_t count = aggregation.count;
  // The vertices of every aggregate (a counting sort).
  std::vector<std::uint32_t> first(count + 1, 0), members(aggregation.aggregate.size());
  for(const std::uint32_t a : aggregation.aggregate)
    if(a != invalid)
      ++first[a + 1];
  for(std::uint32_t a = 0; a < count; ++a)
    first[a + 1] += first[a];
  std::vector<std::uint32_t> next(first.begin(), first.end() - 1);
  for(std::size_t v = 0; v < aggregation.aggregate.size(); ++v)
    if(aggregation.aggregate[v] != invalid)
      members[next[aggregation.aggregate[v]]++] = static_cast<std::uint32_t>(v);
  // Block column b of PᵀAP: Σ over w in b and every entry A(2v+r, 2w+s) of T_v(r,·)ᵀ A T_w(s,·),
  // summed per row aggregate a in a sparse accumulator (no product matrix in between).
  std::vector<Block> sum(count);
  std::vector<std::uint32_t> seen(count, invalid), rows;
  std::vector<int> outer(2 * static_cast<std::size_t>(count) + 1, 0), inner;
  std::vector<double> values;
  for(std::uint32_t b = 0; b < count; ++b) {
    rows.clear();
    for(std::uint32_t k = first[b]; k < first[b + 1]; ++k) {
      const std::uint32_t w = members[k];
      const Block& tw = aggregation.transport[w];
      for(int s = 0; s < 2; ++s)
        for(Sparse_matrix::InnerIterator it(full, 2 * static_cast<Eigen::Index>(w) + s); it; ++it) {
          const auto v = static_cast<std::uint32_t>(it.row() / 2);
          const std::uint32_t a = aggregation.aggregate[v];
          if(a == invalid)
            continue;
          if(seen[a] != b) {
            seen[a] = b;
            sum[a] = Block{0., 0., 0., 0.};
            rows.push_back(a);
          }
          const Block& tv = aggregation.transport[v];
          const int r = static_cast<int>(it.row() % 2);
          for(int alpha = 0; alpha < 2; ++alpha)
            for(int beta = 0; beta < 2; ++beta)
              sum[a][2 * alpha + beta] += tv[2 * r + alpha] * it.value() * tw[2 * s + beta];
        }
    }
    std::sort(rows.begin(), rows.end());
    for(int beta = 0; beta < 2; ++beta) {
      for(const std::uint32_t a : rows)
        for(int alpha = 0; alpha < 2; ++alpha) {
          inner.push_back(static_cast<int>(2 * a + alpha));
          values.push_back(sum[a][2 * alpha + beta]);
        }
      outer[2 * b + beta + 1] = static_cast<int>(inner.size());
    }
  }
  const auto n = 2 * static_cast<Eigen::Index>(count);
  return Eigen::Map<const Sparse_matrix>(n, n, static_cast<Eigen::Index>(values.size()), outer.data(), inner.data(),
                                         values.data());
}

namespace {

/// one coarse level: its operators and the prolongation from it to the next finer level
struct Coarse_level
{
  Sparse_matrix full, P;
  Eigen::VectorXd mass;
  std::vector<Block_range> ranges;
};

/// the Galerkin level below (`full`, `mass`, `ranges`); false when the aggregation does not coarsen
bool coarsen(const Sparse_matrix& full, const Eigen::VectorXd& mass, const std::vector<Block_range>& ranges,
             Coarse_level& level)
{
  const Vertex_aggregation g = aggregate_vertices(full, ranges);
  if(g.count == 0 || 3 * static_cast<Eigen::Index>(g.count) > 2 * block_vertices(ranges))
    return false;
  level.P = prolongation(g, full.rows());
  level.full = galerkin_operator(full, g);
  level.mass = Eigen::VectorXd::Zero(level.full.rows());
  for(std::size_t v = 0; v < g.aggregate.size(); ++v)
    if(g.aggregate[v] != Vertex_aggregation::invalid) {
      const double m = 0.5 * (mass[2 * v] + mass[2 * v + 1]);
      level.mass[2 * g.aggregate[v]] += m;
      level.mass[2 * g.aggregate[v] + 1] += m;
    }
  level.ranges = g.ranges;
  return true;
}

/// `steps` damped Jacobi sweeps x ← x − ω D⁻¹ (A x − ρ M x) on the eigen-equation of every column x
/// of X, ρ = xᵀAx / xᵀMx per block (θ + ε): smooths the jumps that a piecewise prolongation leaves
void smooth(const Sparse_matrix& full, const Eigen::VectorXd& mass, const std::vector<Block_range>& ranges, int steps,
            Eigen::MatrixXd& X)
{
  constexpr double omega = 2. / 3.;
  const Eigen::VectorXd inverse_diagonal = full.diagonal().cwiseInverse();
  for(int step = 0; step < steps; ++step) {
    const Eigen::MatrixXd AX = full * X;
    for(Eigen::Index c = 0; c < X.cols(); ++c)
      for(const Block_range& r : ranges) {
        const auto x = X.col(c).segment(r.begin, r.size);
        const auto ax = AX.col(c).segment(r.begin, r.size);
        const auto m = mass.segment(r.begin, r.size);
        const double mx = x.cwiseAbs2().dot(m);
        if(!(mx > 0.))
          continue;
        const double theta_shifted = x.dot(ax) / mx; // θ + ε
        X.col(c).segment(r.begin, r.size) -=
            omega * inverse_diagonal.segment(r.begin, r.size).cwiseProduct(ax - theta_shifted * m.cwiseProduct(x));
      }
  }
}

} // namespace

Error_code multilevel_start(const Sparse_matrix& full, const Eigen::VectorXd& mass, double shift,
                            const std::vector<Block_range>& ranges, const Multilevel_options& options,
                            Eigen::MatrixXd& start, Multilevel_report& report, Error_detail* detail)
{
  start.resize(0, 0);
  report = Multilevel_report();
  std::vector<Coarse_level> levels;
  while(block_vertices(levels.empty() ? ranges : levels.back().ranges) > options.coarsest_vertices) {
    Coarse_level level;
    const bool coarser = levels.empty() ? coarsen(full, mass, ranges, level)
                                        : coarsen(levels.back().full, levels.back().mass, levels.back().ranges, level);
    if(!coarser)
      break;
    levels.push_back(std::move(level));
  }
  if(levels.empty())
    return Error_code::OK;
  // The smallest eigenvectors of the coarsest level (a block of them), then up level by level.
  const Coarse_level& coarsest = levels.back();
  const Sparse_matrix lower = coarsest.full.triangularView<Eigen::Lower>();
  Linear_solver solver(lower, true);
  if(!solver.prepare())
    return Error_code::OK; // no start: the fine level starts from random vectors
  Eigensolver_options eigen;
  eigen.tolerance = options.tolerance;
  eigen.max_iterations = options.max_iterations;
  eigen.seed = options.seed;
  eigen.block_size = std::max(1, options.start_vectors);
  Eigensolver_result result;
  if(const Error_code code =
         smallest_eigenvectors(solver, coarsest.mass, shift, coarsest.ranges, eigen, result, detail);
     code != Error_code::OK)
    return code;
  report.coarsest_iterations = result.iterations;
  Eigen::MatrixXd x = std::move(result.vectors);
  for(std::size_t k = levels.size(); k-- > 0;) {
    x = levels[k].P * x;
    if(k > 0)
      smooth(levels[k - 1].full, levels[k - 1].mass, levels[k - 1].ranges, options.smoothing_steps, x);
    report.vertices.insert(report.vertices.begin(), levels[k].full.rows() / 2);
  }
  report.levels = static_cast<int>(levels.size());
  start = std::move(x);
  return Error_code::OK;
}

} // namespace internal
} // namespace ReSy
