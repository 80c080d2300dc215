// `seedtwin calibrate configs/piling_test.yaml --target 19.79 --factor KEY=LO:HI ...`: the
// paper's calibration (section 3.3, Tables 4-8) on the twin. A central composite design over
// the factors (layout keys, e.g. seed_soil.sliding_friction) is run through the piling test,
// one heap per design run and replicate, the angle of repose fitted with a quadratic response
// surface (twin/doe) and optimised to the measured angle. Writes report.md, report.json and
// design.csv all-or-nothing.

#include "twin/cli/commands.h"
#include "twin/cli/doe_factors.h"
#include "twin/cli/layout_options.h"
#include "twin/doe/calibration.h"
#include "twin/doe/report.h"
#include "twin/io/output_set.h"
#include "twin/piling_experiment.h"
#include "twin/strip_experiment.h"
#include "twin/sweep/grid.h"

#include <algorithm>
#include <fmt/format.h>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>

namespace seedtwin::cli {

namespace {

struct CalibrateOptions {
  LayoutOptions layout;
  double target = 0.0; // deg, measured angle of repose
  std::vector<std::string> factors;
  int centre_points = 5;
  int replicates = 1;
  std::string out = "seedtwin-calibration";
};

std::vector<std::string> runOverrides(const CalibrateOptions& options, const doe::Design& design,
                                      const std::vector<double>& natural) {
  std::vector<std::string> overrides = options.layout.overrides;
  for (size_t i = 0; i < design.factors.size(); ++i)
    overrides.push_back(fmt::format("{}={:.17g}", design.factors[i].name, natural[i]));
  overrides.push_back("piling.replicates=1"); // the design's replicates are the heaps
  return overrides;
}

int runCalibrate(const CalibrateOptions& options, CommandContext& context) {
  const doe::Design design = doe::centralComposite(parseFactors(options.factors),
                                                   {.kind = doe::CcdKind::rotatable,
                                                    .centre_points = options.centre_points,
                                                    .limits = doe::FactorLimits::axial_points});
  const auto experimentAt = [&](const std::vector<double>& natural) {
    return loadStripExperiment(options.layout.config, runOverrides(options, design, natural));
  };
  // Every run's layout is checked before the first heap: a bad key or value stops here. The
  // same pass finds each factor's lowest and highest value in the design.
  std::vector<double> lowest(design.factors.size(), std::numeric_limits<double>::infinity());
  std::vector<double> highest(design.factors.size(), -std::numeric_limits<double>::infinity());
  for (const doe::DesignRun& run : design.runs) {
    const std::vector<double> natural = design.natural(run);
    if (experimentAt(natural).layout.bound.settings.experiment.kind != ExperimentKind::PilingTest)
      throw std::invalid_argument("calibrate needs a piling_test layout (experiment.kind: "
                                  "piling_test), e.g. configs/piling_test.yaml");
    for (std::size_t i = 0; i < natural.size(); ++i) {
      lowest[i] = std::min(lowest[i], natural[i]);
      highest[i] = std::max(highest[i], natural[i]);
    }
  }
  // A factor must reach the heap: its lowest and highest value in the design, the others at
  // their centre, must give different piling inputs (twin/piling_experiment.h), or the
  // response would be flat.
  std::vector<double> centre;
  for (std::size_t i = 0; i < design.factors.size(); ++i)
    centre.push_back(0.5 * (lowest[i] + highest[i]));
  const auto inputsAt = [&](std::size_t i, double value) {
    std::vector<double> natural = centre;
    natural[i] = value;
    const StripExperiment experiment = experimentAt(natural);
    return pilingInputs(experiment.layout.bound.settings, experiment.species());
  };
  for (std::size_t i = 0; i < design.factors.size(); ++i) {
    const doe::Factor& factor = design.factors[i];
    if (inputsAt(i, lowest[i]) == inputsAt(i, highest[i])) {
      const std::string hint = pilingKeyHint(factor.name);
      throw std::invalid_argument(fmt::format(
          "--factor {}: the piling test does not read this key{}: the heap's inputs are the "
          "same at {:g} and {:g}, so the angle would not respond to it; calibrate a key the "
          "heap depends on (seed_soil.sliding_friction, tray.rigid.*, piling.*, seeds.*)",
          factor.name, hint.empty() ? "" : " (" + hint + ")", lowest[i], highest[i]));
    }
  }
  int evaluations = 0;
  const int total = static_cast<int>(design.runs.size()) * options.replicates;
  const doe::Evaluator evaluate = [&](const std::vector<double>& natural, int repetition) {
    const StripExperiment experiment = experimentAt(natural);
    std::vector<std::pair<std::string, std::string>> point;
    for (size_t i = 0; i < design.factors.size(); ++i)
      point.emplace_back(design.factors[i].name, fmt::format("{:.17g}", natural[i]));
    // The heap's seed comes from its design point and repetition, not from the run order:
    // the centre runs are heaps of their own (before, they were one heap over again and the
    // pure error was zero).
    const TwinRunOptions twin{.threads = context.threads,
                              .seed = sweep::runSeed(context.seed, point, repetition),
                              .progress = {}};
    const PilingRun heap =
        runPilingTest(experiment.layout.bound.settings, experiment.species(), twin);
    const double angle = heap.piles.front().angle * 180.0 / std::numbers::pi;
    ++evaluations;
    context.logger->info("calibration heap {}/{}: {:.2f} deg{}", evaluations, total, angle,
                         heap.piles.front().settled ? "" : " (not settled)");
    return angle;
  };
  doe::CalibrationSettings settings;
  settings.replicates = options.replicates;
  settings.response = "angle_of_repose_deg";
  settings.analysis.target = options.target;
  settings.analysis.robustness.physical_min = 0.0;
  settings.analysis.robustness.physical_max = 90.0;
  const doe::CalibrationResult result = doe::calibrate(design, evaluate, settings);
  io::OutputSet output(options.out);
  output.stageText("report.md", doe::analysisMarkdown(result.analysis));
  output.stageText("report.json", doe::analysisJson(result.analysis));
  output.stageText("design.csv", doe::designCsv(result.design));
  output.commit();
  std::cout << doe::analysisMarkdown(result.analysis);
  return kExitSuccess;
}

} // namespace

void addCalibrateCommand(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<CalibrateOptions>();
  CLI::App* command = app.add_subcommand(
      "calibrate", "Calibrate layout keys to a measured angle of repose through the piling test "
                   "(central composite design, response surface, desirability)");
  addLayoutOptions(*command, options->layout, true);
  command->add_option("--target", options->target, "Measured angle of repose, deg")->required();
  command
      ->add_option("--factor", options->factors,
                   "KEY=LOW:HIGH, the design's axial range, e.g. "
                   "seed_soil.sliding_friction=0.01:0.7 (two or more)")
      ->required();
  command->add_option("--centre-points", options->centre_points, "Centre runs (default 5)");
  command->add_option("--replicates", options->replicates, "Heaps per design run (default 1)");
  command->add_option("--out", options->out, "Output folder (default seedtwin-calibration)");
  command->callback([&action, options] {
    action = [options](CommandContext& context) { return runCalibrate(*options, context); };
  });
}

} // namespace seedtwin::cli
