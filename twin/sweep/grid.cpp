#include "twin/sweep/grid.h"

#include "seeds/random.h"

#include "soil/bed/fnv_hash.h"

#include "twin/config/config_error.h"

#include <cmath>
#include <fmt/format.h>
#include <map>

namespace seedtwin::sweep {

using seeds::splitmix64;

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end - start));
    if (end == std::string::npos)
      return parts;
    start = end + 1;
  }
}

[[noreturn]] void fail(const std::string& written_as, const std::string& message) {
  config::ConfigIssue issue;
  issue.where.file = written_as;
  issue.message = message;
  throw config::ConfigError(std::vector<config::ConfigIssue>{issue});
}

double parseNumber(const std::string& specification, const std::string& text) {
  try {
    size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size() && std::isfinite(value))
      return value;
  } catch (const std::exception&) {
  }
  fail(specification, fmt::format("'{}' is not a number in first:last:step", text));
}

// "k=v;k=v;": the point as the seed hashes it.
std::string pointText(const std::vector<std::pair<std::string, std::string>>& point) {
  std::string text;
  for (const auto& [key, value] : point)
    text += key + "=" + value + ";";
  return text;
}

} // namespace

std::uint64_t textHash(const std::string& text) {
  soil::Fnv1a hash;
  hash.addBytes(text.data(), text.size());
  return hash.value();
}

GridAxis parseGridAxis(const std::string& specification, const std::string& option) {
  const std::string written_as = option + " " + specification;
  const size_t equals = specification.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == specification.size())
    fail(written_as, "expected key=v1,v2,... or key=first:last:step");
  GridAxis axis;
  axis.key = specification.substr(0, equals);
  axis.written_as = written_as;
  const std::string values = specification.substr(equals + 1);
  if (values.find(':') != std::string::npos) {
    const std::vector<std::string> range = split(values, ':');
    if (range.size() != 3)
      fail(written_as, "a range is first:last:step");
    const double first = parseNumber(written_as, range[0]);
    const double last = parseNumber(written_as, range[1]);
    const double step = parseNumber(written_as, range[2]);
    if (!(step > 0.0) || last < first)
      fail(written_as, "a range needs first <= last and step > 0");
    const int count = static_cast<int>(std::floor((last - first) / step + 1e-9)) + 1;
    for (int i = 0; i < count; ++i)
      axis.values.push_back(fmt::format("{:.10g}", first + i * step));
  } else {
    axis.values = split(values, ',');
  }
  for (const std::string& value : axis.values)
    if (value.empty())
      fail(written_as, "empty value in the list");
  return axis;
}

GridDimension singleAxis(const GridAxis& axis) {
  GridDimension dimension;
  dimension.keys = {axis.key};
  for (const std::string& value : axis.values)
    dimension.values.push_back({value});
  dimension.written_as = axis.written_as;
  return dimension;
}

GridDimension zipAxes(const std::vector<GridAxis>& axes) {
  GridDimension dimension;
  if (axes.empty())
    return dimension;
  for (const GridAxis& axis : axes) {
    if (axis.values.size() != axes.front().values.size())
      fail(axis.written_as,
           fmt::format("{} values, but {} has {}: zipped axes pair their values one to one, so "
                       "every --zip needs the same number of values",
                       axis.values.size(), axes.front().written_as, axes.front().values.size()));
    dimension.keys.push_back(axis.key);
  }
  dimension.values.resize(axes.front().values.size());
  for (const GridAxis& axis : axes)
    for (size_t i = 0; i < axis.values.size(); ++i)
      dimension.values[i].push_back(axis.values[i]);
  dimension.written_as = axes.front().written_as;
  return dimension;
}

std::vector<std::string> Grid::keys() const {
  std::vector<std::string> all;
  for (const GridDimension& dimension : dimensions)
    all.insert(all.end(), dimension.keys.begin(), dimension.keys.end());
  return all;
}

std::vector<std::string> SweepRun::overrides() const {
  std::vector<std::string> assignments;
  for (const auto& [key, value] : point)
    assignments.push_back(key + "=" + value);
  return assignments;
}

std::uint64_t runSeed(std::uint64_t sweep_seed,
                      const std::vector<std::pair<std::string, std::string>>& point,
                      int replicate) {
  return splitmix64(sweep_seed ^ textHash(pointText(point) + fmt::format("#{}", replicate)));
}

std::vector<SweepRun> expandGrid(const Grid& grid, int replicates, std::uint64_t sweep_seed) {
  std::map<std::string, std::string> dimension_of_key;
  for (const GridDimension& dimension : grid.dimensions)
    for (const std::string& key : dimension.keys) {
      const auto [found, added] = dimension_of_key.emplace(key, dimension.written_as);
      if (!added)
        fail(dimension.written_as, fmt::format("'{}' is already an axis of {}; a key can vary "
                                               "along one grid dimension only",
                                               key, found->second));
    }

  struct Point {
    std::vector<std::pair<std::string, std::string>> values;
    std::vector<config::SourceLocation> written_at;
  };
  std::vector<Point> points{{}};
  for (const GridDimension& dimension : grid.dimensions) {
    std::vector<Point> extended;
    for (const Point& point : points)
      for (size_t position = 0; position < dimension.values.size(); ++position) {
        Point longer = point;
        for (size_t k = 0; k < dimension.keys.size(); ++k) {
          longer.values.emplace_back(dimension.keys[k], dimension.values[position][k]);
          longer.written_at.push_back(dimension.written_at.empty()
                                          ? config::SourceLocation{dimension.written_as}
                                          : dimension.written_at[position][k]);
        }
        extended.push_back(std::move(longer));
      }
    points = std::move(extended);
  }

  std::vector<SweepRun> runs;
  std::map<std::string, int> replicates_so_far; // by point, for repeated points
  for (const Point& point : points) {
    int& first_replicate = replicates_so_far[pointText(point.values)];
    for (int replicate = first_replicate; replicate < first_replicate + replicates; ++replicate) {
      SweepRun run;
      run.index = static_cast<int>(runs.size());
      run.point = point.values;
      run.point_written_at = point.written_at;
      run.replicate = replicate;
      run.seed = runSeed(sweep_seed, point.values, replicate);
      run.id = fmt::format("run-{:016x}", run.seed);
      runs.push_back(std::move(run));
    }
    first_replicate += replicates;
  }
  return runs;
}

config::ConfigError pointingIntoTheGrid(const config::ConfigError& error, const SweepRun& run) {
  std::vector<config::ConfigIssue> issues = error.issues();
  for (config::ConfigIssue& issue : issues)
    for (size_t k = 0; k < run.point.size() && k < run.point_written_at.size(); ++k)
      if (issue.where.file == "--set " + run.point[k].first + "=" + run.point[k].second)
        issue.where = run.point_written_at[k];
  return config::ConfigError(std::move(issues));
}

} // namespace seedtwin::sweep
