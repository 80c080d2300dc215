#include "twin/diagnose/measured_data.h"

#include "twin/config/suggest.h"
#include "twin/config/units.h"
#include "twin/throwing_experiment.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

namespace seedtwin::diagnose {

namespace {

// ---------------------------------------------------------------------------------------------
// The three formats: every column with its unit, admissible range and advice. Which cells are
// text, whole numbers or values is said by the row readers below.

struct ColumnSpec {
  std::string name;
  config::Unit unit = config::units::none;
  config::Interval range = config::any();
  std::string advice;                 // what the value is, said when it is out of range
  bool required = true;               // else an optional column
  bool may_be_empty = false;          // an empty cell means "not measured"
  std::vector<std::string> allowed{}; // Text: the admissible words; empty = any non-empty text
};

struct FormatSpec {
  MeasuredKind kind = MeasuredKind::Strip;
  std::vector<ColumnSpec> columns;

  const ColumnSpec* find(const std::string& name) const {
    const auto found = std::find_if(columns.begin(), columns.end(),
                                    [&](const ColumnSpec& column) { return column.name == name; });
    return found == columns.end() ? nullptr : &*found;
  }
  std::vector<std::string> names(bool required) const {
    std::vector<std::string> selected;
    for (const ColumnSpec& column : columns)
      if (column.required == required)
        selected.push_back(column.name);
    return selected;
  }
  std::vector<std::string> allNames() const {
    std::vector<std::string> all;
    for (const ColumnSpec& column : columns)
      all.push_back(column.name);
    return all;
  }
};

ColumnSpec varietyColumn() {
  return {.name = "variety", .advice = "give the variety's name, e.g. SN42"};
}

ColumnSpec countColumn(const std::string& name) {
  return {.name = name, .advice = "number them 0, 1, 2, ..."};
}

ColumnSpec lengthColumn(const std::string& name, config::Interval range, std::string advice) {
  return {
      .name = name, .unit = config::units::millimetre, .range = range, .advice = std::move(advice)};
}

std::vector<std::string> orientationNames() {
  using seeds::ImpactOrientation;
  std::vector<std::string> names;
  for (ImpactOrientation orientation : {ImpactOrientation::Horizontal, ImpactOrientation::Lateral,
                                        ImpactOrientation::Vertical, ImpactOrientation::Random})
    names.push_back(orientationName(orientation));
  return names;
}

const std::vector<FormatSpec>& formats() {
  static const std::vector<FormatSpec> all = [] {
    ColumnSpec impact_x = lengthColumn("impact_x_mm", config::any(), "");
    ColumnSpec impact_y = lengthColumn("impact_y_mm", config::any(), "");
    for (ColumnSpec* impact : {&impact_x, &impact_y}) {
      impact->required = false;
      impact->may_be_empty = true;
    }
    const FormatSpec strip{MeasuredKind::Strip,
                           {varietyColumn(),
                            {.name = "belt_speed_mps",
                             .unit = config::units::metre_per_second,
                             .range = config::atLeast(0.0),
                             .advice = "give the belt's speed along travel as a magnitude"},
                            countColumn("replicate"),
                            countColumn("seed_id"),
                            lengthColumn("x_mm", config::any(), ""),
                            lengthColumn("y_mm", config::any(), ""),
                            impact_x,
                            impact_y}};

    ColumnSpec bounce = lengthColumn(
        "bounce_mm", config::atLeast(0.0),
        "bounce is the highest rise after the first bounce; leave the cell empty if not measured");
    ColumnSpec roll = lengthColumn(
        "roll_mm", config::atLeast(0.0),
        "roll is the largest distance from the point of impact; leave the cell empty if not "
        "measured");
    bounce.may_be_empty = roll.may_be_empty = true;
    const FormatSpec throwing{
        MeasuredKind::Throwing,
        {varietyColumn(),
         lengthColumn("height_mm", config::atLeast(0.0),
                      "the drop height is measured up from the soil surface"),
         {.name = "inclination_deg",
          .unit = config::units::degree,
          .range = config::closedOpen(0.0, 90.0),
          .advice = "the soil plane's inclination is measured from the horizontal"},
         {.name = "orientation",
          .advice = "the axis of the seed that meets the soil, paper Figure 13",
          .allowed = orientationNames()},
         countColumn("replicate"),
         bounce,
         roll}};

    const FormatSpec piling{
        MeasuredKind::Piling,
        {varietyColumn(),
         countColumn("replicate"),
         {.name = "angle_deg",
          .unit = config::units::degree,
          .range = {.min = 0.0, .max = 90.0, .min_open = true, .max_open = true},
          .advice = "the angle of repose is measured from the horizontal"}}};
    return std::vector<FormatSpec>{strip, throwing, piling};
  }();
  return all;
}

// ---------------------------------------------------------------------------------------------
// Text helpers.

std::string trimmed(std::string_view text) {
  const size_t first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos)
    return "";
  const size_t last = text.find_last_not_of(" \t\r");
  return std::string(text.substr(first, last - first + 1));
}

std::vector<std::string> cellsOf(const std::string& line) {
  std::vector<std::string> cells;
  std::string_view rest = line;
  for (size_t comma = rest.find(','); comma != std::string_view::npos; comma = rest.find(',')) {
    cells.push_back(trimmed(rest.substr(0, comma)));
    rest.remove_prefix(comma + 1);
  }
  cells.push_back(trimmed(rest));
  return cells;
}

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) {
    if (!text.empty())
      text += ", ";
    text += item;
  }
  return text;
}

