#include "twin/diagnose/diagnosis_problem.h"

#include "seeds/random.h"
#include "twin/diagnose/effect_catalog.h"
#include "twin/strip_experiment.h"
#include "twin/throwing_experiment.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>

namespace seedtwin::diagnose {

namespace {

constexpr double kUndefined = std::numeric_limits<double>::quiet_NaN();
// The smallest replicate SD of a statistic: a tenth of a millimetre, what the camera's 0.5 mm
// per seed leaves of a mean over ~25 seeds.
constexpr double kStatisticFloor = 1.0e-4;

double mean(const std::vector<double>& values) {
  if (values.empty())
    return kUndefined;
  double sum = 0.0;
  for (double value : values)
    sum += value;
  return sum / static_cast<double>(values.size());
}

double standardDeviation(const std::vector<double>& values) {
  if (values.size() < 2)
    return kUndefined;
  const double centre = mean(values);
  double squares = 0.0;
  for (double value : values)
    squares += (value - centre) * (value - centre);
  return std::sqrt(squares / static_cast<double>(values.size() - 1));
}

std::vector<std::string> withFidelity(const ProblemSettings& settings,
                                      std::vector<std::string> overrides) {
  std::vector<std::string> all = settings.layout_overrides;
  all.push_back("tray.soil_model=" + settings.fidelity);
  all.insert(all.end(), overrides.begin(), overrides.end());
  return all;
}

// Every candidate's layout at both ends of its range is loaded once before anything runs, so a
// bad key stops the diagnosis before it has spent time.
void checkCandidates(const std::vector<Candidate>& candidates,
                     const std::function<void(const std::vector<std::string>&)>& load) {
  for (const Candidate& candidate : candidates) {
    load(candidate.overridesAt(candidate.low));
    load(candidate.overridesAt(candidate.high));
  }
}

} // namespace

std::vector<Observable> stripObservables(bool with_impacts) {
  std::vector<Observable> observables{
      {"lateral_mean", "mm", 1e3, kStatisticFloor},
      {"lateral_sd", "mm", 1e3, kStatisticFloor},
      {"x_mean", "mm", 1e3, kStatisticFloor},
      {"spacing_sd", "mm", 1e3, kStatisticFloor},
  };
  if (with_impacts) {
    observables.push_back({"roll_along", "mm", 1e3, kStatisticFloor});
    observables.push_back({"roll_lateral_sd", "mm", 1e3, kStatisticFloor});
    observables.push_back({"impact_lateral_sd", "mm", 1e3, kStatisticFloor});
    observables.push_back({"impact_x_mean", "mm", 1e3, kStatisticFloor});
    observables.push_back({"impact_spacing_sd", "mm", 1e3, kStatisticFloor});
  }
  return observables;
}

std::vector<double> stripReplicateStatistics(const std::vector<StripSeedPosition>& seeds,
                                             bool with_impacts) {
  std::vector<double> lateral;
  std::vector<double> along;
  for (const StripSeedPosition& seed : seeds) {
    lateral.push_back(seed.position.y());
    along.push_back(seed.position.x());
  }
  std::sort(along.begin(), along.end());
  std::vector<double> gaps;
  for (std::size_t i = 1; i < along.size(); ++i)
    gaps.push_back(along[i] - along[i - 1]);
  std::vector<double> statistics{mean(lateral), standardDeviation(lateral), mean(along),
                                 standardDeviation(gaps)};
  if (with_impacts) {
    std::vector<double> roll_along;
    std::vector<double> roll_lateral;
    std::vector<double> impact_lateral;
    std::vector<double> impact_along;
    for (const StripSeedPosition& seed : seeds) {
      if (!seed.impact)
        continue;
      roll_along.push_back(seed.position.x() - seed.impact->x());
      roll_lateral.push_back(seed.position.y() - seed.impact->y());
      impact_lateral.push_back(seed.impact->y());
      impact_along.push_back(seed.impact->x());
    }
    statistics.push_back(mean(roll_along));
    statistics.push_back(standardDeviation(roll_lateral));
    statistics.push_back(standardDeviation(impact_lateral));
    // x_mean minus roll_along, but without the roll's scatter: the flight's shift along
    // travel (air drag, release timing) shows here above the noise that rolling adds to x_mean.
    statistics.push_back(mean(impact_along));
    // The spacing of the impacts, likewise: release timing and belt speed without the roll.
    std::sort(impact_along.begin(), impact_along.end());
    std::vector<double> impact_gaps;
    for (std::size_t i = 1; i < impact_along.size(); ++i)
      impact_gaps.push_back(impact_along[i] - impact_along[i - 1]);
    statistics.push_back(standardDeviation(impact_gaps));
  }
  return statistics;
}

std::vector<StripSeedPosition> simulateStripSeeds(const std::string& layout_path,
                                                  const std::vector<std::string>& overrides,
                                                  const PatchProvider& patches, std::uint64_t seed,
                                                  double position_error) {
  const StripExperiment experiment = loadStripExperiment(layout_path, overrides);
  const Layout& layout = experiment.layout.bound.settings;
  const StripRunResult result = runStripTwin(layout, experiment.species(), patches,
                                             {.threads = 1, .seed = seed, .progress = {}});
  std::mt19937_64 camera(seed ^ 0xca3e7a0000000001ULL);
  // seeds::standardNormal, not std::normal_distribution: the same errors with every compiler.
  const auto error = [position_error](std::mt19937_64& engine) {
    return position_error * seeds::standardNormal(engine);
  };
  std::vector<StripSeedPosition> seeds;
  for (const SeedOutcome& outcome : result.seeds) {
    const double row_line = layout.wheel.rows_y.at(static_cast<std::size_t>(outcome.row));
    StripSeedPosition seed_position;
    seed_position.position = {outcome.final_position.x() + error(camera),
                              outcome.final_position.y() - row_line + error(camera)};
    seed_position.impact = Eigen::Vector2d(outcome.impact_point.x() + error(camera),
                                           outcome.impact_point.y() - row_line + error(camera));
    seeds.push_back(seed_position);
  }
  return seeds;
}

DiagnosisProblem stripProblem(const MeasuredData& data, const ProblemSettings& settings) {
  DiagnosisProblem problem;
  const bool with_impacts = data.hasImpacts();
  problem.observables = stripObservables(with_impacts);
  problem.candidates = stripCandidates();
  problem.layout_path =
      settings.layout_path.empty() ? "configs/strip_width_bench.yaml" : settings.layout_path;

  // Conditions in the order (variety, speed) first appear; replicates likewise.
  struct Group {
    std::string variety;
    double speed = 0.0;
    std::map<int, std::vector<StripSeedPosition>> replicates;
  };
  std::vector<Group> groups;
  for (const StripMeasurement& row : data.strip) {
    auto group = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
      return g.variety == row.variety && g.speed == row.belt_speed;
    });
    if (group == groups.end()) {
      groups.push_back({row.variety, row.belt_speed, {}});
      group = groups.end() - 1;
    }
    group->replicates[row.replicate].push_back({row.position, row.impact});
  }
  std::vector<int> seeds_per_run;
  for (const Group& group : groups) {
    Condition condition;
    condition.label = fmt::format("{} at {:.2f} m/s", group.variety, group.speed);
    condition.factors = {{"belt_speed_mps", group.speed}};
    condition.holdout_group = fmt::format("{:.2f} m/s", group.speed);
    std::size_t seeds = 0;
    for (const auto& [replicate, positions] : group.replicates) {
      condition.measured.push_back(stripReplicateStatistics(positions, with_impacts));
      seeds += positions.size();
    }
    seeds_per_run.push_back(static_cast<int>(
        std::lround(static_cast<double>(seeds) / static_cast<double>(group.replicates.size()))));
    problem.conditions.push_back(std::move(condition));
  }

  const auto conditionOverrides = [groups, seeds_per_run, settings](std::size_t c) {
    return std::vector<std::string>{fmt::format("seeds.variety={}", groups[c].variety),
                                    fmt::format("belt.speed_mps={:.17g}", groups[c].speed),
                                    fmt::format("seeds.max_count={}", seeds_per_run[c])};
  };
  const std::string layout_path = problem.layout_path;
  const auto load = [layout_path, settings](const std::vector<std::string>& overrides) {
    return loadStripExperiment(layout_path, withFidelity(settings, overrides));
  };
  for (std::size_t c = 0; c < groups.size(); ++c) {
    const StripExperiment experiment = load(conditionOverrides(c));
    const std::vector<PlannedSeed> plan = [&] {
      std::mt19937_64 random(1);
      return planStripSeeds(experiment.layout.bound.settings, experiment.species(), random);
    }();
    if (static_cast<int>(plan.size()) < seeds_per_run[c])
      problem.notes.push_back(fmt::format(
          "{}: the layout's tray holds {} seeds per pass, the data has {} per replicate; the "
          "simulation compares {} (lengthen tray.length_mm to match)",
          problem.conditions[c].label, plan.size(), seeds_per_run[c], plan.size()));
  }
  checkCandidates(problem.candidates, [&](const std::vector<std::string>& overrides) {
    std::vector<std::string> all = conditionOverrides(0);
    all.insert(all.end(), overrides.begin(), overrides.end());
    load(all);
  });

  const double position_error = settings.position_error;
  const PatchProvider patches = settings.patches;
  problem.simulate = [=](std::size_t c, const std::vector<std::string>& overrides,
                         std::uint64_t seed) {
    std::vector<std::string> all = withFidelity(settings, conditionOverrides(c));
    all.insert(all.end(), overrides.begin(), overrides.end());
    return stripReplicateStatistics(
        simulateStripSeeds(layout_path, all, patches, seed, position_error), with_impacts);
  };
  return problem;
}

