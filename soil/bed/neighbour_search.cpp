#include "soil/bed/neighbour_search.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace seedtwin::soil {

Vec3 PeriodicImage::wrapped(Vec3 position) const {
  if (periodic_x) {
    position.x() -= length * std::floor(position.x() / length);
    if (position.x() >= length) { // round-off of a tiny negative coordinate
      position.x() = 0.0;
    }
  }
  if (periodic_y) {
    position.y() -= width * std::floor(position.y() / width);
    if (position.y() >= width) {
      position.y() = 0.0;
    }
  }
  return position;
}

namespace {

// Caps the number of cells so that a particle flung far away does not allocate a huge grid:
// spheres beyond the grid are clamped into its edge cells, which stays correct (a clamped
// sphere is still visited by every stencil that could hold a neighbour) and only slower.
constexpr long long kMaxCellsPerSphere = 8;
constexpr long long kMinCellCap = 4096;

} // namespace

int CellGrid::axisCell(int axis, double coordinate) const {
  double scaled = (coordinate - origin_[axis]) / cell_size_[axis];
  if (periodic_[axis]) {
    scaled -= cells_[axis] * std::floor(scaled / cells_[axis]);
  }
  const int cell = static_cast<int>(std::floor(scaled));
  return std::clamp(cell, 0, cells_[axis] - 1);
}

int CellGrid::cellOf(const Vec3& position) const {
  return (axisCell(2, position.z()) * cells_[1] + axisCell(1, position.y())) * cells_[0] +
         axisCell(0, position.x());
}

void CellGrid::build(const NeighbourInput& input, double cell_size) {
  image_ = input.image;
  periodic_[0] = input.image.periodic_x;
  periodic_[1] = input.image.periodic_y;
  periodic_[2] = false;
  const std::size_t sphere_count = input.positions.size();

  Vec3 lower = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 upper = Vec3::Constant(std::numeric_limits<double>::lowest());
  std::size_t binned = 0;
  for (std::size_t sphere = 0; sphere < sphere_count; ++sphere) {
    if (input.roles[sphere] == SphereRole::Excluded) {
      continue;
    }
    lower = lower.cwiseMin(input.positions[sphere]);
    upper = upper.cwiseMax(input.positions[sphere]);
    ++binned;
  }
  if (binned == 0) {
    lower.setZero();
    upper.setZero();
  }
  const double periods[3] = {input.image.length, input.image.width, 0.0}; // z never periodic
  double size = cell_size;
  for (;;) {
    for (int axis = 0; axis < 3; ++axis) {
      if (periodic_[axis]) {
        origin_[axis] = 0.0;
        cells_[axis] = std::max(1, static_cast<int>(std::floor(periods[axis] / size)));
        cell_size_[axis] = periods[axis] / cells_[axis];
      } else {
        origin_[axis] = lower[axis];
        cells_[axis] =
            std::max(1, static_cast<int>(std::floor((upper[axis] - lower[axis]) / size)) + 1);
        cell_size_[axis] = size;
      }
    }
    const long long total = static_cast<long long>(cells_[0]) * cells_[1] * cells_[2];
    if (total <= std::max(kMinCellCap, kMaxCellsPerSphere * static_cast<long long>(binned))) {
      break;
    }
    size *= 1.25;
  }

  // Counting sort by cell; visiting spheres in index order keeps each cell ascending.
  const int cell_count = cellCount();
  cell_start_.assign(cell_count + 1, 0);
  std::vector<int> sphere_cell(sphere_count, -1);
  for (std::size_t sphere = 0; sphere < sphere_count; ++sphere) {
    if (input.roles[sphere] == SphereRole::Excluded) {
      continue;
    }
    sphere_cell[sphere] = cellOf(input.positions[sphere]);
    ++cell_start_[sphere_cell[sphere] + 1];
  }
  for (int cell = 0; cell < cell_count; ++cell) {
    cell_start_[cell + 1] += cell_start_[cell];
  }
  cell_spheres_.resize(binned);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t sphere = 0; sphere < sphere_count; ++sphere) {
    if (sphere_cell[sphere] >= 0) {
      cell_spheres_[fill[sphere_cell[sphere]]++] = static_cast<std::uint32_t>(sphere);
    }
  }
}

