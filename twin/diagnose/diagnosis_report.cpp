#include "twin/diagnose/diagnosis_report.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <set>

namespace seedtwin::diagnose {

namespace {

std::string jsonNumber(double value) {
  return std::isfinite(value) ? fmt::format("{:.6g}", value) : "null";
}

std::string jsonString(const std::string& text) {
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\')
      quoted += '\\';
    if (c == '\n') {
      quoted += "\\n";
      continue;
    }
    quoted += c;
  }
  return quoted + "\"";
}

double shown(const Observable& observable, double value) {
  return value * observable.display_scale;
}

std::string cell(double value) {
  return std::isfinite(value) ? fmt::format("{:.3g}", value) : "-";
}

// Held-out error per observable in its unit, as a JSON object.
std::string heldoutJson(const std::vector<Observable>& observables,
                        const std::vector<double>& errors) {
  std::string json = "{";
  for (std::size_t k = 0; k < observables.size(); ++k)
    json += fmt::format("{}{}: {}", k ? ", " : "",
                        jsonString(observables[k].name + "_" + observables[k].unit),
                        jsonNumber(shown(observables[k], errors[k])));
  return json + "}";
}

std::string comparisonsJson(const Diagnosis& diagnosis, const std::vector<Comparison>& rows) {
  std::string json = "[";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Comparison& row = rows[i];
    const Observable& observable = diagnosis.observables[row.observable];
    json += fmt::format(
        "{}\n      {{\"condition\": {}, \"observable\": {}, \"unit\": {}, \"measured\": {}, "
        "\"measured_sd\": {}, \"measured_n\": {}, \"simulated\": {}, \"simulated_sd\": {}, "
        "\"simulated_n\": {}, \"z\": {}, \"p\": {}, \"exceeds_noise\": {}}}",
        i ? "," : "", jsonString(diagnosis.conditions[row.condition].label),
        jsonString(observable.name), jsonString(observable.unit),
        jsonNumber(shown(observable, row.measured_mean)),
        jsonNumber(shown(observable, row.measured_sd)), row.measured_count,
        jsonNumber(shown(observable, row.simulated_mean)),
        jsonNumber(shown(observable, row.simulated_sd)), row.simulated_count, jsonNumber(row.z),
        jsonNumber(row.p), row.exceeds_noise ? "true" : "false");
  }
  return json + "\n    ]";
}

std::string gainJson(const Diagnosis& diagnosis, const CandidateResult& candidate) {
  std::string json = "{";
  for (std::size_t k = 0; k < diagnosis.observables.size(); ++k) {
    const Observable& observable = diagnosis.observables[k];
    const double baseline = shown(observable, diagnosis.baseline_heldout_error[k]);
    const double extended = shown(observable, candidate.heldout_error[k]);
    json += fmt::format("{}\n    {}: {{\"unit\": {}, \"baseline\": {}, \"extended\": {}, "
                        "\"absolute\": {}, \"fraction\": {}}}",
                        k ? "," : "", jsonString(observable.name), jsonString(observable.unit),
                        jsonNumber(baseline), jsonNumber(extended), jsonNumber(baseline - extended),
                        jsonNumber(baseline > 0.0 ? (baseline - extended) / baseline : NAN));
  }
  return json + "\n  }";
}

std::string profileJson(const std::vector<ProfilePoint>& profile) {
  std::string json = "[";
  for (std::size_t i = 0; i < profile.size(); ++i)
    json += fmt::format("{}[{}, {}]", i ? ", " : "", jsonNumber(profile[i].value),
                        jsonNumber(profile[i].chi2));
  return json + "]";
}

std::string intervalText(const CandidateResult& candidate) {
  if (candidate.candidate.discrete)
    return "(model switch)";
  return fmt::format("[{:.4g}, {:.4g}]", candidate.interval_low, candidate.interval_high);
}

} // namespace

const CandidateResult* reportedCandidate(const Diagnosis& diagnosis) {
  if (diagnosis.candidates.empty())
    return nullptr;
  return &diagnosis.candidates[diagnosis.named.value_or(0)];
}

std::vector<std::string> diagnosisFactors(const Diagnosis& diagnosis) {
  std::vector<std::string> factors;
  for (const Condition& condition : diagnosis.conditions)
    for (const auto& [name, value] : condition.factors)
      if (std::find(factors.begin(), factors.end(), name) == factors.end())
        factors.push_back(name);
  return factors;
}

