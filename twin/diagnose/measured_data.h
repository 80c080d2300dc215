#pragma once
// Measured data that `seedtwin diagnose` compares the twin with: tidy CSV files, one row per
// seed, throw or heap, in the units the paper prints (mm, m/s, degrees). Three kinds, told
// apart by their header (docs/measured-data.md):
//
//   strip     variety, belt_speed_mps, replicate, seed_id, x_mm, y_mm [, impact_x_mm, impact_y_mm]
//             final (and impact) positions on the strip-width bench (paper 5.4) in the tray
//             frame: x along travel from the tray's leading edge, y across from the seed's own
//             row line.
//   throwing  variety, height_mm, inclination_deg, orientation, replicate, bounce_mm, roll_mm
//             the seed-throwing test (paper 4.1): bounce = highest rise after the first
//             bounce, roll = largest distance from the point of impact.
//   piling    variety, replicate, angle_deg
//             the piling test (paper 2.3): the heap's angle of repose.
//
// Columns come in any order; '#' lines and blank lines are skipped; an unknown column is an
// error. Values are converted to SI (mm -> m, degrees -> rad) on reading.
//
// Bad data stops with MeasuredDataError listing every problem of the file, each as
// "FILE:LINE:COLUMN: what is wrong; what to do". Data that is well-formed but suspicious
// (a repeated seed id, a position off the tray, an outlier) is kept and reported as a
// MeasuredWarning naming the lines it concerns: no row read is ever dropped.

#include <Eigen/Dense>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace seedtwin::diagnose {

enum class MeasuredKind { Strip, Throwing, Piling };

// One seed at rest on the strip-width bench's tray.
struct StripMeasurement {
  std::string variety;
  double belt_speed = 0; // m/s
  int replicate = 0;
  int seed_id = 0;
  Eigen::Vector2d position =
      Eigen::Vector2d::Zero();           // m, tray frame (x along travel, y from the row line)
  std::optional<Eigen::Vector2d> impact; // m, tray frame; empty when the row gives no impact point
  int line = 0;                          // 1-based line in the file
};

// One seed dropped by the throwing test's nozzle. A row may leave bounce_mm or roll_mm empty
// (not both) when that value was not measured, e.g. the paper prints the mean roll on a 15 deg
// plane but not the bounce: the missing value is NaN here.
struct ThrowMeasurement {
  std::string variety;
  double height = 0;       // m, drop height
  double inclination = 0;  // rad, soil plane from the horizontal
  std::string orientation; // horizontal, lateral, vertical or random
  int replicate = 0;
  double bounce = 0; // m, highest rise after the first bounce (NaN: not measured)
  double roll = 0;   // m, largest distance from the point of impact (NaN: not measured)
  int line = 0;
};

// One heap of the piling test.
struct PileMeasurement {
  std::string variety;
  int replicate = 0;
  double angle = 0; // rad, angle of repose
  int line = 0;
};

struct MeasuredWarning {
  std::string message;
  std::vector<int> lines; // every row it concerns, ascending
};

// Plausibility limits; 0 = not checked. The diagnosis fills them from the layout (tray size).
struct MeasuredDataLimits {
  double tray_length = 0; // m, along travel
  double tray_width = 0;  // m, across travel
  // A value further than this many scaled MADs (1.4826 x median absolute deviation) from its
  // condition's median is an outlier; groups of fewer than 5 values are not judged.
  double outlier_mads = 5.0;
};

struct MeasuredData {
  MeasuredKind kind = MeasuredKind::Strip;
  std::string file; // as named to the reader
  std::vector<StripMeasurement> strip;
  std::vector<ThrowMeasurement> throws;
  std::vector<PileMeasurement> piles;
  std::vector<MeasuredWarning> warnings;

  bool hasImpacts() const; // strip data whose every row has an impact point
};

struct MeasuredDataIssue {
  std::string file;
  int line = 0;       // 1-based; 0 for the file as a whole
  std::string column; // the column concerned; empty for a whole line
  std::string message;

  std::string describe() const; // "strip.csv:12:y_mm: 'abc' is not a number; ..."
};

class MeasuredDataError : public std::runtime_error {
public:
  explicit MeasuredDataError(std::vector<MeasuredDataIssue> issues);
  const std::vector<MeasuredDataIssue>& issues() const { return issues_; }

private:
  std::vector<MeasuredDataIssue> issues_;
};

MeasuredData readMeasuredData(const std::filesystem::path& file,
                              const MeasuredDataLimits& limits = {});
// The same from text; `file_name` names it in messages (for tests).
MeasuredData parseMeasuredData(const std::string& text, const std::string& file_name,
                               const MeasuredDataLimits& limits = {});

std::string kindName(MeasuredKind kind); // "strip", "throwing", "piling"

} // namespace seedtwin::diagnose
