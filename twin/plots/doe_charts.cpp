#include "twin/plots/doe_charts.h"

#include "twin/plots/cairo_output.h"
#include "twin/plots/chart.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace seedtwin::plots {

namespace {

constexpr double kWidth = 560.0; // px
constexpr double kHeight = 420.0;
constexpr double kDoeLeft = 80.0;
constexpr double kDoeRight = 30.0;
constexpr double kDoeTop = 40.0;
constexpr double kDoeBottom = 55.0;

void drawFrame(cairo_t* cr) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, kDoeLeft, kDoeTop, kWidth - kDoeLeft - kDoeRight,
                  kHeight - kDoeTop - kDoeBottom);
  cairo_stroke(cr);
}

} // namespace

void writeParetoChart(const doe::StandardizedEffects& effects, const std::string& title,
                      const std::filesystem::path& png_path,
                      const std::filesystem::path& svg_path) {
  std::vector<doe::StandardizedEffect> sorted = effects.effects;
  std::sort(sorted.begin(), sorted.end(),
            [](const auto& a, const auto& b) { return std::abs(a.t) > std::abs(b.t); });
  double largest = std::isfinite(effects.critical_t) ? effects.critical_t : 0.0;
  for (const doe::StandardizedEffect& effect : sorted)
    largest = std::max(largest, std::isfinite(effect.t) ? std::abs(effect.t) : 0.0);
  const std::vector<double> ticks = niceTicks(0.0, std::max(largest, 1e-9));
  const double plot_width = kWidth - kDoeLeft - kDoeRight;
  const double plot_height = kHeight - kDoeTop - kDoeBottom;
  auto px = [&](double t) { return kDoeLeft + t / ticks.back() * plot_width; };
  const double bar_pitch = plot_height / static_cast<double>(std::max<size_t>(sorted.size(), 1));
  writePngAndSvg(
      kWidth, kHeight,
      [&](cairo_t* cr) {
        drawFrame(cr);
        drawText(cr, kDoeLeft, 24, title, 14);
        for (double tick : ticks) {
          cairo_set_source_rgb(cr, 0, 0, 0);
          cairo_move_to(cr, px(tick), kDoeTop + plot_height);
          cairo_line_to(cr, px(tick), kDoeTop + plot_height + 5);
          cairo_stroke(cr);
          drawText(cr, px(tick) - 8, kDoeTop + plot_height + 18, fmt::format("{:g}", tick), 11);
        }
        drawText(cr, kDoeLeft + 0.3 * plot_width, kHeight - 14, "standardized effect |t|", 12);
        for (size_t i = 0; i < sorted.size(); ++i) {
          const double top = kDoeTop + bar_pitch * (static_cast<double>(i) + 0.15);
          const double t = std::isfinite(sorted[i].t) ? std::abs(sorted[i].t) : 0.0;
          cairo_set_source_rgb(cr, 0.12, 0.47, 0.71);
          cairo_rectangle(cr, kDoeLeft, top, px(t) - kDoeLeft, 0.7 * bar_pitch);
          cairo_fill(cr);
          cairo_set_source_rgb(cr, 0, 0, 0);
          drawText(cr, 6, top + 0.45 * bar_pitch, sorted[i].term, 11);
        }
        if (std::isfinite(effects.critical_t)) {
          cairo_set_source_rgb(cr, 0.84, 0.15, 0.16);
          const double dashes[] = {6.0, 4.0};
          cairo_set_dash(cr, dashes, 2, 0);
          cairo_move_to(cr, px(effects.critical_t), kDoeTop);
          cairo_line_to(cr, px(effects.critical_t), kDoeTop + plot_height);
          cairo_stroke(cr);
          cairo_set_dash(cr, nullptr, 0, 0);
          drawText(cr, px(effects.critical_t) + 4, kDoeTop + plot_height - 6,
                   fmt::format("{:.3f} (p = 0.05)", effects.critical_t), 11);
        }
      },
      png_path, svg_path);
}

