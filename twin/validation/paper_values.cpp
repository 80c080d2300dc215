#include "twin/validation/paper_values.h"

#include "twin/config/config_error.h"
#include "twin/config/config_files.h"
#include "twin/config/suggest.h"
#include "twin/config/yaml_document.h"

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <map>
#include <yaml-cpp/yaml.h>

namespace seedtwin::validation {

namespace {

constexpr int kSchemaVersion = 1;

const std::vector<std::string> kOrientations = {"horizontal", "lateral", "vertical"};
const std::vector<std::string> kVarieties = {"SN42", "JD17", "ZD39"};

// The twin fields a `twin:` map may set; each may be one scalar or a list of them.
const std::vector<std::string> kConditionFields = {"variety",     "height_mm", "inclination_deg",
                                                   "orientation", "surface",   "belt_speed_mps"};

// A `twin:` map before expansion: each condition field's values as written.
struct TwinSpec {
  Experiment experiment = Experiment::Throwing;
  Measure measure = Measure::Roll;
  Reduction reduction = Reduction::Mean;
  std::map<std::string, std::vector<std::string>> fields;
  std::map<std::string, YAML::Mark> marks;
  std::vector<std::string> list_fields; // fields written as lists, in file order
  YAML::Mark mark;
};

std::string formatNumber(double value) {
  return fmt::format("{:g}", value);
}

class PaperValuesReader {
public:
  explicit PaperValuesReader(std::string name) : name_(std::move(name)) {}

  PaperValues read(const std::string& text) {
    const YAML::Node document = config::loadYamlDocument(text, name_);
    if (!document.IsMap())
      fail(document.Mark(), "the paper's values are a YAML map with 'version', 'source', "
                            "'replicates', 'agreement', 'values' and 'trends'");
    checkKeys(document, "the file",
              {"version", "source", "replicates", "agreement", "resolution", "values", "trends"});
    if (!document["version"] || number(document["version"], "version") != kSchemaVersion)
      fail(document.Mark(), fmt::format("'version: {}' is required", kSchemaVersion));
    PaperValues paper;
    paper.file = name_;
    paper.source = textOf(document["source"], "source");
    if (const YAML::Node replicates = document["replicates"]) {
      checkKeys(replicates, "'replicates'", {"piling", "throwing", "strip"});
      paper.replicates.piling = count(replicates["piling"], "replicates.piling");
      paper.replicates.throwing = count(replicates["throwing"], "replicates.throwing");
      paper.replicates.strip = count(replicates["strip"], "replicates.strip");
    }
    if (const YAML::Node agreement = document["agreement"]) {
      checkKeys(agreement, "'agreement'", {"relative"});
      paper.agreement_relative = number(agreement["relative"], "agreement.relative");
      if (paper.agreement_relative <= 0.0)
        fail(agreement["relative"].Mark(), "'agreement.relative' must be > 0");
    }
    if (document["resolution"]) {
      paper.resolution = number(document["resolution"], "resolution");
      if (paper.resolution < 0.0)
        fail(document["resolution"].Mark(), "'resolution' must be >= 0");
    }
    const YAML::Node values = document["values"];
    if (!values || !values.IsSequence() || values.size() == 0)
      fail(document.Mark(), "'values' must be a non-empty list of paper values");
    for (const YAML::Node& value : values)
      paper.values.push_back(readValue(value, paper.values));
    if (const YAML::Node trends = document["trends"]) {
      if (!trends.IsSequence())
        fail(trends.Mark(), "'trends' must be a list of trends");
      for (const YAML::Node& trend : trends)
        paper.trends.push_back(readTrend(trend, paper.values));
      for (PaperTrend& trend : paper.trends)
        trend.judge.resolution = paper.resolution;
    }
    return paper;
  }

private:
  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) const {
    config::failAtMark(name_, mark, message);
  }

