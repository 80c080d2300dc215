#pragma once
// The paper's reference values and trends that `seedtwin validate` compares the twin with,
// read from configs/paper/paper_values.yaml (compiled in, like the shipped layouts, so a
// fresh clone needs no /work/shared). Each value names its source in the paper and the twin
// condition that gives the comparable number; each trend names the series of conditions it
// is judged on and the judge. Values are in the paper's units (mm, deg, %).

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace seedtwin::validation {

// The built-in reference file, found like a shipped layout (twin/config/load_layout.cpp):
// from disk when the path exists, else from the copy compiled into seedtwin.
inline constexpr const char* kPaperValuesFile = "configs/paper/paper_values.yaml";

enum class Experiment { Piling, Throwing, Strip };
enum class Surface { Soil, BareBelt };

// What is read off a condition's runs, one number per replicate.
enum class Measure {
  Angle,          // deg, angle of repose of a heap (piling)
  Bounce,         // mm, highest rise after the first impact (throwing)
  Roll,           // mm, largest distance from the impact point (throwing)
  RelativeWidth,  // mm, range of the lateral offsets (strip, the paper's 5.4 definition)
  LateralSd,      // mm, SD of the lateral offsets (strip)
  DeviatingShare, // %, seeds beyond output.deviating_threshold_mm of their row line (strip)
};

// One condition the twin runs: an experiment, a variety and the experiment's settings.
struct Condition {
  Experiment experiment = Experiment::Throwing;
  std::string variety;
  double height_mm = 0.0;          // throwing: drop height
  double inclination_deg = 0.0;    // throwing: soil plane
  std::string orientation;         // throwing: horizontal, lateral, vertical
  Surface surface = Surface::Soil; // strip
  double belt_speed_mps = 0.0;     // strip

  // A text naming the condition uniquely, "throwing SN42 100 mm 0 deg vertical".
  std::string key() const;
  // The layout keys the condition sets, as `--set` pairs (seeds.variety first).
  std::vector<std::pair<std::string, std::string>> point() const;
};

enum class Reduction {
  Mean,  // the mean over the replicates of one condition
  Range, // the largest minus the smallest condition mean over several conditions
};

struct TwinQuantity {
  Measure measure = Measure::Roll;
  Reduction reduction = Reduction::Mean;
  std::vector<Condition> conditions; // one for Mean, the spanned ones for Range
};

struct PaperValue {
  std::string id; // "roll_at_15deg.SN42"
  std::string what;
  std::string unit;
  std::string source;          // section, figure or table of the paper
  std::optional<double> paper; // the printed number; none when the paper only plots it
  std::string paper_text;      // what the paper says instead of a number
  // The paper's own EDEM simulation's difference from its test, where it states one.
  std::optional<double> paper_simulation_difference;
  TwinQuantity twin;
};

enum class JudgeKind {
  Increasing,        // every step up
  Decreasing,        // every step down
  OverallIncreasing, // least-squares slope > 0 and last above first (single dips allowed)
  DipAt,             // the point at x = parameter is below its predecessor
  AtMost,            // every point <= parameter
  NearlyConstant,    // range of the points <= parameter x their mean
  MinimumInside,     // the smallest point is neither the first nor the last
  Extremes,          // the largest (and/or smallest) point has the given label
};

struct TrendJudge {
  JudgeKind kind = JudgeKind::Increasing;
  double parameter = 0.0;
  std::string largest; // Extremes: label of the expected largest point, empty = any
  std::string smallest;
  double resolution = 0.0; // the file's `resolution`: smaller differences do not count
};

struct SeriesPoint {
  std::string label; // the axis value as written ("vertical", "0.5") or a value's id
  double x = 0.0;    // from the trend's `x.values`, else the axis value, else the index
  TwinQuantity quantity;
};

// One series of a trend: a variety's points along the axis.
struct TrendSeries {
  std::string name; // the variety, or the trend's id when the series is a list of values
  std::vector<SeriesPoint> points;
};

struct PaperTrend {
  std::string id;
  std::string statement;
  std::string source;
  TrendJudge judge;
  std::string x_name; // the axis, for the report and the chart
  std::string x_unit;
  std::vector<TrendSeries> series; // the trend must hold in each
};

struct PaperReplicates {
  int piling = 3;
  int throwing = 5;
  int strip = 3;
};

struct PaperValues {
  std::string file;   // where they were read from
  std::string source; // the paper
  PaperReplicates replicates;
  double agreement_relative = 0.25; // a value agrees within this share of the paper's
  double resolution = 0.01;         // paper units; the paper prints two decimals
  std::vector<PaperValue> values;
  std::vector<PaperTrend> trends;
};

// `path` empty: the built-in kPaperValuesFile. Throws config::ConfigError naming the file,
// line and column of what is wrong.
PaperValues loadPaperValues(const std::string& path);
// The same from text; `name` is used in error messages.
PaperValues parsePaperValues(const std::string& text, const std::string& name);

// Every condition the values and trends need, each once, in order of first use.
std::vector<Condition> requiredConditions(const PaperValues& paper);

std::string experimentName(Experiment experiment);
std::string measureName(Measure measure);
std::string measureUnit(Measure measure);

} // namespace seedtwin::validation