DiagnosisProblem throwingProblem(const MeasuredData& data, const ProblemSettings& settings) {
  DiagnosisProblem problem;
  problem.observables = {{"bounce", "mm", 1e3, kStatisticFloor},
                         {"roll", "mm", 1e3, kStatisticFloor}};
  problem.candidates = throwingCandidates();
  problem.layout_path =
      settings.layout_path.empty() ? "configs/throwing_test.yaml" : settings.layout_path;
  struct Group {
    std::string variety;
    double height = 0.0;
    double inclination = 0.0;
    std::string orientation;
    std::vector<std::vector<double>> rows;
    bool means = false; // replicate 0: a row is the paper's mean of its replicates
  };
  std::vector<Group> groups;
  for (const ThrowMeasurement& row : data.throws) {
    auto group = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
      return g.variety == row.variety && g.height == row.height &&
             g.inclination == row.inclination && g.orientation == row.orientation;
    });
    if (group == groups.end()) {
      groups.push_back({row.variety, row.height, row.inclination, row.orientation, {}, false});
      group = groups.end() - 1;
    }
    group->rows.push_back({row.bounce, row.roll});
    group->means = group->means || row.replicate == 0;
  }
  constexpr int kPaperReplicates = 5; // paper section 4.1: 5 throws per condition
  for (const Group& group : groups) {
    Condition condition;
    const double degrees = group.inclination * 180.0 / std::numbers::pi;
    condition.label = fmt::format("{} {} from {:.0f} mm on {:.0f} deg", group.variety,
                                  group.orientation, group.height * 1e3, degrees);
    condition.factors = {{"height_mm", group.height * 1e3}, {"inclination_deg", degrees}};
    condition.holdout_group = fmt::format("{:.0f} deg", degrees);
    condition.measured = group.rows;
    condition.replicates_per_row = group.means ? kPaperReplicates : 1;
    problem.conditions.push_back(std::move(condition));
  }
  if (std::any_of(groups.begin(), groups.end(), [](const Group& g) { return g.means; }))
    problem.notes.push_back(
        "rows with replicate 0 are the paper's means of 5 throws: their spread is taken from "
        "the simulated replicates");

  const auto conditionOverrides = [groups](std::size_t c) {
    const Group& group = groups[c];
    return std::vector<std::string>{fmt::format("seeds.variety={}", group.variety),
                                    fmt::format("throwing.height_mm={:.17g}", group.height * 1e3),
                                    fmt::format("throwing.inclination_deg={:.17g}",
                                                group.inclination * 180.0 / std::numbers::pi),
                                    fmt::format("throwing.orientation={}", group.orientation),
                                    "throwing.replicates=1"};
  };
  const std::string layout_path = problem.layout_path;
  const auto load = [layout_path, settings](const std::vector<std::string>& overrides) {
    return loadStripExperiment(layout_path, withFidelity(settings, overrides));
  };
  for (std::size_t c = 0; c < groups.size(); ++c)
    load(conditionOverrides(c));
  checkCandidates(problem.candidates, [&](const std::vector<std::string>& overrides) {
    std::vector<std::string> all = conditionOverrides(0);
    all.insert(all.end(), overrides.begin(), overrides.end());
    load(all);
  });
  const PatchProvider patches = settings.patches;
  problem.simulate = [=](std::size_t c, const std::vector<std::string>& overrides,
                         std::uint64_t seed) {
    std::vector<std::string> all = conditionOverrides(c);
    all.insert(all.end(), overrides.begin(), overrides.end());
    const StripExperiment experiment = load(all);
    const ThrowingRun run = runThrowingTest(experiment.layout.bound.settings, experiment.species(),
                                            patches, {.threads = 1, .seed = seed, .progress = {}});
    const ThrowRecord& record = run.throws.at(0);
    return std::vector<double>{record.bounce, record.roll};
  };
  return problem;
}

