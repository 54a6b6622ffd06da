// Copyright (c) 2026 ReSy developers. All rights reserved.
// SPDX-License-Identifier: MIT
// Reducing a field's singularities by cancelling close pairs and zero-sum clusters (noise).
#include "topology/edit_singularities_internal.h"

#include <algorithm>
#include <cmath>

namespace ReSy {

using namespace internal::edit;

Error_code reduce_singularities(const Reflection_field& field, const Reduction_options& options,
                                Reflection_field& result, Reduction_report& report)
{
  const auto start = Clock::now();
  report = Reduction_report();
  if(field.is_empty() || !(options.max_distance >= 0.) || !std::isfinite(options.max_distance) ||
     options.edit.initial_rings < 0 || options.edit.max_rings < options.edit.initial_rings)
    return Error_code::ERROR_INVALID_ARGUMENT;
  const Field_surface& surface = field.surface();
  report.max_distance = options.max_distance > 0. ? options.max_distance : 4. * surface.mean_edge_length();
  result = field;
  Edit_context context(result);
  report.singularities_before = context.singularities.singularities.size();
  report.numerator_sum_before = context.singularities.numerator_sum;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> refused; // face pairs, smaller first
  const std::vector<std::uint8_t> open(surface.number_of_faces(), 0);
  std::unordered_map<std::uint32_t, double> distance;
  std::unordered_map<std::uint32_t, std::uint32_t> previous;
  bool progress = true;
  while(progress && report.cancellations < options.max_cancellations) {
    progress = false;
    // Candidate pairs: opposite numerators within the distance along the dual graph.
    struct Pair
    {
      double distance;
      std::uint32_t a, b;
    };
    std::vector<Pair> pairs;
    const auto& numerators = context.singularities.face_numerators;
    for(const Singularity& s : context.singularities.singularities) {
      dual_distances(context.charts, context.centroids, s.face, invalid, open, report.max_distance, distance, previous);
      for(const auto& [g, d] : distance)
        if(d <= report.max_distance && g > s.face && numerators[g] == -s.index_numerator &&
           std::find(refused.begin(), refused.end(), std::make_pair(s.face, g)) == refused.end())
          pairs.push_back({d, s.face, g});
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
      return x.distance < y.distance ||
             (x.distance == y.distance && std::make_pair(x.a, x.b) < std::make_pair(y.a, y.b));
    });
    for(const Pair& p : pairs) {
      if(report.cancellations >= options.max_cancellations)
        break;
      // An earlier cancellation of this pass may have changed them.
      const auto& now = context.singularities.face_numerators;
      if(now[p.a] == 0 || now[p.a] != -now[p.b])
        continue;
      Reflection_field next;
      Edit_report edit;
      // Noise comes in clusters: a region may hold several singularities if they sum to zero.
      if(const Error_code code = cancel_in_context(context, p.a, p.b, options.edit, true, next, edit);
         code != Error_code::OK)
        return code;
      if(edit.success) {
        result = std::move(next);
        context.rebind(result);
        ++report.cancellations;
        progress = true;
      } else {
        refused.emplace_back(p.a, p.b);
        ++report.refused_pairs;
      }
    }
  }
  report.singularities_after = context.singularities.singularities.size();
  report.numerator_sum_after = context.singularities.numerator_sum;
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return Error_code::OK;
}

} // namespace ReSy
