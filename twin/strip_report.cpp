#include "twin/strip_report.h"

#include "machines/metering_wheel.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <sys/resource.h>

namespace seedtwin {

namespace {

double lateralOffset(const Layout& layout, const SeedOutcome& seed) {
  return seed.final_position.y() - layout.wheel.rows_y[static_cast<size_t>(seed.row)];
}

std::string jsonNumber(double value) {
  if (!std::isfinite(value))
    return "null";
  return fmt::format("{:.6g}", value);
}

} // namespace

double peakResidentMegabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0; // Linux reports KiB
}

StripSummary summariseStrip(const Layout& layout, const StripRunResult& result) {
  StripSummary summary;
  summary.seeds = static_cast<int>(result.seeds.size());
  summary.belt_speed = layout.belt.speed;
  summary.relative_throwing_speed = std::abs(
      machines::cellVelocity(layout.wheel, {machines::BeltMotion{layout.belt.speed, 0, 0}, 0}, 0)
          .x());
  const double seed_rate = layout.wheel.cells * layout.wheel.speed / (2.0 * M_PI); // 1/s per row
  summary.theoretical_spacing = layout.belt.speed / seed_rate;
  summary.deviating_threshold = layout.output.deviating_threshold;

  std::vector<double> offsets;
  std::vector<std::vector<double>> rows(layout.wheel.rows_y.size());
  double roll_sum = 0.0;
  double bounce_sum = 0.0;
  for (const SeedOutcome& seed : result.seeds) {
    summary.settled += seed.settled ? 1 : 0;
    offsets.push_back(lateralOffset(layout, seed));
    rows[static_cast<size_t>(seed.row)].push_back(seed.final_position.x());
    roll_sum += seed.roll;
    bounce_sum += seed.bounce;
  }
  summary.lateral = analysis::lateralSpread(offsets, layout.output.deviating_threshold);
  summary.spacing = analysis::spacingQuality(rows, summary.theoretical_spacing);
  if (!result.seeds.empty()) {
    summary.mean_roll = roll_sum / static_cast<double>(result.seeds.size());
    summary.mean_bounce = bounce_sum / static_cast<double>(result.seeds.size());
  }
  summary.statistics = result.statistics;
  summary.peak_rss_mb = peakResidentMegabytes();
  return summary;
}

std::string seedsCsv(const Layout& layout, const std::string& variety,
                     const StripRunResult& result) {
  std::string csv = "seed_id,row,variety,release_time_s,impact_x_mm,impact_y_mm,impact_speed_mps,"
                    "final_x_mm,final_y_mm,bounce_mm,roll_mm,settled\n";
  for (const SeedOutcome& seed : result.seeds) {
    const double row_y = layout.wheel.rows_y[static_cast<size_t>(seed.row)];
    const std::string impact_x =
        seed.impacted ? fmt::format("{:.4f}", seed.impact_point.x() * 1e3) : "";
    const std::string impact_y =
        seed.impacted ? fmt::format("{:.4f}", (seed.impact_point.y() - row_y) * 1e3) : "";
    csv +=
        fmt::format("{},{},{},{:.6f},{},{},{:.5f},{:.4f},{:.4f},{:.4f},{:.4f},{}\n", seed.seed_id,
                    seed.row, variety, seed.release_time, impact_x, impact_y, seed.impact_speed,
                    seed.final_position.x() * 1e3, lateralOffset(layout, seed) * 1e3,
                    seed.bounce * 1e3, seed.roll * 1e3, seed.settled ? "true" : "false");
  }
  return csv;
}

std::string summaryJson(const StripSummary& summary, const std::string& variety) {
  const auto& lateral = summary.lateral;
  const auto& spacing = summary.spacing;
  const auto& statistics = summary.statistics;
  return fmt::format(
      "{{\n"
      "  \"variety\": \"{}\",\n"
      "  \"seeds\": {},\n"
      "  \"settled\": {},\n"
      "  \"belt_speed_mps\": {},\n"
      "  \"relative_throwing_speed_mps\": {},\n"
      "  \"relative_width_mm\": {},\n"
      "  \"lateral_mean_mm\": {},\n"
      "  \"lateral_sd_mm\": {},\n"
      "  \"lateral_iqr_mm\": {},\n"
      "  \"lateral_w95_mm\": {},\n"
      "  \"deviating_percent\": {},\n"
      "  \"deviating_threshold_mm\": {},\n"
      "  \"mean_roll_mm\": {},\n"
      "  \"mean_bounce_mm\": {},\n"
      "  \"iso7256\": {{\n"
      "    \"theoretical_spacing_mm\": {},\n"
      "    \"spacings\": {},\n"
      "    \"multiples_index\": {},\n"
      "    \"miss_index\": {},\n"
      "    \"quality_of_feed_index\": {},\n"
      "    \"precision_cv\": {},\n"
      "    \"precision_sd_over_reference\": {}\n"
      "  }},\n"
      "  \"wall_s\": {},\n"
      "  \"steps\": {},\n"
      "  \"soil_steps\": {},\n"
      "  \"dem_time_step_s\": {},\n"
      "  \"simulated_time_s\": {},\n"
      "  \"soil_windows\": {},\n"
      "  \"active_particles_max\": {},\n"
      "  \"soil_sphere_steps\": {},\n"
      "  \"peak_rss_mb\": {}\n"
      "}}\n",
      variety, summary.seeds, summary.settled, jsonNumber(summary.belt_speed),
      jsonNumber(summary.relative_throwing_speed), jsonNumber(lateral.relative_width * 1e3),
      jsonNumber(lateral.mean * 1e3), jsonNumber(lateral.standard_deviation * 1e3),
      jsonNumber(lateral.interquartile_range * 1e3), jsonNumber(lateral.central_95_width * 1e3),
      jsonNumber(lateral.deviating_fraction * 100.0), jsonNumber(summary.deviating_threshold * 1e3),
      jsonNumber(summary.mean_roll * 1e3), jsonNumber(summary.mean_bounce * 1e3),
      jsonNumber(summary.theoretical_spacing * 1e3), spacing.spacings,
      jsonNumber(spacing.multiples_index * 100.0), jsonNumber(spacing.miss_index * 100.0),
      jsonNumber(spacing.quality_of_feed_index * 100.0), jsonNumber(spacing.precision_cv),
      jsonNumber(spacing.precision_sd_over_reference), jsonNumber(statistics.wall_seconds),
      statistics.steps, statistics.soil_steps, jsonNumber(statistics.dem_time_step),
      jsonNumber(statistics.simulated_time), statistics.windows_built,
      statistics.active_particles_max, statistics.soil_sphere_steps,
      jsonNumber(summary.peak_rss_mb));
}

