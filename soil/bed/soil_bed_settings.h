#pragma once
// Settings of the DEM soil bed (paper section 3.2: 1 mm particles, a uniform mix of
// single spheres and rigid 3-sphere clumps; Table 1 soil-soil contact).
// Units SI. Where the paper is silent the value is a literature choice, cited here.

#include "soil/contact/eepa_parameters.h"

namespace seedtwin::soil {

struct SoilMaterial {
  // The paper does not print the soil's elastic constants or density.
  // 1e7 Pa shear modulus is within the range DEM soil studies use for moist loam
  // (1e6-1e8 Pa, ../shared/reference/notes.md section 4) and keeps overlaps below
  // 10 % of the radius at 1 m/s impacts; density of mineral grains 2600 kg/m^3.
  double shear_modulus = 1.0e7; // G, Pa
  double poisson_ratio = 0.3;   // nu, 1
  double density = 2600.0;      // rho, kg/m^3
};

// Table 1's soil-soil row (EepaParameters' defaults) with type-C rolling resistance. The
// paper ran EDEM's type A (eq. 12), whose torque keeps its full size mu_r R* |f_n| down to
// zero spin and flips with it, so it cannot hold a loaded grain still: the grain chatters
// (for a 1 mm grain carrying its own weight, Table 1's mu_r = 0.7 turns its spin by 0.08
// rad/s per 4.4 us step) and a seed's roll over such grains depends on the step: -26 % from
// 0.2 to 0.4 of the Rayleigh time (docs/soil.md, "Type-A rolling among the grains"). Type C
// (Ai et al. 2011) has the same limit torque, holds a grain still below it like the
// continuous type A does, and its rolls agree between those steps. The seed-soil and
// seed-seed pairs keep type A: a seed's inertia is 1e4 times a grain's.
inline EepaParameters tableOneSoilSoil() {
  EepaParameters soil_soil;
  soil_soil.rolling_model = RollingResistanceModel::ElasticPlasticSpring;
  return soil_soil;
}

struct SoilBedSettings {
  double particle_diameter = 1.0e-3; // m, paper section 3.2
  double clump_fraction = 0.5;       // share of 3-sphere clumps in the mix, 1 ("uniform mix")
  SoilMaterial material;
  EepaParameters soil_soil = tableOneSoilSoil(); // Table 1 soil-soil, type-C rolling
  // Time step as a fraction of the Rayleigh time computed with the unloading stiffness k2
  // (notes section 4: EDEM users take 20-40 %). A fixed step (time_step > 0) overrides it
  // and must not exceed the stable limit.
  double rayleigh_fraction = 0.2; // 1
  double time_step = 0.0;         // s, 0 = derive from rayleigh_fraction
  double verlet_skin = 0.2e-3;    // m, neighbour-list skin
  // Only soil within this many seed diameters of a seed's surface is integrated; the next
  // shell is held fixed as a boundary (issue: "cost grows with seeds, not with tray area");
  // 0 integrates the whole window. Measured on one SN42 strip seed at 0.57 m/s: 0.5 diameters
  // (174 active grains) let it roll 82.7 mm, 1.5 diameters (2224 grains, 4x the cost)
  // 16.7 mm, because a thin active layer over a fixed shell cannot form the crater that stops
  // the seed. Over 16 paired throws (docs/soil.md, "Active window") 1.5 diameters still rolls
  // 31 % further than a fully dynamic window and rests 1.9 mm further along travel. In the
  // twin's 4 x 4-tile window, over the 100 pre-registered throws of the long test
  // (docs/soil.md, "The active region in the twin's own window"), 2 diameters still rolls
  // +5.2 % +- 5.1 % (95 %) further (the held shell is stiffer than soil that gives) and 3
  // diameters +1.0 % +- 3.8 %, rest point within 0.03 +- 0.19 mm: inside the 5 % and
  // 0.5 mm. Hence 3 (since 24 Dec 2026), at 1.6x the cost per throw of 2 (93 against 57 s).
  double active_radius_seed_diameters = 3.0; // 1
  double settle_kinetic_energy = 1.0e-12;    // J per particle, bed counts as settled below it
  // Health check: an overlap above this fraction of the smaller radius stops the run (too
  // large a step or overlapping initial particles). EEPA soil under a seed impact stays
  // below a few per cent at the default stiffness (notes section 4).
  double max_overlap_fraction = 0.25; // 1

  // Throws std::invalid_argument naming the field (its YAML key), its value and the range.
  void validate() const;
};

} // namespace seedtwin::soil
