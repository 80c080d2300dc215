// `seedtwin validate [--quick] [--fidelity rigid|dem] --out DIR`: every experiment at the
// paper's conditions, compared with the paper's numbers and trends (twin/validation/,
// docs/validation.md); validation.md, validation.json and the trend charts all-or-nothing.
// Exits 0 whether or not the twin agrees with the paper; 2 for bad input.

#include "twin/cli/commands.h"
#include "twin/cli/run_support.h"
#include "twin/io/output_set.h"
#include "twin/progress.h"
#include "twin/validation/validation_report.h"
#include "twin/validation/validation_runs.h"
#include "twin/version.h"

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <iostream>
#include <memory>

namespace seedtwin::cli {

namespace {

struct ValidateOptions {
  bool quick = false;
  std::string fidelity; // empty: rigid with --quick, dem without
  std::string out;
  std::string paper_values; // empty: the built-in configs/paper/paper_values.yaml
  std::string cache;
};

// A folder we can write into, checked before any run so a bad --out costs nothing.
void checkOutputFolder(const std::filesystem::path& out) {
  std::error_code error;
  if (std::filesystem::exists(out, error) && !std::filesystem::is_directory(out, error))
    throw std::invalid_argument(fmt::format(
        "--out '{}' is a file, not a folder; name a folder for the report", out.string()));
  const std::filesystem::path parent = std::filesystem::absolute(out, error).parent_path();
  if (!std::filesystem::is_directory(parent, error))
    throw std::invalid_argument(
        fmt::format("--out '{}': its parent folder '{}' does not exist; create it first",
                    out.string(), parent.string()));
}

validation::ValidationPlan planOf(const ValidateOptions& options,
                                  const validation::PaperValues& paper) {
  validation::ValidationPlan plan =
      options.quick ? validation::quickPlan(paper) : validation::fullPlan(paper);
  if (!options.fidelity.empty())
    plan.fidelity =
        options.fidelity == "rigid" ? validation::Fidelity::Rigid : validation::Fidelity::Dem;
  return plan;
}

validation::ReportHeader headerOf(const validation::ValidationPlan& plan,
                                  const validation::PaperValues& paper,
                                  const CommandContext& context) {
  validation::ReportHeader header;
  header.fidelity = validation::fidelityName(plan.fidelity);
  header.quick = plan.quick;
  header.piling_replicates = plan.piling_replicates;
  header.throwing_replicates = plan.throwing_replicates;
  header.strip_replicates = plan.strip_replicates;
  header.paper_replicates = paper.replicates;
  header.piling_seed_count = plan.piling_seed_count ? std::to_string(*plan.piling_seed_count)
                                                    : std::string("the layout's piling.seed_count");
  header.paper_file = paper.file;
  header.paper_source = paper.source;
  header.agreement_relative = paper.agreement_relative;
  header.seed = context.seed;
  header.threads = context.threads;
  header.version = fmt::format("seedtwin {} (git {}, {})", versionString(), gitHash(), buildType());
  return header;
}

int runValidate(const ValidateOptions& options, CommandContext& context) {
  const double start = steadySeconds();
  checkOutputFolder(options.out);
  const validation::PaperValues paper = validation::loadPaperValues(options.paper_values);
  const validation::ValidationPlan plan = planOf(options, paper);
  validation::ReportHeader header = headerOf(plan, paper, context);

  // Every condition's layout is loaded and checked before the first run.
  const std::vector<validation::Condition> conditions = validation::requiredConditions(paper);
  const std::vector<validation::PlannedCondition> planned =
      validation::planConditions(conditions, plan, context.seed);
  for (const validation::Condition& condition : conditions)
    if (!validation::planRuns(plan, condition))
      header.skipped.push_back(condition.key() + " (--quick runs heaps of " +
                               fmt::format("{}", fmt::join(plan.piling_varieties, ", ")) +
                               " only)");
  context.logger->info("validate: {} conditions at fidelity {}{}; reference values from {}",
                       planned.size(), validation::fidelityName(plan.fidelity),
                       plan.quick ? " (--quick)" : "", paper.file);

  RunOptions run_options;
  run_options.cache = options.cache;
  const PatchProvider patches = cachedPatches(run_options, context);
  // A progress line only where a run lasts: rigid runs take milliseconds per seed.
  const bool progress_line = plan.fidelity == validation::Fidelity::Dem;
  const validation::TwinOptionsFor twin_options = [&context, progress_line](std::uint64_t seed) {
    TwinRunOptions twin = twinProgress(context, seed).options;
    if (!progress_line)
      twin.progress = nullptr;
    return twin;
  };
  validation::Measurements measurements;
  for (size_t i = 0; i < planned.size(); ++i) {
    const double condition_start = steadySeconds();
    const validation::ConditionMeasurements measured =
        validation::runCondition(planned[i], plan, patches, twin_options);
    const double seconds = steadySeconds() - condition_start;
    const std::string key = planned[i].condition.key();
    int replicates = 0;
    for (const auto& [measure, values] : measured.replicates)
      replicates = std::max(replicates, static_cast<int>(values.size()));
    context.logger->info(
        "[{}/{}] {}: {} replicate(s), {:.1f} s{}", i + 1, planned.size(), key, replicates, seconds,
        measured.not_settled > 0
            ? fmt::format(", {} not at rest by run.time_limit_s", measured.not_settled)
            : "");
    header.runs.push_back({key, replicates, measured.not_settled, seconds, measured.note});
    measurements[key] = measured;
  }

  const validation::ValidationResult result = validation::compareWithPaper(paper, measurements);
  header.wall_seconds = steadySeconds() - start;
  io::OutputSet output(options.out);
  output.stageText("validation.md", validation::validationMarkdown(result, header));
  output.stageText("validation.json", validation::validationJson(result, header));
  for (const validation::TrendChart& chart : validation::trendCharts(result))
    plots::writeChart({chart.panel}, output.stagePath(chart.file_stem + ".png"),
                      output.stagePath(chart.file_stem + ".svg"));
  output.commit();

  int agree = 0;
  int compared = 0;
  for (const validation::ValueResult& row : result.values) {
    compared += row.difference ? 1 : 0;
    agree += row.agreement == validation::Agreement::Agrees ? 1 : 0;
  }
  int reproduced = 0;
  for (const validation::TrendResult& row : result.trends)
    reproduced += row.verdict.reproduced ? 1 : 0;
  std::cout << fmt::format("{} of {} paper numbers agree, {} of {} trends reproduced; "
                           "report in {}/validation.md\n",
                           agree, compared, reproduced, result.trends.size(), options.out);
  context.logger->info("validate: total {:.1f} s", steadySeconds() - start);
  return kExitSuccess;
}

} // namespace

void addValidateCommand(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<ValidateOptions>();
  CLI::App* command = app.add_subcommand(
      "validate", "Run every experiment at the paper's conditions and compare with its "
                  "measurements: validation.md, validation.json, charts (docs/validation.md)");
  command->add_flag("--quick", options->quick,
                    "Rigid soil, two small SN42 heaps: well under a minute, for CI");
  command
      ->add_option("--fidelity", options->fidelity,
                   "Soil under the seeds: rigid (a plane, ms per seed) or dem (the EEPA "
                   "bed as shipped); default rigid with --quick, dem without")
      ->check(CLI::IsMember({"rigid", "dem"}));
  command->add_option("--out", options->out, "Output folder for the report")->required();
  command->add_option(
      "--paper-values", options->paper_values,
      fmt::format("Reference values (default: the built-in {})", validation::kPaperValuesFile));
  command->add_option("--cache", options->cache,
                      "Folder of cached settled soil beds (default ~/.cache/seedtwin)");
  command->callback([&action, options] {
    action = [options](CommandContext& context) { return runValidate(*options, context); };
  });
}

} // namespace seedtwin::cli
