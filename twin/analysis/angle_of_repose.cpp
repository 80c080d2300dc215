#include "twin/analysis/angle_of_repose.h"

#include <algorithm>
#include <cmath>

namespace seedtwin::analysis {

AngleOfRepose angleOfRepose(const std::vector<HeapSurfacePoint>& seed_tops,
                            const HeapProfileSettings& settings) {
  AngleOfRepose result;
  double farthest = -1.0;
  for (const HeapSurfacePoint& top : seed_tops)
    if (top.distance >= 0.0)
      farthest = std::max(farthest, top.distance);
  if (farthest < 0.0)
    return result; // nothing flowed out
  const int bins = static_cast<int>(std::floor(farthest / settings.bin_width)) + 1;
  std::vector<double> highest(static_cast<size_t>(bins), 0.0);
  for (const HeapSurfacePoint& top : seed_tops) {
    if (top.distance < 0.0)
      continue;
    const auto bin = static_cast<size_t>(std::floor(top.distance / settings.bin_width));
    highest[bin] = std::max(highest[bin], top.height);
  }
  for (int bin = 0; bin < bins; ++bin)
    result.profile.push_back({(bin + 0.5) * settings.bin_width, highest[static_cast<size_t>(bin)]});
  if (result.profile.empty())
    return result;
  auto outflow = result.profile.begin();
  while (outflow != result.profile.end() && outflow->distance < settings.outflow_start)
    ++outflow;
  if (outflow == result.profile.end())
    return result; // nothing beyond the opening
  const auto peak = std::max_element(
      outflow, result.profile.end(),
      [](const HeapSurfacePoint& a, const HeapSurfacePoint& b) { return a.height < b.height; });
  result.peak_height = peak->height;
  if (result.peak_height <= 0.0)
    return result;
  // Least squares over the qualifying bins from the peak outwards.
  double count = 0.0, sum_d = 0.0, sum_h = 0.0, sum_dd = 0.0, sum_dh = 0.0;
  for (auto point = peak; point != result.profile.end(); ++point) {
    if (point->height < settings.lower_fraction * result.peak_height ||
        point->height > settings.upper_fraction * result.peak_height)
      continue;
    count += 1.0;
    sum_d += point->distance;
    sum_h += point->height;
    sum_dd += point->distance * point->distance;
    sum_dh += point->distance * point->height;
  }
  result.bins_fitted = static_cast<int>(count);
  const double spread = count * sum_dd - sum_d * sum_d;
  if (count < 2.0 || spread <= 0.0)
    return result;
  const double slope = (count * sum_dh - sum_d * sum_h) / spread;
  result.angle = std::atan(-slope);
  return result;
}

} // namespace seedtwin::analysis