// Section 5: the named cause simulated again at the confirming fidelity, or why that stopped.
std::string confirmationMarkdown(const Diagnosis& diagnosis, const Confirmation& confirmation) {
  std::string md =
      fmt::format("\n## 5. Confirmation at the {} fidelity\n\n", confirmation.fidelity);
  std::string labels;
  for (std::size_t c : confirmation.conditions)
    labels += (labels.empty() ? "" : ", ") + diagnosis.conditions[c].label;
  if (!confirmation.failure.empty())
    return md + fmt::format("The confirming simulations at {} stopped, so the cause is **not "
                            "confirmed**: {}\n",
                            labels, confirmation.failure);
  md += fmt::format(
      "{} at its fitted value against the baseline, both simulated again at the {} fidelity "
      "({} runs) at {}: chi^2 {:.1f} (extended) against {:.1f} (baseline), both on one scale "
      "(each squared difference over the mean of the two models' squared standard errors, so "
      "an effect cannot win by scatter alone). **{}**\n\n"
      "| observable | baseline error | extended error | gain fraction |\n|---|---|---|---|\n",
      reportedCandidate(diagnosis)->candidate.effect, confirmation.fidelity,
      confirmation.simulations, labels, confirmation.extended_chi2, confirmation.baseline_chi2,
      confirmation.confirmed ? "Confirmed: the extended model agrees better there too."
                             : "Not confirmed: at this fidelity the effect does not improve "
                               "the agreement, so the screening's cause is in doubt.");
  for (std::size_t k = 0; k < diagnosis.observables.size(); ++k) {
    if (!confirmation.observables_used[k])
      continue;
    const Observable& observable = diagnosis.observables[k];
    const double baseline = shown(observable, confirmation.baseline_error[k]);
    const double extended = shown(observable, confirmation.extended_error[k]);
    md += fmt::format(
        "| {} ({}) | {} | {} | {} |\n", observable.name, observable.unit, cell(baseline),
        cell(extended),
        baseline > 0.0 ? fmt::format("{:.0f} %", 100.0 * (baseline - extended) / baseline) : "-");
  }
  return md;
}

std::vector<plots::ChartPanel> residualPanels(const Diagnosis& diagnosis,
                                              const std::string& factor) {
  const CandidateResult* candidate = reportedCandidate(diagnosis);
  std::vector<plots::ChartPanel> panels;
  for (std::size_t k = 0; k < diagnosis.observables.size(); ++k) {
    const Observable& observable = diagnosis.observables[k];
    plots::ChartPanel panel;
    panel.title = observable.name;
    panel.x_label = factor;
    panel.y_label = fmt::format("measured - simulated, {}", observable.unit);
    const auto series = [&](const std::string& label, const std::vector<Comparison>& rows) {
      plots::ChartSeries result{label, {}};
      for (const Comparison& row : rows) {
        if (row.observable != k || !std::isfinite(row.z) || row.z == 0.0)
          continue;
        const Condition& condition = diagnosis.conditions[row.condition];
        const auto at = std::find_if(condition.factors.begin(), condition.factors.end(),
                                     [&](const auto& f) { return f.first == factor; });
        if (at == condition.factors.end())
          continue;
        const double difference = shown(observable, row.measured_mean - row.simulated_mean);
        result.points.push_back({at->second, difference, std::abs(difference / row.z)});
      }
      std::stable_sort(result.points.begin(), result.points.end(),
                       [](const auto& a, const auto& b) { return a.x < b.x; });
      return result;
    };
    panel.series.push_back(series("baseline", diagnosis.baseline));
    if (candidate)
      panel.series.push_back(series(candidate->candidate.effect, candidate->comparisons));
    panels.push_back(std::move(panel));
  }
  return panels;
}