// At most `shown` items, then how many more.
std::string listed(const std::vector<std::string>& items, size_t shown = 10) {
  if (items.size() <= shown)
    return joined(items);
  const std::vector<std::string> head(items.begin(), items.begin() + static_cast<long>(shown));
  return fmt::format("{} and {} more", joined(head), items.size() - shown);
}

std::string unitSuffix(const config::Unit& unit) {
  return unit.name == config::units::none.name ? "" : fmt::format(" {}", unit.name);
}

// ---------------------------------------------------------------------------------------------
// The file as lines: the header and the data rows with their line numbers.

struct CsvRow {
  int line = 0;
  std::vector<std::string> cells;
};

struct CsvTable {
  int header_line = 0;
  std::vector<std::string> header;
  std::vector<CsvRow> rows;
};

CsvTable splitTable(const std::string& text) {
  CsvTable table;
  std::istringstream stream(text);
  std::string line;
  for (int line_number = 1; std::getline(stream, line); ++line_number) {
    // Spreadsheets often save CSV with a UTF-8 byte order mark before the first column name.
    constexpr std::string_view byte_order_mark = "\xEF\xBB\xBF";
    if (line_number == 1 && line.starts_with(byte_order_mark))
      line.erase(0, byte_order_mark.size());
    const std::string content = trimmed(line);
    if (content.empty() || content.front() == '#')
      continue;
    if (table.header_line == 0) {
      table.header_line = line_number;
      table.header = cellsOf(line);
    } else {
      table.rows.push_back({line_number, cellsOf(line)});
    }
  }
  return table;
}

class IssueList {
public:
  explicit IssueList(std::string file) : file_(std::move(file)) {}
  void add(int line, const std::string& column, const std::string& message) {
    issues_.push_back({file_, line, column, message});
  }
  void throwIfAny() const {
    if (!issues_.empty())
      throw MeasuredDataError(issues_);
  }
  [[noreturn]] void throwWith(int line, const std::string& column, const std::string& message) {
    add(line, column, message);
    throw MeasuredDataError(issues_);
  }

private:
  std::string file_;
  std::vector<MeasuredDataIssue> issues_;
};

// The kind whose own columns (those not shared by all kinds) the header names most; none when
// it names none or two kinds equally.
const FormatSpec* recogniseFormat(const std::vector<std::string>& header) {
  auto sharedByAll = [](const std::string& name) {
    return std::all_of(formats().begin(), formats().end(),
                       [&](const FormatSpec& format) { return format.find(name) != nullptr; });
  };
  const FormatSpec* best = nullptr;
  int best_score = 0;
  bool tie = false;
  for (const FormatSpec& format : formats()) {
    const auto score =
        static_cast<int>(std::count_if(header.begin(), header.end(), [&](const std::string& name) {
          return format.find(name) != nullptr && !sharedByAll(name);
        }));
    if (score > best_score) {
      best = &format;
      best_score = score;
      tie = false;
    } else if (score == best_score && score > 0) {
      tie = true;
    }
  }
  return tie ? nullptr : best;
}

