#include "twin/sweep/local_sweep.h"

#include "twin/config/config_error.h"
#include "twin/config/layout_schema.h"
#include "twin/config/schema_text.h"
#include "twin/config/variety_schema.h"
#include "twin/io/output_set.h"
#include "twin/plots/chart.h"
#include "twin/strip_experiment.h"
#include "twin/strip_report.h"
#include "twin/version.h"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

namespace seedtwin::sweep {

namespace {

// Fields that measure the machine, not the physics: kept in row.csv and sweep_timing.csv,
// left out of sweep.csv and sweep_summary.csv so that those are the same wherever they ran.
bool measuresTheMachine(const std::string& field_name) {
  return field_name == "wall_s";
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream file(path);
  if (!file)
    return {};
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// What a finished run depends on (the resolved layout and variety, the seed, the code) and
// what it wrote (the hash of row.csv, so a row.csv from another attempt is never paired
// with this manifest).
std::string manifestText(const SweepRun& run, std::uint64_t configuration_hash,
                         const std::string& row_csv) {
  return fmt::format("{{\n  \"run\": \"{}\",\n  \"seed\": {},\n  \"configuration_hash\": "
                     "\"{:016x}\",\n  \"code_version\": \"{} {}\",\n  \"row_hash\": "
                     "\"{:016x}\"\n}}\n",
                     run.id, run.seed, configuration_hash, versionString(), gitHash(),
                     textHash(row_csv));
}

// Files a killed attempt left staged (io::OutputSet names them ".<name>.partial-<pid>").
void removeStagedLeftovers(const std::filesystem::path& folder) {
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error))
    return;
  std::vector<std::filesystem::path> leftovers;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(".") && name.find(".partial-") != std::string::npos)
      leftovers.push_back(entry.path());
  }
  for (const std::filesystem::path& leftover : leftovers)
    std::filesystem::remove(leftover, error);
}

double field(const SweepRow& row, const std::string& name) {
  for (const auto& [key, value] : row.fields)
    if (key == name)
      return value;
  return std::nan("");
}

struct Statistics {
  int count = 0;
  double mean = 0.0;
  double sd = 0.0;
  double ci95 = 0.0; // half-width
};

Statistics statisticsOf(const std::vector<double>& values) {
  Statistics stats;
  stats.count = static_cast<int>(values.size());
  if (values.empty())
    return stats;
  for (double value : values)
    stats.mean += value;
  stats.mean /= stats.count;
  if (stats.count > 1) {
    double sum_of_squares = 0.0;
    for (double value : values)
      sum_of_squares += (value - stats.mean) * (value - stats.mean);
    stats.sd = std::sqrt(sum_of_squares / (stats.count - 1));
    stats.ci95 = studentT975(stats.count - 1) * stats.sd / std::sqrt(stats.count);
  }
  return stats;
}

std::string pointKey(const SweepRun& run) {
  std::string key;
  for (const auto& [name, value] : run.point)
    key += name + "=" + value + ";";
  return key;
}

} // namespace

double studentT975(int dof) {
  static const double table[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                 2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                 2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                 2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < 1)
    return std::nan("");
  if (dof <= 30)
    return table[dof - 1];
  return 1.959964 + 2.4 / dof; // within 0.2 % of the exact quantile above 30
}

std::string rowCsv(const SweepRow& row) {
  std::string header = "variety";
  std::string values = row.variety;
  for (const auto& [name, value] : row.fields) {
    header += "," + name;
    values += fmt::format(",{:.17g}", value);
  }
  return header + "\n" + values + "\n";
}

std::optional<SweepRow> parseRowCsv(const std::string& text, const SweepRun& run) {
  std::istringstream csv(text);
  std::string header;
  std::string values;
  if (!std::getline(csv, header) || !std::getline(csv, values))
    return std::nullopt;
  std::vector<std::string> names;
  std::vector<std::string> cells;
  std::istringstream header_stream(header);
  std::istringstream value_stream(values);
  for (std::string cell; std::getline(header_stream, cell, ',');)
    names.push_back(cell);
  for (std::string cell; std::getline(value_stream, cell, ',');)
    cells.push_back(cell);
  if (names.size() != cells.size() || names.empty() || names[0] != "variety")
    return std::nullopt;
  SweepRow row;
  row.run = run;
  row.variety = cells[0];
  for (size_t i = 1; i < names.size(); ++i) {
    char* end = nullptr;
    const double value = std::strtod(cells[i].c_str(), &end);
    if (cells[i].empty() || end != cells[i].c_str() + cells[i].size())
      return std::nullopt;
    row.fields.emplace_back(names[i], value);
  }
  return row;
}

