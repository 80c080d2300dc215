// The diagnosis's confusion study (issue "Diagnose", a benchmark, not CI): for each effect of
// the catalog, several trials with the effect hidden at a value drawn from its range, and a
// control trial of the baseline; prints, per effect, how often the diagnosis named it, what
// it named instead, and the time per diagnosis.
//
//   bench/diagnose_confusion [--trials N] [--threads T] [--replicates R] [--effect NAME]
//                            [--impacts] [--speeds 0.5,1.0,1.5] [--only-trial K]
//
// A trial that names nothing prints its two leading candidates and the measurement that
// would separate them (diagnose::separatingMeasurement). --only-trial reruns one trial of a
// study with the same hidden value and seeds.

#include "twin/diagnose/diagnosis_problem.h"
#include "twin/diagnose/effect_catalog.h"
#include "twin/diagnose/measured_data.h"
#include "twin/diagnose/synthetic_data.h"

#include <CLI/CLI.hpp>
#include <chrono>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <map>

using namespace seedtwin::diagnose;

int main(int argc, char** argv) {
  CLI::App app("seedtwin diagnosis confusion study");
  int trials = 3;
  int threads = 2;
  int replicates = 3;
  std::string only;
  bool impacts = false;
  std::vector<double> speeds{0.5, 0.75, 1.0, 1.25, 1.5};
  app.add_option("--trials", trials, "Trials per effect");
  app.add_option("--threads", threads, "Threads");
  app.add_option("--replicates", replicates, "Measured and simulated replicates");
  app.add_option("--effect", only, "Only this effect, or (none) for the control");
  app.add_flag("--impacts", impacts, "Measured data with impact points");
  app.add_option("--speeds", speeds, "Belt speeds, m/s")->delimiter(',');
  std::string dump;
  app.add_option("--dump", dump, "Write each trial's synthetic CSV into this folder");
  std::vector<std::string> extra;
  app.add_option("--set", extra, "Extra layout overrides for data and simulation");
  int only_trial = -1;
  app.add_option("--only-trial", only_trial, "Run only this trial (0-based) of each effect");
  CLI11_PARSE(app, argc, argv);

  std::vector<Candidate> candidates = stripCandidates();
  std::vector<std::pair<std::string, std::vector<std::string>>> cases{{"(none)", {}}};
  std::mt19937_64 random(20261213);
  std::map<std::string, std::vector<HiddenEffect>> hidden;
  for (const Candidate& candidate : candidates)
    for (int trial = 0; trial < trials; ++trial)
      hidden[candidate.effect].push_back(drawHiddenEffect(candidate, random));

  int identified_effects = 0;
  int studied_effects = 0;
  std::vector<std::string> effects{"(none)"};
  for (const Candidate& candidate : candidates)
    effects.push_back(candidate.effect);
  for (const std::string& effect : effects) {
    if (!only.empty() && effect != only)
      continue;
    const int count = effect == "(none)" ? 1 : trials;
    int correct = 0;
    std::string named_list;
    double seconds = 0.0;
    int run_trials = 0;
    for (int trial = 0; trial < count; ++trial) {
      if (only_trial >= 0 && trial != only_trial)
        continue;
      ++run_trials;
      SyntheticStripSettings synthetic;
      synthetic.belt_speeds = speeds;
      synthetic.replicates = replicates;
      synthetic.impacts = impacts;
      synthetic.seed = 1000 + static_cast<std::uint64_t>(trial);
      synthetic.overrides = extra;
      double truth = 0.0;
      if (effect != "(none)") {
        const HiddenEffect& h = hidden[effect][static_cast<std::size_t>(trial)];
        synthetic.overrides.insert(synthetic.overrides.end(), h.overrides.begin(),
                                   h.overrides.end());
        truth = h.value;
      }
      const auto start = std::chrono::steady_clock::now();
      const std::string csv = syntheticStripCsv(synthetic);
      if (!dump.empty())
        std::ofstream(fmt::format("{}/{}-{}.csv", dump, effect, trial)) << csv;
      const MeasuredData data = parseMeasuredData(csv, "synthetic.csv");
      ProblemSettings problem_settings;
      problem_settings.layout_path = synthetic.layout_path;
      problem_settings.layout_overrides = extra;
      const DiagnosisProblem problem = stripProblem(data, problem_settings);
      DiagnosisSettings settings;
      settings.simulated_replicates = replicates;
      settings.threads = threads;
      settings.seed = 77 + static_cast<std::uint64_t>(trial);
      const Diagnosis diagnosis = diagnose(problem.observables, problem.conditions,
                                           problem.simulate, problem.candidates, settings);
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::string named =
          diagnosis.named ? diagnosis.candidates[*diagnosis.named].candidate.effect : "(none)";
      const bool right = named == effect;
      correct += right ? 1 : 0;
      std::string detail = named;
      if (diagnosis.named && !diagnosis.candidates[*diagnosis.named].candidate.discrete) {
        const CandidateResult& result = diagnosis.candidates[*diagnosis.named];
        detail += fmt::format(" {:.3g} [{:.3g}, {:.3g}] (true {:.3g})", result.value,
                              result.interval_low, result.interval_high, truth);
      }
      named_list += (named_list.empty() ? "" : "; ") + detail;
      std::cout << fmt::format("  {} trial {}: named {}; best score {:.1f}, runner-up {:.1f}\n",
                               effect, trial, detail, diagnosis.candidates[0].score,
                               diagnosis.candidates.size() > 1 ? diagnosis.candidates[1].score
                                                               : 0.0)
                << std::flush;
      if (!diagnosis.named && diagnosis.candidates.size() > 1) {
        const std::string& leader = diagnosis.candidates[0].candidate.effect;
        const std::string& runner_up = diagnosis.candidates[1].candidate.effect;
        std::cout << fmt::format("    leading: {} ({:.1f}), {} ({:.1f}); would separate them: {}\n",
                                 leader, diagnosis.candidates[0].score, runner_up,
                                 diagnosis.candidates[1].score,
                                 separatingMeasurement(leader, runner_up))
                  << std::flush;
      }
    }
    if (run_trials == 0)
      continue;
    if (effect != "(none)") {
      ++studied_effects;
      identified_effects += correct * 5 >= run_trials * 4 ? 1 : 0;
    }
    std::cout << fmt::format("{:<26} {}/{} identified, {:.0f} s per diagnosis: {}\n", effect,
                             correct, run_trials, seconds / run_trials, named_list)
              << std::flush;
  }
  std::cout << fmt::format("{} of {} effects identified in at least 80 % of their trials\n",
                           identified_effects, studied_effects);
  return 0;
}