std::string formatsDescription() {
  std::vector<std::string> descriptions;
  for (const FormatSpec& format : formats()) {
    const std::vector<std::string> optional = format.names(false);
    descriptions.push_back(
        fmt::format("a {} file needs {}{}", kindName(format.kind), joined(format.names(true)),
                    optional.empty() ? "" : fmt::format(" (optional: {})", joined(optional))));
  }
  return fmt::format("{}; {}; {}", descriptions[0], descriptions[1], descriptions[2]);
}

// Checks the header against `format`; returns the cell index of each column present.
std::map<std::string, size_t> checkHeader(const CsvTable& table, const FormatSpec& format,
                                          IssueList& issues) {
  std::map<std::string, size_t> index;
  const std::string kind = kindName(format.kind);
  for (size_t cell = 0; cell < table.header.size(); ++cell) {
    const std::string& name = table.header[cell];
    if (name.empty()) {
      issues.add(table.header_line, "",
                 fmt::format("column {} of the header has no name; name it or remove the "
                             "stray comma",
                             cell + 1));
    } else if (index.contains(name)) {
      issues.add(table.header_line, name, "the column appears twice in the header; keep one");
    } else if (format.find(name) == nullptr) {
      const std::optional<std::string> suggestion = config::suggestKey(name, "", format.allNames());
      issues.add(table.header_line, name,
                 fmt::format("unknown column for a {} file{}; the allowed columns are: {}", kind,
                             suggestion ? fmt::format(" (did you mean '{}'?)", *suggestion) : "",
                             joined(format.allNames())));
    } else {
      index[name] = cell;
    }
  }
  for (const std::string& name : format.names(true))
    if (!index.contains(name))
      issues.add(
          table.header_line, name,
          fmt::format("missing column; a {} file needs: {}", kind, joined(format.names(true))));
  if (format.kind == MeasuredKind::Strip &&
      index.contains("impact_x_mm") != index.contains("impact_y_mm")) {
    const bool has_x = index.contains("impact_x_mm");
    issues.add(table.header_line, has_x ? "impact_x_mm" : "impact_y_mm",
               fmt::format("{} without {}; give both impact columns or neither",
                           has_x ? "impact_x_mm" : "impact_y_mm",
                           has_x ? "impact_y_mm" : "impact_x_mm"));
  }
  return index;
}

// ---------------------------------------------------------------------------------------------
// One data row: typed cells, each problem recorded against its line and column.

class RowReader {
public:
  RowReader(const FormatSpec& format, const std::map<std::string, size_t>& index, const CsvRow& row,
            IssueList& issues)
      : format_(format), index_(index), row_(row), issues_(issues) {}

  int line() const { return row_.line; }
  bool hasColumn(const std::string& name) const { return index_.contains(name); }
  bool isEmpty(const std::string& name) const { return cell(name).empty(); }
  void fail(const std::string& name, const std::string& message) {
    issues_.add(row_.line, name, message);
  }

  std::string text(const std::string& name) {
    const ColumnSpec& column = spec(name);
    const std::string& value = cell(name);
    if (value.empty()) {
      fail(name, column.allowed.empty()
                     ? fmt::format("empty cell; {}", column.advice)
                     : fmt::format("empty cell; use one of {}", joined(column.allowed)));
    } else if (!column.allowed.empty() && std::find(column.allowed.begin(), column.allowed.end(),
                                                    value) == column.allowed.end()) {
      const std::optional<std::string> suggestion = config::suggestKey(value, "", column.allowed);
      fail(name, fmt::format("'{}' is not allowed{}; use one of {} ({})", value,
                             suggestion ? fmt::format(" (did you mean '{}'?)", *suggestion) : "",
                             joined(column.allowed), column.advice));
    }
    return value;
  }

