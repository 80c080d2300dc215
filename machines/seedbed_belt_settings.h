#pragma once
// The seedbed belt and the soil tray it carries (paper section 5.4, Figure 16). Units SI.

namespace seedtwin::machines {

enum class BeltSurface {
  TrayOnBelt, // the 500 x 500 x 8 mm soil tray rides on the belt
  BareBelt    // seeds land on the belt itself (the paper's comparison, Figure 18a)
};

struct SeedbedBeltSettings {
  double speed = 0.5; // m/s, belt surface speed (paper: 0.5-1.5 m/s)
  BeltSurface surface = BeltSurface::TrayOnBelt;
  double tray_entry_time = 0.2; // s, when the tray's leading edge passes under the wheel
  // Seed-belt contact. The paper is silent. Computer-vision seeding benches catch the seeds on
  // a greased (sticky) belt so they stay where they land (notes section 6, "sticky/grease belt
  // benches"); the paper's bare-belt seeds "lie almost on one straight line". We take a
  // sticky surface: low restitution, high sliding and rolling friction.
  double seed_restitution = 0.2;      // 1
  double seed_friction = 0.9;         // 1
  double seed_rolling_friction = 1.0; // 1 (seeds stop within a few mm at 1.5 m/s)
};

// What the tray's soil is in the twin. `Dem` resolves it as the EEPA bed of 1 mm grains (paper
// section 3.2; 60-150 CPU s per seed). `Rigid` is the fast fidelity for screening (the
// diagnosis, validate --quick): the soil surface is a rigid Bullet plane (a height field when
// the soil_roughness effect is on) carrying the seed-soil restitution, sliding and rolling
// friction of Table 9, plus a lumped adhesion while touching (twin/rigid_soil.h); no crater,
// no grain motion (milliseconds per seed).
enum class SoilModel { Dem, Rigid };

// The rigid soil's contact, standing for what the EEPA bed does to a seed as a whole. Table
// 9's seed-soil restitution (0.75) and rolling friction are contact parameters of the bed's
// grains: a rigid plane with them bounces a seed 50 mm and rolls it 400 mm, because the
// plastic crater that dissipates the impact is missing. These effective values are fitted to
// the paper's throwing test instead (section 4.1, SN42 from 150 mm on 0 degrees: bounce 1.13
// mm, roll 5.09 mm; docs/fidelity.md has the fit). Sliding friction and adhesion keep Table 9.
struct RigidSoilContact {
  double restitution = 0.092;    // 1
  double rolling_friction = 0.3; // mu_r of the constant-torque law, 1
};

// The DEM bed's surface relief (machines/soil_tray.h, RandomSurface): a poured bed of grains
// is flat-topped, the tray's tilled soil is not. Its millimetre valleys and ridges are what
// stop a seed rolling down 15 degrees after some tens of mm as in the paper's throwing test
// (section 5.2: SN42 43.16 mm), where the seed's own rolling friction (Table 9: 0.011) does
// not; the amplitude is calibrated there (docs/diagnosis.md, "One relief for both
// inclinations"). Only the DEM soil reads it: the rigid soil's coefficients (RigidSoilContact)
// are fitted to the paper's drops as a whole and so stand for the surface, relief included.
// The soil_roughness effect adds an independent relief on top of this one.
struct SurfaceRelief {
  double amplitude = 0.0;            // m, RMS height; 0 = the pour's flat top
  double correlation_length = 0.005; // m
};

struct SoilTraySettings {
  SoilModel soil_model = SoilModel::Dem;
  RigidSoilContact rigid;
  SurfaceRelief relief;
  double length = 0.5;             // m, along travel
  double width = 0.5;              // m, across travel
  double depth = 0.008;            // m, soil depth
  double inclination_along = 0.0;  // rad, positive: leading edge up
  double inclination_across = 0.0; // rad, positive: +y side up
  // The tray's soil is a tiling of one settled periodic patch of this side; a seed near the
  // soil gets a window of window_tiles x window_tiles patches around it.
  double patch_size = 0.016; // m
  // Seed of the random pour that settles the patch: another seed is another arrangement of
  // the same soil's grains (twin/soil_patch_cache.h). With patch_pours > 1, seed i of a run
  // lands on the pour of seed patch_pour_seed + (i mod patch_pours).
  int patch_pour_seed = 1;
  int patch_pours = 1;
  // Time step of the patch's pour, as a fraction of the Rayleigh time (soil/bed/time_step.h).
  // The pour has its own step so that a run's soil.rayleigh_fraction can change without
  // pouring another arrangement of grains: a settled patch poured at another step is another
  // arrangement (the pour is chaotic), and the arrangement moves a seed's roll several fold
  // (twin/soil_patch_cache.h), which would hide what the run's step itself changes. The pour
  // takes this fraction also when soil.time_step_s fixes the run's step.
  double patch_pour_rayleigh_fraction = 0.2; // 1
  int window_tiles = 4;
};

} // namespace seedtwin::machines
