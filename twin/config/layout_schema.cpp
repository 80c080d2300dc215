#include "twin/config/layout_schema.h"

#include "twin/config/eepa_schema.h"

namespace seedtwin::config {

const Schema<Layout>& layoutSchema() {
  static const Schema<Layout> schema = [] {
    Schema<Layout> built;
    built.title = "Layout files";
    SectionBuilder<Layout, Layout> root = rootBuilder(built);
    describeExperimentKeys(root);
    describeRunKeys(root);
    describeMachineKeys(root);
    describeSoilKeys(root);
    describeSeedKeys(root);
    describeEffectKeys(root);
    return built;
  }();
  return schema;
}

void describeRunKeys(SectionBuilder<Layout, Layout>& root) {
  root.section("run", &Layout::run, "How long a run lasts and when a seed counts as at rest.")
      .number("time_limit_s", &RunSettings::time_limit, units::second, greaterThan(0),
              "Simulated time after which the run stops; seeds not at rest are reported.")
      .number("rest_speed_mps", &RunSettings::rest_speed, units::metre_per_second, greaterThan(0),
              "A seed slower than this for rest_duration_s is at rest.")
      .number("rest_duration_s", &RunSettings::rest_duration, units::second, greaterThan(0),
              "How long a seed must stay slow to count as at rest.")
      .number("flight_step_s", &RunSettings::flight_step, units::second, closed(1e-7, 1e-3),
              "Time step while every seed is in free flight.")
      .number("soil_approach_gap_mm", &RunSettings::soil_approach_gap, units::millimetre,
              greaterThan(0), "A seed this close to the soil surface is handed to the DEM.");
  root.section("output", &Layout::output, "What a run writes besides seeds.csv and summary.json.")
      .flag("scatter_map", &OutputSettings::scatter_map, "Write scatter.png and scatter.svg.")
      .flag("impact_arrows", &OutputSettings::impact_arrows,
            "Draw impact-to-rest arrows on the scatter map.")
      .number("vtk_interval_ms", &OutputSettings::vtk_interval, units::millisecond, atLeast(0),
              "Interval between ParaView snapshots; 0 writes none.")
      .number("deviating_threshold_mm", &OutputSettings::deviating_threshold, units::millimetre,
              greaterThan(0), "Lateral offset beyond which a seed deviates from its row line.");
}

void describeMachineKeys(SectionBuilder<Layout, Layout>& root) {
  using machines::BeltSurface;
  using machines::MeteringWheelSettings;
  using machines::ReleaseDirection;
  using machines::SeedbedBeltSettings;
  using machines::SoilModel;
  using machines::SoilTraySettings;
  using machines::WheelMode;

  auto wheel =
      root.section("wheel", &Layout::wheel, "The seed-metering cell wheel (paper section 5.4).");
  wheel
      .choice("mode", &MeteringWheelSettings::mode,
              {{"kinematic", WheelMode::Kinematic}, {"geometric", WheelMode::Geometric}},
              "kinematic: seeds spawn at the release point; geometric: seeds ride in Bullet "
              "cell pockets.")
      .choice("kinematic_release", &MeteringWheelSettings::kinematic_release,
              {{"cell", machines::KinematicRelease::Cell},
               {"guard_edge_roll", machines::KinematicRelease::GuardEdgeRoll}},
              "kinematic mode: leave with the cell's velocity, or rolled over the guard's end "
              "as the geometric wheel's seeds do (docs/wheel.md).")
      .number("radius_mm", &MeteringWheelSettings::radius, units::millimetre, greaterThan(0),
              "Release radius; 33.4 mm gives the paper's 0.07 m/s at 20 r/min.")
      .number("speed_rpm", &MeteringWheelSettings::speed, units::rev_per_minute, greaterThan(0),
              "Wheel speed.")
      .integer("cells", &MeteringWheelSettings::cells, closed(1, 1000), "Number of seed cells.")
      .choice("direction", &MeteringWheelSettings::direction,
              {{"against_belt", ReleaseDirection::AgainstBelt},
               {"with_belt", ReleaseDirection::WithBelt}},
              "Sense of the release velocity relative to belt travel.")
      .number("centre_height_mm", &MeteringWheelSettings::centre_height, units::millimetre,
              greaterThan(0), "Height of the wheel centre above the soil surface.")
      .number("release_angle_deg", &MeteringWheelSettings::release_angle, units::degree,
              closed(-180, 180), "Angle of the release point from bottom dead centre.")
      .number("guard_end_angle_deg", &MeteringWheelSettings::guard_end_angle, units::degree,
              closed(-180, 180), "Angle from bottom dead centre where the guard ends.")
      .numberList("rows_y_mm", &MeteringWheelSettings::rows_y, units::millimetre, any(),
                  "Lateral position of each row line (one wheel per row).");
  wheel
      .section(
          "geometric", &MeteringWheelSettings::geometric,
          "The wheel's solid cells and guard in wheel.mode: geometric (machines/cell_wheel.h); "
          "the paper gives none of these sizes.")
      .number("fin_thickness_mm", &machines::GeometricWheelSettings::fin_thickness,
              units::millimetre, greaterThan(0), "Thickness of the radial fins between cells.")
      .number("cell_width_mm", &machines::GeometricWheelSettings::cell_width, units::millimetre,
              greaterThan(0), "Axial width of a cell between the wheel's side discs.")
      .number("radial_play_mm", &machines::GeometricWheelSettings::radial_play, units::millimetre,
              atLeast(0), "Room between the cell floor and a mean seed lying on the guard.")
      .number("guard_gap_mm", &machines::GeometricWheelSettings::guard_gap, units::millimetre,
              greaterThan(0), "Gap between the fin tips and the guard.")
      .number("guard_thickness_mm", &machines::GeometricWheelSettings::guard_thickness,
              units::millimetre, greaterThan(0), "Thickness of the guard's arc shell.")
      .number("spawn_lead_deg", &machines::GeometricWheelSettings::spawn_lead, units::degree,
              closed(5, 170),
              "Wheel angle before the guard's end at which a seed is put into its cell.")
      .number("cell_step_s", &machines::GeometricWheelSettings::cell_step, units::second,
              closed(1e-7, 1e-3), "Time step while any seed rides in a cell.")
      .number("seed_restitution", &machines::GeometricWheelSettings::seed_restitution, units::none,
              openClosed(0, 1), "Seed-wheel and seed-guard coefficient of restitution.")
      .number("seed_friction", &machines::GeometricWheelSettings::seed_friction, units::none,
              atLeast(0), "Seed-wheel and seed-guard sliding friction coefficient.")
      .number("seed_rolling_friction", &machines::GeometricWheelSettings::seed_rolling_friction,
              units::none, atLeast(0), "Seed-wheel and seed-guard rolling friction coefficient.");
  root.section("belt", &Layout::belt, "The seedbed belt (paper section 5.4).")
      .number("speed_mps", &SeedbedBeltSettings::speed, units::metre_per_second, closed(0, 10),
              "Belt surface speed; the paper's relative throwing speed is this + 0.07 m/s. The "
              "paper's bench runs 0.5-1.5 m/s; a value above 10 m/s is refused as a typing "
              "error.")
      .choice("surface", &SeedbedBeltSettings::surface,
              {{"tray_on_belt", BeltSurface::TrayOnBelt}, {"bare_belt", BeltSurface::BareBelt}},
              "What the seeds land on.")
      .number("tray_entry_time_s", &SeedbedBeltSettings::tray_entry_time, units::second, atLeast(0),
              "When the tray's leading edge passes under the wheel.")
      .number("seed_restitution", &SeedbedBeltSettings::seed_restitution, units::none,
              openClosed(0, 1), "Seed-belt coefficient of restitution.")
      .number("seed_friction", &SeedbedBeltSettings::seed_friction, units::none, atLeast(0),
              "Seed-belt sliding friction coefficient.")
      .number("seed_rolling_friction", &SeedbedBeltSettings::seed_rolling_friction, units::none,
              atLeast(0), "Seed-belt rolling friction coefficient.");
  auto tray = root.section("tray", &Layout::tray, "The soil tray (paper: 500 x 500 x 8 mm).");
  tray.choice("soil_model", &SoilTraySettings::soil_model,
              {{"dem", SoilModel::Dem}, {"rigid", SoilModel::Rigid}},
              "The soil as the EEPA DEM bed, or the fast rigid plane with Table 9's seed-soil "
              "coefficients (screening fidelity).")
      .number("length_mm", &SoilTraySettings::length, units::millimetre, greaterThan(0),
              "Tray length along travel.")
      .number("width_mm", &SoilTraySettings::width, units::millimetre, greaterThan(0),
              "Tray width across travel.")
      .number("depth_mm", &SoilTraySettings::depth, units::millimetre, greaterThan(0),
              "Soil depth.")
      .number("inclination_along_deg", &SoilTraySettings::inclination_along, units::degree,
              closed(-45, 45), "Inclination along travel, positive with the leading edge up.")
      .number("inclination_across_deg", &SoilTraySettings::inclination_across, units::degree,
              closed(-45, 45), "Inclination across travel, positive with the +y side up.")
      .number("patch_size_mm", &SoilTraySettings::patch_size, units::millimetre, greaterThan(0),
              "Side of the settled periodic soil patch the tray is tiled with.")
      .integer("patch_pour_seed", &SoilTraySettings::patch_pour_seed, atLeast(1),
               "Seed of the random pour that settles the patch: another value is another "
               "arrangement of the same soil's grains, to average a figure over.")
      .integer("patch_pours", &SoilTraySettings::patch_pours, closed(1, 64),
               "Number of pours the seeds' soil is drawn from: seed i lands on the pour of "
               "seed patch_pour_seed + (i mod patch_pours), so a run's figures average over "
               "that many arrangements of grains (each pour is settled once and cached).")
      .number("patch_pour_rayleigh_fraction", &SoilTraySettings::patch_pour_rayleigh_fraction,
              units::none, openClosed(0, 1),
              "Time step of the patch's pour as a fraction of the Rayleigh time; the run steps "
              "at soil.rayleigh_fraction (or soil.time_step_s), so changing those keeps the "
              "arrangement of grains.")
      .integer("window_tiles", &SoilTraySettings::window_tiles, closed(1, 16),
               "A seed near the soil gets a window of this many patches per side.");
  tray.section("rigid", &SoilTraySettings::rigid,
               "The rigid soil's effective contact (tray.soil_model: rigid), fitted to the "
               "paper's throwing test.")
      .number("restitution", &machines::RigidSoilContact::restitution, units::none,
              openClosed(0, 1), "Seed-soil restitution of the rigid surface.")
      .number("rolling_friction", &machines::RigidSoilContact::rolling_friction, units::none,
              atLeast(0), "Seed-soil rolling friction of the rigid surface.");
  tray.section("relief", &SoilTraySettings::relief,
               "The DEM soil's surface relief (tray.soil_model: dem): a Gaussian random surface "
               "carved into the poured bed for the tilled soil's relief, calibrated on the "
               "throwing test; the rigid soil's fitted coefficients already stand for it.")
      .number("amplitude_mm", &machines::SurfaceRelief::amplitude, units::millimetre, atLeast(0),
              "RMS height of the relief; 0 keeps the pour's flat top.")
      .number("correlation_length_mm", &machines::SurfaceRelief::correlation_length,
              units::millimetre, greaterThan(0), "Correlation length of the relief.");
}

void describeSoilKeys(SectionBuilder<Layout, Layout>& root) {
  using soil::SoilBedSettings;
  using soil::SoilMaterial;

  auto bed = root.section("soil", &Layout::soil, "The DEM soil bed (paper section 3.2).");
  bed.number("particle_diameter_mm", &SoilBedSettings::particle_diameter, units::millimetre,
             greaterThan(0), "Diameter of a soil sphere.")
      .number("clump_fraction", &SoilBedSettings::clump_fraction, units::none, closed(0, 1),
              "Share of rigid 3-sphere clumps in the mix.")
      .number("rayleigh_fraction", &SoilBedSettings::rayleigh_fraction, units::none,
              openClosed(0, 1), "Time step as a fraction of the Rayleigh time (with k2).")
      .number("time_step_s", &SoilBedSettings::time_step, units::second, atLeast(0),
              "Fixed DEM time step; 0 derives it from rayleigh_fraction.")
      .number("verlet_skin_mm", &SoilBedSettings::verlet_skin, units::millimetre, greaterThan(0),
              "Neighbour-list skin.")
      .number("active_radius_seed_diameters", &SoilBedSettings::active_radius_seed_diameters,
              units::none, atLeast(0),
              "Soil within this many seed diameters of a seed is integrated; 0 integrates the "
              "whole window.")
      .number("settle_kinetic_energy_j", &SoilBedSettings::settle_kinetic_energy, units::joule,
              greaterThan(0), "Kinetic energy per particle below which a bed is settled.")
      .number("max_overlap_fraction", &SoilBedSettings::max_overlap_fraction, units::none,
              openClosed(0, 1),
              "Overlap, as a fraction of the radius, that stops the run as unhealthy.");
  bed.section("material", &SoilBedSettings::material, "Soil grain material (not in the paper).")
      .number("shear_modulus_pa", &SoilMaterial::shear_modulus, units::pascal, greaterThan(0),
              "Shear modulus G.")
      .number("poisson_ratio", &SoilMaterial::poisson_ratio, units::none, closedOpen(0, 0.5),
              "Poisson ratio.")
      .number("density_kgpm3", &SoilMaterial::density, units::kg_per_m3, greaterThan(0),
              "Grain density.");
  describeEepaKeys(
      bed.section("soil_soil", &SoilBedSettings::soil_soil, "EEPA soil-soil contact (Table 1)."));
}

void describeSeedKeys(SectionBuilder<Layout, Layout>& root) {
  using seeds::SeedLotSettings;
  using seeds::SeedShapeModel;

  root.section("seeds", &Layout::seeds, "The seeds released by the wheels.")
      .text("variety", &SeedLotSettings::variety,
            "Soybean variety: the name of a file seeds/<variety>.yaml (SN42, JD17, ZD39).")
      .required()
      .integer("max_count", &SeedLotSettings::max_count, atLeast(0),
               "Cap on the number of seeds released; 0 = no cap.")
      .choice("shape", &SeedLotSettings::shape,
              {{"clump13", SeedShapeModel::Clump13},
               {"sphere", SeedShapeModel::Sphere},
               {"smooth", SeedShapeModel::Smooth}},
              "Seed model: the paper's 13-sphere clump, an equal-volume sphere, or a finer clump.")
      .number("min_volume_fraction", &SeedLotSettings::min_volume_fraction, units::none,
              closedOpen(0, 1), "Seed volumes are truncated below this fraction of the mean.");
}

void describeEffectKeys(SectionBuilder<Layout, Layout>& root) {
  using namespace machines;
  auto effects = root.section("effects", &Layout::effects,
                              "Switchable physics for the diagnosis; setting a parameter "
                              "switches its effect on.");
  const std::string enable_doc = "Switch the effect on (set automatically by its parameters).";
  effects.section("air_drag", &EffectsSettings::air_drag, "Quadratic air drag on flying seeds.")
      .switchable(&AirDragEffect::enabled, enable_doc)
      .number("drag_coefficient", &AirDragEffect::drag_coefficient, units::none, atLeast(0),
              "Drag coefficient C_d on the seed's frontal area.");
  effects.section("release_spin", &EffectsSettings::release_spin, "Spin given at release.")
      .switchable(&ReleaseSpinEffect::enabled, enable_doc)
      .number("rate_radps", &ReleaseSpinEffect::rate, units::rad_per_second, any(),
              "Spin rate about the wheel axis.");
  effects.section("release_jitter", &EffectsSettings::release_jitter, "Scatter of release times.")
      .switchable(&ReleaseJitterEffect::enabled, enable_doc)
      .number("sd_s", &ReleaseJitterEffect::sd, units::second, atLeast(0),
              "Standard deviation of the release time.");
  effects
      .section("lateral_release_velocity", &EffectsSettings::lateral_release_velocity,
               "Random across-travel release velocity.")
      .switchable(&LateralReleaseVelocityEffect::enabled, enable_doc)
      .number("sd_mps", &LateralReleaseVelocityEffect::sd, units::metre_per_second, atLeast(0),
              "Standard deviation of the lateral release velocity.");
  effects
      .section("belt_speed_ripple", &EffectsSettings::belt_speed_ripple,
               "Sinusoidal belt speed variation.")
      .switchable(&BeltSpeedRippleEffect::enabled, enable_doc)
      .number("amplitude", &BeltSpeedRippleEffect::amplitude, units::none, closedOpen(0, 1),
              "Amplitude as a fraction of the belt speed.")
      .number("frequency_hz", &BeltSpeedRippleEffect::frequency, units::hertz, atLeast(0),
              "Ripple frequency.");
  effects
      .section("tray_cross_slope", &EffectsSettings::tray_cross_slope, "Tray tilted across travel.")
      .switchable(&TrayCrossSlopeEffect::enabled, enable_doc)
      .number("angle_deg", &TrayCrossSlopeEffect::angle, units::degree, closed(-30, 30),
              "Cross slope, positive with the +y side up.");
  effects
      .section("soil_roughness", &EffectsSettings::soil_roughness,
               "Surface relief of the soil bed.")
      .switchable(&SoilRoughnessEffect::enabled, enable_doc)
      .number("amplitude_mm", &SoilRoughnessEffect::amplitude, units::millimetre, atLeast(0),
              "RMS height of the relief.")
      .number("correlation_length_mm", &SoilRoughnessEffect::correlation_length, units::millimetre,
              greaterThan(0), "Correlation length of the relief.");
  effects
      .section("soil_cohesion", &EffectsSettings::soil_cohesion, "Scaled seed-soil surface energy.")
      .switchable(&SoilCohesionEffect::enabled, enable_doc)
      .number("multiplier", &SoilCohesionEffect::multiplier, units::none, atLeast(0),
              "Factor on the seed-soil surface energy.");
  effects
      .section("rolling_resistance", &EffectsSettings::rolling_resistance,
               "Scaled seed-soil rolling friction.")
      .switchable(&RollingResistanceEffect::enabled, enable_doc)
      .number("multiplier", &RollingResistanceEffect::multiplier, units::none, atLeast(0),
              "Factor on the seed-soil rolling friction.");
  effects.section("seed_shape", &EffectsSettings::seed_shape, "Replaced seed shape.")
      .switchable(&SeedShapeEffect::enabled, enable_doc)
      .choice("model", &SeedShapeEffect::model,
              {{"clump", SeedShapeOverride::Clump}, {"sphere", SeedShapeOverride::Sphere}},
              "Seed shape used instead of the lot's.");
}

} // namespace seedtwin::config