  // A whole number >= 0.
  int count(const std::string& name) {
    const std::string& value = cell(name);
    int parsed = 0;
    const char* end = value.data() + value.size();
    const auto [pointer, error] = std::from_chars(value.data(), end, parsed);
    if (value.empty() || value.front() == '-' || error != std::errc() || pointer != end) {
      fail(name, fmt::format("'{}' is not a whole number >= 0; {}", value, spec(name).advice));
      return 0;
    }
    return parsed;
  }

  // The value in SI; empty when the cell is empty and may be, or when the cell is wrong
  // (recorded).
  std::optional<double> number(const std::string& name) {
    const ColumnSpec& column = spec(name);
    const std::string& value = cell(name);
    const std::string unit = unitSuffix(column.unit);
    if (value.empty()) {
      if (!column.may_be_empty)
        fail(name,
             fmt::format("empty cell; give the value in{}", unit.empty() ? " numbers" : unit));
      return std::nullopt;
    }
    const std::string_view digits =
        value.front() == '+' ? std::string_view(value).substr(1) : std::string_view(value);
    double parsed = 0.0;
    const char* end = digits.data() + digits.size();
    const auto [pointer, error] = std::from_chars(digits.data(), end, parsed);
    if (digits.empty() || error != std::errc() || pointer != end) {
      fail(name, fmt::format("'{}' is not a number; write a decimal number such as 2.5 (in{}, "
                             "without the unit)",
                             value, unit));
      return std::nullopt;
    }
    if (!std::isfinite(parsed)) {
      fail(name, fmt::format("'{}' is not a finite number; give the measured value{}", value,
                             column.may_be_empty ? ", or leave the cell empty" : ""));
      return std::nullopt;
    }
    if (!column.range.contains(parsed)) {
      fail(name, fmt::format("{}{} is out of range (allowed: {}{}); {}", value, unit,
                             column.range.describe(), unit, column.advice));
      return std::nullopt;
    }
    return parsed * column.unit.to_si;
  }

private:
  const ColumnSpec& spec(const std::string& name) const { return *format_.find(name); }
  const std::string& cell(const std::string& name) const { return row_.cells[index_.at(name)]; }

  const FormatSpec& format_;
  const std::map<std::string, size_t>& index_;
  const CsvRow& row_;
  IssueList& issues_;
};

StripMeasurement readStripRow(RowReader& row) {
  StripMeasurement seed;
  seed.line = row.line();
  seed.variety = row.text("variety");
  seed.belt_speed = row.number("belt_speed_mps").value_or(0.0);
  seed.replicate = row.count("replicate");
  seed.seed_id = row.count("seed_id");
  seed.position = {row.number("x_mm").value_or(0.0), row.number("y_mm").value_or(0.0)};
  if (row.hasColumn("impact_x_mm") && row.hasColumn("impact_y_mm")) {
    const bool x_empty = row.isEmpty("impact_x_mm");
    if (x_empty != row.isEmpty("impact_y_mm")) {
      row.fail(x_empty ? "impact_x_mm" : "impact_y_mm",
               "empty while the other impact coordinate is given; give both coordinates of the "
               "impact point or leave both empty");
    } else {
      const std::optional<double> impact_x = row.number("impact_x_mm");
      const std::optional<double> impact_y = row.number("impact_y_mm");
      if (impact_x && impact_y)
        seed.impact = Eigen::Vector2d(*impact_x, *impact_y);
    }
  }
  return seed;
}

ThrowMeasurement readThrowRow(RowReader& row) {
  constexpr double not_measured = std::numeric_limits<double>::quiet_NaN();
  ThrowMeasurement drop;
  drop.line = row.line();
  drop.variety = row.text("variety");
  drop.height = row.number("height_mm").value_or(0.0);
  drop.inclination = row.number("inclination_deg").value_or(0.0);
  drop.orientation = row.text("orientation");
  drop.replicate = row.count("replicate");
  if (row.isEmpty("bounce_mm") && row.isEmpty("roll_mm"))
    row.fail("bounce_mm", "bounce_mm and roll_mm are both empty; give at least one of them");
  drop.bounce = row.number("bounce_mm").value_or(not_measured);
  drop.roll = row.number("roll_mm").value_or(not_measured);
  return drop;
}

