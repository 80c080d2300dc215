#pragma once
// Calibration by design of experiments, the paper's Section 3.3 as a driver: run a design
// (each run `replicates` times) through an evaluator, fit the response surface, check the
// runs, and optimise to the measured target. With the piling simulation as the evaluator
// and the measured angle of repose as the target, this is the paper's calibration of the
// static and rolling friction coefficients (Tables 4-8); `seedtwin calibrate` plugs the
// twin in here.
//
// The evaluator gets a run's natural factor values (in Design::factors order) and its
// repetition: how many evaluations at exactly these values came before (0-based; the
// design's centre runs and each run's replicates repeat a point). It returns the response.
// It is called in run order, replicate by replicate, from the calling thread; it must be
// deterministic in its arguments for the calibration to be reproducible (derive a
// simulation's seed from them: the repetition makes each centre run a heap of its own, so
// the pure error measures the scatter between them).

#include "twin/doe/analysis.h"
#include "twin/doe/design.h"

#include <functional>
#include <string>
#include <vector>

namespace seedtwin::doe {

using Evaluator = std::function<double(const std::vector<double>& natural_factors, int repetition)>;

struct CalibrationSettings {
  int replicates = 1;                // evaluations per design run, each a row of the table
  std::string response = "response"; // the response's name in reports
  SurfaceAnalysisSettings analysis;  // its `target` is the calibration target
};

struct CalibrationResult {
  Design design;
  SurfaceAnalysis analysis; // analysis.table holds every evaluation
};

// Runs are numbered 1, 2, ... in evaluation order (run order, then replicate). Throws
// std::invalid_argument when no target is set or the analysis fails.
CalibrationResult calibrate(const Design& design, const Evaluator& evaluate,
                            const CalibrationSettings& settings);

} // namespace seedtwin::doe
