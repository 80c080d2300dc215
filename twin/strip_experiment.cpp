#include "twin/strip_experiment.h"

namespace seedtwin {

SeedSpecies StripExperiment::species() const {
  SeedSpecies species;
  species.variety = variety.seed;
  species.seed_seed = variety.seed_seed;
  species.seed_soil = variety.seed_soil;
  const SeedSoilOverrides& overrides = layout.bound.settings.seed_soil;
  species.seed_soil.restitution = overrides.restitution.value_or(species.seed_soil.restitution);
  species.seed_soil.sliding_friction =
      overrides.sliding_friction.value_or(species.seed_soil.sliding_friction);
  species.seed_soil.rolling_friction =
      overrides.rolling_friction.value_or(species.seed_soil.rolling_friction);
  species.seed_soil.surface_energy =
      overrides.surface_energy.value_or(species.seed_soil.surface_energy);
  species.seed_soil.pull_off_rule =
      overrides.pull_off_rule.value_or(species.seed_soil.pull_off_rule);
  return species;
}

StripExperiment loadStripExperiment(const std::string& layout_path,
                                    const std::vector<std::string>& overrides) {
  StripExperiment experiment;
  experiment.layout = config::loadLayout(layout_path, overrides);
  const auto& origins = experiment.layout.bound.origins;
  const auto named_at = origins.find("seeds.variety");
  experiment.variety =
      loadVariety(experiment.layout.bound.settings.seeds.variety, experiment.layout.layers.top,
                  named_at != origins.end() ? named_at->second : config::SourceLocation{});
  return experiment;
}

} // namespace seedtwin