std::span<const int> CellGrid::stencilOf(int cell, std::vector<int>& scratch) const {
  const int cx = cell % cells_[0];
  const int cy = (cell / cells_[0]) % cells_[1];
  const int cz = cell / (cells_[0] * cells_[1]);
  scratch.clear();
  for (int dz = -1; dz <= 1; ++dz) {
    const int z = cz + dz;
    if (z < 0 || z >= cells_[2]) {
      continue;
    }
    for (int dy = -1; dy <= 1; ++dy) {
      int y = cy + dy;
      if (periodic_[1]) {
        y = (y + cells_[1]) % cells_[1];
      } else if (y < 0 || y >= cells_[1]) {
        continue;
      }
      for (int dx = -1; dx <= 1; ++dx) {
        int x = cx + dx;
        if (periodic_[0]) {
          x = (x + cells_[0]) % cells_[0];
        } else if (x < 0 || x >= cells_[0]) {
          continue;
        }
        scratch.push_back((z * cells_[1] + y) * cells_[0] + x);
      }
    }
  }
  // With fewer than three cells along a periodic axis two offsets name the same cell.
  std::sort(scratch.begin(), scratch.end());
  scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
  return scratch;
}

void buildHalfNeighbourList(const NeighbourInput& input, const CellGrid& grid, int threads,
                            HalfNeighbourList& list) {
  const std::size_t sphere_count = input.positions.size();
  list.offsets.assign(sphere_count + 1, 0);
  const int thread_count = std::max(1, threads);
  // Each thread lists a contiguous range of spheres; the ranges are joined in order, so the
  // list is the same for every thread count.
  std::vector<std::vector<std::uint32_t>> partners_of_thread(thread_count);
#pragma omp parallel num_threads(thread_count)
  {
    const int thread = omp_get_thread_num();
    const std::size_t begin = sphere_count * thread / thread_count;
    const std::size_t end = sphere_count * (thread + 1) / thread_count;
    std::vector<std::uint32_t>& partners = partners_of_thread[thread];
    std::vector<int> stencil_scratch;
    for (std::size_t sphere = begin; sphere < end; ++sphere) {
      if (input.roles[sphere] == SphereRole::Excluded) {
        continue;
      }
      const std::size_t first = partners.size();
      const auto i = static_cast<std::uint32_t>(sphere);
      for (int cell : grid.stencilOf(grid.cellOf(input.positions[sphere]), stencil_scratch)) {
        for (std::uint32_t j : grid.spheresIn(cell)) {
          if (j < i && isNeighbourPair(input, i, j)) {
            partners.push_back(j);
          }
        }
      }
      std::sort(partners.begin() + static_cast<std::ptrdiff_t>(first), partners.end());
      list.offsets[sphere + 1] = static_cast<std::uint32_t>(partners.size() - first);
    }
  }
  for (std::size_t sphere = 0; sphere < sphere_count; ++sphere) {
    list.offsets[sphere + 1] += list.offsets[sphere];
  }
  list.partners.clear();
  list.partners.reserve(list.offsets[sphere_count]);
  for (const auto& partners : partners_of_thread) {
    list.partners.insert(list.partners.end(), partners.begin(), partners.end());
  }
  list.owners.resize(list.partners.size());
  for (std::size_t sphere = 0; sphere < sphere_count; ++sphere) {
    std::fill(list.owners.begin() + list.offsets[sphere],
              list.owners.begin() + list.offsets[sphere + 1], static_cast<std::uint32_t>(sphere));
  }
}

std::vector<std::pair<std::uint32_t, std::uint32_t>>
bruteForceNeighbourPairs(const NeighbourInput& input) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  const auto sphere_count = static_cast<std::uint32_t>(input.positions.size());
  for (std::uint32_t i = 0; i < sphere_count; ++i) {
    for (std::uint32_t j = i + 1; j < sphere_count; ++j) {
      if (isNeighbourPair(input, i, j)) {
        pairs.emplace_back(i, j);
      }
    }
  }
  return pairs;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> listedPairs(const HalfNeighbourList& list) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  pairs.reserve(list.pairCount());
  for (std::size_t i = 0; i + 1 < list.offsets.size(); ++i) {
    for (std::uint32_t p = list.offsets[i]; p < list.offsets[i + 1]; ++p) {
      pairs.emplace_back(list.partners[p], static_cast<std::uint32_t>(i));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

} // namespace seedtwin::soil
