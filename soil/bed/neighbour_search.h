#pragma once
// Neighbour search of the soil bed: a uniform cell grid and a half Verlet list with a skin
// (LAMMPS GRANULAR style): a pair of spheres is listed once, under the larger of its two
// indices, when the gap between the two spheres is below the skin, and the list stays valid
// until some sphere has moved more than half the skin since it was built. Periodic directions
// use the minimum image.
//
// Plain arrays in, plain arrays out; bruteForceNeighbourPairs is the O(N^2) reference the
// tests compare with pair for pair.

#include "soil/contact/contact.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace seedtwin::soil {

// Minimum-image convention for periodic x and y. Valid while every listed pair is closer
// than half a period, which the bed checks when it is built (period >= 2 x list range).
struct PeriodicImage {
  bool periodic_x = false;
  bool periodic_y = false;
  double length = 0.0; // period along x, m
  double width = 0.0;  // period along y, m

  // The shortest periodic copy of a separation of up to 1.5 periods (positions are wrapped at
  // every rebuild and move less than half the skin between rebuilds). Comparisons, not a
  // division: this runs for every listed pair at every step.
  Vec3 shortest(Vec3 separation) const {
    if (periodic_x) {
      separation.x() = shortestAlong(separation.x(), length);
    }
    if (periodic_y) {
      separation.y() = shortestAlong(separation.y(), width);
    }
    return separation;
  }
  // Brings a position into [0, length) x [0, width) along the periodic directions.
  Vec3 wrapped(Vec3 position) const;

private:
  static double shortestAlong(double offset, double period) {
    if (offset > 0.5 * period) {
      return offset - period;
    }
    if (offset < -0.5 * period) {
      return offset + period;
    }
    return offset;
  }
};

// What a sphere takes part in. Excluded spheres are not binned; a pair is listed only when at
// least one of its spheres moves (two boundary spheres never exert forces that matter).
enum class SphereRole : std::uint8_t { Excluded = 0, Boundary = 1, Moving = 2 };

struct NeighbourInput {
  std::span<const Vec3> positions;       // sphere centres, m
  std::span<const double> radii;         // m
  std::span<const std::uint32_t> bodies; // spheres of one body never pair
  std::span<const SphereRole> roles;
  PeriodicImage image;
  double skin = 0.0; // m
};

class CellGrid {
public:
  // Bins every non-excluded sphere. cell_size must be >= the largest r_i + r_j + skin.
  void build(const NeighbourInput& input, double cell_size);

  // Calls visit(sphere) for every binned sphere in the cells that can hold a sphere centre
  // within `range` of point (a superset; the caller checks the distance), in a fixed order.
  template <class Visit>
  void forEachNear(const Vec3& point, double range, Visit&& visit) const;

  // Calls visit(sphere) for every binned sphere of the 27 cells around sphere `centre_cell`.
  int cellOf(const Vec3& position) const;
  std::span<const int> stencilOf(int cell, std::vector<int>& scratch) const;
  std::span<const std::uint32_t> spheresIn(int cell) const {
    return {cell_spheres_.data() + cell_start_[cell], cell_spheres_.data() + cell_start_[cell + 1]};
  }
  int cellCount() const { return cells_[0] * cells_[1] * cells_[2]; }

private:
  int axisCell(int axis, double coordinate) const;
  PeriodicImage image_;
  Vec3 origin_ = Vec3::Zero();
  Vec3 cell_size_ = Vec3::Ones();
  int cells_[3] = {1, 1, 1};
  bool periodic_[3] = {false, false, false};
  std::vector<std::uint32_t> cell_start_;   // CSR offsets, size cellCount() + 1
  std::vector<std::uint32_t> cell_spheres_; // sphere indices, ascending within a cell
};

// Half list in CSR form: the partners of sphere i are partners[offsets[i] .. offsets[i+1]),
// all < i and ascending. Why below and not above i: a loop over the listing spheres in index
// order then reads each partner's data after it has read that sphere's own, while it is still
// in the cache (docs/soil.md, "Partners behind the listing sphere").
struct HalfNeighbourList {
  std::vector<std::uint32_t> offsets;
  std::vector<std::uint32_t> partners;
  // The listing sphere of each pair (offsets inverted), so that the force loop can run over a
  // range of pairs as one flat, vectorisable loop.
  std::vector<std::uint32_t> owners;
  std::size_t pairCount() const { return partners.size(); }
};

void buildHalfNeighbourList(const NeighbourInput& input, const CellGrid& grid, int threads,
                            HalfNeighbourList& list);

// Every pair (i < j) the half list must contain, by testing all N^2 / 2 pairs; sorted.
std::vector<std::pair<std::uint32_t, std::uint32_t>>
bruteForceNeighbourPairs(const NeighbourInput& input);

// The listed pairs as (smaller, larger) index, sorted: the form of bruteForceNeighbourPairs.
std::vector<std::pair<std::uint32_t, std::uint32_t>> listedPairs(const HalfNeighbourList& list);

// Whether two spheres are listed (same rule for the grid search and the brute force).
inline bool isNeighbourPair(const NeighbourInput& input, std::uint32_t i, std::uint32_t j) {
  if (input.bodies[i] == input.bodies[j]) {
    return false;
  }
  if (input.roles[i] == SphereRole::Excluded || input.roles[j] == SphereRole::Excluded) {
    return false;
  }
  if (input.roles[i] != SphereRole::Moving && input.roles[j] != SphereRole::Moving) {
    return false;
  }
  const double range = input.radii[i] + input.radii[j] + input.skin;
  return input.image.shortest(input.positions[i] - input.positions[j]).squaredNorm() <
         range * range;
}

template <class Visit>
void CellGrid::forEachNear(const Vec3& point, double range, Visit&& visit) const {
  int low[3];
  int high[3];
  for (int axis = 0; axis < 3; ++axis) {
    const double offset = (point[axis] - range - origin_[axis]) / cell_size_[axis];
    const double end = (point[axis] + range - origin_[axis]) / cell_size_[axis];
    low[axis] = static_cast<int>(std::floor(offset));
    high[axis] = static_cast<int>(std::floor(end));
    if (periodic_[axis]) {
      if (high[axis] - low[axis] + 1 >= cells_[axis]) {
        low[axis] = 0;
        high[axis] = cells_[axis] - 1;
      }
    } else {
      low[axis] = std::max(low[axis], 0);
      high[axis] = std::min(high[axis], cells_[axis] - 1);
      if (low[axis] > high[axis]) {
        return;
      }
    }
  }
  for (int cz = low[2]; cz <= high[2]; ++cz) {
    for (int cy = low[1]; cy <= high[1]; ++cy) {
      const int wy = periodic_[1] ? ((cy % cells_[1]) + cells_[1]) % cells_[1] : cy;
      for (int cx = low[0]; cx <= high[0]; ++cx) {
        const int wx = periodic_[0] ? ((cx % cells_[0]) + cells_[0]) % cells_[0] : cx;
        for (std::uint32_t sphere : spheresIn((cz * cells_[1] + wy) * cells_[0] + wx)) {
          visit(sphere);
        }
      }
    }
  }
}

} // namespace seedtwin::soil