  void checkKeys(const YAML::Node& map, const std::string& where,
                 const std::vector<std::string>& allowed) const {
    if (!map.IsMap())
      fail(map.Mark(), fmt::format("{} must be a map", where));
    for (const auto& item : map) {
      const std::string key = item.first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end())
        continue;
      const auto suggestion = config::suggestKey(key, "", allowed);
      fail(item.first.Mark(),
           fmt::format("unknown key '{}' in {}{}", key, where,
                       suggestion ? " (did you mean '" + *suggestion + "'?)"
                                  : fmt::format(" (it takes {})", fmt::join(allowed, ", "))));
    }
  }

  std::string textOf(const YAML::Node& node, const std::string& key) const {
    if (!node || !node.IsScalar() || node.Scalar().empty())
      fail(node ? node.Mark() : YAML::Mark::null_mark(),
           fmt::format("'{}' must be a non-empty text", key));
    return node.Scalar();
  }

  double number(const YAML::Node& node, const std::string& key) const {
    if (!node || !node.IsScalar())
      fail(node ? node.Mark() : YAML::Mark::null_mark(), fmt::format("'{}' must be a number", key));
    try {
      return node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node.Mark(), fmt::format("'{}' must be a number, not '{}'", key, node.Scalar()));
    }
  }

  int count(const YAML::Node& node, const std::string& key) const {
    const double value = number(node, key);
    if (value < 1.0 || value != static_cast<int>(value))
      fail(node.Mark(), fmt::format("'{}' must be a whole number >= 1", key));
    return static_cast<int>(value);
  }

  PaperValue readValue(const YAML::Node& node, const std::vector<PaperValue>& earlier) const {
    checkKeys(node, "a value",
              {"id", "what", "paper", "paper_text", "unit", "source", "paper_simulation_difference",
               "twin"});
    PaperValue value;
    value.id = textOf(node["id"], "id");
    for (const PaperValue& other : earlier)
      if (other.id == value.id)
        fail(node["id"].Mark(), fmt::format("duplicate value id '{}'", value.id));
    value.what = textOf(node["what"], "what");
    value.unit = textOf(node["unit"], "unit");
    value.source = textOf(node["source"], "source");
    if (node["paper"])
      value.paper = number(node["paper"], "paper");
    if (node["paper_text"])
      value.paper_text = textOf(node["paper_text"], "paper_text");
    if (!value.paper && value.paper_text.empty())
      fail(node.Mark(), fmt::format("value '{}' needs 'paper' (the printed number) or "
                                    "'paper_text' (what the paper says instead)",
                                    value.id));
    if (node["paper_simulation_difference"])
      value.paper_simulation_difference =
          number(node["paper_simulation_difference"], "paper_simulation_difference");
    if (!node["twin"])
      fail(node.Mark(), fmt::format("value '{}' needs 'twin', the condition that gives the "
                                    "twin's number",
                                    value.id));
    const TwinSpec spec = readTwinSpec(node["twin"]);
    if (spec.list_fields.size() > 1 ||
        (spec.list_fields.size() == 1) != (spec.reduction == Reduction::Range))
      fail(spec.mark, "a value's 'twin' has one condition, or one list with 'reduce: range'");
    if (!spec.list_fields.empty() && spec.list_fields.front() == "variety")
      fail(spec.marks.at("variety"), "a range is over the conditions of one variety");
    value.twin = quantityOf(spec, spec.fields);
    if (measureUnit(value.twin.measure) != value.unit)
      fail(node["unit"].Mark(),
           fmt::format("'unit: {}' does not match the twin's {} in {}", value.unit,
                       measureName(value.twin.measure), measureUnit(value.twin.measure)));
    return value;
  }

  TwinSpec readTwinSpec(const YAML::Node& node) const {
    std::vector<std::string> allowed = kConditionFields;
    allowed.insert(allowed.end(), {"experiment", "measure", "reduce"});
    checkKeys(node, "'twin'", allowed);
    TwinSpec spec;
    spec.mark = node.Mark();
    const std::string experiment = textOf(node["experiment"], "twin.experiment");
    if (experiment == "piling")
      spec.experiment = Experiment::Piling;
    else if (experiment == "throwing")
      spec.experiment = Experiment::Throwing;
    else if (experiment == "strip")
      spec.experiment = Experiment::Strip;
    else
      fail(node["experiment"].Mark(),
           fmt::format("unknown experiment '{}' (piling, throwing or strip)", experiment));
    spec.measure = readMeasure(node["measure"], spec.experiment);
    if (node["reduce"]) {
      const std::string reduce = textOf(node["reduce"], "twin.reduce");
      if (reduce != "range" && reduce != "mean")
        fail(node["reduce"].Mark(), fmt::format("unknown reduce '{}' (mean or range)", reduce));
      spec.reduction = reduce == "range" ? Reduction::Range : Reduction::Mean;
    }
    for (const auto& item : node) {
      const std::string key = item.first.Scalar();
      if (std::find(kConditionFields.begin(), kConditionFields.end(), key) ==
          kConditionFields.end())
        continue;
      spec.marks[key] = item.second.Mark();
      if (item.second.IsSequence()) {
        if (item.second.size() == 0)
          fail(item.second.Mark(), fmt::format("'{}' lists no values", key));
        spec.list_fields.push_back(key);
        for (const YAML::Node& entry : item.second)
          spec.fields[key].push_back(textOf(entry, key));
      } else {
        spec.fields[key].push_back(textOf(item.second, key));
      }
    }
    checkFields(spec);
    return spec;
  }

  Measure readMeasure(const YAML::Node& node, Experiment experiment) const {
    const std::string name = textOf(node, "twin.measure");
    const std::map<std::string, std::pair<Measure, Experiment>> measures = {
        {"angle", {Measure::Angle, Experiment::Piling}},
        {"bounce", {Measure::Bounce, Experiment::Throwing}},
        {"roll", {Measure::Roll, Experiment::Throwing}},
        {"relative_width", {Measure::RelativeWidth, Experiment::Strip}},
        {"lateral_sd", {Measure::LateralSd, Experiment::Strip}},
        {"deviating_share", {Measure::DeviatingShare, Experiment::Strip}}};
    const auto found = measures.find(name);
    if (found == measures.end() || found->second.second != experiment)
      fail(node.Mark(), fmt::format("'{}' is not a measure of the {} experiment (piling: angle; "
                                    "throwing: bounce, roll; strip: relative_width, lateral_sd, "
                                    "deviating_share)",
                                    name, experimentName(experiment)));
    return found->second.first;
  }

  // Which fields each experiment needs, and that their values are valid.
  void checkFields(const TwinSpec& spec) const {
    std::vector<std::string> needed = {"variety"};
    if (spec.experiment == Experiment::Throwing)
      needed.insert(needed.end(), {"height_mm", "inclination_deg", "orientation"});
    if (spec.experiment == Experiment::Strip)
      needed.insert(needed.end(), {"surface", "belt_speed_mps"});
    for (const std::string& field : needed)
      if (!spec.fields.contains(field))
        fail(spec.mark, fmt::format("the {} experiment's 'twin' needs '{}'",
                                    experimentName(spec.experiment), field));
    for (const auto& [field, values] : spec.fields) {
      if (std::find(needed.begin(), needed.end(), field) == needed.end())
        fail(spec.marks.at(field), fmt::format("'{}' is not a setting of the {} experiment", field,
                                               experimentName(spec.experiment)));
      for (const std::string& text : values) {
        if (field == "variety")
          checkMember(text, kVarieties, spec.marks.at(field), "variety");
        else if (field == "orientation")
          checkMember(text, kOrientations, spec.marks.at(field), "orientation");
        else if (field == "surface")
          checkMember(text, {"soil", "bare_belt"}, spec.marks.at(field), "surface");
        else
          number(YAML::Load(text), field);
      }
    }
  }

  void checkMember(const std::string& text, const std::vector<std::string>& allowed,
                   const YAML::Mark& mark, const std::string& what) const {
    if (std::find(allowed.begin(), allowed.end(), text) == allowed.end())
      fail(mark, fmt::format("unknown {} '{}' (one of {})", what, text, fmt::join(allowed, ", ")));
  }

  Condition conditionOf(const TwinSpec& spec,
                        const std::map<std::string, std::string>& chosen) const {
    Condition condition;
    condition.experiment = spec.experiment;
    condition.variety = chosen.at("variety");
    const auto numberOf = [&](const std::string& field) {
      return chosen.contains(field) ? YAML::Load(chosen.at(field)).as<double>() : 0.0;
    };
    condition.height_mm = numberOf("height_mm");
    condition.inclination_deg = numberOf("inclination_deg");
    condition.belt_speed_mps = numberOf("belt_speed_mps");
    if (chosen.contains("orientation"))
      condition.orientation = chosen.at("orientation");
    if (chosen.contains("surface"))
      condition.surface = chosen.at("surface") == "bare_belt" ? Surface::BareBelt : Surface::Soil;
    return condition;
  }

  // The quantity of `spec` with its fields as given; a Range spans its one list field.
  TwinQuantity quantityOf(const TwinSpec& spec,
                          const std::map<std::string, std::vector<std::string>>& fields) const {
    TwinQuantity quantity;
    quantity.measure = spec.measure;
    quantity.reduction = spec.reduction;
    std::map<std::string, std::string> chosen;
    std::string spanned;
    for (const auto& [field, values] : fields) {
      if (values.size() > 1 || (quantity.reduction == Reduction::Range &&
                                std::find(spec.list_fields.begin(), spec.list_fields.end(),
                                          field) != spec.list_fields.end()))
        spanned = field;
      else
        chosen[field] = values.front();
    }
    if (spanned.empty()) {
      quantity.conditions.push_back(conditionOf(spec, chosen));
      return quantity;
    }
    for (const std::string& value : fields.at(spanned)) {
      chosen[spanned] = value;
      quantity.conditions.push_back(conditionOf(spec, chosen));
    }
    return quantity;
  }

  TrendJudge readJudge(const YAML::Node& node) const {
    TrendJudge judge;
    if (!node)
      fail(YAML::Mark::null_mark(), "a trend needs 'judge'");
    if (node.IsScalar()) {
      const std::map<std::string, JudgeKind> kinds = {
          {"increasing", JudgeKind::Increasing},
          {"decreasing", JudgeKind::Decreasing},
          {"overall_increasing", JudgeKind::OverallIncreasing},
          {"minimum_inside", JudgeKind::MinimumInside}};
      const auto found = kinds.find(node.Scalar());
      if (found == kinds.end())
        fail(node.Mark(), fmt::format("unknown judge '{}' (increasing, decreasing, "
                                      "overall_increasing, minimum_inside, or a map with dip_at, "
                                      "at_most, nearly_constant, largest/smallest)",
                                      node.Scalar()));
      judge.kind = found->second;
      return judge;
    }
    checkKeys(node, "'judge'", {"dip_at", "at_most", "nearly_constant", "largest", "smallest"});
    if (node["dip_at"]) {
      judge.kind = JudgeKind::DipAt;
      judge.parameter = number(node["dip_at"], "judge.dip_at");
    } else if (node["at_most"]) {
      judge.kind = JudgeKind::AtMost;
      judge.parameter = number(node["at_most"], "judge.at_most");
    } else if (node["nearly_constant"]) {
      judge.kind = JudgeKind::NearlyConstant;
      judge.parameter = number(node["nearly_constant"], "judge.nearly_constant");
    } else {
      judge.kind = JudgeKind::Extremes;
      if (node["largest"])
        judge.largest = textOf(node["largest"], "judge.largest");
      if (node["smallest"])
        judge.smallest = textOf(node["smallest"], "judge.smallest");
    }
    if (node.size() != 1 && judge.kind != JudgeKind::Extremes)
      fail(node.Mark(), "a judge map has one key (largest and smallest may go together)");
    return judge;
  }

  PaperTrend readTrend(const YAML::Node& node, const std::vector<PaperValue>& values) const {
    checkKeys(node, "a trend", {"id", "statement", "source", "judge", "x", "twin", "values"});
    PaperTrend trend;
    trend.id = textOf(node["id"], "id");
    trend.statement = textOf(node["statement"], "statement");
    trend.source = textOf(node["source"], "source");
    trend.judge = readJudge(node["judge"]);
    std::vector<double> x_values;
    if (const YAML::Node x = node["x"]) {
      checkKeys(x, "'x'", {"name", "unit", "values"});
      trend.x_name = textOf(x["name"], "x.name");
      trend.x_unit = textOf(x["unit"], "x.unit");
      if (!x["values"] || !x["values"].IsSequence())
        fail(x.Mark(), "'x.values' must be a list of numbers");
      for (const YAML::Node& entry : x["values"])
        x_values.push_back(number(entry, "x.values"));
    }
    if (node["twin"].IsDefined() == node["values"].IsDefined())
      fail(node.Mark(), fmt::format("trend '{}' needs either 'twin' (a series of conditions) or "
                                    "'values' (a list of value ids)",
                                    trend.id));
    if (node["values"])
      trend.series.push_back(seriesOfValues(node["values"], values, trend.id));
    else
      trend.series = seriesOfSpec(readTwinSpec(node["twin"]));
    for (TrendSeries& series : trend.series) {
      if (!x_values.empty() && x_values.size() != series.points.size())
        fail(node["x"].Mark(), fmt::format("'x.values' has {} entries but the series has {} points",
                                           x_values.size(), series.points.size()));
      for (size_t i = 0; i < series.points.size() && !x_values.empty(); ++i) {
        series.points[i].x = x_values[i];
        // A numeric axis is labelled in the trend's own quantity ("0.57 m/s" of relative
        // throwing speed, not the belt speed it is set by); names (orientations) stay.
        if (node["twin"] && numericAxis(readTwinSpec(node["twin"])))
          series.points[i].label = fmt::format("{:g} {}", x_values[i], trend.x_unit);
      }
    }
    return trend;
  }

  TrendSeries seriesOfValues(const YAML::Node& node, const std::vector<PaperValue>& values,
                             const std::string& trend_id) const {
    if (!node.IsSequence() || node.size() < 2)
      fail(node.Mark(), "'values' must list at least two value ids");
    TrendSeries series;
    series.name = trend_id;
    for (const YAML::Node& entry : node) {
      const std::string id = textOf(entry, "values");
      const auto found = std::find_if(values.begin(), values.end(),
                                      [&](const PaperValue& value) { return value.id == id; });
      if (found == values.end())
        fail(entry.Mark(), fmt::format("no value with id '{}' above", id));
      series.points.push_back({id, static_cast<double>(series.points.size()), found->twin});
    }
    return series;
  }

  // The list field of a trend's `twin:` besides the variety, or "" when there is none.
  std::string axisOf(const TwinSpec& spec) const {
    std::string axis;
    for (const std::string& field : spec.list_fields)
      if (field != "variety") {
        if (!axis.empty())
          fail(spec.marks.at(field), "a trend has one axis: one list besides 'variety'");
        axis = field;
      }
    return axis;
  }

  bool numericAxis(const TwinSpec& spec) const {
    const std::string axis = axisOf(spec);
    return !axis.empty() && axis != "orientation" && axis != "surface";
  }

  // One series per variety; the other list field, if any, is the axis.
  std::vector<TrendSeries> seriesOfSpec(const TwinSpec& spec) const {
    if (spec.reduction == Reduction::Range)
      fail(spec.mark, "a trend's 'twin' is a series of means; take a range as a value and "
                      "list the values' ids instead");
    const std::string axis = axisOf(spec);
    std::vector<TrendSeries> all;
    for (const std::string& variety : spec.fields.at("variety")) {
      TrendSeries series;
      series.name = variety;
      std::map<std::string, std::vector<std::string>> fields = spec.fields;
      fields["variety"] = {variety};
      const std::vector<std::string> axis_values =
          axis.empty() ? std::vector<std::string>{""} : spec.fields.at(axis);
      for (size_t i = 0; i < axis_values.size(); ++i) {
        if (!axis.empty())
          fields[axis] = {axis_values[i]};
        SeriesPoint point;
        point.label = axis_values[i]; // empty without an axis: the series name says it
        point.x =
            numericAxis(spec) ? YAML::Load(axis_values[i]).as<double>() : static_cast<double>(i);
        TwinSpec single = spec;
        single.list_fields.clear();
        point.quantity = quantityOf(single, fields);
        series.points.push_back(point);
      }
      all.push_back(series);
    }
    return all;
  }

  std::string name_;
};

} // namespace

