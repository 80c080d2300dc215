// `seedtwin diagnose --measured FILE.csv [--config LAYOUT.yaml] --out DIR`: where the twin
// disagrees with measured data, which effect of its catalog explains it, the extended layout
// and the gain on held-out conditions (twin/diagnose/diagnosis.h). Screening runs at the rigid
// soil fidelity by default (docs/fidelity.md); every output is written all-or-nothing.

#include "twin/cli/commands.h"
#include "twin/cli/layout_options.h"
#include "twin/config/config_files.h"
#include "twin/diagnose/diagnosis_problem.h"
#include "twin/diagnose/diagnosis_report.h"
#include "twin/diagnose/measured_data.h"
#include "twin/io/output_set.h"
#include "twin/plots/chart.h"
#include "twin/soil_patch_cache.h"
#include "twin/strip_experiment.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <memory>

namespace seedtwin::cli {

namespace {

struct DiagnoseOptions {
  LayoutOptions layout;
  std::string measured;
  std::string out;
  std::string fidelity = "rigid";
  int replicates = 4;
  int grid_values = 5;
  double position_error_mm = 0.5;
  // Confirmation of a named cause at a second fidelity (the full twin by default).
  bool confirm = false;
  std::string confirm_fidelity = "dem";
  int confirm_conditions = 2;
  int confirm_replicates = 2;
  int confirm_seeds = 6; // strip runs: seeds per pass (seeds.max_count), 0 = all
};

// The layout the extended model includes: a file on disk by its absolute path, a built-in one
// copied next to the report (with what it includes), so extended.yaml runs from anywhere.
std::string includableLayout(const std::string& layout, io::OutputSet& output) {
  if (std::filesystem::exists(layout))
    return std::filesystem::absolute(layout).string();
  for (const auto& [name, text] : config::builtInConfigFiles())
    output.stageText(name, std::string(text));
  return layout;
}

// Runs the named cause again at the confirming fidelity on a few conditions spread over the
// data (the slowest and fastest belt speed by default) and stores the result in the
// diagnosis; returns what the report must say about it.
template <class ProblemAt>
std::vector<std::string> confirmNamedCause(const DiagnoseOptions& options,
                                           diagnose::MeasuredKind kind, const ProblemAt& problemAt,
                                           const diagnose::DiagnosisSettings& screening,
                                           diagnose::Diagnosis& diagnosis, spdlog::logger& logger) {
  if (!diagnosis.named) {
    logger.info("diagnose: no cause is named, so there is nothing to confirm");
    return {"--confirm: no cause was named, so nothing was confirmed."};
  }
  std::vector<std::string> notes;
  std::vector<std::string> overrides;
  std::vector<bool> used(diagnosis.observables.size(), true);
  if (kind == diagnose::MeasuredKind::Strip && options.confirm_seeds > 0) {
    overrides.push_back(fmt::format("seeds.max_count={}", options.confirm_seeds));
    // The first N seeds of a pass lie at its start: their mean x is not the pass's.
    for (std::size_t k = 0; k < used.size(); ++k)
      if (diagnosis.observables[k].name == "x_mean")
        used[k] = false;
    notes.push_back(fmt::format(
        "The confirmation ran the first {} seeds of each pass (seeds.max_count) to keep the "
        "{} fidelity affordable, so it does not compare x_mean.",
        options.confirm_seeds, options.confirm_fidelity));
  }
  const diagnose::DiagnosisProblem confirming = problemAt(options.confirm_fidelity, overrides);
  diagnose::DiagnosisSettings settings = screening;
  settings.simulated_replicates = options.confirm_replicates;
  const std::vector<std::size_t> conditions =
      diagnose::spreadConditions(diagnosis.conditions.size(), options.confirm_conditions);
  const diagnose::CandidateResult& named = diagnosis.candidates[*diagnosis.named];
  logger.info("diagnose: confirming {} = {:.4g} at the {} fidelity on {} condition(s), {} "
              "replicate(s) each",
              named.candidate.key, named.value, options.confirm_fidelity, conditions.size(),
              options.confirm_replicates);
  // A confirming run that stops (a health check of the DEM bed, say) must not cost the
  // screening's results: the report says what stopped it.
  try {
    diagnosis.confirmation =
        diagnose::confirmCause(diagnosis, named, conditions, used, confirming.simulate,
                               options.confirm_fidelity, settings);
    diagnosis.simulations += diagnosis.confirmation->simulations;
  } catch (const std::exception& error) {
    logger.error("diagnose: the confirmation at the {} fidelity stopped: {}",
                 options.confirm_fidelity, error.what());
    diagnose::Confirmation failed;
    failed.fidelity = options.confirm_fidelity;
    failed.conditions = conditions;
    failed.observables_used = used;
    failed.failure = error.what();
    failed.baseline_error.assign(diagnosis.observables.size(), std::nan(""));
    failed.extended_error = failed.baseline_error;
    diagnosis.confirmation = failed;
  }
  return notes;
}

int runDiagnose(const DiagnoseOptions& options, CommandContext& context) {
  const auto start = std::chrono::steady_clock::now();
  const std::string default_layout = options.layout.config;
  // The tray's size bounds plausible positions; any layout of the right kind gives it.
  const StripExperiment reference = loadStripExperiment(default_layout, options.layout.overrides);
  diagnose::MeasuredDataLimits limits;
  limits.tray_length = reference.layout.bound.settings.tray.length;
  limits.tray_width = reference.layout.bound.settings.tray.width;
  const diagnose::MeasuredData data = diagnose::readMeasuredData(options.measured, limits);
  std::vector<std::string> warnings;
  for (const diagnose::MeasuredWarning& warning : data.warnings) {
    warnings.push_back(warning.message);
    context.logger->warn("{}: {}", options.measured, warning.message);
  }

  const PatchProvider dem_patches = cachedSoilPatches(defaultCacheFolder(), 1, context.logger);
  const auto problemAt = [&](const std::string& fidelity,
                             const std::vector<std::string>& extra_overrides) {
    diagnose::ProblemSettings problem_settings;
    problem_settings.layout_path = options.layout.config;
    problem_settings.layout_overrides = options.layout.overrides;
    problem_settings.layout_overrides.insert(problem_settings.layout_overrides.end(),
                                             extra_overrides.begin(), extra_overrides.end());
    problem_settings.position_error = options.position_error_mm * 1e-3;
    problem_settings.fidelity = fidelity;
    if (fidelity == "dem")
      problem_settings.patches = dem_patches;
    switch (data.kind) {
    case diagnose::MeasuredKind::Strip:
      return diagnose::stripProblem(data, problem_settings);
    case diagnose::MeasuredKind::Throwing:
      return diagnose::throwingProblem(data, problem_settings);
    case diagnose::MeasuredKind::Piling:
      break;
    }
    throw std::invalid_argument(
        "diagnose: piling data cannot be screened yet: one heap costs about 5 CPU minutes at "
        "the only fidelity a heap has (twin/piling_experiment.h); compare heaps with `seedtwin "
        "validate` or calibrate them with `seedtwin calibrate`");
  };
  const diagnose::DiagnosisProblem problem = problemAt(options.fidelity, {});
  for (const std::string& note : problem.notes)
    context.logger->info("{}", note);

  diagnose::DiagnosisSettings settings;
  settings.simulated_replicates = options.replicates;
  settings.grid_values = options.grid_values;
  settings.seed = context.seed;
  settings.threads = context.threads;
  auto last_report = std::make_shared<double>(-1.0);
  settings.progress = [&context, start, last_report](std::size_t done, std::size_t total) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (context.quiet || (elapsed - *last_report < 5.0 && done != total))
      return;
    *last_report = elapsed;
    const double eta = done > 0 ? elapsed * static_cast<double>(total - done) / done : 0.0;
    std::cerr << fmt::format("diagnose: {}/{} runs, {:.0f} s, ETA {:.0f} s\n", done, total, elapsed,
                             eta);
  };
  context.logger->info("diagnosing {} ({} conditions, {} candidate effects) at the {} fidelity",
                       options.measured, problem.conditions.size(), problem.candidates.size(),
                       options.fidelity);
  diagnose::Diagnosis diagnosis = diagnose::diagnose(
      problem.observables, problem.conditions, problem.simulate, problem.candidates, settings);
  std::vector<std::string> confirmation_notes;
  if (options.confirm)
    confirmation_notes =
        confirmNamedCause(options, data.kind, problemAt, settings, diagnosis, *context.logger);

