#include "twin/doe/calibration.h"

#include <map>
#include <stdexcept>

namespace seedtwin::doe {

CalibrationResult calibrate(const Design& design, const Evaluator& evaluate,
                            const CalibrationSettings& settings) {
  if (!settings.analysis.target)
    throw std::invalid_argument("a calibration needs a target value of the response");
  if (settings.replicates < 1)
    throw std::invalid_argument("a calibration needs at least one replicate per run");
  ResponseTable table;
  table.source = design.description;
  table.response = settings.response;
  for (const Factor& factor : design.factors)
    table.factors.push_back(factor.name);
  const auto evaluations = static_cast<Eigen::Index>(design.runs.size()) * settings.replicates;
  table.factor_values.resize(evaluations, static_cast<Eigen::Index>(design.factors.size()));
  table.values.resize(evaluations);
  Eigen::Index row = 0;
  std::map<std::vector<double>, int> evaluations_at_point; // exact values: same point
  for (const DesignRun& run : design.runs) {
    const std::vector<double> natural = design.natural(run);
    for (int replicate = 0; replicate < settings.replicates; ++replicate, ++row) {
      for (size_t j = 0; j < natural.size(); ++j)
        table.factor_values(row, static_cast<Eigen::Index>(j)) = natural[j];
      table.values(row) = evaluate(natural, evaluations_at_point[natural]++);
      table.runs.push_back(static_cast<int>(row) + 1);
      table.lines.push_back(0);
    }
  }
  return CalibrationResult{design, analyseSurface(table, settings.analysis)};
}

} // namespace seedtwin::doe
