#include "twin/config/variety_schema.h"

#include "twin/config/eepa_schema.h"

namespace seedtwin::config {

namespace {

// The paper prints sphericity in percent; so does the file.
const Unit percent{"%", "_percent", 0.01};

} // namespace

const Schema<VarietyFile>& varietySchema() {
  static const Schema<VarietyFile> schema = [] {
    using seeds::Variety;
    Schema<VarietyFile> built;
    built.title = "Variety files (configs/seeds/<name>.yaml)";
    SectionBuilder<VarietyFile, VarietyFile> root = rootBuilder(built);
    root.section("seed", &VarietyFile::seed,
                 "Size distribution and density of the variety's seeds (docs/seeds.md).")
        .number("length_mm", &Variety::length, units::millimetre, greaterThan(0),
                "Mean length L, the longest axis.")
        .required()
        .number("length_sd_mm", &Variety::length_sd, units::millimetre, atLeast(0),
                "Standard deviation of L.")
        .required()
        .number("width_mm", &Variety::width, units::millimetre, greaterThan(0),
                "Mean width W (L >= W >= T).")
        .required()
        .number("width_sd_mm", &Variety::width_sd, units::millimetre, atLeast(0),
                "Standard deviation of W.")
        .required()
        .number("thickness_mm", &Variety::thickness, units::millimetre, greaterThan(0),
                "Mean thickness T, the shortest axis.")
        .required()
        .number("thickness_sd_mm", &Variety::thickness_sd, units::millimetre, atLeast(0),
                "Standard deviation of T.")
        .required()
        .number("density_kgpm3", &Variety::density, units::kg_per_m3, closed(500, 2000),
                "Particle (true) density of a seed.")
        .required()
        .number("hundred_seed_mass_g", &Variety::hundred_seed_mass, units::gram, greaterThan(0),
                "Mass of 100 seeds; must agree with 100 x density x pi/6 L W T within 10 %.")
        .required()
        .number("sphericity_percent", &Variety::sphericity, percent, closed(0, 100),
                "Measured sphericity (L W T)^(1/3) / L; the mean L, W, T must give it within "
                "0.2 points.")
        .required();
    describeEepaKeys(root.section("seed_seed", &VarietyFile::seed_seed,
                                  "EEPA contact between two seeds (the paper's Table 1); every "
                                  "key but rolling_model and pull_off_rule must be given."));
    describeEepaKeys(root.section("seed_soil", &VarietyFile::seed_soil,
                                  "EEPA contact between a seed and a soil particle (Table 9); "
                                  "every key but rolling_model and pull_off_rule must be given."));
    return built;
  }();
  return schema;
}

} // namespace seedtwin::config
