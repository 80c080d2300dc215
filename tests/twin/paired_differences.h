#pragma once
// Paired differences over an ensemble of throws (twin/throw_ensemble.h: throw k lands on the
// same grains in both arms): the mean difference and its standard error, the sample standard
// deviation over sqrt(n). The long tests turn them into Student t intervals.

#include <cmath>
#include <vector>

namespace seedtwin::testing {

struct PairedDifferences {
  int count = 0;
  double mean = 0.0;
  double standard_error = 0.0;
};

inline PairedDifferences pairedDifferences(const std::vector<double>& differences) {
  const double count = static_cast<double>(differences.size());
  PairedDifferences result;
  result.count = static_cast<int>(differences.size());
  for (const double difference : differences)
    result.mean += difference / count;
  double variance = 0.0;
  for (const double difference : differences)
    variance += (difference - result.mean) * (difference - result.mean) / (count - 1.0);
  result.standard_error = std::sqrt(variance / count);
  return result;
}

} // namespace seedtwin::testing
