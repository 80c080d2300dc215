#include "soil/bed/soil_bed_settings.h"

#include <sstream>
#include <stdexcept>
#include <string>

namespace seedtwin::soil {

namespace {

void require(bool valid, const char* key, double value, const char* range) {
  if (!valid) {
    std::ostringstream message;
    message << "soil." << key << " = " << value << " is out of range: it must be " << range;
    throw std::invalid_argument(message.str());
  }
}

} // namespace

void SoilBedSettings::validate() const {
  // The YAML keys carry the file's units; the values here are SI.
  require(particle_diameter > 0.0, "particle_diameter (m)", particle_diameter, "> 0");
  require(clump_fraction >= 0.0 && clump_fraction <= 1.0, "clump_fraction", clump_fraction,
          "in [0, 1]");
  require(rayleigh_fraction > 0.0 && rayleigh_fraction <= 1.0, "rayleigh_fraction",
          rayleigh_fraction, "in (0, 1]");
  require(time_step >= 0.0, "time_step_s", time_step, ">= 0");
  require(verlet_skin > 0.0, "verlet_skin (m)", verlet_skin, "> 0");
  require(active_radius_seed_diameters >= 0.0, "active_radius_seed_diameters",
          active_radius_seed_diameters, ">= 0 (0 integrates the whole window)");
  require(settle_kinetic_energy > 0.0, "settle_kinetic_energy_j", settle_kinetic_energy, "> 0");
  require(max_overlap_fraction > 0.0 && max_overlap_fraction <= 1.0, "max_overlap_fraction",
          max_overlap_fraction, "in (0, 1]");
  require(material.shear_modulus > 0.0, "material.shear_modulus_pa", material.shear_modulus, "> 0");
  require(material.poisson_ratio >= 0.0 && material.poisson_ratio < 0.5, "material.poisson_ratio",
          material.poisson_ratio, "in [0, 0.5)");
  require(material.density > 0.0, "material.density_kgpm3", material.density, "> 0");
  soil_soil.validate();
}

} // namespace seedtwin::soil