std::vector<std::pair<std::string, double>> summaryFields(const StripSummary& summary) {
  const auto& lateral = summary.lateral;
  const auto& spacing = summary.spacing;
  return {{"seeds", summary.seeds},
          {"settled", summary.settled},
          {"belt_speed_mps", summary.belt_speed},
          {"relative_throwing_speed_mps", summary.relative_throwing_speed},
          {"relative_width_mm", lateral.relative_width * 1e3},
          {"lateral_mean_mm", lateral.mean * 1e3},
          {"lateral_sd_mm", lateral.standard_deviation * 1e3},
          {"lateral_iqr_mm", lateral.interquartile_range * 1e3},
          {"lateral_w95_mm", lateral.central_95_width * 1e3},
          {"deviating_percent", lateral.deviating_fraction * 100.0},
          {"mean_roll_mm", summary.mean_roll * 1e3},
          {"mean_bounce_mm", summary.mean_bounce * 1e3},
          {"multiples_index", spacing.multiples_index * 100.0},
          {"miss_index", spacing.miss_index * 100.0},
          {"quality_of_feed_index", spacing.quality_of_feed_index * 100.0},
          {"precision_cv", spacing.precision_cv},
          {"wall_s", summary.statistics.wall_seconds},
          {"steps", static_cast<double>(summary.statistics.steps)},
          {"active_particles_max", static_cast<double>(summary.statistics.active_particles_max)}};
}

plots::ScatterMap scatterMap(const Layout& layout, const std::string& variety,
                             const StripRunResult& result, const StripSummary& summary) {
  plots::ScatterMap map;
  map.tray_length = layout.tray.length;
  map.tray_width = layout.tray.width;
  map.impact_arrows = layout.output.impact_arrows;
  for (size_t row = 0; row < layout.wheel.rows_y.size(); ++row) {
    plots::ScatterRow scatter_row{layout.wheel.rows_y[row], layout.wheel.rows_y[row],
                                  layout.wheel.rows_y[row]};
    bool any = false;
    for (const SeedOutcome& seed : result.seeds) {
      if (static_cast<size_t>(seed.row) != row)
        continue;
      const double y = seed.final_position.y();
      scatter_row.outermost_low = any ? std::min(scatter_row.outermost_low, y) : y;
      scatter_row.outermost_high = any ? std::max(scatter_row.outermost_high, y) : y;
      any = true;
    }
    map.rows.push_back(scatter_row);
  }
  for (const SeedOutcome& seed : result.seeds) {
    plots::ScatterSeed drawn;
    drawn.x = seed.final_position.x();
    drawn.y = seed.final_position.y();
    const Eigen::Vector3d long_axis = seed.final_orientation * Eigen::Vector3d::UnitX();
    drawn.heading = std::atan2(long_axis.y(), long_axis.x());
    // The footprint of the long axis shrinks as the seed stands up.
    drawn.length = std::max(seed.length * long_axis.head<2>().norm(), seed.width);
    drawn.width = seed.width;
    if (seed.impacted) {
      drawn.impact_x = seed.impact_point.x();
      drawn.impact_y = seed.impact_point.y();
    }
    drawn.settled = seed.settled;
    map.seeds.push_back(drawn);
  }
  map.legend = {
      fmt::format("{}  |  belt {:.2f} m/s  |  relative throwing speed {:.2f} m/s", variety,
                  summary.belt_speed, summary.relative_throwing_speed),
      fmt::format("{} seeds ({} at rest)  |  relative width {:.1f} mm  |  lateral SD {:.1f} mm",
                  summary.seeds, summary.settled, summary.lateral.relative_width * 1e3,
                  summary.lateral.standard_deviation * 1e3),
      "blue: row lines, dashed red: lines through the outermost seeds, green: impact -> rest"};
  return map;
}

} // namespace seedtwin
