// Claims (issue "strip-width twin"), on the bare belt where Bullet alone carries the seeds:
// - seeds lie on their row line (lateral SD < 1 mm; the paper's Figure 18a) for every variety
//   at the slowest and fastest belt speed;
// - a run is reproducible bit for bit and a different seed gives a different strip;
// - effects acting before the soil do what physics predicts: a random lateral release
//   velocity spreads the strip sideways, air drag slows the seed before impact, release-time
//   jitter and belt-speed ripple make the along-track spacing irregular.

#include "twin/strip_experiment.h"
#include "twin/strip_report.h"
#include "twin_fixture.h"

#include <gtest/gtest.h>

namespace seedtwin {
namespace {

StripSummary bareBeltStrip(std::vector<std::string> overrides, std::uint64_t seed = 3,
                           StripRunResult* result_out = nullptr) {
  overrides.insert(overrides.begin(), "belt.surface=bare_belt");
  Layout layout;
  const StripRunResult result = testing::stripRun(overrides, seed, &layout);
  if (result_out != nullptr)
    *result_out = result;
  return summariseStrip(layout, result);
}

TEST(StripTwinOnBareBelt, SeedsLieOnTheirRowLine) {
  for (const std::string variety : {"SN42", "JD17", "ZD39"}) {
    for (const std::string speed : {"0.5", "1.5"}) {
      const StripSummary strip =
          bareBeltStrip({"seeds.variety=" + variety, "belt.speed_mps=" + speed});
      EXPECT_EQ(strip.settled, strip.seeds) << variety << " at " << speed;
      EXPECT_GE(strip.seeds, 10);
      EXPECT_LT(strip.lateral.standard_deviation, 1e-3) << variety << " at " << speed << " m/s";
      EXPECT_EQ(strip.statistics.soil_sphere_steps, 0) << "no soil on the bare belt";
    }
  }
}

TEST(StripTwinOnBareBelt, SameSeedSameBitsOtherSeedOtherStrip) {
  StripRunResult first;
  StripRunResult second;
  StripRunResult other;
  bareBeltStrip({"seeds.variety=ZD39"}, 3, &first);
  bareBeltStrip({"seeds.variety=ZD39"}, 3, &second);
  bareBeltStrip({"seeds.variety=ZD39"}, 4, &other);
  ASSERT_EQ(first.seeds.size(), second.seeds.size());
  for (size_t i = 0; i < first.seeds.size(); ++i)
    EXPECT_EQ(first.seeds[i].final_position, second.seeds[i].final_position) << "seed " << i;
  EXPECT_NE(first.seeds[0].final_position, other.seeds[0].final_position);
}

// The progress line counts down to the run's expected end (the last landing plus a settling
// allowance, always ahead of the present), not to its 10 s time limit: on the bare belt every
// seed rests before the first estimate.
TEST(StripTwinOnBareBelt, ProgressCountsDownToTheExpectedEndNotTheTimeLimit) {
  const StripExperiment experiment = testing::benchExperiment({"belt.surface=bare_belt"});
  const Layout& layout = experiment.layout.bound.settings;
  std::vector<double> times;
  std::vector<double> ends;
  const StripRunResult result = runStripTwin(
      layout, experiment.species(), {},
      {.threads = 1, .seed = 3, .progress = [&](double time, double end, long long, std::size_t) {
         times.push_back(time);
         ends.push_back(end);
       }});
  ASSERT_FALSE(ends.empty());
  double last_release = 0.0;
  for (const SeedOutcome& seed : result.seeds)
    last_release = std::max(last_release, seed.release_time);
  for (size_t i = 0; i < ends.size(); ++i) {
    EXPECT_GT(ends[i], times[i]);
    EXPECT_LT(ends[i], layout.run.time_limit);
  }
  EXPECT_GT(ends.front(), last_release);
  EXPECT_LT(ends.front(), last_release + 1.0);
  EXPECT_LE(result.statistics.simulated_time, ends.front());
}

TEST(StripTwinEffects, LateralReleaseVelocitySpreadsTheStripSideways) {
  const StripSummary plain = bareBeltStrip({});
  const StripSummary spread = bareBeltStrip({"effects.lateral_release_velocity.sd_mps=0.05"});
  // A 0.05 m/s lateral speed over a ~0.14 s fall moves a seed ~7 mm sideways.
  EXPECT_GT(spread.lateral.standard_deviation, plain.lateral.standard_deviation + 2e-3);
}

TEST(StripTwinEffects, AirDragSlowsTheSeedBeforeImpact) {
  StripRunResult plain;
  StripRunResult dragged;
  bareBeltStrip({}, 3, &plain);
  bareBeltStrip({"effects.air_drag.drag_coefficient=0.47"}, 3, &dragged);
  ASSERT_EQ(plain.seeds.size(), dragged.seeds.size());
  for (size_t i = 0; i < plain.seeds.size(); ++i) {
    // Below 1 % over a 100 mm fall (notes section 6), but always a loss.
    EXPECT_LT(dragged.seeds[i].impact_speed, plain.seeds[i].impact_speed);
    EXPECT_GT(dragged.seeds[i].impact_speed, 0.99 * plain.seeds[i].impact_speed);
  }
}

TEST(StripTwinEffects, ReleaseJitterAndBeltRippleMakeSpacingIrregular) {
  const StripSummary plain = bareBeltStrip({});
  const StripSummary jittered = bareBeltStrip({"effects.release_jitter.sd_s=0.02"});
  const StripSummary rippled = bareBeltStrip(
      {"effects.belt_speed_ripple.amplitude=0.3", "effects.belt_speed_ripple.frequency_hz=3"});
  EXPECT_LT(plain.spacing.precision_cv, 0.01) << "a perfect wheel on a steady belt";
  EXPECT_GT(jittered.spacing.precision_cv, plain.spacing.precision_cv + 0.05);
  EXPECT_GT(rippled.spacing.precision_cv, plain.spacing.precision_cv + 0.05);
}

} // namespace
} // namespace seedtwin