SweepPlan planSweep(const SweepOptions& options, const std::vector<SweepRun>& runs) {
  SweepPlan plan;
  plan.runs = runs;
  for (const SweepRun& run : runs) {
    std::vector<std::string> overrides = options.overrides;
    for (const std::string& assignment : run.overrides())
      overrides.push_back(assignment);
    try {
      plan.experiments.push_back(loadStripExperiment(options.layout, overrides));
    } catch (const config::ConfigError& error) {
      throw pointingIntoTheGrid(error, run);
    }
    const StripExperiment& experiment = plan.experiments.back();
    const std::string layout =
        config::resolvedYaml(config::layoutSchema(), experiment.layout.bound.settings, nullptr);
    const std::string variety =
        config::resolvedYaml(config::varietySchema(), experiment.variety, nullptr);
    plan.configuration_hashes.push_back(textHash(layout + variety));
  }
  return plan;
}

std::optional<SweepRow> readFinishedRun(const SweepPlan& plan, size_t index,
                                        const std::filesystem::path& out) {
  const SweepRun& run = plan.runs[index];
  const std::filesystem::path folder = out / "runs" / run.id;
  const std::string row_csv = readFile(folder / "row.csv");
  if (readFile(folder / "manifest.json") !=
      manifestText(run, plan.configuration_hashes[index], row_csv))
    return std::nullopt;
  std::optional<SweepRow> row = parseRowCsv(row_csv, run);
  if (row)
    row->resumed = true;
  return row;
}

SweepRow computeRun(const SweepPlan& plan, size_t index, const SweepOptions& options) {
  const SweepRun& run = plan.runs[index];
  const std::filesystem::path folder = options.out / "runs" / run.id;
  // An earlier attempt's manifest goes first, so that no mix of its files and this
  // attempt's can ever look finished.
  std::error_code ignored;
  std::filesystem::remove(folder / "manifest.json", ignored);
  removeStagedLeftovers(folder);

  const StripExperiment& experiment = plan.experiments[index];
  const Layout& layout = experiment.layout.bound.settings;
  TwinRunOptions twin_options;
  twin_options.threads = 1;
  twin_options.seed = run.seed;
  const StripRunResult result =
      runStripTwin(layout, experiment.species(), options.patches, twin_options);
  const StripSummary summary = summariseStrip(layout, result);
  SweepRow row;
  row.run = run;
  row.variety = experiment.variety.seed.name;
  row.fields = summaryFields(summary);
  const std::string row_csv = rowCsv(row);
  io::OutputSet output(folder);
  output.stageText("seeds.csv", seedsCsv(layout, row.variety, result));
  output.stageText("summary.json", summaryJson(summary, row.variety));
  output.stageText("row.csv", row_csv);
  // The manifest goes last: a folder without it is never trusted.
  output.stageText("manifest.json", manifestText(run, plan.configuration_hashes[index], row_csv));
  output.commit();
  // The row as a resumed sweep would read it back, so every path gives the same doubles.
  return *parseRowCsv(row_csv, run);
}

std::vector<SweepRow> runLocalSweep(const SweepOptions& options,
                                    const std::vector<SweepRun>& runs) {
  const SweepPlan plan = planSweep(options, runs);
  std::vector<SweepRow> rows(runs.size());
  std::vector<size_t> pending;
  int finished = 0;
  for (size_t index = 0; index < runs.size(); ++index) {
    if (auto finished_row = readFinishedRun(plan, index, options.out)) {
      rows[index] = std::move(*finished_row);
      ++finished;
      if (options.on_run_done)
        options.on_run_done(rows[index], finished, static_cast<int>(runs.size()));
    } else {
      pending.push_back(index);
    }
  }

  std::atomic<size_t> next{0};
  std::mutex report_mutex;
  std::exception_ptr failure;
  auto worker = [&] {
    while (true) {
      const size_t position = next.fetch_add(1);
      if (position >= pending.size())
        return;
      const size_t index = pending[position];
      try {
        rows[index] = computeRun(plan, index, options);
      } catch (...) {
        const std::lock_guard lock(report_mutex);
        if (!failure)
          failure = std::current_exception();
        next = pending.size();
        return;
      }
      const std::lock_guard lock(report_mutex);
      ++finished;
      if (options.on_run_done)
        options.on_run_done(rows[index], finished, static_cast<int>(runs.size()));
    }
  };
  std::vector<std::thread> threads;
  const int jobs = std::max(1, std::min(options.jobs, static_cast<int>(pending.size())));
  for (int job = 0; job < jobs; ++job)
    threads.emplace_back(worker);
  for (std::thread& thread : threads)
    thread.join();
  if (failure)
    std::rethrow_exception(failure);
  return rows;
}

