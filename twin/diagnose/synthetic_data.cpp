#include "twin/diagnose/synthetic_data.h"

#include "seeds/random.h"
#include "twin/diagnose/diagnosis_problem.h"

#include <fmt/format.h>

namespace seedtwin::diagnose {

std::string syntheticStripCsv(const SyntheticStripSettings& settings) {
  std::string csv = "variety,belt_speed_mps,replicate,seed_id,x_mm,y_mm";
  csv += settings.impacts ? ",impact_x_mm,impact_y_mm\n" : "\n";
  for (std::size_t s = 0; s < settings.belt_speeds.size(); ++s)
    for (int replicate = 0; replicate < settings.replicates; ++replicate) {
      std::vector<std::string> overrides = settings.overrides;
      overrides.push_back("seeds.variety=" + settings.variety);
      overrides.push_back(fmt::format("belt.speed_mps={:.17g}", settings.belt_speeds[s]));
      // A stream apart from the diagnosis's own run seeds.
      const std::uint64_t seed = settings.seed * 0x2545f4914f6cdd1dULL + s * 7919 + replicate;
      const std::vector<StripSeedPosition> seeds =
          simulateStripSeeds(settings.layout_path, overrides, {}, seed, settings.position_error);
      for (std::size_t i = 0; i < seeds.size(); ++i) {
        csv +=
            fmt::format("{},{:.2f},{},{},{:.3f},{:.3f}", settings.variety, settings.belt_speeds[s],
                        replicate, i, seeds[i].position.x() * 1e3, seeds[i].position.y() * 1e3);
        if (settings.impacts)
          csv +=
              fmt::format(",{:.3f},{:.3f}", seeds[i].impact->x() * 1e3, seeds[i].impact->y() * 1e3);
        csv += "\n";
      }
    }
  return csv;
}

HiddenEffect drawHiddenEffect(const Candidate& candidate, std::mt19937_64& random) {
  HiddenEffect hidden;
  hidden.effect = candidate.effect;
  if (candidate.discrete) {
    hidden.value = 1.0;
    hidden.overrides = candidate.overridesAt(1.0);
    return hidden;
  }
  // seeds::uniform01, not the std distributions: the same draws with every compiler.
  const double reach = 0.4 + 0.6 * seeds::uniform01(random);
  const bool inside = candidate.baseline > candidate.low && candidate.baseline < candidate.high;
  // Inside the range, either side of the baseline; at its edge, towards the far end.
  const bool upper =
      inside ? seeds::uniform01(random) < 0.5
             : candidate.high - candidate.baseline >= candidate.baseline - candidate.low;
  const double end = upper ? candidate.high : candidate.low;
  hidden.value = candidate.baseline + reach * (end - candidate.baseline);
  hidden.overrides = candidate.overridesAt(hidden.value);
  return hidden;
}

} // namespace seedtwin::diagnose
