#pragma once
// A measured data set turned into what the diagnosis engine (twin/diagnose/diagnosis.h)
// needs: conditions with their measured replicate statistics, the observables, a simulator
// of one replicate run at a condition, and the candidate effects.
//
// Strip runs: a condition is (variety, belt speed); a replicate is one pass of the tray. Its
// observables, computed the same way from measured and simulated seeds:
//   lateral_mean, lateral_sd    mean and SD of y (from the seed's row line)
//   x_mean                      mean final x along travel
//   spacing_sd                  SD of the gaps between consecutive final x (sorted)
//   with impact points also: roll_along (mean x - impact x), roll_lateral_sd (SD of
//   y - impact y), impact_lateral_sd (SD of impact y), impact_x_mean (mean impact x) and
//   impact_spacing_sd (SD of the gaps between consecutive impact x).
// The simulated positions get the camera's position error (Gaussian, `position_error` per
// coordinate) that the measured ones carry, so a perfect model matches in distribution.
// Throwing tests: a condition is (variety, height, inclination, orientation); a replicate is
// one throw; observables bounce and roll.

#include "twin/diagnose/diagnosis.h"
#include "twin/diagnose/measured_data.h"
#include "twin/strip_twin.h"

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace seedtwin::diagnose {

struct ProblemSettings {
  std::string layout_path; // "" = the built-in layout of the experiment
  std::vector<std::string> layout_overrides;
  double position_error = 0.5e-3; // m, SD per coordinate (camera, paper 5.4 bench)
  std::string fidelity = "rigid"; // tray.soil_model for every simulated run
  PatchProvider patches;          // for the dem fidelity
};

struct DiagnosisProblem {
  std::vector<Observable> observables;
  std::vector<Condition> conditions;
  ReplicateSimulator simulate;
  std::vector<Candidate> candidates;
  std::string layout_path;        // the layout the simulations use
  std::vector<std::string> notes; // what the report must say about the set-up
};

// A seed as the strip statistics see it.
struct StripSeedPosition {
  Eigen::Vector2d position = Eigen::Vector2d::Zero(); // m, y from the row line
  std::optional<Eigen::Vector2d> impact;
};

std::vector<Observable> stripObservables(bool with_impacts);
// One replicate's observables (stripObservables order); NaN where too few seeds.
std::vector<double> stripReplicateStatistics(const std::vector<StripSeedPosition>& seeds,
                                             bool with_impacts);

// One simulated pass of the strip bench: each seed's final (and impact) position from its row
// line, with the camera's position error added from a stream of its own.
std::vector<StripSeedPosition> simulateStripSeeds(const std::string& layout_path,
                                                  const std::vector<std::string>& overrides,
                                                  const PatchProvider& patches, std::uint64_t seed,
                                                  double position_error);

DiagnosisProblem stripProblem(const MeasuredData& data, const ProblemSettings& settings);
DiagnosisProblem throwingProblem(const MeasuredData& data, const ProblemSettings& settings);

// Which extra measurement would tell two candidate effects apart (the physics of how each
// moves the seeds), for a report that cannot name a cause.
std::string separatingMeasurement(const std::string& effect_a, const std::string& effect_b);

} // namespace seedtwin::diagnose
