// The keys that choose a layout's experiment, set up its rigs and override the variety's
// seed-soil contact.

#include "twin/config/eepa_schema.h"
#include "twin/config/layout_schema.h"

namespace seedtwin::config {

void describeExperimentKeys(SectionBuilder<Layout, Layout>& root) {
  using machines::ThrowingRigSettings;
  using seeds::ImpactOrientation;
  root.section("experiment", &Layout::experiment, "Which of the paper's experiments this is.")
      .choice("kind", &ExperimentSettings::kind,
              {{"strip_width", ExperimentKind::StripWidth},
               {"throwing_test", ExperimentKind::ThrowingTest},
               {"piling_test", ExperimentKind::PilingTest}},
              "strip_width: wheels over the tray on the belt (paper 5.4); throwing_test: the "
              "vacuum nozzle drops single seeds (4.1); piling_test: the loading box (2.3).");
  root.section("seed_soil", &Layout::seed_soil,
               "Replace the variety's seed-soil contact values (its seed_soil section, paper "
               "Table 9) in this layout; unset keys keep the variety's.")
      .optionalNumber("restitution", &SeedSoilOverrides::restitution, units::none, closed(0, 1),
                      "Seed-soil coefficient of restitution.")
      .optionalNumber("sliding_friction", &SeedSoilOverrides::sliding_friction, units::none,
                      closed(0, 2), "Seed-soil coefficient of sliding (static) friction.")
      .optionalNumber("rolling_friction", &SeedSoilOverrides::rolling_friction, units::none,
                      closed(0, 2), "Seed-soil coefficient of rolling friction.")
      .optionalNumber("surface_energy_jpm2", &SeedSoilOverrides::surface_energy,
                      units::joule_per_m2, closed(0, 100), "Seed-soil surface energy gamma.")
      .optionalChoice("pull_off_rule", &SeedSoilOverrides::pull_off_rule, pullOffRuleNames(),
                      "How the seed-soil surface energy gives the limit force "
                      "(soil/contact/eepa.h).");
  root.section("throwing", &Layout::throwing,
               "The seed-throwing rig (paper section 4.1), used when experiment.kind is "
               "throwing_test.")
      .number("height_mm", &ThrowingRigSettings::height, units::millimetre, closed(1, 2000),
              "Vertical drop of the seed's lowest point to the soil (paper: 100, 150, 200 mm).")
      .number("inclination_deg", &ThrowingRigSettings::inclination, units::degree, closed(0, 45),
              "Inclination of the soil plane, rising along travel (paper: 0-15 deg).")
      .choice("orientation", &ThrowingRigSettings::orientation,
              {{"horizontal", ImpactOrientation::Horizontal},
               {"lateral", ImpactOrientation::Lateral},
               {"vertical", ImpactOrientation::Vertical},
               {"random", ImpactOrientation::Random}},
              "The seed axis that meets the soil: horizontal = T, lateral = W, vertical = L.")
      .integer("replicates", &ThrowingRigSettings::replicates, closed(1, 50),
               "Seeds dropped per condition, each on its own bed location (paper: 5).")
      .number("replicate_spacing_mm", &ThrowingRigSettings::replicate_spacing, units::millimetre,
              closed(50, 1000), "Distance across the tray between replicate drop points.");
  using machines::LoadingBoxSettings;
  root.section("piling", &Layout::piling,
               "The piling test's loading box (paper section 2.3), used when experiment.kind is "
               "piling_test. The paper gives neither the box's size nor the seed count.")
      .number("length_mm", &LoadingBoxSettings::length, units::millimetre, closed(10, 500),
              "Inner length along x; the insert plate closes the +x side.")
      .number("width_mm", &LoadingBoxSettings::width, units::millimetre, closed(10, 500),
              "Inner width across.")
      .number("height_mm", &LoadingBoxSettings::height, units::millimetre, closed(10, 1000),
              "Height of the walls and the plate.")
      .number("lift_speed_mps", &LoadingBoxSettings::lift_speed, units::metre_per_second,
              greaterThan(0), "Speed of the insert plate (paper: 1 m/s).")
      .number("settle_time_s", &LoadingBoxSettings::settle_time, units::second, atLeast(0),
              "Time for the poured seeds to settle before the plate lifts.")
      .number("lift_height_mm", &LoadingBoxSettings::lift_height, units::millimetre, greaterThan(0),
              "How far the plate is lifted.")
      .integer("seed_count", &LoadingBoxSettings::seed_count, closed(10, 5000),
               "Seeds poured into the box.")
      .integer("replicates", &LoadingBoxSettings::replicates, closed(1, 50),
               "Heaps per condition, each from its own seeds (paper: 3).");
}

} // namespace seedtwin::config