std::string diagnosisMarkdown(const Diagnosis& diagnosis, const ReportContext& context) {
  std::string md = fmt::format("# Diagnosis of {}\n\n", context.data_file);
  md += fmt::format("- data: {} ({} conditions)\n", context.kind, diagnosis.conditions.size());
  md += fmt::format("- layout: {}{}\n", context.layout,
                    context.layout_overrides.empty()
                        ? ""
                        : fmt::format(" with {}", fmt::join(context.layout_overrides, ", ")));
  md += fmt::format("- fidelity: tray.soil_model = {} (docs/fidelity.md){}\n", context.fidelity,
                    context.fidelity == "rigid"
                        ? ": the screening fidelity, a rigid soil surface with effective "
                          "contact values; no DEM bed"
                        : ": the EEPA DEM soil bed");
  md += fmt::format("- simulated replicates per condition and value: {}; {} runs; seed {}, {} "
                    "thread(s); {:.1f} s wall\n",
                    context.simulated_replicates, diagnosis.simulations, context.seed,
                    context.threads, context.wall_seconds);
  for (const std::string& note : context.notes)
    md += fmt::format("- note: {}\n", note);
  for (const std::string& warning : context.warnings)
    md += fmt::format("- data warning: {}\n", warning);

  md += "\n## 1. What the baseline simulation gets wrong\n\n";
  md += "| condition | observable | measured (sd, n) | simulated (sd, n) | difference | p | "
        "beyond noise |\n|---|---|---|---|---|---|---|\n";
  int beyond = 0;
  for (const Comparison& row : diagnosis.baseline) {
    const Observable& observable = diagnosis.observables[row.observable];
    beyond += row.exceeds_noise ? 1 : 0;
    md += fmt::format("| {} | {} ({}) | {} ({}, {}) | {} ({}, {}) | {} | {} | {} |\n",
                      diagnosis.conditions[row.condition].label, observable.name, observable.unit,
                      cell(shown(observable, row.measured_mean)),
                      cell(shown(observable, row.measured_sd)), row.measured_count,
                      cell(shown(observable, row.simulated_mean)),
                      cell(shown(observable, row.simulated_sd)), row.simulated_count,
                      cell(shown(observable, row.measured_mean - row.simulated_mean)), cell(row.p),
                      row.exceeds_noise ? "**yes**" : "no");
  }
  md += fmt::format("\n{} of {} differences exceed replicate noise (two-sample t, p < 0.05); "
                    "baseline chi^2 = {:.1f}. Residual plots: residuals_<factor>.png.\n",
                    beyond, diagnosis.baseline.size(), diagnosis.baseline_chi2);

  md += "\n## 2. Candidate causes, ranked\n\nscore = AIC(baseline) - AIC(candidate), one "
        "parameter each; held-out error: each hold-out group refitted without it and "
        "predicted.\n\n| rank | effect | parameter | value | 95 % interval | score | held-out "
        "chi^2 |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < diagnosis.candidates.size(); ++i) {
    const CandidateResult& candidate = diagnosis.candidates[i];
    md += fmt::format("| {} | {} | {} ({}) | {:.4g} | {} | {:.1f} | {:.1f} |\n", i + 1,
                      candidate.candidate.effect, candidate.candidate.parameter,
                      candidate.candidate.unit, candidate.value, intervalText(candidate),
                      candidate.score, candidate.heldout_chi2);
  }
  md += fmt::format("\nBaseline held-out chi^2: {:.1f}.\n\n**{}**\n",
                    diagnosis.baseline_heldout_chi2, diagnosis.verdict);
  if (!diagnosis.named && !context.separating_measurement.empty())
    md += fmt::format("\nA measurement that would separate the leading candidates: {}.\n",
                      context.separating_measurement);

  md += "\n## 3. Extended model\n\n";
  if (diagnosis.named)
    md += "extended.yaml switches the named effect on at its fitted value:\n\n```yaml\n" +
          extendedLayoutYaml(diagnosis, context) + "```\n";
  else
    md += "No cause is named, so extended.yaml is the baseline layout unchanged.\n";

  md += "\n## 4. Gain on held-out conditions\n\n";
  if (const CandidateResult* candidate = reportedCandidate(diagnosis)) {
    md += fmt::format("{} ({}):\n\n| observable | baseline error | extended error | gain | "
                      "gain fraction |\n|---|---|---|---|---|\n",
                      candidate->candidate.effect,
                      diagnosis.named ? "the named cause" : "the best candidate, not named");
    for (std::size_t k = 0; k < diagnosis.observables.size(); ++k) {
      const Observable& observable = diagnosis.observables[k];
      const double baseline = shown(observable, diagnosis.baseline_heldout_error[k]);
      const double extended = shown(observable, candidate->heldout_error[k]);
      md += fmt::format(
          "| {} ({}) | {} | {} | {} | {} |\n", observable.name, observable.unit, cell(baseline),
          cell(extended), cell(baseline - extended),
          baseline > 0.0 ? fmt::format("{:.0f} %", 100.0 * (baseline - extended) / baseline) : "-");
    }
  }
  if (diagnosis.confirmation)
    md += confirmationMarkdown(diagnosis, *diagnosis.confirmation);
  return md;
}