PileMeasurement readPileRow(RowReader& row) {
  PileMeasurement pile;
  pile.line = row.line();
  pile.variety = row.text("variety");
  pile.replicate = row.count("replicate");
  pile.angle = row.number("angle_deg").value_or(0.0);
  return pile;
}

// ---------------------------------------------------------------------------------------------
// Warnings.

std::string linesText(const std::vector<int>& lines) {
  std::vector<std::string> items;
  for (int line : lines)
    items.push_back(std::to_string(line));
  return listed(items);
}

struct Sample {
  double value = 0.0; // SI
  int line = 0;
};

// Values grouped by condition, groups in order of first appearance.
class SampleGroups {
public:
  void add(const std::string& condition, double value, int line) {
    if (std::isnan(value))
      return; // not measured
    const auto [found, inserted] = index_.try_emplace(condition, groups_.size());
    if (inserted)
      groups_.push_back({condition, {}});
    groups_[found->second].second.push_back({value, line});
  }
  const std::vector<std::pair<std::string, std::vector<Sample>>>& groups() const { return groups_; }

private:
  std::map<std::string, size_t> index_;
  std::vector<std::pair<std::string, std::vector<Sample>>> groups_;
};

double median(std::vector<double> values) {
  const size_t middle = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<long>(middle), values.end());
  const double upper = values[middle];
  if (values.size() % 2 == 1)
    return upper;
  const double lower =
      *std::max_element(values.begin(), values.begin() + static_cast<long>(middle));
  return 0.5 * (lower + upper);
}

// A value further than `outlier_mads` scaled MADs from its group's median. The MAD scaled by
// 1.4826 estimates the standard deviation of normal data (Rousseeuw and Croux 1993) and, unlike
// it, is not inflated by the outliers it is to find. A group whose values are mostly equal has
// MAD 0 and is not judged.
void warnOutliers(const SampleGroups& samples, const std::string& column, double outlier_mads,
                  std::vector<MeasuredWarning>& warnings) {
  constexpr size_t minimum_group = 5;
  constexpr double mad_to_sigma = 1.4826;
  const config::Unit& unit_of_file =
      column.ends_with("_mm") ? config::units::millimetre : config::units::degree;
  const double to_file_unit = 1.0 / unit_of_file.to_si;
  const std::string& unit = unit_of_file.name;
  if (outlier_mads <= 0.0)
    return;
  for (const auto& [condition, group] : samples.groups()) {
    if (group.size() < minimum_group)
      continue;
    std::vector<double> values;
    for (const Sample& sample : group)
      values.push_back(sample.value);
    const double centre = median(values);
    for (double& value : values)
      value = std::abs(value - centre);
    const double scaled_mad = mad_to_sigma * median(values);
    if (scaled_mad <= 0.0)
      continue;
    MeasuredWarning warning;
    std::vector<std::string> outliers;
    for (const Sample& sample : group) {
      const double distance = std::abs(sample.value - centre) / scaled_mad;
      if (distance <= outlier_mads)
        continue;
      warning.lines.push_back(sample.line);
      outliers.push_back(fmt::format("{:.2f} {} on line {} ({:.1f} MADs)",
                                     sample.value * to_file_unit, unit, sample.line, distance));
    }
    if (outliers.empty())
      continue;
    warning.message = fmt::format(
        "{} of {}: {} lie further than {:g} scaled MADs from the median {:.2f} {} (scaled MAD "
        "{:.2f} {}, {} values); check these rows, and keep them if they are what was measured",
        column, condition, listed(outliers), outlier_mads, centre * to_file_unit, unit,
        scaled_mad * to_file_unit, unit, group.size());
    std::sort(warning.lines.begin(), warning.lines.end());
    warnings.push_back(std::move(warning));
  }
}

std::string stripCondition(const StripMeasurement& seed) {
  return fmt::format("{} at {:g} m/s", seed.variety, seed.belt_speed);
}