std::string experimentName(Experiment experiment) {
  switch (experiment) {
  case Experiment::Piling:
    return "piling";
  case Experiment::Throwing:
    return "throwing";
  case Experiment::Strip:
    return "strip";
  }
  return "?";
}

std::string measureName(Measure measure) {
  switch (measure) {
  case Measure::Angle:
    return "angle of repose";
  case Measure::Bounce:
    return "bounce";
  case Measure::Roll:
    return "roll";
  case Measure::RelativeWidth:
    return "relative width";
  case Measure::LateralSd:
    return "lateral SD";
  case Measure::DeviatingShare:
    return "deviating share";
  }
  return "?";
}

std::string measureUnit(Measure measure) {
  switch (measure) {
  case Measure::Angle:
    return "deg";
  case Measure::DeviatingShare:
    return "%";
  case Measure::Bounce:
  case Measure::Roll:
  case Measure::RelativeWidth:
  case Measure::LateralSd:
    return "mm";
  }
  return "?";
}

std::string Condition::key() const {
  switch (experiment) {
  case Experiment::Piling:
    return fmt::format("piling {}", variety);
  case Experiment::Throwing:
    return fmt::format("throwing {} {} mm {} deg {}", variety, formatNumber(height_mm),
                       formatNumber(inclination_deg), orientation);
  case Experiment::Strip:
    return fmt::format("strip {} {} {} m/s", variety,
                       surface == Surface::BareBelt ? "bare belt" : "soil",
                       formatNumber(belt_speed_mps));
  }
  return "?";
}

