#pragma once
// The angle of repose of a heap from its surface profile, the way an image of the heap's
// side is read (paper section 2.3, Figure 4b; the paper does not state its fitting rule).
// Ours, the line the issue describes (the heap's outer surface between 10 % and 90 % of its
// height):
//   1. the profile h(d): the highest seed top in bins of width `bin_width` along the outflow
//      distance d (from the box's back wall in the piling test);
//   2. the bins at or beyond `outflow_start` (0 by default: all of them); the peak is the
//      highest of those;
//   3. from the peak outwards, the bins whose height lies between `lower_fraction` and
//      `upper_fraction` of the peak height (10 % and 90 %: the rounded crest and the
//      scattered toe are left out);
//   4. a least-squares line h = a + b d through those bins; the angle is atan(-b).
// `outflow_start` at the box's opening fits only the seeds that flowed out (the paper's words
// for its simulations, section 3.1). The piling test reports both (twin/piling_experiment.h):
// the whole surface needs a box that drains into one free slope (a plateau of seeds held in
// the box moves the start of the fit, docs/validation.md), the outflow alone needs a heap
// several seed layers high.
// Units SI; the angle in radians.

#include <vector>

namespace seedtwin::analysis {

struct HeapSurfacePoint {
  double distance = 0.0; // m, along the outflow (from the box's back wall)
  double height = 0.0;   // m, above the soil
};

struct HeapProfileSettings {
  double bin_width = 0.007;    // m, about one seed
  double lower_fraction = 0.1; // of the peak height
  double upper_fraction = 0.9;
  double outflow_start = 0.0; // m, where the outflow begins (0: the whole profile)
};

struct AngleOfRepose {
  double angle = 0.0;                    // rad; 0 when fewer than 2 bins qualify
  int bins_fitted = 0;                   // bins between the height fractions
  double peak_height = 0.0;              // m, of the fitted part
  std::vector<HeapSurfacePoint> profile; // bin centres and highest tops, outwards
};

AngleOfRepose angleOfRepose(const std::vector<HeapSurfacePoint>& seed_tops,
                            const HeapProfileSettings& settings = {});

} // namespace seedtwin::analysis
