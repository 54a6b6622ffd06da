// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// The cancellation of a pair of singularities, and what every edit shares.
#include "topology/edit_singularities_internal.h"

#include <CGAL/assertions.h>

#include <algorithm>
#include <cmath>

namespace ReSy {
namespace internal {
namespace edit {

std::string fraction(long k, int n) { return std::to_string(k) + "/" + std::to_string(n); }

Edit_context::Edit_context(const Reflection_field& f)
  : field(&f)
  , surface(f.surface())
  , charts(f.surface())
{
  // Edit_context is built on non-empty fields only (checked by every caller): the one failure.
  [[maybe_unused]] const Error_code code = compute_singularities(f, singularities);
  CGAL_assertion(code == Error_code::OK);
  centroids.resize(surface.number_of_faces());
  for(std::uint32_t g = 0; g < surface.number_of_faces(); ++g)
    centroids[g] = centroid(surface, g);
}

void Edit_context::rebind(const Reflection_field& f)
{
  field = &f;
  [[maybe_unused]] const Error_code code = compute_singularities(f, singularities);
  CGAL_assertion(code == Error_code::OK);
}

Error_code grow_and_try(const Edit_context& context, const std::vector<std::uint32_t>& path,
                        const std::vector<std::uint32_t>& own_faces, const Edit_options& options, bool clusters,
                        Edit_report& report,
                        const std::function<Error_code(const std::vector<std::uint8_t>&, bool&)>& attempt)
{
  const auto& numerators = context.singularities.face_numerators;
  for(int rings = std::max(0, options.initial_rings); rings <= options.max_rings; ++rings) {
    report.rings = rings;
    const std::vector<std::uint8_t> in = dilate(context.surface, path, rings);
    report.region_faces = members(in);
    long sum = 0;
    std::uint32_t foreign = invalid;
    for(std::uint32_t f : report.region_faces) {
      sum += numerators[f];
      if(numerators[f] != 0 && foreign == invalid &&
         std::find(own_faces.begin(), own_faces.end(), f) == own_faces.end())
        foreign = f;
    }
    if(foreign != invalid && !clusters) {
      report.reason = "another singularity (triangle " + std::to_string(foreign) + ", index " +
                      fraction(numerators[foreign], context.field->symmetry()) + ") lies within " +
                      std::to_string(rings) + " rings of the path; a region around the path would contain it";
      return Error_code::OK;
    }
    if(clusters && sum != 0) {
      report.reason = "the indices in the region of " + std::to_string(rings) + " rings do not sum to zero";
      continue;
    }
    const Region_topology topology = region_topology(context.surface, report.region_faces);
    if(!topology.is_disk()) {
      report.reason = "the region of " + std::to_string(rings) + " rings is not a disk (chi " +
                      std::to_string(topology.euler_characteristic) + ", " + std::to_string(topology.boundary_loops) +
                      " boundary loops" + (topology.manifold_boundary ? "" : ", pinched boundary") + ")";
      continue;
    }
    bool done = false;
    if(const Error_code code = attempt(in, done); code != Error_code::OK)
      return code;
    if(done) {
      report.success = true;
      return Error_code::OK;
    }
  }
  return Error_code::OK;
}

Error_code cancel_in_context(const Edit_context& context, std::uint32_t a, std::uint32_t b, const Edit_options& options,
                             bool clusters, Reflection_field& result, Edit_report& report)
{
  const Reflection_field& field = *context.field;
  std::vector<std::uint8_t> blocked(field.surface().number_of_faces(), 0);
  if(!clusters)
    for(const Singularity& s : context.singularities.singularities)
      blocked[s.face] = s.face != a && s.face != b;
  const std::vector<std::uint32_t> path = dual_path(context.charts, context.centroids, a, b, blocked);
  if(path.empty()) {
    report.reason = "no path of triangles joins the two singularities without passing another one";
    return Error_code::OK;
  }
  report.reason = "a singularity remained in the region after " + std::to_string(options.max_rings) + " rings";
  return grow_and_try(
      context, path, {a, b}, options, clusters, report, [&](const std::vector<std::uint8_t>& in, bool& done) {
        std::vector<std::uint8_t> free;
        Reflection_field candidate;
        std::string why;
        const std::unordered_map<std::uint32_t, int> none;
        const Region_request request{in, report.region_faces, none, invalid, {}, options.weights};
        if(const Error_code e = resolve_region(field, context.singularities, request, free, candidate, why);
           e != Error_code::OK)
          return e;
        report.free_vertices = static_cast<std::size_t>(std::count(free.begin(), free.end(), 1));
        auto clean = [&](const Reflection_field& x) {
          if(x.is_empty())
            return false;
          Singularity_report after;
          if(compute_singularities(x, after) != Error_code::OK)
            return false;
          for(std::uint32_t f : report.region_faces)
            if(after.face_numerators[f] != 0)
              return false;
          return true;
        };
        if(!clean(candidate)) {
          // Where the lifted angles turn too fast (by more than π/N across an edge), the linear
          // harmonic extension of the representatives sometimes does better (noise clusters).
          std::vector<std::complex<double>> values = field.representatives();
          if(const Error_code e = solve_dirichlet(field.surface(), field.symmetry(), options.weights, free, values);
             e != Error_code::OK)
            return e;
          candidate = Reflection_field(field.surface_pointer(), field.symmetry(), std::move(values));
          if(!clean(candidate)) {
            report.reason = why.empty() ? "singular triangles remained in the region after " +
                                              std::to_string(options.max_rings) + " rings"
                                        : why + " (" + std::to_string(report.rings) + " rings)";
            return Error_code::OK;
          }
        }
        result = std::move(candidate);
        report.reason = "cancelled in a disk of " + std::to_string(report.region_faces.size()) + " triangles (" +
                        std::to_string(report.rings) + " rings)";
        done = true;
        return Error_code::OK;
      });
}

void finish(const Reflection_field& result, Edit_report& report, Clock::time_point start)
{
  Singularity_report after;
  [[maybe_unused]] const Error_code code = compute_singularities(result, after); // result is not empty
  CGAL_assertion(code == Error_code::OK);
  report.singularities_after = after.singularities.size();
  report.numerator_sum_after = after.numerator_sum;
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
}

} // namespace edit
} // namespace internal

using namespace internal::edit;

Error_code cancel_singularity_pair(const Reflection_field& field, std::size_t first, std::size_t second,
                                   const Edit_options& options, Reflection_field& result, Edit_report& report)
{
  const auto start = Clock::now();
  report = Edit_report();
  if(field.is_empty())
    return Error_code::ERROR_INVALID_ARGUMENT;
  result = field;
  const Edit_context context(field);
  const auto& list = context.singularities.singularities;
  const int n = field.symmetry();
  report.singularities_before = report.singularities_after = list.size();
  report.numerator_sum_before = report.numerator_sum_after = context.singularities.numerator_sum;
  if(first >= list.size() || second >= list.size() || first == second) {
    report.reason =
        "the field has " + std::to_string(list.size()) + " singularities; give two different indices below that";
    return Error_code::ERROR_INVALID_ARGUMENT;
  }
  const Singularity& a = list[first];
  const Singularity& b = list[second];
  if(a.index_numerator + b.index_numerator != 0) {
    report.reason = "indices " + fraction(a.index_numerator, n) + " and " + fraction(b.index_numerator, n) +
                    " do not cancel (their sum must be 0)";
    return Error_code::ERROR_INVALID_ARGUMENT;
  }
  if(options.initial_rings < 0 || options.max_rings < options.initial_rings) {
    report.reason = "the rings must satisfy 0 <= initial_rings <= max_rings";
    return Error_code::ERROR_INVALID_ARGUMENT;
  }
  const Error_code code = cancel_in_context(context, a.face, b.face, options, false, result, report);
  finish(result, report, start);
  return code;
}

} // namespace ReSy
