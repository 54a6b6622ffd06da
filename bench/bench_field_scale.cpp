// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Fields at scale (issue 19): the smoothest 4-field on the torus and the figure-8 Klein bottle of
// `resy generate` at 50k, 200k and 1M faces (4R² faces for resolution R), stage by stage (read,
// surface, assembly, ordering, factorization, iterations, singularities), with the peak memory of
// each run (one child process per size) and the growth exponent of each stage from the smallest
// to the largest size; beside it one plain Eigen SimplicialLDLT and one CHOLMOD factorization and
// solve of the same matrix L + εM. Times are CPU seconds of the process (all threads: run with
// OPENBLAS_NUM_THREADS=1 for one thread), fairer than wall time on a shared machine. Usage:
//   bench_field_scale [--resolutions 112,224,500] [--shapes torus,klein-figure8] [--no-ldlt-above F]
//                     [--tolerance T] [--block-size B] [--multilevel V] [--designed]
#include <ReSy/IO/read_triangle_soup.h>
#include <ReSy/IO/write_triangle_soup.h>
#include <ReSy/field/Field_surface.h>
#include <ReSy/field/singularities.h>
#include <ReSy/field/solve_reflection_field.h>
#include <ReSy/shapes/generate_shape.h>
#include <ReSy/surface/Surface.h>

#include "bench_support.h"

#include "field/connection_system.h"
#include "field/linear_solver.h"

#include <Eigen/SparseCholesky>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