  diagnose::ReportContext report;
  report.data_file = options.measured;
  report.kind = diagnose::kindName(data.kind);
  report.fidelity = options.fidelity;
  report.layout = problem.layout_path;
  report.layout_overrides = options.layout.overrides;
  report.simulated_replicates = options.replicates;
  report.seed = context.seed;
  report.threads = context.threads;
  report.notes = problem.notes;
  report.notes.insert(report.notes.end(), confirmation_notes.begin(), confirmation_notes.end());
  report.warnings = warnings;
  if (!diagnosis.named && diagnosis.candidates.size() > 1)
    report.separating_measurement = diagnose::separatingMeasurement(
        diagnosis.candidates[0].candidate.effect, diagnosis.candidates[1].candidate.effect);

  io::OutputSet output(options.out);
  report.layout = includableLayout(problem.layout_path, output);
  report.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  output.stageText("extended.yaml", diagnose::extendedLayoutYaml(diagnosis, report));
  for (const std::string& factor : diagnose::diagnosisFactors(diagnosis))
    plots::writeChart(diagnose::residualPanels(diagnosis, factor),
                      output.stagePath("residuals_" + factor + ".png"),
                      output.stagePath("residuals_" + factor + ".svg"));
  report.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  output.stageText("report.md", diagnose::diagnosisMarkdown(diagnosis, report));
  output.stageText("report.json", diagnose::diagnosisJson(diagnosis, report));
  output.commit();
  std::cout << diagnosis.verdict << "\n"
            << fmt::format("{} simulations in {:.1f} s on {} thread(s); report in {}/\n",
                           diagnosis.simulations, report.wall_seconds, context.threads,
                           options.out);
  return kExitSuccess;
}

} // namespace