std::vector<std::pair<std::string, std::string>> Condition::point() const {
  std::vector<std::pair<std::string, std::string>> point = {{"seeds.variety", variety}};
  if (experiment == Experiment::Throwing) {
    point.emplace_back("throwing.height_mm", formatNumber(height_mm));
    point.emplace_back("throwing.inclination_deg", formatNumber(inclination_deg));
    point.emplace_back("throwing.orientation", orientation);
  }
  if (experiment == Experiment::Strip) {
    point.emplace_back("belt.surface", surface == Surface::BareBelt ? "bare_belt" : "tray_on_belt");
    point.emplace_back("belt.speed_mps", formatNumber(belt_speed_mps));
  }
  return point;
}

PaperValues parsePaperValues(const std::string& text, const std::string& name) {
  return PaperValuesReader(name).read(text);
}

PaperValues loadPaperValues(const std::string& path) {
  // As loadLayout: a path not on disk that names the compiled-in file is read from the
  // program, so `seedtwin validate` works from any folder.
  const std::string name = path.empty() ? kPaperValuesFile : path;
  const bool built_in = path.empty() || (!std::filesystem::exists(path) &&
                                         config::builtInConfigFiles().contains(path));
  const std::optional<std::string> text = config::readConfigFile({name, built_in});
  if (!text) {
    config::ConfigIssue issue;
    issue.where = {name, 0, 0, false};
    issue.message = "cannot read the paper's values (no such file)";
    throw config::ConfigError(std::vector<config::ConfigIssue>{issue});
  }
  return parsePaperValues(*text, name);
}

std::vector<Condition> requiredConditions(const PaperValues& paper) {
  std::vector<Condition> conditions;
  std::vector<std::string> keys;
  const auto add = [&](const TwinQuantity& quantity) {
    for (const Condition& condition : quantity.conditions)
      if (std::find(keys.begin(), keys.end(), condition.key()) == keys.end()) {
        keys.push_back(condition.key());
        conditions.push_back(condition);
      }
  };
  for (const PaperValue& value : paper.values)
    add(value.twin);
  for (const PaperTrend& trend : paper.trends)
    for (const TrendSeries& series : trend.series)
      for (const SeriesPoint& point : series.points)
        add(point.quantity);
  return conditions;
}

} // namespace seedtwin::validation