std::string separatingMeasurement(const std::string& effect_a, const std::string& effect_b) {
  const auto pair = [&](const std::string& x, const std::string& y) {
    return (effect_a == x && effect_b == y) || (effect_a == y && effect_b == x);
  };
  const auto either = [&](const std::string& x) { return effect_a == x || effect_b == x; };
  if (pair("lateral_release_velocity", "soil_roughness"))
    return "impact positions (impact_x_mm, impact_y_mm): a lateral release velocity scatters "
           "the impact points, soil roughness only the roll after impact";
  if (pair("release_jitter", "belt_speed_ripple"))
    return "a run at a second wheel speed or a longer pass: jitter scatters each release "
           "independently, a ripple shifts neighbouring seeds together at its frequency";
  if (pair("soil_cohesion", "rolling_resistance") || pair("soil_cohesion", "seed_shape") ||
      pair("rolling_resistance", "seed_shape"))
    return "throwing tests from several heights and on 15 degrees: adhesion holds slow seeds "
           "and matters most for small drops, rolling resistance scales with the normal force "
           "at every speed, the shape changes how a seed tumbles on the plane";
  if (either("air_drag"))
    return "impact positions at the fastest belt speed, more replicates there when the data "
           "already hold them: drag grows with the square of the relative air speed and shifts "
           "the impact point back along travel, what happens on the soil does not";
  if (either("tray_cross_slope"))
    return "the tray's level, or throwing tests on a level plane: a cross slope shifts every "
           "seed the same way";
  return "impact positions and throwing tests at two heights, which separate what happens in "
         "flight from what happens on the soil";
}

} // namespace seedtwin::diagnose