void addDiagnoseCommand(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<DiagnoseOptions>();
  CLI::App* command = app.add_subcommand(
      "diagnose", "Find what the twin gets wrong against measured data, name the cause among "
                  "its effects, write the extended layout and measure the gain");
  command
      ->add_option("--measured", options->measured,
                   "Measured CSV: strip, throwing or piling (docs/measured-data.md)")
      ->required();
  command->add_option("--config", options->layout.config,
                      "Layout of the measured bench (default: the experiment's built-in one)");
  command->add_option("--set", options->layout.overrides,
                      "Override a layout key, e.g. --set tray.length_mm=3000 (repeatable)");
  command->add_option("--out", options->out, "Output folder")->required();
  command->add_option("--fidelity", options->fidelity, "Soil of the simulations: rigid or dem")
      ->check(CLI::IsMember({"rigid", "dem"}));
  command
      ->add_option("--replicates", options->replicates,
                   "Simulated replicates per condition and parameter value (default 4)")
      ->check(CLI::Range(2, 100));
  command
      ->add_option("--grid-values", options->grid_values,
                   "Coarse parameter values profiled per candidate (default 5)")
      ->check(CLI::Range(3, 50));
  command
      ->add_option("--position-error-mm", options->position_error_mm,
                   "Camera position error per coordinate, given to simulated seeds "
                   "(default 0.5)")
      ->check(CLI::NonNegativeNumber);
  command->add_flag("--confirm", options->confirm,
                    "Confirm a named cause at a second fidelity (--confirm-fidelity, default the "
                    "DEM bed) on a few conditions");
  command
      ->add_option("--confirm-fidelity", options->confirm_fidelity,
                   "Soil of the confirming simulations: dem (default) or rigid")
      ->check(CLI::IsMember({"rigid", "dem"}));
  command
      ->add_option("--confirm-conditions", options->confirm_conditions,
                   "Conditions confirmed, spread over the data, ends first (default 2)")
      ->check(CLI::Range(1, 1000));
  command
      ->add_option("--confirm-replicates", options->confirm_replicates,
                   "Replicates per condition and model in the confirmation (default 2)")
      ->check(CLI::Range(2, 100));
  command
      ->add_option("--confirm-seeds", options->confirm_seeds,
                   "Strip data: seeds per simulated pass in the confirmation, 0 = all (default 6)")
      ->check(CLI::Range(0, 100000));
  command->callback([&action, options] {
    action = [options](CommandContext& context) { return runDiagnose(*options, context); };
  });
}

} // namespace seedtwin::cli