std::string sweepCsv(const std::vector<std::string>& keys, const std::vector<SweepRow>& rows) {
  std::string csv = "run";
  for (const std::string& key : keys)
    csv += "," + key;
  csv += ",replicate,seed,variety";
  if (!rows.empty())
    for (const auto& [name, value] : rows.front().fields)
      if (!measuresTheMachine(name))
        csv += "," + name;
  csv += "\n";
  for (const SweepRow& row : rows) {
    csv += std::to_string(row.run.index);
    for (const auto& [key, value] : row.run.point)
      csv += "," + value;
    csv += fmt::format(",{},{},{}", row.run.replicate, row.run.seed, row.variety);
    for (const auto& [name, value] : row.fields)
      if (!measuresTheMachine(name))
        csv += fmt::format(",{:.6g}", value);
    csv += "\n";
  }
  return csv;
}

std::string sweepSummaryCsv(const std::vector<std::string>& keys,
                            const std::vector<SweepRow>& rows) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<const SweepRow*>> groups;
  for (const SweepRow& row : rows) {
    const std::string key = pointKey(row.run);
    if (!groups.contains(key))
      order.push_back(key);
    groups[key].push_back(&row);
  }
  std::string csv;
  for (const std::string& key : keys)
    csv += key + ",";
  csv += "variety,replicates";
  if (rows.empty())
    return csv + "\n";
  for (const auto& [name, value] : rows.front().fields)
    if (!measuresTheMachine(name))
      csv += fmt::format(",{0}_mean,{0}_sd,{0}_ci95", name);
  csv += "\n";
  for (const std::string& key : order) {
    const std::vector<const SweepRow*>& group = groups[key];
    for (const auto& [name, value] : group.front()->run.point)
      csv += value + ",";
    csv += fmt::format("{},{}", group.front()->variety, group.size());
    for (const auto& [name, value] : group.front()->fields) {
      if (measuresTheMachine(name))
        continue;
      std::vector<double> values;
      for (const SweepRow* row : group)
        values.push_back(field(*row, name));
      const Statistics stats = statisticsOf(values);
      csv += fmt::format(",{:.6g},{:.6g},{:.6g}", stats.mean, stats.sd, stats.ci95);
    }
    csv += "\n";
  }
  return csv;
}

std::string sweepTimingCsv(const std::vector<SweepRow>& rows) {
  std::string csv = "run,id,wall_s,resumed,rank,handout_wait_s\n";
  for (const SweepRow& row : rows)
    csv +=
        fmt::format("{},{},{:.6g},{},{},{:.6g}\n", row.run.index, row.run.id, field(row, "wall_s"),
                    row.resumed ? 1 : 0, row.rank, row.handout_wait_seconds);
  return csv;
}

void writeSweepOutputs(const std::filesystem::path& out, const std::vector<std::string>& keys,
                       const std::vector<SweepRow>& rows) {
  io::OutputSet output(out);
  output.stageText("sweep.csv", sweepCsv(keys, rows));
  output.stageText("sweep_summary.csv", sweepSummaryCsv(keys, rows));
  output.stageText("sweep_timing.csv", sweepTimingCsv(rows));
  writeWidthVsSpeed(rows, output.stagePath("width_vs_speed.png"),
                    output.stagePath("width_vs_speed.svg"));
  output.commit();
}

void writeWidthVsSpeed(const std::vector<SweepRow>& rows, const std::filesystem::path& png,
                       const std::filesystem::path& svg) {
  // Panel per variety; points: replicate mean at each relative throwing speed, bars: SD.
  std::vector<std::string> varieties;
  std::map<std::string, std::map<double, std::pair<std::vector<double>, std::vector<double>>>> data;
  for (const SweepRow& row : rows) {
    if (!data.contains(row.variety))
      varieties.push_back(row.variety);
    auto& at_speed = data[row.variety][field(row, "relative_throwing_speed_mps")];
    at_speed.first.push_back(field(row, "relative_width_mm"));
    at_speed.second.push_back(field(row, "lateral_sd_mm"));
  }
  std::vector<plots::ChartPanel> panels;
  for (const std::string& variety : varieties) {
    plots::ChartPanel panel{variety, "relative throwing speed, m/s", "mm", {}};
    plots::ChartSeries width{"relative width", {}};
    plots::ChartSeries spread{"lateral SD", {}};
    for (const auto& [speed, values] : data[variety]) {
      const Statistics width_stats = statisticsOf(values.first);
      const Statistics spread_stats = statisticsOf(values.second);
      width.points.push_back({speed, width_stats.mean, width_stats.sd});
      spread.points.push_back({speed, spread_stats.mean, spread_stats.sd});
    }
    panel.series = {width, spread};
    panels.push_back(panel);
  }
  plots::writeChart(panels, png, svg);
}

} // namespace seedtwin::sweep