void warnDuplicateSeeds(const std::vector<StripMeasurement>& strip,
                        std::vector<MeasuredWarning>& warnings) {
  std::map<std::tuple<std::string, int, int>, std::vector<int>> lines_of_seed;
  for (const StripMeasurement& seed : strip)
    lines_of_seed[{stripCondition(seed), seed.replicate, seed.seed_id}].push_back(seed.line);
  std::vector<MeasuredWarning> duplicates;
  for (const auto& [seed, lines] : lines_of_seed)
    if (lines.size() > 1)
      duplicates.push_back(
          {fmt::format("seed {} of {}, replicate {} appears on {} rows (lines {}); give each seed "
                       "of a replicate its own id",
                       std::get<2>(seed), std::get<0>(seed), std::get<1>(seed), lines.size(),
                       linesText(lines)),
           lines});
  std::sort(duplicates.begin(), duplicates.end(),
            [](const MeasuredWarning& a, const MeasuredWarning& b) { return a.lines < b.lines; });
  warnings.insert(warnings.end(), duplicates.begin(), duplicates.end());
}

void warnOutsideTray(const std::vector<StripMeasurement>& strip, const MeasuredDataLimits& limits,
                     std::vector<MeasuredWarning>& warnings) {
  auto outside = [&](const Eigen::Vector2d& point) {
    return (limits.tray_length > 0.0 && (point.x() < 0.0 || point.x() > limits.tray_length)) ||
           (limits.tray_width > 0.0 && std::abs(point.y()) > 0.5 * limits.tray_width);
  };
  const std::string tray = fmt::format(
      "{}{}",
      limits.tray_length > 0.0 ? fmt::format("x from 0 to {:g} mm", limits.tray_length * 1e3) : "",
      limits.tray_width > 0.0
          ? fmt::format("{}|y| up to {:g} mm", limits.tray_length > 0.0 ? ", " : "",
                        0.5 * limits.tray_width * 1e3)
          : "");
  for (const bool impacts : {false, true}) {
    MeasuredWarning warning;
    std::vector<std::string> points;
    for (const StripMeasurement& seed : strip) {
      if (impacts && !seed.impact)
        continue;
      const Eigen::Vector2d& point = impacts ? *seed.impact : seed.position;
      if (!outside(point))
        continue;
      warning.lines.push_back(seed.line);
      points.push_back(fmt::format("({:.1f}, {:.1f}) mm on line {}", point.x() * 1e3,
                                   point.y() * 1e3, seed.line));
    }
    if (points.empty())
      continue;
    warning.message = fmt::format(
        "{} {} outside the tray ({}): {}; check that x is measured along travel from the tray's "
        "leading edge and y across from the seed's row line, both in mm",
        points.size(), impacts ? "impact points lie" : "final positions lie", tray, listed(points));
    warnings.push_back(std::move(warning));
  }
}

void warnStrip(MeasuredData& data, const MeasuredDataLimits& limits) {
  warnDuplicateSeeds(data.strip, data.warnings);
  if (limits.tray_length > 0.0 || limits.tray_width > 0.0)
    warnOutsideTray(data.strip, limits, data.warnings);
  SampleGroups lateral;
  for (const StripMeasurement& seed : data.strip)
    lateral.add(stripCondition(seed), seed.position.y(), seed.line);
  warnOutliers(lateral, "y_mm", limits.outlier_mads, data.warnings);
}

void warnThrowing(MeasuredData& data, const MeasuredDataLimits& limits) {
  SampleGroups bounce;
  SampleGroups roll;
  for (const ThrowMeasurement& drop : data.throws) {
    const std::string condition =
        fmt::format("{} from {:g} mm on {:g} deg, {}", drop.variety, drop.height * 1e3,
                    drop.inclination / config::units::degree.to_si, drop.orientation);
    bounce.add(condition, drop.bounce, drop.line);
    roll.add(condition, drop.roll, drop.line);
  }
  warnOutliers(bounce, "bounce_mm", limits.outlier_mads, data.warnings);
  warnOutliers(roll, "roll_mm", limits.outlier_mads, data.warnings);
}

void warnPiling(MeasuredData& data, const MeasuredDataLimits& limits) {
  SampleGroups angle;
  for (const PileMeasurement& pile : data.piles)
    angle.add(pile.variety, pile.angle, pile.line);
  warnOutliers(angle, "angle_deg", limits.outlier_mads, data.warnings);
}