std::string diagnosisJson(const Diagnosis& diagnosis, const ReportContext& context) {
  std::string json = "{\n";
  json += fmt::format("  \"data\": {},\n  \"kind\": {},\n  \"fidelity\": {},\n  \"layout\": {},\n",
                      jsonString(context.data_file), jsonString(context.kind),
                      jsonString(context.fidelity), jsonString(context.layout));
  json += fmt::format("  \"simulated_replicates\": {},\n  \"simulations\": {},\n  \"seed\": {},\n"
                      "  \"threads\": {},\n  \"wall_s\": {},\n",
                      context.simulated_replicates, diagnosis.simulations, context.seed,
                      context.threads, jsonNumber(context.wall_seconds));
  json +=
      fmt::format("  \"baseline\": {{\n    \"chi2\": {},\n    \"heldout_chi2\": {},\n    "
                  "\"heldout_error\": {},\n    \"comparisons\": {}\n  }},\n",
                  jsonNumber(diagnosis.baseline_chi2), jsonNumber(diagnosis.baseline_heldout_chi2),
                  heldoutJson(diagnosis.observables, diagnosis.baseline_heldout_error),
                  comparisonsJson(diagnosis, diagnosis.baseline));
  json += "  \"candidates\": [";
  for (std::size_t i = 0; i < diagnosis.candidates.size(); ++i) {
    const CandidateResult& candidate = diagnosis.candidates[i];
    json += fmt::format(
        "{}\n    {{\"effect\": {}, \"parameter\": {}, \"key\": {}, \"unit\": {}, \"value\": {}, "
        "\"interval\": [{}, {}], \"score\": {}, \"chi2\": {}, \"heldout_chi2\": {}, "
        "\"heldout_error\": {}, \"profile\": {}}}",
        i ? "," : "", jsonString(candidate.candidate.effect),
        jsonString(candidate.candidate.parameter), jsonString(candidate.candidate.key),
        jsonString(candidate.candidate.unit), jsonNumber(candidate.value),
        jsonNumber(candidate.interval_low), jsonNumber(candidate.interval_high),
        jsonNumber(candidate.score), jsonNumber(candidate.chi2), jsonNumber(candidate.heldout_chi2),
        heldoutJson(diagnosis.observables, candidate.heldout_error),
        profileJson(candidate.profile));
  }
  json += "\n  ],\n";
  if (diagnosis.named) {
    const CandidateResult& named = diagnosis.candidates[*diagnosis.named];
    json += fmt::format("  \"named_cause\": {{\"effect\": {}, \"parameter\": {}, \"value\": {}, "
                        "\"interval\": [{}, {}]}},\n",
                        jsonString(named.candidate.effect), jsonString(named.candidate.parameter),
                        jsonNumber(named.value), jsonNumber(named.interval_low),
                        jsonNumber(named.interval_high));
    json += "  \"gain\": " + gainJson(diagnosis, named) + ",\n";
  } else {
    json += "  \"named_cause\": null,\n  \"gain\": null,\n";
  }
  if (const std::optional<Confirmation>& confirmation = diagnosis.confirmation) {
    std::string conditions;
    for (std::size_t c : confirmation->conditions)
      conditions += (conditions.empty() ? "" : ", ") + jsonString(diagnosis.conditions[c].label);
    json += fmt::format(
        "  \"confirmation\": {{\n    \"fidelity\": {},\n    \"conditions\": [{}],\n    "
        "\"simulations\": {},\n    \"baseline_chi2\": {},\n    \"extended_chi2\": {},\n    "
        "\"baseline_error\": {},\n    \"extended_error\": {},\n    \"confirmed\": {},\n    "
        "\"failure\": {},\n    \"baseline\": {},\n    \"extended\": {}\n  }},\n",
        jsonString(confirmation->fidelity), conditions, confirmation->simulations,
        jsonNumber(confirmation->baseline_chi2), jsonNumber(confirmation->extended_chi2),
        heldoutJson(diagnosis.observables, confirmation->baseline_error),
        heldoutJson(diagnosis.observables, confirmation->extended_error),
        confirmation->confirmed ? "true" : "false",
        confirmation->failure.empty() ? "null" : jsonString(confirmation->failure),
        comparisonsJson(diagnosis, confirmation->baseline),
        comparisonsJson(diagnosis, confirmation->extended));
  } else {
    json += "  \"confirmation\": null,\n";
  }
  json += fmt::format("  \"verdict\": {}\n}}\n", jsonString(diagnosis.verdict));
  return json;
}

std::string extendedLayoutYaml(const Diagnosis& diagnosis, const ReportContext& context) {
  std::string yaml = fmt::format(
      "# Written by seedtwin diagnose from {} ({} fidelity).\nversion: 1\ninclude: {}\n",
      context.data_file, context.fidelity, context.layout);
  if (!diagnosis.named) {
    yaml += "# No cause was named: this is the baseline layout.\n";
    return yaml;
  }
  const CandidateResult& named = diagnosis.candidates[*diagnosis.named];
  const Candidate& candidate = named.candidate;
  yaml += fmt::format("effects:\n  {}:\n", candidate.effect);
  if (candidate.discrete) {
    yaml += "    model: sphere\n";
    return yaml;
  }
  for (const std::string& fixed : candidate.fixed_overrides) {
    const auto equals = fixed.find('=');
    const std::string key = fixed.substr(0, equals);
    yaml += fmt::format("    {}: {}\n", key.substr(key.rfind('.') + 1), fixed.substr(equals + 1));
  }
  yaml += fmt::format("    {}: {:.6g} # fitted; 95 % interval {:.6g} to {:.6g} {}\n",
                      candidate.parameter, named.value, named.interval_low, named.interval_high,
                      candidate.unit);
  return yaml;
}

} // namespace seedtwin::diagnose
