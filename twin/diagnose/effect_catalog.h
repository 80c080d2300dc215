#pragma once
// The twin's effects catalog (machines/effects_settings.h) as diagnosis candidates: for each
// effect, the parameter the diagnosis fits and its physical range. Ranges (ours; the paper
// states none):
//   air_drag.drag_coefficient          0 - 2      smooth sphere 0.47, rough bodies up to ~1.2
//   release_spin.rate_radps          -50 - 50     a cell wheel at 20 r/min turns at 2 rad/s;
//                                                 a seed tumbling off the cell edge, tens
//   release_jitter.sd_s                0 - 0.01   a tenth of the 125 ms cell period
//   lateral_release_velocity.sd_mps    0 - 0.1    a seed glancing off the cell wall
//   belt_speed_ripple.amplitude        0 - 0.1    of the belt speed, at 5 Hz (a drive roller)
//   tray_cross_slope.angle_deg        -5 - 5      a bench out of level
//   soil_roughness.amplitude_mm        0 - 1.5    up to 1.5 grain diameters RMS, over 20 mm
//                                                 (RMS slope 2A/L <= 0.15: steeper relief
//                                                 traps seeds rocking in its pits)
//   soil_cohesion.multiplier           0 - 6      on Table 9's surface energy
//   rolling_resistance.multiplier    0.5 - 2      on the seed-soil rolling friction
//   seed_shape.model                  sphere      a model switch instead of the 13-sphere clump

#include "twin/diagnose/diagnosis.h"

#include <vector>

namespace seedtwin::diagnose {

// All ten effects; a strip-width data set can inform every one.
std::vector<Candidate> stripCandidates();

// The effects that act on a seed dropped at rest by the throwing rig (no wheel, no belt).
std::vector<Candidate> throwingCandidates();

} // namespace seedtwin::diagnose
