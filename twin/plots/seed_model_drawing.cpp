#include "twin/plots/seed_model_drawing.h"

#include "twin/plots/cairo_output.h"

#include <algorithm>
#include <array>
#include <numbers>

namespace seedtwin::plots {

namespace {

constexpr double kPixelsPerMillimetre = 28.0;
constexpr double kPanelSize = 300.0;  // px, each view's square
constexpr double kPanelMargin = 24.0; // px
constexpr double kTitleHeight = 40.0;
constexpr double kCaptionLine = 20.0;

struct View {
  const char* name;
  int horizontal; // body axis drawn to the right
  int vertical;   // body axis drawn upwards
};

constexpr std::array<View, 3> kViews{{
    {"top: L right, W up", 0, 1},
    {"side: L right, T up", 0, 2},
    {"end: W right, T up", 1, 2},
}};

void drawView(cairo_t* cr, const SeedModelDrawing& drawing, const View& view, double left,
              double top) {
  const double scale = kPixelsPerMillimetre * 1e3; // px per m
  const double centre_x = left + 0.5 * kPanelSize;
  const double centre_y = top + 0.5 * kPanelSize;
  auto px = [&](double u) { return centre_x + u * scale; };
  auto py = [&](double v) { return centre_y - v * scale; };

  cairo_set_source_rgb(cr, 0.96, 0.96, 0.94);
  cairo_rectangle(cr, left, top, kPanelSize, kPanelSize);
  cairo_fill(cr);

  // Spheres, back to front along the viewing axis, translucent so overlaps show.
  const int depth_axis = 3 - view.horizontal - view.vertical;
  std::vector<std::size_t> order(drawing.spheres.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return drawing.spheres.centres[a][depth_axis] < drawing.spheres.centres[b][depth_axis];
  });
  cairo_set_line_width(cr, 1.2);
  for (std::size_t i : order) {
    const Eigen::Vector3d& centre = drawing.spheres.centres[i];
    cairo_new_path(cr);
    cairo_arc(cr, px(centre[view.horizontal]), py(centre[view.vertical]),
              drawing.spheres.radii[i] * scale, 0.0, 2.0 * std::numbers::pi);
    cairo_set_source_rgba(cr, 0.80, 0.62, 0.20, 0.30);
    cairo_fill_preserve(cr);
    cairo_set_source_rgba(cr, 0.40, 0.28, 0.05, 0.9);
    cairo_stroke(cr);
  }
  // Sphere centres, so the layout of the contact points reads through the overlaps.
  cairo_set_source_rgb(cr, 0.35, 0.0, 0.0);
  for (const Eigen::Vector3d& centre : drawing.spheres.centres) {
    cairo_new_path(cr);
    cairo_arc(cr, px(centre[view.horizontal]), py(centre[view.vertical]), 2.0, 0.0,
              2.0 * std::numbers::pi);
    cairo_fill(cr);
  }

  // The ellipsoid's outline in this view: an ellipse with the two semi-axes.
  const Eigen::Vector3d semi = drawing.axes.semiAxes();
  cairo_save(cr);
  cairo_translate(cr, centre_x, centre_y);
  cairo_scale(cr, semi[view.horizontal] * scale, semi[view.vertical] * scale);
  cairo_new_path(cr);
  cairo_arc(cr, 0.0, 0.0, 1.0, 0.0, 2.0 * std::numbers::pi);
  cairo_restore(cr);
  const double dashes[] = {6.0, 4.0};
  cairo_set_dash(cr, dashes, 2, 0.0);
  cairo_set_source_rgb(cr, 0.1, 0.3, 0.8);
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);

  cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
  drawText(cr, left + 6.0, top + 18.0, view.name, 13.0);
  // Scale bar, 1 mm.
  cairo_set_line_width(cr, 3.0);
  cairo_move_to(cr, left + 10.0, top + kPanelSize - 12.0);
  cairo_line_to(cr, left + 10.0 + kPixelsPerMillimetre, top + kPanelSize - 12.0);
  cairo_stroke(cr);
  drawText(cr, left + 16.0 + kPixelsPerMillimetre, top + kPanelSize - 7.0, "1 mm", 12.0);
}

} // namespace

void writeSeedModelDrawing(const SeedModelDrawing& drawing, const std::filesystem::path& png_path,
                           const std::filesystem::path& svg_path) {
  const double width = kPanelMargin + kViews.size() * (kPanelSize + kPanelMargin);
  const double height = kTitleHeight + kPanelSize + kPanelMargin +
                        kCaptionLine * static_cast<double>(drawing.captions.size()) + kPanelMargin;
  writePngAndSvg(
      width, height,
      [&](cairo_t* cr) {
        cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
        cairo_paint(cr);
        cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
        drawText(cr, kPanelMargin, 28.0, drawing.title, 18.0);
        for (std::size_t i = 0; i < kViews.size(); ++i)
          drawView(cr, drawing, kViews[i],
                   kPanelMargin + static_cast<double>(i) * (kPanelSize + kPanelMargin),
                   kTitleHeight);
        double caption_y = kTitleHeight + kPanelSize + kPanelMargin + 4.0;
        cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
        for (const std::string& caption : drawing.captions) {
          drawText(cr, kPanelMargin, caption_y, caption, 14.0);
          caption_y += kCaptionLine;
        }
      },
      png_path, svg_path);
}

} // namespace seedtwin::plots
