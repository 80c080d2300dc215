#include "twin/sweep/grid_file.h"

#include "twin/config/config_error.h"
#include "twin/config/suggest.h"
#include "twin/config/yaml_document.h"

#include <algorithm>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <fstream>
#include <sstream>
#include <yaml-cpp/yaml.h>

namespace seedtwin::sweep {

namespace {

constexpr int kMaxReplicates = 1000; // as --replicates

// Built field by field: GCC 12 warns (-Wmaybe-uninitialized) on a braced issue list.
[[noreturn]] void failAt(config::SourceLocation where, const std::string& message) {
  config::ConfigIssue issue;
  issue.where = std::move(where);
  issue.message = message;
  throw config::ConfigError(std::vector<config::ConfigIssue>{issue});
}

class GridFileReader {
public:
  explicit GridFileReader(std::string name) : name_(std::move(name)) {}

  GridFile read(const std::string& text) {
    const YAML::Node document = config::loadYamlDocument(text, name_);
    if (!document.IsMap())
      fail({}, "a grid file is a YAML map with 'runs:' (a list of runs, each a map of key "
               "paths to values) and an optional 'replicates:'");
    GridFile grid;
    grid.design.written_as = name_;
    std::vector<std::string> seen;
    for (const auto& item : document) {
      const std::string key = item.first.IsScalar() ? item.first.Scalar() : "";
      if (std::find(seen.begin(), seen.end(), key) != seen.end())
        fail(item.first.Mark(), fmt::format("duplicate key '{}'", key));
      seen.push_back(key);
      if (key == "runs") {
        readRuns(item.second, grid.design);
      } else if (key == "replicates") {
        grid.replicates = readReplicates(item.second);
      } else {
        const auto suggestion = config::suggestKey(key, "", {"runs", "replicates"});
        fail(item.first.Mark(), fmt::format("unknown key '{}' in a grid file{}", key,
                                            suggestion ? " (did you mean '" + *suggestion + "'?)"
                                                       : " (it has 'runs' and 'replicates')"));
      }
    }
    if (grid.design.values.empty())
      fail({}, "missing 'runs:', the list of runs (each a map of key paths to values)");
    return grid;
  }

private:
  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) const {
    config::failAtMark(name_, mark, message);
  }

  config::SourceLocation at(const YAML::Mark& mark) const {
    return {name_, mark.line + 1, mark.column + 1};
  }

  void readRuns(const YAML::Node& runs, GridDimension& design) const {
    if (!runs.IsSequence() || runs.size() == 0)
      fail(runs.Mark(), "'runs' must be a non-empty list of runs, each a map of key paths to "
                        "values ({belt.speed_mps: 0.5, seeds.variety: SN42})");
    int number = 0;
    for (const YAML::Node& run : runs) {
      ++number;
      if (!run.IsMap() || run.size() == 0)
        fail(run.Mark(), fmt::format("run {} must be a map of layout key paths to values "
                                     "({{belt.speed_mps: 0.5}})",
                                     number));
      std::vector<std::string> keys;
      std::vector<std::string> values;
      std::vector<config::SourceLocation> written_at;
      for (const auto& assignment : run) {
        if (!assignment.first.IsScalar())
          fail(assignment.first.Mark(), fmt::format("run {}: keys must be key paths such as "
                                                    "belt.speed_mps",
                                                    number));
        const std::string key = assignment.first.Scalar();
        if (std::find(keys.begin(), keys.end(), key) != keys.end())
          fail(assignment.first.Mark(), fmt::format("run {} sets '{}' twice", number, key));
        if (!assignment.second.IsScalar())
          fail(assignment.second.Mark(),
               fmt::format("run {}: the value of '{}' must be a single value (a number or "
                           "a name); nested maps are written as key paths (friction.mu_s: 0.1)",
                           number, key));
        keys.push_back(key);
        values.push_back(assignment.second.Scalar());
        written_at.push_back(at(assignment.second.Mark()));
      }
      if (number == 1) {
        design.keys = keys;
      } else {
        std::vector<std::string> sorted_keys = keys;
        std::vector<std::string> sorted_first = design.keys;
        std::sort(sorted_keys.begin(), sorted_keys.end());
        std::sort(sorted_first.begin(), sorted_first.end());
        if (sorted_keys != sorted_first)
          fail(run.Mark(),
               fmt::format("run {} sets {}, but run 1 sets {}: every run of a "
                           "design sets the same keys",
                           number, fmt::join(keys, ", "), fmt::join(design.keys, ", ")));
      }
      // In the first run's key order, so the point reads the same for every run.
      std::vector<std::string> ordered_values;
      std::vector<config::SourceLocation> ordered_at;
      for (const std::string& key : design.keys) {
        const size_t k =
            static_cast<size_t>(std::find(keys.begin(), keys.end(), key) - keys.begin());
        ordered_values.push_back(values[k]);
        ordered_at.push_back(written_at[k]);
      }
      design.values.push_back(std::move(ordered_values));
      design.written_at.push_back(std::move(ordered_at));
    }
  }

  int readReplicates(const YAML::Node& node) const {
    int replicates = 0;
    try {
      replicates = node.as<int>();
    } catch (const YAML::Exception&) {
      fail(node.Mark(), "'replicates' must be a whole number of runs per design point");
    }
    if (replicates < 1 || replicates > kMaxReplicates)
      fail(node.Mark(), fmt::format("'replicates' is {}; it must be between 1 and {}", replicates,
                                    kMaxReplicates));
    return replicates;
  }

  std::string name_;
};

} // namespace

GridFile parseGridFile(const std::string& text, const std::string& name) {
  return GridFileReader(name).read(text);
}

GridFile loadGridFile(const std::string& path) {
  std::ifstream file(path);
  if (!file)
    failAt({path}, "cannot read the grid file (check the path)");
  std::stringstream text;
  text << file.rdbuf();
  return parseGridFile(text.str(), path);
}

} // namespace seedtwin::sweep