/// CPU seconds of this process (all threads): on a shared machine a fairer measure than wall time
double cpu_now()
{
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

const char* stage_names[] = {"read",          "surface", "assembly", "ordering", "factorization", "iterations",
                             "singularities", "total",   "designed", "ldlt",     "cholmod"};
constexpr int stage_count = sizeof(stage_names) / sizeof(stage_names[0]);

struct Options
{
  std::vector<int> resolutions{112, 224, 500};
  std::vector<std::string> shapes{"torus", "klein-figure8"};
  std::size_t ldlt_limit = 300000; // faces above which the plain SimplicialLDLT is skipped (minutes, GBs)
  double tolerance = 0.;           // 0: the library default
  int block_size = 1;
  long multilevel = -1; // Field_options::multilevel_vertices (negative: the library default)
  bool designed = false;
};

/// one (shape, resolution) in this process; writes the stage CPU seconds to `seconds` (negative:
/// skipped; "ordering" is the wall-time share of the factorization's CPU seconds)
int run_one(const Options& o, const std::string& shape, int resolution, double* seconds, std::FILE* log)
{
  for(int s = 0; s < stage_count; ++s)
    seconds[s] = -1.;
  ReSy::Triangle_soup generated;
  ReSy::Shape_info info;
  ReSy::Shape_options shape_options;
  shape_options.resolution = resolution;
  if(ReSy::generate_shape(shape, generated, info, shape_options) != ReSy::Error_code::OK)
    return 1;
  const std::string path =
      (std::filesystem::temp_directory_path() / ("bench_field_scale_" + std::to_string(getpid()) + ".off")).string();
  if(ReSy::write_triangle_soup(path, generated) != ReSy::Error_code::OK)
    return 1;
  generated = ReSy::Triangle_soup();
  double c = cpu_now();
  ReSy::Triangle_soup soup;
  ReSy::Read_report read_report;
  const ReSy::Error_code read = ReSy::read_triangle_soup(path, soup, read_report);
  seconds[0] = cpu_now() - c;
  std::remove(path.c_str());
  if(read != ReSy::Error_code::OK)
    return 1;
  const std::size_t faces = soup.triangles.size();
  c = cpu_now();
  std::shared_ptr<const ReSy::Surface> surface;
  std::shared_ptr<const ReSy::Field_surface> field_surface;
  if(ReSy::make_surface(std::move(soup), surface) != ReSy::Error_code::OK ||
     ReSy::make_field_surface(surface, field_surface) != ReSy::Error_code::OK)
    return 1;
  seconds[1] = cpu_now() - c;
  ReSy::Field_options options;
  if(o.tolerance > 0.)
    options.tolerance = o.tolerance;
  options.max_iterations = 5000;
  options.block_size = o.block_size;
  if(o.multilevel >= 0)
    options.multilevel_vertices = static_cast<std::size_t>(o.multilevel);
  ReSy::Reflection_field field;
  ReSy::Field_report report;
  // CPU seconds at the end of each stage, from the progress callback
  double cpu_assembly = 0., cpu_factorization = 0.;
  options.progress = [&](const ReSy::Field_progress& p) {
    if(std::string(p.stage) == "assembly")
      cpu_assembly = cpu_now();
    else if(std::string(p.stage) == "factorization")
      cpu_factorization = cpu_now();
  };
  c = cpu_now();
  if(ReSy::compute_smoothest_field(field_surface, options, field, report) != ReSy::Error_code::OK)
    return 1;
  const double cpu_end = cpu_now();
  options.progress = nullptr;
  seconds[2] = cpu_assembly - c;
  const double factorization = cpu_factorization - cpu_assembly;
  const double ordering_share =
      report.seconds_factorization > 0. ? report.seconds_ordering / report.seconds_factorization : 0.;
  seconds[3] = ordering_share * factorization;
  seconds[4] = (1. - ordering_share) * factorization;
  seconds[5] = cpu_end - cpu_factorization;
  c = cpu_now();
  ReSy::Singularity_report singularities;
  ReSy_bench::require_ok(ReSy::compute_singularities(field, singularities), "the singularities");
  seconds[6] = cpu_now() - c;
  seconds[7] = seconds[0] + seconds[1] + (cpu_end - (cpu_assembly - seconds[2])) + seconds[6];
  std::fprintf(log,
               "  %s R=%d: %zu faces, lambda %.10g, %d iterations (%d coarse levels, %.3f s), residual %.2g%s, %zu "
               "singular triangles\n",
               shape.c_str(), resolution, faces, report.eigenvalue, report.iterations, report.coarse_levels,
               report.seconds_coarse_start, report.residual, report.converged ? "" : " NOT converged",
               singularities.singularities.size());
  if(o.designed) {
    const auto F = static_cast<std::uint32_t>(faces);
    const std::vector<ReSy::Design_element> elements = {
        ReSy::Design_element::singular(ReSy::Surface_location::in_face(F / 7, {0.3, 0.3, 0.4}), 1),
        ReSy::Design_element::singular(ReSy::Surface_location::in_face((3 * F) / 7, {0.3, 0.3, 0.4}), -1),
        ReSy::Design_element::regular(ReSy::Surface_location::in_face((5 * F) / 7, {0.3, 0.3, 0.4}), {0., 0., 1.})};
    c = cpu_now();
    ReSy_bench::require_ok(ReSy::compute_designed_field(field_surface, elements, options, field, report),
                           "the designed field");
    seconds[8] = cpu_now() - c;
  }
  // The same matrix A = L + εM, solved once by a plain SimplicialLDLT and once by CHOLMOD.
  {
    std::vector<std::uint8_t> all(field_surface->number_of_vertices());
    for(std::uint32_t v = 0; v < all.size(); ++v)
      all[v] = field_surface->is_used_vertex(v);
    const auto free = ReSy::internal::number_free_vertices(all);
    std::vector<double> diagonal(all.size(), 0.);
    for(std::uint32_t v = 0; v < all.size(); ++v)
      if(all[v])
        diagonal[v] = report.shift * field_surface->vertex_mass(v);
    ReSy::internal::Split_system system;
    ReSy::internal::assemble_connection_system(*field_surface, 4, options.weights, free, {}, diagonal, system);
    const Eigen::VectorXd b = Eigen::VectorXd::Ones(system.lower.rows());
    field = ReSy::Reflection_field();
    field_surface.reset();
    surface.reset();
    if(faces <= o.ldlt_limit) {
      c = cpu_now();
      Eigen::SimplicialLDLT<ReSy::internal::Sparse_matrix> ldlt(system.lower);
      const Eigen::VectorXd x = ldlt.solve(b);
      seconds[9] = cpu_now() - c;
      if(!x.allFinite())
        std::fprintf(log, "  plain LDLT failed\n");
    }
    if(ReSy::internal::Sparse_cholesky::has_cholmod()) {
      c = cpu_now();
      ReSy::internal::Sparse_cholesky cholesky;
      Eigen::MatrixXd X;
      if(!cholesky.factorize(system.lower) || !cholesky.solve(b, X))
        std::fprintf(log, "  CHOLMOD failed\n");
      seconds[10] = cpu_now() - c;
      std::fprintf(log, "  %s R=%d: the same matrix once by %s\n", shape.c_str(), resolution, cholesky.name().c_str());
    }
  }
  return 0;
}

std::vector<std::string> split(const std::string& s)
{
  std::vector<std::string> out;
  std::stringstream in(s);
  for(std::string item; std::getline(in, item, ',');)
    out.push_back(item);
  return out;
}

double load_average()
{
  double load = -1.;
  if(std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if(std::fscanf(f, "%lf", &load) != 1)
      load = -1.;
    std::fclose(f);
  }
  return load;
}

} // namespace