std::vector<std::array<double, 4>> contourSegments(const doe::ResponseSurface& surface,
                                                   const doe::FactorBox& box, double level,
                                                   int grid) {
  const int n = std::max(grid, 2);
  auto coordinate = [&](size_t axis, int index) {
    return box.low[axis] + (box.high[axis] - box.low[axis]) * index / (n - 1);
  };
  std::vector<double> values(static_cast<size_t>(n * n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      values[static_cast<size_t>(i * n + j)] =
          surface.predict({coordinate(0, i), coordinate(1, j)}) - level;
  std::vector<std::array<double, 4>> segments;
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) {
      // Corners counter-clockwise; a crossing on each edge whose ends differ in sign.
      const int corner_i[4] = {i, i + 1, i + 1, i};
      const int corner_j[4] = {j, j, j + 1, j + 1};
      std::vector<std::array<double, 2>> crossings;
      for (int edge = 0; edge < 4; ++edge) {
        const int a = edge, b = (edge + 1) % 4;
        const double va = values[static_cast<size_t>(corner_i[a] * n + corner_j[a])];
        const double vb = values[static_cast<size_t>(corner_i[b] * n + corner_j[b])];
        if ((va < 0.0) == (vb < 0.0))
          continue;
        const double fraction = va / (va - vb);
        const double xa = coordinate(0, corner_i[a]), xb = coordinate(0, corner_i[b]);
        const double ya = coordinate(1, corner_j[a]), yb = coordinate(1, corner_j[b]);
        crossings.push_back({xa + fraction * (xb - xa), ya + fraction * (yb - ya)});
      }
      for (size_t c = 0; c + 1 < crossings.size(); c += 2)
        segments.push_back(
            {crossings[c][0], crossings[c][1], crossings[c + 1][0], crossings[c + 1][1]});
    }
  return segments;
}

void writeResponseContour(const doe::ResponseSurface& surface, const ContourPlot& plot,
                          const std::filesystem::path& png_path,
                          const std::filesystem::path& svg_path) {
  if (surface.model.factors.size() != 2 || plot.box.low.size() != 2)
    throw std::invalid_argument("a contour plot needs a surface of two factors");
  constexpr int kGrid = 81;
  double lowest = INFINITY, highest = -INFINITY;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const double value = surface.predict(
          {plot.box.low[0] + (plot.box.high[0] - plot.box.low[0]) * i / (kGrid - 1),
           plot.box.low[1] + (plot.box.high[1] - plot.box.low[1]) * j / (kGrid - 1)});
      lowest = std::min(lowest, value);
      highest = std::max(highest, value);
    }
  const std::vector<double> levels = niceTicks(lowest, highest, 8);
  const std::vector<double> x_ticks = niceTicks(plot.box.low[0], plot.box.high[0]);
  const std::vector<double> y_ticks = niceTicks(plot.box.low[1], plot.box.high[1]);
  const double plot_width = kWidth - kDoeLeft - kDoeRight;
  const double plot_height = kHeight - kDoeTop - kDoeBottom;
  auto px = [&](double x) {
    return kDoeLeft + (x - plot.box.low[0]) / (plot.box.high[0] - plot.box.low[0]) * plot_width;
  };
  auto py = [&](double y) {
    return kDoeTop + plot_height -
           (y - plot.box.low[1]) / (plot.box.high[1] - plot.box.low[1]) * plot_height;
  };
  auto strokeLevel = [&](cairo_t* cr, double level) {
    for (const auto& segment : contourSegments(surface, plot.box, level, kGrid)) {
      cairo_move_to(cr, px(segment[0]), py(segment[1]));
      cairo_line_to(cr, px(segment[2]), py(segment[3]));
    }
    cairo_stroke(cr);
  };
  writePngAndSvg(
      kWidth, kHeight,
      [&](cairo_t* cr) {
        drawFrame(cr);
        drawText(cr, kDoeLeft, 24, plot.title, 14);
        for (double tick : x_ticks)
          if (tick >= plot.box.low[0] - 1e-12 && tick <= plot.box.high[0] + 1e-12) {
            cairo_move_to(cr, px(tick), kDoeTop + plot_height);
            cairo_line_to(cr, px(tick), kDoeTop + plot_height + 5);
            cairo_stroke(cr);
            drawText(cr, px(tick) - 10, kDoeTop + plot_height + 18, fmt::format("{:g}", tick), 11);
          }
        for (double tick : y_ticks)
          if (tick >= plot.box.low[1] - 1e-12 && tick <= plot.box.high[1] + 1e-12) {
            cairo_move_to(cr, kDoeLeft - 5, py(tick));
            cairo_line_to(cr, kDoeLeft, py(tick));
            cairo_stroke(cr);
            drawText(cr, kDoeLeft - 42, py(tick) + 4, fmt::format("{:g}", tick), 11);
          }
        drawText(cr, kDoeLeft + 0.45 * plot_width, kHeight - 14, plot.factors[0], 12);
        cairo_save(cr);
        cairo_translate(cr, 22, kDoeTop + 0.6 * plot_height);
        cairo_rotate(cr, -M_PI / 2);
        drawText(cr, 0, 0, plot.factors[1], 12);
        cairo_restore(cr);

        cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
        cairo_set_line_width(cr, 1.0);
        for (double level : levels)
          strokeLevel(cr, level);
        // Each level labelled at the middle segment of its line.
        for (double level : levels) {
          const auto segments = contourSegments(surface, plot.box, level, 21);
          if (!segments.empty())
            drawText(cr, px(segments[segments.size() / 2][0]) + 2,
                     py(segments[segments.size() / 2][1]) - 2, fmt::format("{:g}", level), 9);
        }
        if (plot.has_target) {
          cairo_set_source_rgb(cr, 0.84, 0.15, 0.16);
          cairo_set_line_width(cr, 2.5);
          strokeLevel(cr, plot.target);
          drawText(cr, kDoeLeft + 230, 24, fmt::format("thick line: the target {:g}", plot.target),
                   11);
        }
        cairo_set_source_rgb(cr, 0, 0, 0);
        for (const std::vector<double>& point : plot.design_points) {
          cairo_arc(cr, px(point[0]), py(point[1]), 2.5, 0, 2 * M_PI);
          cairo_fill(cr);
        }
        for (size_t s = 0; s < plot.solutions.size(); ++s) {
          const doe::Solution& solution = plot.solutions[s];
          cairo_set_source_rgb(cr, 0.12, 0.47, 0.71);
          cairo_arc(cr, px(solution.factors[0]), py(solution.factors[1]), 5.0, 0, 2 * M_PI);
          cairo_fill(cr);
          cairo_set_source_rgb(cr, 0, 0, 0);
          drawText(cr, px(solution.factors[0]) + 6, py(solution.factors[1]) - 6,
                   std::to_string(s + 1), 11);
        }
        drawText(cr, kDoeLeft + 8, kDoeTop + plot_height - 8, plot.response, 11);
      },
      png_path, svg_path);
}

} // namespace seedtwin::plots
