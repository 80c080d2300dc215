#pragma once
// A whole bench layout: every component's settings, in SI. Built from YAML by
// twin/config/load_layout.h; the core never sees YAML.

#include "machines/effects_settings.h"
#include "machines/loading_box.h"
#include "machines/metering_wheel_settings.h"
#include "machines/seedbed_belt_settings.h"
#include "machines/throwing_rig.h"
#include "seeds/seed_lot_settings.h"
#include "soil/bed/soil_bed_settings.h"
#include "soil/contact/eepa_parameters.h"

#include <optional>

namespace seedtwin {

struct RunSettings {
  double time_limit = 10.0; // s of simulated time before the run stops
  // A seed is at rest when its speed stays below rest_speed for rest_duration.
  double rest_speed = 0.005;   // m/s
  double rest_duration = 0.05; // s
  // While every seed is in free flight only Bullet has work, and the twin steps at this
  // (free fall over 0.1 mm per step); near the soil it steps in lock with the DEM.
  double flight_step = 1.0e-4; // s
  // A seed whose lowest point comes within this gap of the soil surface hands over to the
  // DEM (more than a flight step's travel, 2 m/s x 1e-4 s = 0.2 mm).
  double soil_approach_gap = 0.003; // m
};

struct OutputSettings {
  bool scatter_map = true;   // scatter.png and scatter.svg
  bool impact_arrows = true; // impact-to-rest arrows on the scatter map
  double vtk_interval = 0.0; // s between ParaView snapshots, 0 = none
  // A seed "deviates from the row line" (paper 5.4: 36.67 %) when its final lateral
  // offset exceeds this. The paper does not state its threshold; half a seed width.
  double deviating_threshold = 0.0035; // m
};

// Which of the paper's experiments a layout describes; `seedtwin run` runs that one.
enum class ExperimentKind {
  StripWidth,   // section 5.4: wheels over the soil tray on the belt
  ThrowingTest, // section 4.1: single seeds dropped by the vacuum nozzle
  PilingTest    // section 2.3: the loading box and the angle of repose
};

struct ExperimentSettings {
  ExperimentKind kind = ExperimentKind::StripWidth;
};

// Values that replace the variety file's seed-soil contact (paper Table 9) in this layout,
// so a calibration can vary them per run; unset keeps the variety's value.
struct SeedSoilOverrides {
  std::optional<double> restitution;      // 1
  std::optional<double> sliding_friction; // 1
  std::optional<double> rolling_friction; // 1
  std::optional<double> surface_energy;   // gamma, J/m^2
  std::optional<soil::PullOffForceRule> pull_off_rule;
};

struct Layout {
  ExperimentSettings experiment;
  RunSettings run;
  machines::MeteringWheelSettings wheel;
  machines::SeedbedBeltSettings belt;
  machines::SoilTraySettings tray;
  machines::ThrowingRigSettings throwing;
  machines::LoadingBoxSettings piling;
  soil::SoilBedSettings soil;
  seeds::SeedLotSettings seeds;
  SeedSoilOverrides seed_soil;
  OutputSettings output;
  machines::EffectsSettings effects;
};

} // namespace seedtwin