std::string issuesText(const std::vector<MeasuredDataIssue>& issues) {
  constexpr size_t shown = 20;
  std::string text;
  for (size_t i = 0; i < std::min(shown, issues.size()); ++i)
    text += fmt::format("{}{}", i == 0 ? "" : "\n", issues[i].describe());
  if (issues.size() > shown)
    text += fmt::format("\n... and {} more problems", issues.size() - shown);
  return text;
}

} // namespace

std::string MeasuredDataIssue::describe() const {
  if (line <= 0)
    return fmt::format("{}: {}", file, message);
  if (column.empty())
    return fmt::format("{}:{}: {}", file, line, message);
  return fmt::format("{}:{}:{}: {}", file, line, column, message);
}

MeasuredDataError::MeasuredDataError(std::vector<MeasuredDataIssue> issues)
    : std::runtime_error(issuesText(issues)), issues_(std::move(issues)) {}

bool MeasuredData::hasImpacts() const {
  return kind == MeasuredKind::Strip && !strip.empty() &&
         std::all_of(strip.begin(), strip.end(),
                     [](const StripMeasurement& seed) { return seed.impact.has_value(); });
}

std::string kindName(MeasuredKind kind) {
  switch (kind) {
  case MeasuredKind::Strip:
    return "strip";
  case MeasuredKind::Throwing:
    return "throwing";
  case MeasuredKind::Piling:
    return "piling";
  }
  return "unknown";
}

MeasuredData parseMeasuredData(const std::string& text, const std::string& file_name,
                               const MeasuredDataLimits& limits) {
  IssueList issues(file_name);
  const CsvTable table = splitTable(text);
  if (table.rows.empty())
    issues.throwWith(table.header_line, "",
                     fmt::format("no rows: the file {}; it needs a header line and one row per "
                                 "measurement",
                                 table.header_line == 0 ? "is empty" : "has only a header"));
  const FormatSpec* format = recogniseFormat(table.header);
  if (format == nullptr)
    issues.throwWith(table.header_line, "",
                     fmt::format("the header ({}) matches no kind of measured data; {}",
                                 joined(table.header), formatsDescription()));
  const std::map<std::string, size_t> index = checkHeader(table, *format, issues);
  issues.throwIfAny();

  MeasuredData data;
  data.kind = format->kind;
  data.file = file_name;
  for (const CsvRow& row : table.rows) {
    if (row.cells.size() != table.header.size()) {
      issues.add(row.line, "",
                 fmt::format("{} cells where the header (line {}) has {} columns; give every "
                             "row one cell per column",
                             row.cells.size(), table.header_line, table.header.size()));
      continue;
    }
    RowReader reader(*format, index, row, issues);
    switch (format->kind) {
    case MeasuredKind::Strip:
      data.strip.push_back(readStripRow(reader));
      break;
    case MeasuredKind::Throwing:
      data.throws.push_back(readThrowRow(reader));
      break;
    case MeasuredKind::Piling:
      data.piles.push_back(readPileRow(reader));
      break;
    }
  }
  issues.throwIfAny();

  switch (data.kind) {
  case MeasuredKind::Strip:
    warnStrip(data, limits);
    break;
  case MeasuredKind::Throwing:
    warnThrowing(data, limits);
    break;
  case MeasuredKind::Piling:
    warnPiling(data, limits);
    break;
  }
  return data;
}

MeasuredData readMeasuredData(const std::filesystem::path& file, const MeasuredDataLimits& limits) {
  IssueList issues(file.string());
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error))
    issues.throwWith(0, "",
                     std::filesystem::exists(file, error)
                         ? "not a file; name the CSV file of measured data"
                         : "no such file; check the path of the measured data");
  std::ifstream stream(file);
  if (!stream)
    issues.throwWith(0, "", "cannot open the file; check its permissions");
  std::stringstream text;
  text << stream.rdbuf();
  return parseMeasuredData(text.str(), file.string(), limits);
}

} // namespace seedtwin::diagnose
