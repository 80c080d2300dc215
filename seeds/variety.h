#pragma once
// A soybean variety: the size distribution and density of its seeds. Units SI.
// The values come from configs/seeds/<name>.yaml (loaded in twin/, with their sources);
// the paper (Yan et al. 2022) prints only each variety's sphericity, see docs/seeds.md.
//
// Volume distribution. The paper measured L, W, T of 200 seeds per variety "to calculate the
// volume standard deviation" and generated its particles "according to the volume normal
// distribution" (section 3). With the ellipsoid volume V = pi/6 L W T and independent axes,
// first-order error propagation gives
//   mean(V) = pi/6 mean(L) mean(W) mean(T),
//   sd(V) / mean(V) = sqrt((sd(L)/mean(L))^2 + (sd(W)/mean(W))^2 + (sd(T)/mean(T))^2).
// Assumption where the paper is silent: the axes are independent. Real seeds that are long
// tend also to be wide, which would give a larger sd(V) (up to the sum of the three ratios).

#include "seeds/ellipsoid.h"

#include <string>

namespace seedtwin::seeds {

struct Variety {
  std::string name;               // "SN42", the file name of its YAML
  double length = 0.0;            // mean L, m
  double length_sd = 0.0;         // standard deviation of L, m
  double width = 0.0;             // mean W, m
  double width_sd = 0.0;          // m
  double thickness = 0.0;         // mean T, m
  double thickness_sd = 0.0;      // m
  double density = 0.0;           // particle (true) density, kg/m^3
  double hundred_seed_mass = 0.0; // mass of 100 seeds, kg
  double sphericity = 0.0;        // the paper's measured sphericity, 1 (0.9478 for SN42)
  bool operator==(const Variety&) const = default;
};

// A normal distribution of seed volumes, m^3.
struct VolumeDistribution {
  double mean = 0.0; // m^3
  double sd = 0.0;   // m^3
};

SeedAxes meanAxes(const Variety& variety);
VolumeDistribution volumeDistribution(const Variety& variety);

} // namespace seedtwin::seeds
