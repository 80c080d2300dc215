#include "machines/height_field.h"

#include <algorithm>
#include <cmath>

namespace seedtwin::machines {

double HeightField::height(double x, double y) const {
  const double u = std::clamp((x - x0) / spacing, 0.0, static_cast<double>(columns - 1));
  const double v = std::clamp((y - y0) / spacing, 0.0, static_cast<double>(rows - 1));
  const int column = std::min(static_cast<int>(u), columns - 2);
  const int row = std::min(static_cast<int>(v), rows - 2);
  const double s = u - column;
  const double t = v - row;
  const auto at = [this](int c, int r) {
    return heights[static_cast<size_t>(r) * static_cast<size_t>(columns) + static_cast<size_t>(c)];
  };
  return (1.0 - t) * ((1.0 - s) * at(column, row) + s * at(column + 1, row)) +
         t * ((1.0 - s) * at(column, row + 1) + s * at(column + 1, row + 1));
}

HeightField sampleHeightField(const RandomSurface& surface, double x_min, double x_max,
                              double y_min, double y_max, double spacing) {
  HeightField field;
  field.x0 = x_min;
  field.y0 = y_min;
  field.spacing = spacing;
  field.columns = std::max(2, static_cast<int>(std::ceil((x_max - x_min) / spacing)) + 1);
  field.rows = std::max(2, static_cast<int>(std::ceil((y_max - y_min) / spacing)) + 1);
  field.heights.resize(static_cast<size_t>(field.columns) * static_cast<size_t>(field.rows));
  for (int row = 0; row < field.rows; ++row)
    for (int column = 0; column < field.columns; ++column)
      field.heights[static_cast<size_t>(row) * static_cast<size_t>(field.columns) +
                    static_cast<size_t>(column)] =
          surface.height(x_min + column * spacing, y_min + row * spacing);
  return field;
}

} // namespace seedtwin::machines