int main(int argc, char** argv)
{
  Options o;
  for(int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    const bool has_value = a + 1 < argc;
    if(arg == "--resolutions" && has_value) {
      o.resolutions.clear();
      for(const auto& r : split(argv[++a]))
        o.resolutions.push_back(std::atoi(r.c_str()));
    } else if(arg == "--shapes" && has_value)
      o.shapes = split(argv[++a]);
    else if(arg == "--no-ldlt-above" && has_value)
      o.ldlt_limit = static_cast<std::size_t>(std::atof(argv[++a]));
    else if(arg == "--tolerance" && has_value)
      o.tolerance = std::atof(argv[++a]);
    else if(arg == "--block-size" && has_value)
      o.block_size = std::atoi(argv[++a]);
    else if(arg == "--multilevel" && has_value)
      o.multilevel = std::atol(argv[++a]);
    else if(arg == "--designed")
      o.designed = true;
    else {
      std::fprintf(stderr,
                   "usage: %s [--resolutions R,...] [--shapes S,...] [--no-ldlt-above F] [--tolerance T] [--block-size "
                   "B] [--multilevel V] [--designed]\n",
                   argv[0]);
      return 2;
    }
  }
  std::printf("# CPU seconds per stage and peak MB per run (one child process each); load average at its start\n");
  std::printf("%-14s %8s %5s", "shape", "faces", "load");
  for(int s = 0; s < stage_count; ++s)
    std::printf(" %9s", stage_names[s]);
  std::printf(" %8s %8s\n", "cpu_s", "peak_MB");
  std::fflush(stdout);
  for(const std::string& shape : o.shapes) {
    std::vector<std::pair<double, std::vector<double>>> rows; // faces, seconds
    for(int resolution : o.resolutions) {
      const double load = load_average();
      int pipe_fd[2];
      if(pipe(pipe_fd) != 0)
        return 1;
      const pid_t child = fork();
      if(child == 0) {
        close(pipe_fd[0]);
        double seconds[stage_count];
        const int code = run_one(o, shape, resolution, seconds, stderr);
        if(write(pipe_fd[1], seconds, sizeof(seconds)) != static_cast<ssize_t>(sizeof(seconds)))
          _exit(1);
        _exit(code);
      }
      close(pipe_fd[1]);
      std::vector<double> seconds(stage_count, -1.);
      const ssize_t got = read(pipe_fd[0], seconds.data(), sizeof(double) * stage_count);
      close(pipe_fd[0]);
      int status = 0;
      rusage usage{};
      wait4(child, &status, 0, &usage);
      const double faces = 4. * resolution * resolution;
      std::printf("%-14s %8.0f %5.2f", shape.c_str(), faces, load);
      if(got != static_cast<ssize_t>(sizeof(double) * stage_count) || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::printf(" FAILED\n");
        continue;
      }
      for(double s : seconds)
        s < 0. ? std::printf(" %9s", "-") : std::printf(" %9.3f", s);
      const double cpu =
          usage.ru_utime.tv_sec + usage.ru_stime.tv_sec + 1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
      std::printf(" %8.2f %8.0f\n", cpu, usage.ru_maxrss / 1024.);
      std::fflush(stdout);
      rows.emplace_back(faces, seconds);
    }
    if(rows.size() >= 2) {
      const auto& a = rows.front();
      const auto& b = rows.back();
      std::printf("%-14s %8s %5s", shape.c_str(), "exponent", "");
      for(int s = 0; s < stage_count; ++s) {
        if(a.second[s] > 0. && b.second[s] > 0.)
          std::printf(" %9.2f", std::log(b.second[s] / a.second[s]) / std::log(b.first / a.first));
        else
          std::printf(" %9s", "-");
      }
      std::printf("\n");
      std::fflush(stdout);
    }
  }
  return 0;
}
