#pragma once
// A regular grid of surface heights: the rough soil surface of the rigid-soil fidelity, as
// Bullet collides with it (triangles between the grid points) and as the twin measures gaps
// to it (bilinear between the grid points, the same surface up to the choice of diagonal).
// Units SI.

#include "machines/soil_tray.h"

#include <vector>

namespace seedtwin::machines {

struct HeightField {
  double x0 = 0.0;             // m, x of column 0
  double y0 = 0.0;             // m, y of row 0
  double spacing = 0.0;        // m, between neighbouring grid points in x and in y
  int columns = 0;             // points along x
  int rows = 0;                // points along y
  std::vector<double> heights; // m, heights[row * columns + column]

  // Height of the surface at (x, y); outside the grid, the nearest edge's height.
  double height(double x, double y) const;
};

// The relief sampled over [x_min, x_max] x [y_min, y_max] at the given spacing (a few points
// per correlation length resolve it; the caller chooses).
HeightField sampleHeightField(const RandomSurface& surface, double x_min, double x_max,
                              double y_min, double y_max, double spacing);

} // namespace seedtwin::machines
